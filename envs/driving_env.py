"""The Gymnasium environment: a town, traffic, a route, the ego, sensors.

``DrivingEnv`` is registered as ``LeTFuserBench/Driving-v0`` on ``import envs``.
The evaluation harness drives this same environment with the agent's sensor
list; a Gymnasium user drives it with the default LeTFuser observation.

Observation (default, ``observation="letfuser"``), a ``spaces.Dict``:

* ``rgb`` uint8 (160, 768, 3): the left | front | right strip, RGB;
* ``depth`` float32 (160, 768): planar depth [m] of the same strip;
* ``gps`` float64 (2,): [lat, lon] [deg];
* ``compass`` float32 (1,): [rad], 0 = north, clockwise;
* ``speed`` float32 (1,): forward speed [m/s];
* ``target_point`` float32 (2,): the next route point of the global plan in
  the ego frame of the LeTFuser/TransFuser code (x to the right, y = −forward) [m];
* ``command`` Discrete(6): RoadOption of the route ahead, ``value − 1`` (VOID → LANEFOLLOW).

With ``observation="sensors"`` the observation holds one array per sensor id
of the given sensor list (cameras H×W×4 BGRA, gnss (3,), imu (7,), speedometer
(1,)), and ``info["input_data"]`` the leaderboard ``{id: (frame, data)}`` dict.

Action: ``Box([-1, 0, 0], [1, 1, 1])`` = ``[steer, throttle, brake]``.

Reward (per tick): ``0.1 × route progress [m]`` minus ``10`` per new
collision (the same actor counts once per 5 s), ``5`` per red light run, and
``20`` when the episode ends off the route. ``terminated``: route completed or
left (30 m from the route); ``truncated``: route timeout (0.8 s per metre + 5 s)
or blocked 180 s.

``info`` carries the privileged state an expert or a data recorder needs: ego
pose and speed, route completion, light state ahead and distance to it, the
semantic strip (default observation), collisions this tick, hazards.
"""
from __future__ import annotations

import math
from typing import Any

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from envs.actors.ego import EgoState
from envs.actors.traffic import TrafficDensity
from envs.scenarios.base import ScenarioEvent, check_scenario
from envs.sensors import (
    LETFUSER_RIG_WITH_SEMANTICS_DICTS, EgoKinematics, Lighting, PreparedScene, SensorSuite, compass_from_yaw,
    gnss_from_location, random_lighting,
)
from envs.sensors.letfuser_rig import build_strip
from envs.sensors.specs import CameraSpec, GnssSpec, ImuSpec, LidarSpec, SpeedometerSpec
from envs.simulation import DT, World, validate_seed
from envs.world.routing import LANEFOLLOW, DenseRoute, downsample_indices, plan_route, random_route
from envs.world.semantics import colorize
from envs.world.signals import LightState
from envs.world.town import Town, make_town

__all__ = ["DrivingEnv", "ENV_ID", "RouteSpec"]

ENV_ID = "LeTFuserBench/Driving-v0"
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
        observation: ``"letfuser"`` or ``"sensors"``.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(
        self,
        town: str = "town05",
        scenario: str = "1WN",
        route: RouteSpec | DenseRoute | np.ndarray | None = None,
        sensors: list[dict[str, Any]] | None = None,
        density: TrafficDensity | str | None = None,
        render_mode: str | None = None,
        lighting: Lighting | str | None = None,
        observation: str | None = None,
    ) -> None:
        super().__init__()
        self.town = make_town(town)
        self.scenario = check_scenario(scenario)
        self.density = _density(density)
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        self.render_mode = render_mode
        if lighting not in (None, "random") and not isinstance(lighting, Lighting):
            raise ValueError("lighting must be None, 'random' or a Lighting")
        self.lighting_option = lighting
        self.observation_mode = observation or ("sensors" if sensors is not None else "letfuser")
        if self.observation_mode not in ("letfuser", "sensors"):
            raise ValueError(f"observation must be 'letfuser' or 'sensors', got {self.observation_mode!r}")
        self._route_option = route
        scene = prepared_scene(self.town)
        self._rig = SensorSuite(LETFUSER_RIG_WITH_SEMANTICS_DICTS, scene)
        self._gnss_ref = (0.0, 0.0)
        if self.observation_mode == "sensors":
            self.suite = SensorSuite(sensors or [], scene)
            self.observation_space = self._sensor_space(self.suite)
        else:
            self.suite = self._rig
            self.observation_space = spaces.Dict({
                "rgb": spaces.Box(0, 255, (160, 768, 3), np.uint8),
                "depth": spaces.Box(0.0, 1000.0, (160, 768), np.float32),
                "gps": spaces.Box(-90.0, 90.0, (2,), np.float64),
                "compass": spaces.Box(0.0, 2 * np.pi, (1,), np.float32),
                "speed": spaces.Box(0.0, 100.0, (1,), np.float32),
                "target_point": spaces.Box(-1e4, 1e4, (2,), np.float32),
                "command": spaces.Discrete(6),
            })
        self.action_space = spaces.Box(np.array([-1.0, 0.0, 0.0], np.float32), np.array([1.0, 1.0, 1.0], np.float32),
                                       dtype=np.float32)
        self.world: World | None = None
        self.route: DenseRoute | None = None
        self.events: list[ScenarioEvent] = []
        self.scenario_runner = None
        self._last_frames: dict[str, Any] = {}
        self._last_input: dict[str, Any] = {}
        self._last_control = np.zeros(3)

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
            from envs.scenarios.adversarial import random_events

            self.events = random_events(self.town, self.route, self.np_random)
        light_opt = options.get("lighting", self.lighting_option)
        self.lighting = random_lighting(self.np_random) if light_opt == "random" else (
            light_opt if isinstance(light_opt, Lighting) else None)
        r = self.route
        self.world.reset(EgoState(float(r.points[0, 0]), float(r.points[0, 1]), float(r.yaw[0]), 0.0))
        from envs.scenarios.adversarial import ScenarioRunner

        self.scenario_runner = ScenarioRunner(self.world, r, self.events if self.scenario == "1WA" else [],
                                              np.random.default_rng(world_seed + 1))
        self._plan = downsample_indices(r)
        self._route_fwd = np.gradient(r.points, axis=0)
        self._plan_pos = 0
        self._progress_index = 0
        self._timeout = int(0.8 * r.length + 5)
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
        return RouteSpec(random_route(self.town, np.random.default_rng(int(self.np_random.integers(2**31 - 1)))))

    def step(self, action: np.ndarray) -> tuple[dict, float, bool, bool, dict]:
        if self.world is None:
            raise RuntimeError("call reset() before step()")
        a = np.asarray(action, np.float64).reshape(-1)
        if a.shape != (3,) or not np.all(np.isfinite(a)):
            raise ValueError(f"action must be 3 finite numbers [steer, throttle, brake], got {action!r}")
        a = np.clip(a, self.action_space.low, self.action_space.high)
        self._last_control = a
        w = self.world
        w.ego_intent = self._next_connector()
        report = w.step(float(a[0]), float(a[1]), float(a[2]))
        self.last_collisions = report.collisions
        self.scenario_runner.tick(w.time)
        reward = self._reward(report.collisions)
        terminated, truncated = self._done()
        if terminated and self._off_route:
            reward -= 20.0
        obs = self._observe()
        return obs, float(reward), terminated, truncated, self._info(report.collisions)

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
        reward = 0.1 * float(r.cum[k] - r.cum[old])
        for c in collisions:
            key = (int(c.cls), c.other_id)
            if w.time - self._last_collision.get(key, -np.inf) > 5.0:
                reward -= 10.0
            self._last_collision[key] = w.time
        lane = w.ego_lane
        lights = w.traffic.lights
        if lane >= 0 and lights.lane_state[lane] != LightState.OFF:
            end_d = w.town.lanes.length[lane] - w.ego_s
            if end_d < 0.5 and lights.lane_state[lane] == LightState.RED and lane not in self._red_seen:
                self._red_seen.add(lane)
                reward -= 5.0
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
        completed = self._progress_index >= len(r) - 2 and float(np.linalg.norm(pos - r.points[-1])) < 10.0
        lo = max(self._progress_index - 1, 0)
        d = float(np.min(np.linalg.norm(r.points[lo:lo + 5] - pos, axis=1)))
        self._off_route = d >= 30.0
        self._still_time = self._still_time + DT if w.ego.state.speed < 0.1 else 0.0
        truncated = w.time >= self._timeout or self._still_time >= 180.0
        return completed or self._off_route, truncated and not completed

    # ------------------------------------------------------------------ observation
    def kinematics(self) -> EgoKinematics:
        """The ego as the sensors see it."""
        s = self.world.ego.state
        return EgoKinematics(s.x, s.y, 0.0, s.yaw, s.speed, s.accel, s.lateral_accel, s.yaw_rate)

    def read_sensors(self) -> dict[str, tuple[int, Any]]:
        """The leaderboard ``input_data`` of the env's sensor suite for the current tick."""
        w = self.world
        boxes = w.boxes() if self.suite.camera_ids else None
        data, frames = self.suite.read_with_frames(self.kinematics(), boxes, w.frame, self.lighting)
        self._last_frames = frames
        self._last_input = data
        return data

    def _observe(self) -> dict[str, Any]:
        if self.observation_mode == "letfuser":
            return self._observe_letfuser()
        obs = {}
        for sid, (_, value) in self.read_sensors().items():
            if sid in self.observation_space.spaces:
                obs[sid] = np.array([value["speed"]], np.float32) if isinstance(value, dict) else value
        return obs

    def render_rig(self) -> dict[str, np.ndarray]:
        """The LeTFuser rig's strips for the current tick, whatever the observation mode:
        ``rgb`` (160, 768, 3) uint8, ``depth`` (160, 768) float32 [m], ``semantics`` (160, 768) uint8."""
        return _strips(self._rig.render_cameras(self.kinematics(), self.world.boxes(), self.lighting))

    def _observe_letfuser(self) -> dict[str, Any]:
        """The default observation, from the raw camera frames (no CARLA encoding needed)."""
        w = self.world
        ego = self.kinematics()
        f = self._rig.render_cameras(ego, w.boxes(), self.lighting)
        self._last_frames = f
        self._last_input = {}
        strips = _strips(f, semantics=False)
        rgb, depth = strips["rgb"], strips["depth"]
        lat, lon, _ = gnss_from_location(ego.x, ego.y, 0.0)
        compass = compass_from_yaw(ego.yaw)
        target, command = self._target_and_command()
        return {
            "rgb": rgb, "depth": depth.astype(np.float32), "gps": np.array([lat, lon], np.float64),
            "compass": np.array([compass], np.float32), "speed": np.array([self.world.ego.state.speed], np.float32),
            "target_point": target.astype(np.float32), "command": int(command),
        }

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
        option = int(r.options[k])
        if option < 1:
            option = LANEFOLLOW
        return np.array([right, -fwd]), option - 1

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
            info["semantics"] = build_strip("semantic", *(f[f"semantics_{x}"].semantic for x in ("left", "front", "right")))
        return info

    # ------------------------------------------------------------------ rendering
    def render(self) -> np.ndarray | None:
        if self.render_mode != "rgb_array" or self.world is None:
            return None
        return self.composite_frame()

    def composite_frame(self) -> np.ndarray:
        """The three RGB views, depth and semantics strips, a top-down view and a HUD (RGB uint8)."""
        import cv2

        from envs.world.topdown import TopDownRenderer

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
        names = ["LEFT", "RIGHT", "STRAIGHT", "LANEFOLLOW", "CHANGELANELEFT", "CHANGELANERIGHT"]
        st, th, br = self._last_control
        lines = [f"t {w.time:6.1f} s   speed {s.speed:5.2f} m/s", f"command {names[command]}",
                 f"steer {st:+.2f} throttle {th:.2f} brake {br:.2f}",
                 f"route {100 * self.route.cum[self._progress_index] / max(self.route.length, 1):5.1f} %  {self.scenario}"]
        for i, line in enumerate(lines):
            cv2.putText(hud, line, (8, 28 + 34 * i), cv2.FONT_HERSHEY_SIMPLEX, 0.5, (235, 235, 235), 1, cv2.LINE_AA)
        right = np.concatenate([td, hud], axis=0)
        return np.ascontiguousarray(np.concatenate([left, right], axis=1))



def _strips(frames: dict[str, Any], semantics: bool = True) -> dict[str, np.ndarray]:
    """The LeTFuser strips from the rig's raw camera frames: ``rgb`` (160, 768, 3) uint8,
    ``depth`` (160, 768) float32 [m] and, if asked, ``semantics`` (160, 768) uint8."""
    sides = ("left", "front", "right")
    out = {"rgb": build_strip("rgb", *(frames[f"rgb_{s}"].bgra for s in sides)),
           "depth": build_strip("depth", *(frames[f"depth_{s}"].depth for s in sides)).astype(np.float32)}
    if semantics:
        out["semantics"] = build_strip("semantic", *(frames[f"semantics_{s}"].semantic for s in sides))
    return out
