"""CARLA PythonAPI's ``agents`` package as far as an agent imports it (LeTFuser bench's shim)."""
