"""The Gymnasium environment: a town, traffic, a route, the ego, sensors.

``DrivingEnv`` is registered as ``LeTFuserBench/Driving-v0`` on ``import letfuser_bench.envs``.
Gymnasium 1.x has no plugin hook that runs at interpreter start, so either import the
package or name the registering module in the id, which ``gym.make`` imports itself::

    gym.make("letfuser_bench.envs:LeTFuserBench/Driving-v0", config={...})
    import letfuser_bench.envs; gym.make("LeTFuserBench/Driving-v0", config={...})

The evaluation harness drives this same environment with the agent's sensor
list; a Gymnasium user drives it with the default LeTFuser observation.

Configuration (highway-env's way): ``DrivingEnv(config={...})`` merges the dict
into :meth:`DrivingEnv.default_config` (a classmethod that subclasses compose
through ``super().default_config()``); ``env.unwrapped.config`` is the merged
dict. The keyword arguments ``town``, ``scenario``, ``route``, ``sensors``,
``density``, ``lighting``, ``observation`` and ``episode`` fill the config keys
of the same name (give each in one place: a key both as a keyword and in
``config`` is refused). An unknown key is refused with the valid ones named.
The keys, their defaults and units:

* ``town`` ``"town05"``; ``scenario`` ``"1WN"`` | ``"1WA"``;
* ``route`` None (a seeded random route every reset), a :class:`RouteSpec`, a
  :class:`DenseRoute` or (K, 2) keypoints [m];
* ``route_length`` None (the random-route range of
  :func:`~letfuser_bench.envs.world.routing.random_route`) or ``(min, max)`` [m]
  of the random route (drawn uniformly in the range; the walk takes its first lane
  whole from the start point, so a route on a long street can be longer than max);
* ``sensors`` None | leaderboard sensor dicts; ``density`` None (normal traffic) |
  a preset name | :class:`TrafficDensity`; ``lighting`` None (fixed) | ``"random"`` | ``Lighting``;
* ``observation`` None (``"sensors"`` with a sensor list, else ``"letfuser"``) |
  ``"letfuser"`` | ``"sensors"`` | ``"state"`` | a highway-env observation dict;
* ``action`` ``{"type": "ContinuousAction", "normalised": False}`` (see Action);
* ``decision_repeat`` 1: physics ticks (1/20 s each) per env step, the action held,
  the reward summed; the step ends early at the tick the episode ends;
* ``episode`` ``LB1_EPISODE``: the :class:`EpisodeThresholds` that end an episode
  (e.g. ``dataclasses.replace(LB1_EPISODE, blocked_time_s=20.0)``);
* ``progress_reward`` 0.1 [per metre of route progress], ``collision_reward`` −10
  [per new collision], ``red_light_reward`` −5 [per red light run],
  ``off_route_reward`` −20 [once, when the episode ends off the route].

Observation (default, ``observation="letfuser"``), a ``spaces.Dict``:

* ``rgb`` uint8 (160, 768, 3): the left | front | right strip, RGB;
* ``depth`` float32 (160, 768): planar depth [m] of the same strip;
* ``gps`` float64 (2,): [lat, lon] [deg];
* ``compass`` float32 (1,): [rad], 0 = north, clockwise;
* ``speed`` float32 (1,): forward speed [m/s];
* ``target_point`` float32 (2,): the next route point of the global plan in
  the ego frame of the LeTFuser/TransFuser code (x to the right, y = −forward) [m];
* ``command`` Discrete(6): RoadOption of the route ahead, ``value − 1`` (VOID → LANEFOLLOW).

With ``observation="state"`` the observation is one float32 vector (9,) for
small policies: ``[speed [m/s], target_point x, y [m] (as above), command
one-hot (6)]``; with ``action={"type": "ContinuousAction", "normalised": True}``
this config passes stable-baselines3's ``check_env`` without a warning.

With ``observation="sensors"`` the observation holds one array per sensor id
of the given sensor list (cameras H×W×4 BGRA, gnss (3,), imu (7,), speedometer
(1,)), and ``info["input_data"]`` the leaderboard ``{id: (frame, data)}`` dict.

With ``observation={"type": "Kinematics" | "OccupancyGrid" | "TimeToCollision" |
"LidarObservation", ...}`` the observation is highway-env's own type of that name,
fed by a highway-env ``Road`` that mirrors the ego and NPC vehicles every tick
(see :mod:`letfuser_bench.envs.highway_observations` for the frames); the other
keys go to the type, and the observation space is the one it reports.

Action: by default ``Box([-1, 0, 0], [1, 1, 1])`` = ``[steer, throttle, brake]``.
With ``"normalised": True`` it is ``Box(-1, 1, (2,))`` = ``[steer, pedal]``:
``pedal ≥ 0`` is throttle, ``pedal < 0`` brake ``−pedal`` (the symmetric box
stable-baselines3 recommends).

Reward (per tick, summed over the ticks of a step): ``progress_reward × route
progress [m]`` plus ``collision_reward`` per new collision (the same actor counts
once per 5 s), ``red_light_reward`` per red light run, and ``off_route_reward``
when the episode ends off the route. ``terminated``: route completed or
left (30 m from the route); ``truncated``: route timeout (0.8 s per metre + 5 s)
or blocked 180 s (the thresholds of ``episode``, default ``envs.episode.LB1_EPISODE``).

``info`` carries the privileged state an expert or a data recorder needs: ego
pose and speed, route completion, light state ahead and distance to it, the
semantic strip (default observation), collisions of the step, hazards.
"""
from __future__ import annotations

import math
from numbers import Real
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from letfuser_bench.envs import ENV_ID
from letfuser_bench.envs.actors.ego import EgoParams, EgoState
from letfuser_bench.envs.actors.traffic import TrafficDensity
from letfuser_bench.envs.episode import LB1_EPISODE, EpisodeThresholds
from letfuser_bench.envs.highway_observations import HIGHWAY_OBSERVATION_TYPES, HighwayObservation
from letfuser_bench.envs.scenarios.base import ScenarioEvent, check_scenario
from letfuser_bench.envs.sensors import (
    DEPTH_FAR_M,
    LETFUSER_RIG_WITH_SEMANTICS_DICTS,
    EgoKinematics,
    Lighting,
    PreparedScene,
    SensorSuite,
    compass_from_yaw,
    gnss_from_location,
    random_lighting,
)
from letfuser_bench.envs.sensors.letfuser_rig import CAMERA_POSITIONS, DEFAULT_RIG, build_strip, strip_columns
from letfuser_bench.envs.sensors.specs import CameraSpec, GnssSpec, ImuSpec, LidarSpec, SpeedometerSpec
from letfuser_bench.envs.simulation import DT, World, validate_seed
from letfuser_bench.envs.world.commands import N_COMMANDS, RoadOption, command_index
from letfuser_bench.envs.world.routing import DenseRoute, downsample_indices, plan_route, random_route
from letfuser_bench.envs.world.semantics import colorize
from letfuser_bench.envs.world.signals import LightState
from letfuser_bench.envs.world.town import Town, make_town

__all__ = ["DrivingEnv", "ENV_ID", "RouteSpec", "STATE_FEATURES"]

SPEED_BOUND_MPS = 100.0  #: upper bound of the speed observations [m/s]
TARGET_POINT_BOUND_M = 1e4  #: bound of the target point observations, each axis [m]
#: the entries of the ``observation="state"`` vector, in order (speed [m/s], target point [m], command one-hot)
STATE_FEATURES: tuple[str, ...] = ("speed", "target_x", "target_y") + tuple(f"command_{i}" for i in range(N_COMMANDS))
_ACTION_TYPES = ("ContinuousAction",)
_OBSERVATION_MODES = ("letfuser", "sensors", "state")
_REWARD_KEYS = ("progress_reward", "collision_reward", "red_light_reward", "off_route_reward")
_SCENES: dict[str, PreparedScene] = {}


def prepared_scene(town: Town) -> PreparedScene:
    """The renderer's spatially indexed copy of a town's mesh (built once per process)."""
    if town.name not in _SCENES:
        _SCENES[town.name] = PreparedScene(town.mesh)
    return _SCENES[town.name]


class RouteSpec:
    """A route to drive: a dense route (or keypoints to plan) and the events on it."""

    def __init__(self, route: DenseRoute | np.ndarray, events: list[ScenarioEvent] | None = None,
                 route_id: str = "0") -> None:
        self.route = route
        self.events = list(events or [])
        self.route_id = route_id


def _density(value: TrafficDensity | str | None) -> TrafficDensity:
    if value is None:
        return TrafficDensity()
    if isinstance(value, TrafficDensity):
        return value
    if isinstance(value, str):
        return TrafficDensity.named(value)
    raise TypeError(f"density must be a TrafficDensity or a preset name, got {type(value).__name__}")


def _action_config(default: dict[str, Any], given: Any) -> dict[str, Any]:
    """The ``action`` config: ``given`` merged into ``default``; the type and keys checked."""
    if not isinstance(given, dict):
        raise TypeError(f"config action must be a dict like {default!r}, got {type(given).__name__}")
    merged = {**default, **given}
    unknown = sorted(set(merged) - set(default))
    if unknown:
        raise ValueError(f"unknown action config key(s) {', '.join(map(repr, unknown))}; "
                         f"valid keys: {', '.join(default)}")
    if merged["type"] not in _ACTION_TYPES:
        raise ValueError(f"action type must be one of {', '.join(_ACTION_TYPES)}, got {merged['type']!r}")
    if not isinstance(merged["normalised"], (bool, np.bool_)):
        raise TypeError(f"action normalised must be True or False, got {merged['normalised']!r}")
    return merged


def _episode(value: EpisodeThresholds | None) -> EpisodeThresholds:
    """The ``episode`` config: the thresholds as given, or None (``LB1_EPISODE``)."""
    if value is None:
        return LB1_EPISODE
    if not isinstance(value, EpisodeThresholds):
        raise TypeError(f"episode must be an EpisodeThresholds (e.g. dataclasses.replace(LB1_EPISODE, "
                        f"blocked_time_s=20.0)), got {type(value).__name__}")
    return value


class DrivingEnv(gym.Env):
    """Closed-loop driving in a LeTFuser-bench town.

    Args:
        town: town name (``town05`` evaluates; ``town01``..``town04``, ``town06`` train).
        scenario: ``"1WN"`` (normal traffic) or ``"1WA"`` (adversarial events).
        route: a :class:`RouteSpec`, a :class:`DenseRoute`, (K, 2) keypoints [m], or None
            for a seeded random route at every reset.
        sensors: leaderboard sensor dicts (``observation="sensors"``); None = the LeTFuser rig.
        density: background traffic (:class:`TrafficDensity` or 'none'/'light'/'normal'/'busy').
        render_mode: None or ``"rgb_array"`` (composite frame).
        lighting: None (fixed), ``"random"`` (drawn per reset from the seed), or a ``Lighting``.
        observation: ``"letfuser"``, ``"sensors"``, ``"state"``, or a highway-env observation config
            ``{"type": "Kinematics" | "OccupancyGrid" | "TimeToCollision" | "LidarObservation", ...}``.
        episode: when an episode ends and how collisions are deduplicated
            (:class:`~letfuser_bench.envs.episode.EpisodeThresholds`); None = the leaderboard 1.0
            values (``LB1_EPISODE``). The harness passes its rule set's ``episode_thresholds()``.
        config: the config dict merged into :meth:`default_config` (see the module docstring for
            every key); the keyword arguments above fill the keys of their name (None = not given).
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    @classmethod
    def default_config(cls) -> dict[str, Any]:
        """The default configuration; a subclass composes its own as highway-env does::

            @classmethod
            def default_config(cls):
                config = super().default_config()
                config.update({"route_length": (40.0, 80.0)})
                return config

        Units: ``route_length`` [m]; rewards per metre of progress (``progress_reward``) or per
        event (the others); ``decision_repeat`` in physics ticks of 1/20 s.
        """
        return {
            "town": "town05",
            "scenario": "1WN",
            "route": None,
            "route_length": None,
            "sensors": None,
            "density": None,
            "lighting": None,
            "observation": None,
            "action": {"type": "ContinuousAction", "normalised": False},
            "decision_repeat": 1,
            "episode": LB1_EPISODE,
            "progress_reward": 0.1,
            "collision_reward": -10.0,
            "red_light_reward": -5.0,
            "off_route_reward": -20.0,
        }

    def __init__(
        self,
        town: str | None = None,
        scenario: str | None = None,
        route: RouteSpec | DenseRoute | np.ndarray | None = None,
        sensors: list[dict[str, Any]] | None = None,
        density: TrafficDensity | str | None = None,
        render_mode: str | None = None,
        lighting: Lighting | str | None = None,
        observation: str | dict[str, Any] | None = None,
        episode: EpisodeThresholds | None = None,
        *,
        config: dict[str, Any] | None = None,
    ) -> None:
        super().__init__()
        keywords = dict(town=town, scenario=scenario, route=route, sensors=sensors, density=density,
                        lighting=lighting, observation=observation, episode=episode)
        self.config = self._merged_config(config, {k: v for k, v in keywords.items() if v is not None})
        c = self.config
        self.episode = c["episode"]
        self.town = make_town(c["town"])
        self.scenario = check_scenario(c["scenario"])
        self.density = _density(c["density"])
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.render_mode = render_mode
        lighting = c["lighting"]
        if lighting not in (None, "random") and not isinstance(lighting, Lighting):
            raise ValueError("lighting must be None, 'random' or a Lighting")
        self.lighting_option = lighting
        self.highway_observation: HighwayObservation | None = None
        observation, sensors = c["observation"], c["sensors"]
        if isinstance(observation, dict):
            ego = EgoParams()
            self.highway_observation = HighwayObservation(self.town, observation, (ego.length, ego.width),
                                                          lambda: self.np_random)
            observation = "highway"
        self.observation_mode = observation or ("sensors" if sensors is not None else "letfuser")
        if self.observation_mode not in _OBSERVATION_MODES + ("highway",):
            raise ValueError(f"observation must be one of {', '.join(map(repr, _OBSERVATION_MODES))} or a "
                             f"highway-env observation config "
                             f"{{'type': one of {', '.join(HIGHWAY_OBSERVATION_TYPES)}}}, "
                             f"got {self.observation_mode!r}")
        self._route_option = c["route"]
        self._decision_repeat = c["decision_repeat"]
        if self._decision_repeat != 1:  # one env step (and one rendered frame) per decision
            self.metadata = {**type(self).metadata, "render_fps": 1.0 / (DT * self._decision_repeat)}
        self._normalised_action = bool(c["action"]["normalised"])
        scene = prepared_scene(self.town)
        self._rig = SensorSuite(LETFUSER_RIG_WITH_SEMANTICS_DICTS, scene)
        self._strip_columns = strip_columns()  # the rig's frames feed strips only: columns a strip drops aren't drawn
        self._gnss_ref = (0.0, 0.0)
        if self.observation_mode == "sensors":
            self.suite = SensorSuite(sensors or [], scene)
            self.observation_space = self._sensor_space(self.suite)
        elif self.highway_observation is not None:
            self.suite = SensorSuite(sensors or [], scene)
            self.observation_space = self.highway_observation.space
        elif self.observation_mode == "state":
            self.suite = SensorSuite(sensors or [], scene)
            n = len(STATE_FEATURES)
            low = np.full(n, 0.0, np.float32)
            high = np.full(n, 1.0, np.float32)
            high[0] = SPEED_BOUND_MPS
            low[1:3], high[1:3] = -TARGET_POINT_BOUND_M, TARGET_POINT_BOUND_M
            self.observation_space = spaces.Box(low, high, dtype=np.float32)
        else:
            self.suite = self._rig
            self.observation_space = spaces.Dict({
                "rgb": spaces.Box(0, 255, (DEFAULT_RIG.height, DEFAULT_RIG.strip_width, 3), np.uint8),
                "depth": spaces.Box(0.0, DEPTH_FAR_M, (DEFAULT_RIG.height, DEFAULT_RIG.strip_width), np.float32),
                "gps": spaces.Box(-90.0, 90.0, (2,), np.float64),
                "compass": spaces.Box(0.0, 2 * np.pi, (1,), np.float32),
                "speed": spaces.Box(0.0, SPEED_BOUND_MPS, (1,), np.float32),
                "target_point": spaces.Box(-TARGET_POINT_BOUND_M, TARGET_POINT_BOUND_M, (2,), np.float32),
                "command": spaces.Discrete(N_COMMANDS),
            })
        if self._normalised_action:
            self.action_space = spaces.Box(-1.0, 1.0, (2,), np.float32)
        else:
            self.action_space = spaces.Box(np.array([-1.0, 0.0, 0.0], np.float32),
                                           np.array([1.0, 1.0, 1.0], np.float32), dtype=np.float32)
        self.world: World | None = None
        self.route: DenseRoute | None = None
        self.events: list[ScenarioEvent] = []
        self.scenario_runner = None
        self._last_frames: dict[str, Any] = {}
        self._last_input: dict[str, Any] = {}
        self._last_control = np.zeros(3)

    # ------------------------------------------------------------------ configuration
    @classmethod
    def _merged_config(cls, config: dict[str, Any] | None, keywords: dict[str, Any]) -> dict[str, Any]:
        """``default_config()`` updated with ``config`` and the given keyword arguments, validated.

        Raises:
            TypeError: ``config`` is not a dict, or a value has the wrong type.
            ValueError: an unknown key (the valid ones named), a key given twice, or a bad value.
        """
        merged = cls.default_config()
        if config is None:
            config = {}
        if not isinstance(config, dict):
            raise TypeError(f"config must be a dict, got {type(config).__name__}")
        unknown = sorted(set(config) - set(merged), key=str)
        if unknown:
            raise ValueError(f"unknown DrivingEnv config key(s) {', '.join(map(repr, unknown))}; "
                             f"valid keys: {', '.join(merged)}")
        twice = sorted(set(config) & set(keywords))
        if twice:
            raise ValueError(f"DrivingEnv: {', '.join(twice)} given both as a keyword argument and in config; "
                             "give each in one place")
        action = dict(merged["action"])
        merged.update(config)
        merged.update(keywords)
        merged["action"] = _action_config(action, merged["action"])
        merged["episode"] = _episode(merged["episode"])
        repeat = merged["decision_repeat"]
        if not isinstance(repeat, (int, np.integer)) or isinstance(repeat, bool) or repeat < 1:
            raise ValueError(f"config decision_repeat must be an integer >= 1 (physics ticks per step), got {repeat!r}")
        for key in _REWARD_KEYS:
            value = merged[key]
            if not isinstance(value, Real) or isinstance(value, bool) or not math.isfinite(value):
                raise ValueError(f"config {key} must be a finite number, got {value!r}")
        length = merged["route_length"]
        if length is not None:
            ok = isinstance(length, (tuple, list)) and len(length) == 2 and \
                all(isinstance(x, Real) and not isinstance(x, bool) and math.isfinite(x) for x in length) and \
                0 < length[0] <= length[1]
            if not ok:
                raise ValueError(f"config route_length must be None or (min, max) metres with 0 < min <= max, "
                                 f"got {length!r}")
            merged["route_length"] = (float(length[0]), float(length[1]))
        return merged

    # ------------------------------------------------------------------ spaces
    @staticmethod
    def _sensor_space(suite: SensorSuite) -> spaces.Dict:
        d: dict[str, spaces.Space] = {}
        for s in suite.specs:
            if isinstance(s, CameraSpec):
                d[s.id] = spaces.Box(0, 255, (s.height, s.width, 4), np.uint8)
            elif isinstance(s, GnssSpec):
                d[s.id] = spaces.Box(-np.inf, np.inf, (3,), np.float64)
            elif isinstance(s, ImuSpec):
                d[s.id] = spaces.Box(-np.inf, np.inf, (7,), np.float64)
            elif isinstance(s, SpeedometerSpec):
                d[s.id] = spaces.Box(-np.inf, np.inf, (1,), np.float32)
            elif isinstance(s, LidarSpec):
                pass  # variable size: only in info["input_data"]
        return spaces.Dict(d)

    # ------------------------------------------------------------------ life cycle
    def reset(self, *, seed: int | None = None, options: dict[str, Any] | None = None) -> tuple[dict, dict]:
        if seed is not None:
            validate_seed(seed)
        super().reset(seed=seed)
        options = dict(options or {})
        world_seed = int(self.np_random.integers(0, 2**31 - 1))
        self.world = World(self.town, self.density, seed=world_seed)
        route_opt = options.get("route", self._route_option)
        spec = self._route_spec(route_opt)
        self.route = spec.route
        self.events = spec.events
        if not self.events and self.scenario == "1WA" and route_opt is None:
            from letfuser_bench.envs.scenarios.adversarial import random_events

            self.events = random_events(self.town, self.route, self.np_random)
        light_opt = options.get("lighting", self.lighting_option)
        self.lighting = random_lighting(self.np_random) if light_opt == "random" else (
            light_opt if isinstance(light_opt, Lighting) else None)
        r = self.route
        self.world.reset(EgoState(float(r.points[0, 0]), float(r.points[0, 1]), float(r.yaw[0]), 0.0))
        from letfuser_bench.envs.scenarios.adversarial import ScenarioRunner

        self.scenario_runner = ScenarioRunner(self.world, r, self.events if self.scenario == "1WA" else [],
                                              np.random.default_rng(world_seed + 1))
        self._plan = downsample_indices(r)
        self._route_fwd = np.gradient(r.points, axis=0)
        self._plan_pos = 0
        self._progress_index = 0
        self._timeout = self.episode.route_timeout_s(r.length)
        self._still_time = 0.0
        self._last_collision: dict[tuple[int, int], float] = {}
        self._red_seen: set[int] = set()
        self._last_control = np.zeros(3)
        self.last_collisions = []
        obs = self._observe()
        return obs, self._info([])

    def _route_spec(self, route_opt: Any) -> RouteSpec:
        if isinstance(route_opt, RouteSpec):
            r = route_opt.route
            if not isinstance(r, DenseRoute):
                r = plan_route(self.town, np.asarray(r))
            return RouteSpec(r, route_opt.events, route_opt.route_id)
        if isinstance(route_opt, DenseRoute):
            return RouteSpec(route_opt)
        if route_opt is not None:
            return RouteSpec(plan_route(self.town, np.asarray(route_opt, np.float64)))
        rng = np.random.default_rng(int(self.np_random.integers(2**31 - 1)))
        length = self.config["route_length"]
        if length is None:
            return RouteSpec(random_route(self.town, rng))
        return RouteSpec(random_route(self.town, rng, min_length=length[0], max_length=length[1]))

    def step(self, action: np.ndarray) -> tuple[Any, float, bool, bool, dict]:
        """Hold ``action`` for ``decision_repeat`` physics ticks (fewer if the episode ends).

        Returns the observation after the last tick, the reward summed over the ticks,
        ``terminated``, ``truncated`` and ``info`` (its ``collisions`` those of every tick).
        """
        if self.world is None:
            raise RuntimeError("call reset() before step()")
        steer, throttle, brake = self._control(action)
        w = self.world
        c = self.config
        reward = 0.0
        collisions: list = []
        terminated = truncated = False
        for _ in range(self._decision_repeat):
            w.ego_intent = self._next_connector()
            report = w.step(steer, throttle, brake)
            collisions.extend(report.collisions)
            self.scenario_runner.tick(w.time)
            reward += self._reward(report.collisions)
            terminated, truncated = self._done()
            if terminated and self._off_route:
                reward += c["off_route_reward"]
            if terminated or truncated:
                break
        self.last_collisions = collisions
        obs = self._observe()
        return obs, float(reward), terminated, truncated, self._info(collisions)

    def _control(self, action: np.ndarray) -> tuple[float, float, float]:
        """``(steer, throttle, brake)`` of an action of the action space, clipped to it (also kept for the HUD)."""
        a = np.asarray(action, np.float64).reshape(-1)
        if self._normalised_action:
            if a.shape != (2,) or not np.all(np.isfinite(a)):
                raise ValueError(f"action must be 2 finite numbers [steer, pedal] in [-1, 1] "
                                 f"(pedal > 0 throttle, < 0 brake), got {action!r}")
            a = np.clip(a, -1.0, 1.0)
            a = np.array([a[0], max(0.0, a[1]), max(0.0, -a[1])])  # pedal: throttle | brake
        else:
            if a.shape != (3,) or not np.all(np.isfinite(a)):
                raise ValueError(f"action must be 3 finite numbers [steer, throttle, brake], got {action!r}")
            a = np.clip(a, self.action_space.low, self.action_space.high)
        self._last_control = a
        return float(a[0]), float(a[1]), float(a[2])

    # ------------------------------------------------------------------ progress & reward
    def _reward(self, collisions: list) -> float:
        r, w = self.route, self.world
        pos = w.ego.state.position
        old = self._progress_index
        k = old
        fwd = self._route_fwd
        while k < len(r) - 1 and float(np.dot(pos - r.points[k], fwd[k])) > 0:
            k += 1
        self._progress_index = k
        cfg = self.config
        reward = cfg["progress_reward"] * float(r.cum[k] - r.cum[old])
        for c in collisions:
            key = (int(c.cls), c.other_id)
            if w.time - self._last_collision.get(key, -np.inf) > self.episode.collision_dedup_time_s:
                reward += cfg["collision_reward"]
            self._last_collision[key] = w.time
        lane = w.ego_lane
        lights = w.traffic.lights
        if lane >= 0 and lights.lane_state[lane] != LightState.OFF:
            end_d = w.town.lanes.length[lane] - w.ego_s
            if end_d < 0.5 and lights.lane_state[lane] == LightState.RED and lane not in self._red_seen:
                self._red_seen.add(lane)
                reward += cfg["red_light_reward"]
        return reward

    def _next_connector(self, within: float = 8.0) -> int:
        """The intersection connector the route enters within ``within`` metres of the ego, or -1."""
        r = self.route
        k = self._progress_index
        L = self.town.lanes
        end = int(np.searchsorted(r.cum, r.cum[min(k, len(r) - 1)] + within))
        for i in range(k, min(end + 1, len(r))):
            lane = int(r.lanes[i])
            if L.junction[lane] >= 0 and self.town.graph.junctions[L.junction[lane]].is_intersection:
                return lane
        return -1

    def _done(self) -> tuple[bool, bool]:
        r, w = self.route, self.world
        pos = w.ego.state.position
        e = self.episode
        completed = self._progress_index >= len(r) - 2 and \
            float(np.linalg.norm(pos - r.points[-1])) < e.completion_distance_m
        lo = max(self._progress_index - 1, 0)
        d = float(np.min(np.linalg.norm(r.points[lo:lo + e.route_deviation_window_points] - pos, axis=1)))
        self._off_route = d >= e.route_deviation_max_m
        self._still_time = self._still_time + DT if w.ego.state.speed < e.blocked_speed_mps else 0.0
        truncated = w.time >= self._timeout or self._still_time >= e.blocked_time_s
        return completed or self._off_route, truncated and not completed

    # ------------------------------------------------------------------ observation
    def kinematics(self) -> EgoKinematics:
        """The ego as the sensors see it."""
        s = self.world.ego.state
        return EgoKinematics(s.x, s.y, s.z, s.yaw, s.speed, s.accel, s.lateral_accel, s.yaw_rate, s.pitch, s.roll,
                             s.pitch_rate, s.roll_rate)

    def read_sensors(self) -> dict[str, tuple[int, Any]]:
        """The leaderboard ``input_data`` of the env's sensor suite for the current tick."""
        w = self.world
        boxes = w.boxes() if self.suite.camera_ids else None
        data, frames = self.suite.read_with_frames(self.kinematics(), boxes, w.frame, self.lighting, noise_seed=w.seed)
        self._last_frames = frames
        self._last_input = data
        return data

    def _observe(self) -> Any:
        if self.observation_mode == "letfuser":
            return self._observe_letfuser()
        if self.observation_mode == "state":
            return self._observe_state()
        if self.highway_observation is not None:
            self._last_input = {}  # no sensors read: a fresh (empty) input_data per tick
            return self.highway_observation.observe(self.world, self._route_lanes_ahead())
        obs = {}
        for sid, (_, value) in self.read_sensors().items():
            if sid in self.observation_space.spaces:
                obs[sid] = np.array([value["speed"]], np.float32) if isinstance(value, dict) else value
        return obs

    def _route_lanes_ahead(self) -> np.ndarray:
        """Lane ids of the route from the ego's progress point on, each once, in driving order."""
        lanes = self.route.lanes[self._progress_index:]
        if lanes.size == 0:
            return lanes
        return lanes[np.concatenate([[True], lanes[1:] != lanes[:-1]])]

    def render_rig(self) -> dict[str, np.ndarray]:
        """The LeTFuser rig's strips for the current tick, whatever the observation mode:
        ``rgb`` (160, 768, 3) uint8, ``depth`` (160, 768) float32 [m], ``semantics`` (160, 768) uint8."""
        return _strips(self._rig.render_cameras(self.kinematics(), self.world.boxes(), self.lighting,
                                                self._strip_columns))

    def _observe_letfuser(self) -> dict[str, Any]:
        """The default observation, from the raw camera frames (no CARLA encoding needed)."""
        w = self.world
        ego = self.kinematics()
        f = self._rig.render_cameras(ego, w.boxes(), self.lighting, self._strip_columns)
        self._last_frames = f
        self._last_input = {}
        strips = _strips(f, semantics=False)
        rgb, depth = strips["rgb"], strips["depth"]
        lat, lon, _ = gnss_from_location(ego.x, ego.y, 0.0)
        compass = compass_from_yaw(ego.yaw)
        target, command = self._target_and_command()
        return {
            "rgb": rgb, "depth": depth.astype(np.float32, copy=False), "gps": np.array([lat, lon], np.float64),
            "compass": np.array([compass], np.float32), "speed": np.array([self.world.ego.state.speed], np.float32),
            "target_point": target.astype(np.float32), "command": int(command),
        }

    def _observe_state(self) -> np.ndarray:
        """The ``observation="state"`` vector (see :data:`STATE_FEATURES`), clipped to its space."""
        self._last_input = {}  # no sensors read
        target, command = self._target_and_command()
        v = np.zeros(len(STATE_FEATURES), np.float32)
        v[0] = min(max(self.world.ego.state.speed, 0.0), SPEED_BOUND_MPS)
        v[1:3] = np.clip(target, -TARGET_POINT_BOUND_M, TARGET_POINT_BOUND_M)
        v[3 + int(command)] = 1.0
        return v

    def _target_and_command(self) -> tuple[np.ndarray, int]:
        """Next global-plan point ≥ 4 m away, in the LeTFuser frame (x right, y = −forward)."""
        r, w = self.route, self.world
        pos = w.ego.state.position
        while self._plan_pos < len(self._plan) - 1 and \
                np.linalg.norm(r.points[self._plan[self._plan_pos]] - pos) < 4.0:
            self._plan_pos += 1
        k = self._plan[self._plan_pos]
        d = r.points[k] - pos
        yaw = w.ego.state.yaw
        fwd = d[0] * math.cos(yaw) + d[1] * math.sin(yaw)
        right = -d[0] * math.sin(yaw) + d[1] * math.cos(yaw)
        return np.array([right, -fwd]), command_index(r.options[k])

    def _info(self, collisions: list) -> dict[str, Any]:
        w, r = self.world, self.route
        s = w.ego.state
        lane = w.ego_lane
        lights = w.traffic.lights
        info: dict[str, Any] = {
            "time": w.time,
            "ego": {"x": s.x, "y": s.y, "yaw": s.yaw, "speed": s.speed, "lane": lane},
            "route_completion": 100.0 * float(r.cum[self._progress_index]) / max(r.length, 1e-9),
            "collisions": [(int(c.cls), c.other_id, c.other_kind) for c in collisions],
            "light_state": int(lights.lane_state[lane]) if lane >= 0 else int(LightState.OFF),
            "input_data": self._last_input,
        }
        if self.observation_mode == "letfuser" and self._last_frames:
            f = self._last_frames
            info["semantics"] = build_strip("semantic", *(f[f"semantics_{x}"].semantic for x in CAMERA_POSITIONS))
        return info

    # ------------------------------------------------------------------ rendering
    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array" or self.world is None:
            return None
        return self.composite_frame()

    def composite_frame(self) -> np.ndarray:
        """The three RGB views, depth and semantics strips, a top-down view and a HUD (RGB uint8)."""
        import cv2

        from letfuser_bench.envs.world.topdown import TopDownRenderer

        w = self.world
        if self.suite is self._rig and self._last_frames:
            f = self._last_frames
        else:
            _, f = self._rig.read_with_frames(self.kinematics(), w.boxes(), w.frame, self.lighting)
        strips = _strips(f)
        rgb, depth, sem = strips["rgb"], strips["depth"], strips["semantics"]
        d = np.clip(np.log1p(depth) / np.log1p(100.0), 0, 1)
        depth_img = cv2.applyColorMap((255 * (1 - d)).astype(np.uint8), cv2.COLORMAP_MAGMA)[:, :, ::-1]
        left = np.concatenate([rgb, depth_img, colorize(sem)], axis=0)  # 480 × 768
        if not hasattr(self, "_topdown") or self._topdown.town is not self.town:
            self._topdown = TopDownRenderer(self.town, 4.0)
        s = w.ego.state
        td = self._topdown.render(s.position, (320, 320), w.boxes(), w.traffic.lights.lane_state,
                                  (s.x, s.y, s.yaw, w.ego_params.length, w.ego_params.width), self.route.points)
        hud = np.full((160, 320, 3), 25, np.uint8)
        target, command = self._target_and_command()
        st, th, br = self._last_control
        lines = [f"t {w.time:6.1f} s   speed {s.speed:5.2f} m/s", f"command {RoadOption(command + 1).name}",
                 f"steer {st:+.2f} throttle {th:.2f} brake {br:.2f}",
                 f"route {100 * self.route.cum[self._progress_index] / max(self.route.length, 1):5.1f} %  "
                 f"{self.scenario}"]
        for i, line in enumerate(lines):
            cv2.putText(hud, line, (8, 28 + 34 * i), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (235, 235, 235), 1, cv2.LINE_AA)
        right = np.concatenate([td, hud], axis=0)
        return np.ascontiguousarray(np.concatenate([left, right], axis=1))



def _strips(frames: dict[str, Any], semantics: bool = True) -> dict[str, np.ndarray]:
    """The LeTFuser strips from the rig's raw camera frames: ``rgb`` (160, 768, 3) uint8,
    ``depth`` (160, 768) float32 [m] and, if asked, ``semantics`` (160, 768) uint8."""
    sides = CAMERA_POSITIONS
    out = {"rgb": build_strip("rgb", *(frames[f"rgb_{s}"].bgra for s in sides)),
           "depth": build_strip("depth", *(frames[f"depth_{s}"].depth for s in sides)).astype(np.float32, copy=False)}
    if semantics:
        out["semantics"] = build_strip("semantic", *(frames[f"semantics_{s}"].semantic for s in sides))
    return out
