"""What watches a drive: the per-tick callbacks of THE drive loop (:func:`letfuser_bench.evaluator.run_route`).

A route run calls, in this order::

    on_route_start(RouteStart)            env reset, global plan and privileged state handed over
    every tick k = 0, 1, ...:
        control = agent.run_step(...)     (a fault ends the loop before the callbacks see it)
        executed = hooks applied to control, in their order (ControlHook)
        on_control(Tick)                  the world as the agent saw it, before the physics step
        env.step(executed); criteria update
        on_tick(Tick)                     the world after the physics step
    on_route_end(RouteEnd)                always, once the agent is destroyed (also on a fault)

Callbacks only watch: they must not change the env, the agent or the control (a
:class:`ControlHook` is the one place where the executed control may differ from the agent's).
The events are frozen; what they carry (env, agent, monitor) is live and read-only to a callback.
A callback's own exception is a harness fault: it propagates out of ``run_route``.

:class:`VideoRecorder` (the ``--record`` MP4s of ``python -m letfuser_bench.run``: H.264, yuv420p,
``+faststart``, written by the ffmpeg binary that ``imageio-ffmpeg`` ships, so browsers, GitHub and
Jupyter play them) is one such callback; the training-data recorder
(:mod:`letfuser_bench.training.collection`) another. :func:`gif_from_video` turns a recorded MP4
into a small GIF (for a README).
"""
from __future__ import annotations

import subprocess
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, Protocol, runtime_checkable

import numpy as np

from letfuser_bench.agents.base import VehicleControl

if TYPE_CHECKING:
    from letfuser_bench.envs.driving_env import DrivingEnv
    from letfuser_bench.evaluator import RouteJob
    from letfuser_bench.scoring.criteria import RouteMonitor

__all__ = ["ControlHook", "DriveCallback", "RouteEnd", "RouteStart", "Tick", "VideoRecorder", "gif_from_video"]


@dataclass(frozen=True)
class RouteStart:
    """The route is set up: ``env`` reset, the agent holds its global plan.

    Attributes:
        job: the route run.
        env: the environment (its ``world`` and ``route`` are live).
        agent: the agent instance.
        monitor: the route's criteria (``timeout_s`` [s], ``done``, ``completed``, ``failure``).
        world_plan: the global plan the agent received, as (Transform, RoadOption) pairs.
    """

    job: RouteJob
    env: DrivingEnv
    agent: Any
    monitor: RouteMonitor
    world_plan: tuple[tuple[Any, Any], ...]


@dataclass(frozen=True)
class Tick:
    """One tick of the drive loop.

    Attributes:
        index: tick number from 0 (one tick = one physics step of 1/20 s).
        env: the environment.
        agent: the agent instance.
        control: what ``run_step`` returned for this tick.
        executed: what the car gets (``control`` after the control hooks; the same object without hooks).
    """

    index: int
    env: DrivingEnv
    agent: Any
    control: VehicleControl
    executed: VehicleControl


@dataclass(frozen=True)
class RouteEnd:
    """The route run is over.

    Attributes:
        job: the route run.
        record: the leaderboard route record (None only when a harness fault escaped the loop).
        completed: whether the criteria saw the route completed.
    """

    job: RouteJob
    record: dict[str, Any] | None
    completed: bool


class DriveCallback:
    """Base of a drive-loop callback: every method does nothing; override those you need."""

    def on_route_start(self, start: RouteStart) -> None:
        """The route is set up; called once, before the first tick (not when the agent's setup failed)."""

    def on_control(self, tick: Tick) -> None:
        """The agent answered for tick ``tick.index``; the env still shows the world it saw."""

    def on_tick(self, tick: Tick) -> None:
        """The env has stepped with ``tick.executed`` and the criteria have seen the step."""

    def on_route_end(self, end: RouteEnd) -> None:
        """The route run is over (called in every case, also when it never started)."""


@runtime_checkable
class ControlHook(Protocol):
    """Turns the agent's control into the one the car executes (e.g. seeded steering bursts for
    recovery data, :class:`letfuser_bench.training.noise.SteeringNoise`). Must be a pure function
    of (tick, control) and its own seeded state, so a run stays deterministic."""

    def executed(self, tick: int, control: VehicleControl) -> VehicleControl:
        """The control the car gets at tick ``tick`` (number from 0) for the agent's ``control``."""
        ...


class VideoRecorder(DriveCallback):
    """H.264 MP4 of the env's composite view at 20 fps, one frame per tick after the step.

    The file is ``<folder>/route_<index:03d>_<route id>.mp4``, written as ``.part.mp4`` and renamed
    when the route ends (a reader never sees a half-written video under the final name). Encoding:
    libx264, yuv420p (the pixel format every player decodes), CRF :attr:`CRF`, ``-movflags +faststart``
    (the index first, so a browser plays while loading). yuv420p needs even sizes: a frame with an
    odd height or width gets its last row or column repeated. With ``gif=True`` a GIF
    (:func:`gif_from_video`) is written beside each MP4.
    """

    FPS = 20.0  #: frames per second (one per tick)
    CRF = 23  #: x264 constant rate factor (0 lossless .. 51 worst; 23 is x264's default)
    PRESET = "veryfast"  #: x264 speed/size preset

    def __init__(self, folder: str | Path, gif: bool = False) -> None:
        self.folder = Path(folder)
        self.gif = gif
        self.path: Path | None = None
        self._tmp: Path | None = None
        self._writer: Any = None
        self._size: tuple[int, int] | None = None

    def on_route_start(self, start: RouteStart) -> None:
        self.path = self.folder / f"route_{start.job.index:03d}_{start.job.route.id}.mp4"
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._tmp = self.path.with_suffix(".part.mp4")

    def on_tick(self, tick: Tick) -> None:
        self.write(tick.env.composite_frame())

    def write(self, frame: np.ndarray) -> None:
        """Append one RGB frame (H, W, 3) uint8; every frame of a video has the first one's size."""
        if self._tmp is None:
            raise RuntimeError("VideoRecorder.write before on_route_start")
        if frame.ndim != 3 or frame.shape[2] != 3 or frame.dtype != np.uint8:
            raise ValueError(f"VideoRecorder frames are (H, W, 3) uint8 RGB, got {frame.shape} {frame.dtype}")
        h, w = frame.shape[:2]
        if self._writer is None:
            import imageio_ffmpeg

            self._size = (h, w)
            size = (w + w % 2, h + h % 2)  # ffmpeg's (width, height), even
            self._writer = imageio_ffmpeg.write_frames(
                str(self._tmp), size, fps=self.FPS, codec="libx264", pix_fmt_in="rgb24", pix_fmt_out="yuv420p",
                quality=None, macro_block_size=1, ffmpeg_log_level="error",
                output_params=["-crf", str(self.CRF), "-preset", self.PRESET, "-movflags", "+faststart"])
            self._writer.send(None)  # start ffmpeg
        elif (h, w) != self._size:
            raise ValueError(f"VideoRecorder frame size changed from {self._size} to {(h, w)}")
        if h % 2 or w % 2:
            frame = np.pad(frame, ((0, h % 2), (0, w % 2), (0, 0)), mode="edge")
        self._writer.send(np.ascontiguousarray(frame))

    def on_route_end(self, end: RouteEnd) -> None:
        if self._writer is not None:
            self._writer.close()  # ffmpeg finishes the file (and moves the index first)
            self._writer = None
            self._tmp.replace(self.path)
            if self.gif:
                gif_from_video(self.path, self.path.with_suffix(".gif"))


def gif_from_video(video: str | Path, gif: str | Path, fps: float = 10.0, width: int = 544) -> Path:
    """Write ``gif`` from the video file ``video``: ``fps`` frames per second, ``width`` pixels wide
    (height in proportion), one 256-colour palette computed for the whole clip (ffmpeg's
    ``palettegen``/``paletteuse``). Written as ``.part.gif`` and renamed, as the MP4s are.

    Raises:
        RuntimeError: ffmpeg failed (its message included).
    """
    import imageio_ffmpeg

    video, gif = Path(video), Path(gif)
    tmp = gif.with_suffix(".part.gif")
    graph = f"fps={fps:g},scale={int(width)}:-1:flags=lanczos,split[a][b];[a]palettegen[p];[b][p]paletteuse"
    res = subprocess.run([imageio_ffmpeg.get_ffmpeg_exe(), "-y", "-loglevel", "error", "-i", str(video),
                          "-vf", graph, "-loop", "0", str(tmp)], capture_output=True, text=True)
    if res.returncode != 0:
        tmp.unlink(missing_ok=True)
        raise RuntimeError(f"ffmpeg could not write {gif}: {res.stderr.strip()}")
    tmp.replace(gif)
    return gif
