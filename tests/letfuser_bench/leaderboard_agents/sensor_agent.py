"""A TransFuser-style SENSORS-track agent written for the CARLA leaderboard 1.0.

It reads three RGB cameras, GNSS, IMU and the speedometer, converts the
route's GPS points to local metres as CARLA agents do, and drives towards the
next route point with two PID loops; no perception. Nothing in it knows
LeTFuser bench.
"""
import math
from collections import deque

import carla
import numpy as np
from agents.navigation.local_planner import RoadOption
from leaderboard.autoagents import autonomous_agent
from leaderboard.envs.sensor_interface import SensorInterface  # noqa: F401 - imported as agents do
from srunner.scenariomanager.carla_data_provider import CarlaDataProvider  # noqa: F401
from srunner.scenariomanager.timer import GameTime

EARTH_RADIUS = 6378137.0


def get_entry_point():
    return 'SensorAgent'


class PID:
    def __init__(self, k_p, k_i, k_d, n=20):
        self.k_p, self.k_i, self.k_d = k_p, k_i, k_d
        self.window = deque([0.0] * n, maxlen=n)

    def step(self, error):
        self.window.append(error)
        integral = float(np.mean(self.window))
        derivative = self.window[-1] - self.window[-2]
        return self.k_p * error + self.k_i * integral + self.k_d * derivative


class SensorAgent(autonomous_agent.AutonomousAgent):

    def setup(self, path_to_conf_file):
        self.track = autonomous_agent.Track.SENSORS
        self.turn = PID(1.25, 0.75, 0.3)
        self.speed = PID(5.0, 0.5, 1.0)
        self.route = None
        self.times = []

    def sensors(self):
        cams = []
        for name, yaw in (('rgb_left', -60.0), ('rgb_front', 0.0), ('rgb_right', 60.0)):
            cams.append({'type': 'sensor.camera.rgb', 'x': 1.3, 'y': 0.0, 'z': 2.3, 'roll': 0.0, 'pitch': 0.0,
                         'yaw': yaw, 'width': 320, 'height': 160, 'fov': 60, 'id': name})
        return cams + [
            {'type': 'sensor.other.gnss', 'x': 0.0, 'y': 0.0, 'z': 0.0, 'roll': 0.0, 'pitch': 0.0, 'yaw': 0.0,
             'sensor_tick': 0.01, 'id': 'gps'},
            {'type': 'sensor.other.imu', 'x': 0.0, 'y': 0.0, 'z': 0.0, 'roll': 0.0, 'pitch': 0.0, 'yaw': 0.0,
             'sensor_tick': 0.05, 'id': 'imu'},
            {'type': 'sensor.speedometer', 'reading_frequency': 20, 'id': 'speed'},
        ]

    @staticmethod
    def _local(gps):
        lat, lon = gps[0], gps[1]
        return np.array([lon * math.pi * EARTH_RADIUS / 180.0,
                         -math.log(math.tan((90.0 + lat) * math.pi / 360.0)) * EARTH_RADIUS])

    def run_step(self, input_data, timestamp):
        if self.route is None:
            self.route = deque((self._local((p['lat'], p['lon'])), cmd) for p, cmd in self._global_plan)
        assert all(input_data[k][1].shape == (160, 320, 4) for k in ('rgb_left', 'rgb_front', 'rgb_right'))
        assert GameTime.get_time() == timestamp, "the harness ticks scenario_runner's clock"
        self.times.append(GameTime.get_time())
        pos = self._local(input_data['gps'][1])
        compass = float(input_data['imu'][1][-1])
        speed = float(input_data['speed'][1]['speed'])
        while len(self.route) > 1 and np.linalg.norm(self.route[0][0] - pos) < 4.0:
            self.route.popleft()
        target, command = self.route[0]
        assert isinstance(command, RoadOption)
        theta = compass - math.pi / 2.0  # compass 0 = north (-y); heading in the CARLA frame
        d = target - pos
        lateral = -math.sin(theta) * d[0] + math.cos(theta) * d[1]
        forward = math.cos(theta) * d[0] + math.sin(theta) * d[1]
        angle = math.atan2(lateral, max(forward, 1e-3))
        control = carla.VehicleControl()
        control.steer = float(np.clip(self.turn.step(angle), -1.0, 1.0))
        delta = float(np.clip(4.0 - speed, 0.0, 0.25))
        control.throttle = float(np.clip(self.speed.step(delta), 0.0, 0.75))
        control.brake = 0.0
        control.manual_gear_shift = False
        return control
