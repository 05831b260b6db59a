"""Sensors of the CARLA substitute: cameras (rgb / depth / semantic rasteriser), lidar, gnss, imu, speedometer.

Public entry points:

* :class:`PreparedScene`, :class:`CameraRenderer`, :class:`RenderOutput` — the rasteriser;
* :class:`SensorSuite` — an agent's sensor list read into leaderboard ``input_data``;
* :func:`parse_sensor_specs`, :class:`SensorSpecError` and the spec dataclasses;
* :class:`EgoKinematics` and the pure readers :func:`read_gnss`, :func:`read_imu`,
  :func:`read_speedometer`; :func:`gnss_from_location` / :func:`location_from_gnss`;
* :class:`Lighting`, :func:`random_lighting`;
* CARLA formats: :func:`encode_depth`, :func:`decode_depth`, :func:`encode_semantic`, :func:`decode_semantic`;
* LeTFuser (the one home of the rig and its strips): :class:`CameraRig`, :data:`DEFAULT_RIG`,
  :func:`letfuser_sensor_dicts`, :data:`LETFUSER_RIG`, :data:`LETFUSER_RIG_WITH_SEMANTICS`, :func:`rgb_strip`,
  :func:`depth_strip`, :func:`semantic_strip`, :func:`build_strip`.
"""
from letfuser_bench.envs.sensors.carla_format import (
    DEPTH_FAR_M,
    bgra_to_rgb,
    decode_depth,
    decode_semantic,
    encode_depth,
    encode_semantic,
    rgb_to_bgra,
    semantic_palette_bgra,
)
from letfuser_bench.envs.sensors.kinematics import (
    EgoKinematics,
    compass_from_yaw,
    gnss_from_location,
    location_from_gnss,
    read_gnss,
    read_imu,
    read_speedometer,
)
from letfuser_bench.envs.sensors.letfuser_rig import (
    CAMERA_POSITIONS,
    DEFAULT_RIG,
    LETFUSER_RIG,
    LETFUSER_RIG_DICTS,
    LETFUSER_RIG_WITH_SEMANTICS,
    LETFUSER_RIG_WITH_SEMANTICS_DICTS,
    CameraRig,
    build_strip,
    depth_strip,
    letfuser_sensor_dicts,
    rgb_strip,
    rig_cameras,
    semantic_strip,
    strips_from_input_data,
)
from letfuser_bench.envs.sensors.lidar import LidarRenderer
from letfuser_bench.envs.sensors.lighting import DEFAULT_LIGHTING, Lighting, random_lighting
from letfuser_bench.envs.sensors.renderer import CameraRenderer, PreparedScene, RenderOutput
from letfuser_bench.envs.sensors.specs import (
    CameraSpec,
    GnssSpec,
    ImuSpec,
    LidarSpec,
    SensorSpec,
    SensorSpecError,
    SpeedometerSpec,
    check_sensor_limits,
    parse_sensor_spec,
    parse_sensor_specs,
    spec_to_dict,
)
from letfuser_bench.envs.sensors.suite import CameraFrame, SensorSuite
from letfuser_bench.envs.sensors.transforms import Mount, pinhole_intrinsics, rotation_matrix, sensor_world_pose

__all__ = [
    "DEPTH_FAR_M", "bgra_to_rgb", "decode_depth", "decode_semantic", "encode_depth", "encode_semantic", "rgb_to_bgra",
    "semantic_palette_bgra",
    "EgoKinematics", "compass_from_yaw", "gnss_from_location", "location_from_gnss", "read_gnss", "read_imu",
    "read_speedometer",
    "CAMERA_POSITIONS", "CameraRig", "DEFAULT_RIG", "letfuser_sensor_dicts", "rig_cameras",
    "LETFUSER_RIG", "LETFUSER_RIG_DICTS", "LETFUSER_RIG_WITH_SEMANTICS", "LETFUSER_RIG_WITH_SEMANTICS_DICTS",
    "build_strip", "depth_strip", "rgb_strip", "semantic_strip", "strips_from_input_data",
    "LidarRenderer", "DEFAULT_LIGHTING", "Lighting", "random_lighting",
    "CameraRenderer", "PreparedScene", "RenderOutput",
    "CameraSpec", "GnssSpec", "ImuSpec", "LidarSpec", "SensorSpec", "SensorSpecError", "SpeedometerSpec",
    "check_sensor_limits", "parse_sensor_spec", "parse_sensor_specs", "spec_to_dict",
    "CameraFrame", "SensorSuite",
    "Mount", "pinhole_intrinsics", "rotation_matrix", "sensor_world_pose",
]
