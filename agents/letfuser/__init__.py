"""LeTFuser (Agand et al., CVPR-W 2023): model, controller and agent.

- :func:`build_model` — the network from a named config ("paper", "lite") and ablation flags;
- :func:`save_weights` / :func:`load_weights` — safetensors + JSON, :class:`WeightsError` on mismatch;
- :class:`LeTFuserController` — PID + MLP control combination;
- :class:`LeTFuserAgent` — the leaderboard agent.
"""
from .agent import AgentConfigError, LeTFuserAgent, get_entry_point
from .config import ABLATIONS, LeTFuserConfig, SDCConfig, lite_config, named_config, paper_config
from .controller import CONTROL_MODES, ControllerConfig, LeTFuserController, PIDController
from .model import LeTFuser, build_model
from .sensors import letfuser_sensors
from .weights import WeightsError, load_weights, read_weights_config, save_weights

__all__ = [
    "ABLATIONS",
    "AgentConfigError",
    "CONTROL_MODES",
    "ControllerConfig",
    "LeTFuser",
    "LeTFuserAgent",
    "LeTFuserConfig",
    "LeTFuserController",
    "PIDController",
    "SDCConfig",
    "WeightsError",
    "build_model",
    "get_entry_point",
    "letfuser_sensors",
    "lite_config",
    "load_weights",
    "named_config",
    "paper_config",
    "read_weights_config",
    "save_weights",
]
