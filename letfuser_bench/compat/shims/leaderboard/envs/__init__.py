"""``leaderboard.envs`` (LeTFuser bench's shim)."""
