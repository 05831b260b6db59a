"""``agents.navigation`` (LeTFuser bench's shim)."""
