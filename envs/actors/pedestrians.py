"""Pedestrians: walkers on the sidewalk loops who cross at crosswalks.

Pedestrians are not cars: each has its own walking speed [m/s], a side
offset inside the sidewalk band, and a simple state machine:

* ``WALK``: move along a block's sidewalk loop; on reaching a crosswalk end,
  decide (seeded) whether to cross;
* ``WAIT``: stand at the kerb until allowed: on the junction's WALK signal with
  enough time left to finish, or, at unsignalised crosswalks, when no vehicle is
  about to pass;
* ``CROSS``: walk straight over the crosswalk to the other block's loop.

Jaywalkers (1WA) are scripted separately and move with ``FREE`` state.
"""
from __future__ import annotations

from enum import IntEnum

import numpy as np

from letfuser_bench.envs.actors.collision import CollisionClass, Footprints
from letfuser_bench.envs.world.geometry import SHAPE_FLAT_ONLY, SHAPE_PEDESTRIAN, BoxSet
from letfuser_bench.envs.world.semantics import Tag
from letfuser_bench.envs.world.sidewalks import KERB_HEIGHT, Sidewalks
from letfuser_bench.envs.world.signals import TrafficLights, WalkState

WALK_CYCLE_LENGTH = 1.4  #: [m] walked per stride cycle (two steps; drawn walking, detailed look)

__all__ = ["PedState", "Pedestrians"]


class PedState(IntEnum):
    WALK = 0
    WAIT = 1
    CROSS = 2
    FREE = 3  # scripted (1WA jaywalkers): position and velocity set by the scenario


CLOTHES = np.array([
    (40, 40, 120), (120, 30, 30), (30, 90, 40), (200, 200, 190),
    (60, 60, 60), (150, 110, 60), (180, 60, 120), (20, 20, 20),
], np.uint8)


class Pedestrians:
    """All pedestrians of one world (struct of arrays).

    Args:
        sidewalks: blocks and crosswalks of the town.
        lights: the town's lights (walk signals).
        rng: the world's generator.
        capacity: maximum alive at once.
        cross_probability: chance of crossing at each crosswalk end passed [-].
    """

    def __init__(self, sidewalks: Sidewalks, lights: TrafficLights, rng: np.random.Generator,
                 capacity: int = 256, cross_probability: float = 0.35) -> None:
        self.sw = sidewalks
        self.lights = lights
        self.rng = rng
        self.cross_probability = cross_probability
        n = capacity
        self.capacity = n
        self.alive = np.zeros(n, bool)
        self.uid = np.zeros(n, np.int64)
        self.state = np.zeros(n, np.int8)
        self.block = np.zeros(n, np.int64)
        self.p = np.zeros(n)  # loop parameter [m]
        self.direction = np.ones(n)  # +1 / -1 along the loop
        self.speed = np.ones(n)  # walking speed [m/s]
        self.side = np.zeros(n)  # offset across the sidewalk band [m]
        self.cw = np.full(n, -1, np.int64)  # crosswalk being waited at / crossed
        self.cw_from = np.zeros(n, np.int64)  # crosswalk end (0/1) it started from
        self.q = np.zeros(n)  # progress along the crosswalk [m]
        self.wait_time = np.zeros(n)
        self.skip_cw = np.full(n, -1, np.int64)  # crosswalk just arrived from (not re-crossed at once)
        self.x = np.zeros(n)
        self.y = np.zeros(n)
        self.yaw = np.zeros(n)
        self.vx = np.zeros(n)
        self.vy = np.zeros(n)
        self.height = np.ones(n) * 1.75
        self.color = np.zeros((n, 3), np.uint8)
        self._next_uid = 1
        self.n_cw = len(sidewalks.crosswalks)
        self.time = 0.0
        self.cw_length = np.array([c.length for c in sidewalks.crosswalks]) if self.n_cw else np.zeros(0)
        self._cw_ends = np.array([c.ends for c in sidewalks.crosswalks]) if self.n_cw else np.zeros((0, 2, 2))
        # all walk loops concatenated (each closed, separated by a 1 m gap) for vectorised look-ups
        xs, ys, cums, offs, lens = [], [], [], [], []
        base = 0.0
        for b in sidewalks.blocks:
            closed = np.vstack([b.walk_loop, b.walk_loop[:1]])
            xs.append(closed[:, 0])
            ys.append(closed[:, 1])
            cums.append(b.walk_cum + base)
            offs.append(base)
            lens.append(b.loop_length)
            base += b.loop_length + 1.0
        self._loop_x = np.concatenate(xs) if xs else np.zeros(0)
        self._loop_y = np.concatenate(ys) if ys else np.zeros(0)
        self._loop_cum = np.concatenate(cums) if cums else np.zeros(0)
        self._loop_offset = np.array(offs)
        self._loop_length = np.array(lens)

    @property
    def active(self) -> np.ndarray:
        return np.flatnonzero(self.alive)

    def spawn(self, block: int, p: float) -> int:
        """Add a walker on ``block``'s loop at parameter ``p`` [m]; returns its slot."""
        free = np.flatnonzero(~self.alive)
        if free.size == 0:
            raise RuntimeError("pedestrian capacity exhausted")
        i = int(free[0])
        r = self.rng
        self.alive[i] = True
        self.uid[i] = self._next_uid
        self._next_uid += 1
        self.state[i] = PedState.WALK
        self.block[i] = block
        self.p[i] = p % self.sw.blocks[block].loop_length
        self.direction[i] = 1.0 if r.random() < 0.5 else -1.0
        self.speed[i] = r.uniform(1.0, 1.6)
        self.side[i] = r.uniform(-0.8, 0.8)
        self.cw[i] = -1
        self.wait_time[i] = 0.0
        self.skip_cw[i] = -1
        self.height[i] = r.uniform(1.55, 1.9)
        self.color[i] = CLOTHES[int(r.integers(len(CLOTHES)))]
        self._pose(np.array([i]))
        return i

    def retire(self, idx: np.ndarray) -> None:
        self.alive[np.asarray(idx, np.int64)] = False

    # ----------------------------------------------------------------- queries
    def crosswalk_occupancy(self) -> tuple[np.ndarray, list[np.ndarray]]:
        """(blocked (n_crosswalks,) bool, positions along each crosswalk [m] of people on it
        or about to step on it)."""
        blocked = np.zeros(self.n_cw, bool)
        people: list[list[float]] = [[] for _ in range(self.n_cw)]
        idx = self.active
        on = idx[(self.state[idx] == PedState.CROSS)]
        for i in on:
            c = self.cw[i]
            blocked[c] = True
            q = self.q[i] if self.cw_from[i] == 0 else self.cw_length[c] - self.q[i]
            people[c].append(q)
        return blocked, [np.array(p) for p in people]

    def footprints(self) -> Footprints:
        """Collision footprints (0.5 m × 0.6 m, class PEDESTRIAN, ids = uids)."""
        idx = self.active
        n = idx.size
        return Footprints(np.column_stack([self.x[idx], self.y[idx]]), np.full(n, 0.5), np.full(n, 0.6),
                          self.yaw[idx], np.full(n, CollisionClass.PEDESTRIAN, np.int8), self.uid[idx].copy())

    def boxes(self) -> BoxSet:
        """Render boxes: legs and torso per pedestrian."""
        idx = self.active
        if idx.size == 0:
            return BoxSet.empty()
        c = np.column_stack([self.x[idx], self.y[idx]])
        h = self.height[idx]
        z0 = np.where(self.state[idx] == PedState.WALK, KERB_HEIGHT, 0.0)
        z0 = np.where(self.state[idx] == PedState.WAIT, KERB_HEIGHT, z0)
        sem = np.full(idx.size, Tag.PEDESTRIAN, np.uint8)
        # appearance (detailed look): the legs box is the envelope, drawn with limbs; the torso box is flat-only
        walking = self.state[idx] != PedState.WAIT
        stride = (self.time * self.speed[idx] / WALK_CYCLE_LENGTH + 0.37 * self.uid[idx]) * 2 * np.pi
        legs = BoxSet(c, z0, np.full(idx.size, 0.3), np.full(idx.size, 0.4), 0.47 * h, self.yaw[idx], sem,
                      np.full((idx.size, 3), 50, np.uint8), shape=np.full(idx.size, SHAPE_PEDESTRIAN, np.uint8),
                      variant=self.uid[idx].astype(np.uint32), phase=np.where(walking, stride, 0.0), full_height=h)
        torso = BoxSet(c, z0 + 0.47 * h, np.full(idx.size, 0.32), np.full(idx.size, 0.5), 0.53 * h, self.yaw[idx], sem,
                       self.color[idx], shape=np.full(idx.size, SHAPE_FLAT_ONLY, np.uint8))
        return BoxSet.concat([legs, torso])

    # ----------------------------------------------------------------- stepping
    def step(self, dt: float, time: float, vehicle_near_crosswalk: np.ndarray | None = None) -> None:
        """Advance all pedestrians by ``dt`` [s].

        Args:
            vehicle_near_crosswalk: (n_crosswalks,) bool, a vehicle will reach the crosswalk
                soon (unsignalised crosswalks are only entered when False).
        """
        self.time = time
        idx = self.active
        if idx.size == 0:
            return
        st = self.state[idx]
        walk = idx[st == PedState.WALK]
        if walk.size:
            self._walk(walk, dt)
        wait = idx[st == PedState.WAIT]
        for i in wait:
            self._try_cross(i, dt, vehicle_near_crosswalk)
        cross = idx[self.state[idx] == PedState.CROSS]
        if cross.size:
            self.q[cross] += self.speed[cross] * dt
            done = cross[self.q[cross] >= self.cw_length[self.cw[cross]]]
            for i in done:
                c = self.sw.crosswalks[self.cw[i]]
                end = 1 - self.cw_from[i]
                self.state[i] = PedState.WALK
                self.block[i] = c.blocks[end]
                self.p[i] = c.params[end]
                self.direction[i] = 1.0 if self.rng.random() < 0.5 else -1.0
                self.skip_cw[i] = c.id
                self.cw[i] = -1
        moving = idx[self.state[idx] != PedState.FREE]
        self._pose(moving, dt)

    def _walk(self, idx: np.ndarray, dt: float) -> None:
        p_old = self.p[idx].copy()
        self.p[idx] = p_old + self.direction[idx] * self.speed[idx] * dt
        for k, i in enumerate(idx):
            b = self.block[i]
            length = self.sw.blocks[b].loop_length
            lo, hi = sorted((p_old[k], self.p[i]))
            for param, cw, end in self.sw.block_crosswalk_params[b]:
                # crossing a crosswalk end (handle wrap-around)
                passed = lo <= param < hi or lo <= param - length < hi or lo <= param + length < hi
                if not passed:
                    continue
                if cw == self.skip_cw[i]:
                    self.skip_cw[i] = -1
                    continue
                if self.rng.random() < self.cross_probability:
                    self.state[i] = PedState.WAIT
                    self.cw[i] = cw
                    self.cw_from[i] = end
                    self.p[i] = param
                    self.wait_time[i] = 0.0
                    break
            self.p[i] %= length

    def _try_cross(self, i: int, dt: float, vehicle_near: np.ndarray | None) -> None:
        c = self.sw.crosswalks[self.cw[i]]
        self.wait_time[i] += dt
        needed = c.length / self.speed[i] + 0.5
        if c.signalised:
            ws = self.lights.walk_state[c.junction]
            ok = ws == WalkState.WALK and self._walk_time_left(c.junction) >= needed
        else:
            ok = vehicle_near is None or not vehicle_near[c.id]
        if ok:
            self.state[i] = PedState.CROSS
            self.q[i] = 0.0
        elif self.wait_time[i] > 45.0:  # give up and walk on
            self.state[i] = PedState.WALK
            self.skip_cw[i] = c.id
            self.cw[i] = -1

    def _walk_time_left(self, junction: int) -> float:
        """Seconds until the DONT_WALK phase starts at a signalised junction [s]."""
        bounds, offset = self.lights.phase_times(junction)
        cycle = bounds[-1]
        local = (self.lights.time + offset) % cycle
        # WALK and CLEARANCE are the last two phases of the cycle
        return float(cycle - local)

    def _loop_points(self, block: np.ndarray, p: np.ndarray) -> np.ndarray:
        """Positions (N, 2) on the blocks' walk loops at parameters ``p`` [m] (vectorised)."""
        g = self._loop_offset[block] + np.mod(p, self._loop_length[block])
        return np.stack([np.interp(g, self._loop_cum, self._loop_x), np.interp(g, self._loop_cum, self._loop_y)], -1)

    def _pose(self, idx: np.ndarray, dt: float = 0.0) -> None:
        if idx.size == 0:
            return
        old_x, old_y = self.x[idx].copy(), self.y[idx].copy()
        st = self.state[idx]
        walk = idx[st == PedState.WALK]
        if walk.size:
            b, p, d = self.block[walk], self.p[walk], self.direction[walk]
            a0 = self._loop_points(b, p - 0.5)
            a1 = self._loop_points(b, p + 0.5)
            t = (a1 - a0) * d[:, None]
            t /= np.maximum(np.linalg.norm(t, axis=1, keepdims=True), 1e-9)
            n = np.column_stack([-t[:, 1], t[:, 0]])
            pos = 0.5 * (a0 + a1) + n * (self.side[walk] * d)[:, None]
            self.x[walk], self.y[walk] = pos[:, 0], pos[:, 1]
            self.yaw[walk] = np.arctan2(t[:, 1], t[:, 0])
        other = idx[(st == PedState.WAIT) | (st == PedState.CROSS)]
        if other.size:
            cw = self.cw[other]
            frm = self.cw_from[other]
            start = self._cw_ends[cw, frm]
            end = self._cw_ends[cw, 1 - frm]
            f = np.where(self.state[other] == PedState.CROSS,
                         np.clip(self.q[other] / np.maximum(self.cw_length[cw], 1e-6), 0.0, 1.0), 0.0)
            pos = start + (end - start) * f[:, None]
            self.x[other], self.y[other] = pos[:, 0], pos[:, 1]
            self.yaw[other] = np.arctan2(end[:, 1] - start[:, 1], end[:, 0] - start[:, 0])
        if dt > 0:
            self.vx[idx] = (self.x[idx] - old_x) / dt
            self.vy[idx] = (self.y[idx] - old_y) / dt
