"""A leaderboard-style agent that asks for the MAP track, as the leaderboard's dummy agent does."""

import carla
from leaderboard.autoagents.autonomous_agent import AutonomousAgent, Track


def get_entry_point():
    return 'MapTrackAgent'


class MapTrackAgent(AutonomousAgent):

    def setup(self, path_to_conf_file):
        self.track = Track.MAP

    def sensors(self):
        mount = {'x': 0.7, 'y': 0.0, 'z': 1.60, 'roll': 0.0, 'pitch': 0.0, 'yaw': 0.0}
        return [
            dict(mount, type='sensor.camera.rgb', width=800, height=600, fov=100, id='Center'),
            dict(mount, type='sensor.lidar.ray_cast', id='LIDAR'),
            dict(mount, type='sensor.other.radar', fov=30, id='RADAR'),
            dict(mount, type='sensor.other.gnss', id='GPS'),
            dict(mount, type='sensor.other.imu', id='IMU'),
            {'type': 'sensor.opendrive_map', 'reading_frequency': 1, 'id': 'OpenDRIVE'},
        ]

    def run_step(self, input_data, timestamp):
        control = carla.VehicleControl()
        control.steer = 0.0
        control.throttle = 0.0
        control.brake = 0.0
        control.hand_brake = False
        return control
