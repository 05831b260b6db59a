"""Random streams of the noisy sensors (lidar drop-off, GNSS and IMU noise), keyed per tick.

CARLA draws sensor noise from a per-sensor ``RandomEngine``; here every draw
of one sensor in one tick comes from its own generator, keyed by
``(seed, crc32(sensor id), frame, stream)``. The readings are therefore a
pure function of the route's seed, the sensor and the frame: the same run
gives the same noise bit for bit whatever process, worker or backend reads
it, however often a tick is read, and whatever other sensors the agent has.
The ``seed`` is the route's world seed (derived from the seed the run passes
to ``DrivingEnv.reset``).
"""
from __future__ import annotations

import zlib

import numpy as np

__all__ = ["tick_rng", "STREAM_LIDAR", "STREAM_GNSS", "STREAM_IMU"]

#: Stream tags: sensors of different kinds under one id never share draws.
STREAM_LIDAR = 1
STREAM_GNSS = 2
STREAM_IMU = 3


def tick_rng(seed: int, sensor_id: str, frame: int, stream: int) -> np.random.Generator:
    """The generator of one sensor's draws in one tick.

    Args:
        seed: the route's seed (non-negative int).
        sensor_id: the agent's id of the sensor.
        frame: the simulation frame number.
        stream: one of the ``STREAM_*`` tags.
    """
    key = [int(seed) & 0xFFFFFFFF, (int(seed) >> 32) & 0xFFFFFFFF, zlib.crc32(sensor_id.encode("utf-8")),
           int(frame) & 0xFFFFFFFF, (int(frame) >> 32) & 0xFFFFFFFF, int(stream)]
    return np.random.Generator(np.random.PCG64(np.random.SeedSequence(key)))
