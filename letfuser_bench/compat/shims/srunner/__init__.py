"""``srunner`` (scenario_runner) as far as a sensor-only agent imports it: LeTFuser bench's shim."""
