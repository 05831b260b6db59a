"""A minimal plug-in agent: python -m letfuser_bench.run --agent examples/my_agent.py

It asks for a speedometer only and drives straight on at about 4 m/s.
Replace run_step with your driving; see agents/base.py for the interface.
"""
from letfuser_bench.agents.base import AutonomousAgent, VehicleControl


def get_entry_point():
    return "MyAgent"  # the leaderboard's way to name the agent class


class MyAgent(AutonomousAgent):
    def setup(self, path_to_conf_file):
        self.target_speed = 4.0  # m/s

    def sensors(self):
        return [{"type": "sensor.speedometer", "id": "speed", "reading_frequency": 20}]

    def run_step(self, input_data, timestamp):
        speed = input_data["speed"][1]["speed"]  # forward speed, m/s
        throttle = 0.6 if speed < self.target_speed else 0.0
        return VehicleControl(steer=0.0, throttle=throttle, brake=0.0)
