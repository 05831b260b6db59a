"""``leaderboard.autoagents``: the agent base class (LeTFuser bench's shim)."""
