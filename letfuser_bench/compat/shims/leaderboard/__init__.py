"""``leaderboard`` (CARLA leaderboard 1.0) as far as an agent imports it: LeTFuser bench's shim."""
