"""``srunner.scenariomanager`` (LeTFuser bench's shim)."""
