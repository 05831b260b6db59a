"""Pedestrians: walkers on the sidewalk loops who cross at crosswalks.

Pedestrians are not cars: each has its own walking speed [m/s], a side
offset inside the sidewalk band, and a simple state machine:

* ``WALK``: move along a block's sidewalk loop; a few metres before a crosswalk
  end (:data:`DECIDE_AHEAD`), decide (seeded) whether to cross there, and if so
  slow down and stop at the kerb;
* ``WAIT``: stand at the kerb until allowed: on the junction's WALK signal with
  enough time left to finish, or, at unsignalised crosswalks, when no vehicle is
  about to pass;
* ``CROSS``: walk straight over the crosswalk to the other block's loop.

Walkers move like people: their speed changes at most by :data:`WALK_ACCEL` /
:data:`WALK_DECEL`, they step over from their line on the sidewalk to a
crosswalk end (and back) over :data:`KERB_BLEND`, and turn at most at
:data:`TURN_RATE`, so no one jumps from one tick to the next.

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
#: [m/s²] a walker speeds up at most this fast: gait studies find steady walking speed
#: reached within the first two or three steps (about 1.5 s for 1.4 m/s)
WALK_ACCEL = 1.0
#: [m/s²] and slows down at most this fast: a walker stops within one or two steps (about
#: 1 s from 1.4 m/s), the gait-termination finding of the same studies
WALK_DECEL = 1.5
#: [m] a walker decides whether to cross this far before a crosswalk end: more than the
#: longest stop (1.6²/(2 × 1.5) ≈ 0.9 m) and than :data:`KERB_BLEND`
DECIDE_AHEAD = 4.0
#: [m] over this length of sidewalk a walker steps over between its line in the sidewalk
#: band and the crosswalk end (at most 0.8 m aside: a gentle sidestep)
KERB_BLEND = 3.0
TURN_RATE = 3.0  #: [rad/s] a walker turns at most this fast (a quarter turn takes about half a second)

__all__ = ["PedState", "Pedestrians", "WALK_ACCEL", "WALK_DECEL", "TURN_RATE"]


class PedState(IntEnum):
    WALK = 0
    WAIT = 1
    CROSS = 2
    FREE = 3  # scripted (1WA jaywalkers): position and velocity set by the scenario


class _Anchor(IntEnum):
    """How a walker's place on its loop is pulled towards a crosswalk end."""

    NONE = 0
    APPROACH = 1  # heading for the end (it stops there and waits)
    DEPART = 2  # leaving the end it stood at or arrived at


CLOTHES = np.array([
    (40, 40, 120), (120, 30, 30), (30, 90, 40), (200, 200, 190),
    (60, 60, 60), (150, 110, 60), (180, 60, 120), (20, 20, 20),
], np.uint8)


def stop_speed(speed: np.ndarray, distance: np.ndarray, dt: float, decel: float = WALK_DECEL) -> np.ndarray:
    """Highest speed [m/s] to reach at the end of a tick of ``dt`` [s] from ``speed`` [m/s] such
    that braking at ``decel`` [m/s²] afterwards stops within ``distance`` [m] (the tick moves
    at the mean of the two speeds); 0 where that is not possible."""
    h = 0.5 * decel * dt
    room = np.maximum(np.asarray(distance, np.float64) - 0.5 * np.asarray(speed, np.float64) * dt, 0.0)
    return np.maximum(np.sqrt(h * h + 2.0 * decel * room) - h, 0.0)


def _smoothstep(t: np.ndarray) -> np.ndarray:
    t = np.clip(t, 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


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
        self.speed = np.ones(n)  # walking speed (the one it keeps when free to) [m/s]
        self.v = np.zeros(n)  # speed now [m/s]
        self.walked = np.zeros(n)  # distance walked (stride phase) [m]
        self.side = np.zeros(n)  # offset across the sidewalk band [m]
        self.cw = np.full(n, -1, np.int64)  # crosswalk headed for / waited at / crossed
        self.cw_from = np.zeros(n, np.int64)  # crosswalk end (0/1) it starts from
        self.q = np.zeros(n)  # progress along the crosswalk [m]
        self.wait_time = np.zeros(n)
        self.anchor = np.zeros(n, np.int8)  # _Anchor
        self.anchor_p = np.zeros(n)  # loop parameter of the anchoring crosswalk end [m]
        self.anchor_xy = np.zeros((n, 2))  # the crosswalk end [m]
        self.x = np.zeros(n)
        self.y = np.zeros(n)
        self.yaw = np.zeros(n)
        self.vx = np.zeros(n)
        self.vy = np.zeros(n)
        self.height = np.ones(n) * 1.75
        self.color = np.zeros((n, 3), np.uint8)
        self._next_uid = 1
        #: (slots, positions, directions) of walkers whose pose this tick's walk already found
        self._walk_poses: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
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
        """Add a walker on ``block``'s loop at parameter ``p`` [m], walking; returns its slot."""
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
        self.v[i] = self.speed[i]
        self.walked[i] = 0.0
        self.side[i] = r.uniform(-0.8, 0.8)
        self.cw[i] = -1
        self.wait_time[i] = 0.0
        self.anchor[i] = _Anchor.NONE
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
        free = self.state[idx] == PedState.FREE
        walking = np.where(free, True, self.v[idx] > 0.05)
        walked = np.where(free, self.time * self.speed[idx], self.walked[idx])
        stride = (walked / WALK_CYCLE_LENGTH + 0.37 * self.uid[idx]) * 2 * np.pi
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
            v = self.v[cross]
            v_new = np.minimum(v + WALK_ACCEL * dt, self.speed[cross])
            dq = 0.5 * (v + v_new) * dt
            self.v[cross] = v_new
            self.walked[cross] += dq
            self.q[cross] += dq
            done = cross[self.q[cross] >= self.cw_length[self.cw[cross]]]
            for i in done:
                c = self.sw.crosswalks[self.cw[i]]
                end = 1 - self.cw_from[i]
                self.state[i] = PedState.WALK
                self.block[i] = c.blocks[end]
                self.direction[i] = 1.0 if self.rng.random() < 0.5 else -1.0
                # on along the sidewalk by what it walked past the end this tick
                beyond = self.q[i] - self.cw_length[self.cw[i]]
                length = self.sw.blocks[self.block[i]].loop_length
                self.p[i] = (c.params[end] + self.direction[i] * beyond) % length
                self._anchor_at(i, c.params[end], c.ends[end], _Anchor.DEPART)
                self.cw[i] = -1
        moving = idx[self.state[idx] != PedState.FREE]
        self._pose(moving, dt)
        self._walk_poses = None

    def _anchor_at(self, i: int, param: float, xy: np.ndarray, mode: _Anchor) -> None:
        self.anchor[i] = mode
        self.anchor_p[i] = param
        self.anchor_xy[i] = xy

    def _loop_gap(self, idx: np.ndarray, frm: np.ndarray, to: np.ndarray) -> np.ndarray:
        """Distance [m] along each walker's loop, in its walking direction, from ``frm`` to ``to``."""
        return np.mod((to - frm) * self.direction[idx], self._loop_length[self.block[idx]])

    def _walk(self, idx: np.ndarray, dt: float) -> None:
        approach = self.anchor[idx] == _Anchor.APPROACH
        v = self.v[idx]
        target = self.speed[idx]
        d_left = np.full(idx.size, np.inf)
        if approach.any():
            a = idx[approach]
            d_left[approach] = self._loop_gap(a, self.p[a], self.anchor_p[a])
            target = target.copy()
            target[approach] = np.minimum(target[approach], stop_speed(v[approach], d_left[approach], dt))
        v_new = np.minimum(np.maximum(target, v - WALK_DECEL * dt), v + WALK_ACCEL * dt)
        ds = np.minimum(0.5 * (v + v_new) * dt, d_left)
        # where the line through the sidewalk band rounds a block corner on its outer side, or
        # steps over to a crosswalk end, a loop metre is more than a metre of ground: walk on
        # less far, so the walker's own speed is what its position shows
        p_old = self.p[idx].copy()
        pos, tangent = self._walk_frame(idx, p_old + self.direction[idx] * ds)
        here = np.column_stack([self.x[idx], self.y[idx]])
        ground = np.hypot(pos[:, 0] - here[:, 0], pos[:, 1] - here[:, 1])
        longer = ground > ds * (1.0 + 1e-6)  # (rounding aside)
        if longer.any():  # the walker stops short on the chord, by its speed (under 1 mm off the line)
            f = ds[longer] / ground[longer]
            ds[longer] *= f
            pos[longer] = here[longer] + (pos[longer] - here[longer]) * f[:, None]
        arrived = approach & (ds >= d_left - 1e-9)
        ds = np.where(arrived, d_left, ds)
        v_new = np.where(arrived, 0.0, v_new)
        self.v[idx] = v_new
        self.walked[idx] += ds
        self.p[idx] = p_old + self.direction[idx] * ds
        # the pose is found (a crosswalk decision below starts pulling the walker over only
        # KERB_BLEND before the end, beyond this tick's reach)
        kept = ~arrived
        self._walk_poses = (idx[kept], pos[kept], tangent[kept])
        for k in np.flatnonzero(arrived):
            i = idx[k]
            self.state[i] = PedState.WAIT
            self.p[i] = self.anchor_p[i]
            self.wait_time[i] = 0.0
        # decide at the crosswalk ends that come DECIDE_AHEAD ahead this tick (one manoeuvre at a time)
        free = ~arrived & (self.anchor[idx] == _Anchor.NONE)
        for k in np.flatnonzero(free):
            i = idx[k]
            b = self.block[i]
            length = self.sw.blocks[b].loop_length
            a0 = p_old[k] + self.direction[i] * DECIDE_AHEAD
            a1 = self.p[i] + self.direction[i] * DECIDE_AHEAD
            lo, hi = sorted((a0, a1))
            for param, cw, end in self.sw.block_crosswalk_params[b]:
                # the look-ahead point passes a crosswalk end (handle wrap-around)
                passed = lo <= param < hi or lo <= param - length < hi or lo <= param + length < hi
                if not passed:
                    continue
                if self.rng.random() < self.cross_probability:
                    self.cw[i] = cw
                    self.cw_from[i] = end
                    self._anchor_at(i, param, self._cw_ends[cw, end], _Anchor.APPROACH)
                    break
        self.p[idx] = np.mod(self.p[idx], self._loop_length[self.block[idx]])
        departing = idx[self.anchor[idx] == _Anchor.DEPART]
        if departing.size:
            gone = self._loop_gap(departing, self.anchor_p[departing], self.p[departing])
            self.anchor[departing[gone >= KERB_BLEND]] = _Anchor.NONE

    def _try_cross(self, i: int, dt: float, vehicle_near: np.ndarray | None) -> None:
        c = self.sw.crosswalks[self.cw[i]]
        self.wait_time[i] += dt
        # walk time from a standstill, and half a second to spare
        needed = c.length / self.speed[i] + 0.5 * self.speed[i] / WALK_ACCEL + 0.5
        if c.signalised:
            ws = self.lights.walk_state[c.junction]
            ok = ws == WalkState.WALK and self._walk_time_left(c.junction) >= needed
        else:
            ok = vehicle_near is None or not vehicle_near[c.id]
        if ok:
            self.state[i] = PedState.CROSS
            self.anchor[i] = _Anchor.NONE
            self.q[i] = 0.0
        elif self.wait_time[i] > 45.0:  # give up and walk on
            self.state[i] = PedState.WALK
            self._anchor_at(i, self.p[i], self._cw_ends[c.id, self.cw_from[i]], _Anchor.DEPART)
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

    def _walk_frame(self, idx: np.ndarray, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(positions (N, 2) [m], unit walking directions (N, 2)) of walkers ``idx`` at loop
        parameters ``p`` [m]: on their line through the sidewalk band, pulled over to the
        crosswalk end they approach or leave within :data:`KERB_BLEND` of it."""
        b, d = self.block[idx], self.direction[idx]
        n_w = idx.size
        # the loop 0.5 m behind and ahead, in one look-up
        base = np.tile(self._loop_offset[b], 2)
        g = base + np.mod(np.concatenate([p - 0.5, p + 0.5]), np.tile(self._loop_length[b], 2))
        ax = np.interp(g, self._loop_cum, self._loop_x)
        ay = np.interp(g, self._loop_cum, self._loop_y)
        tx, ty = (ax[n_w:] - ax[:n_w]) * d, (ay[n_w:] - ay[:n_w]) * d
        norm = np.maximum(np.hypot(tx, ty), 1e-9)
        tx, ty = tx / norm, ty / norm
        off = self.side[idx] * d
        pos = np.column_stack([0.5 * (ax[:n_w] + ax[n_w:]) - ty * off, 0.5 * (ay[:n_w] + ay[n_w:]) + tx * off])
        t = np.column_stack([tx, ty])
        mode = self.anchor[idx]
        if np.any(mode != _Anchor.NONE):
            ap = self.anchor_p[idx]
            gap = np.where(mode == _Anchor.APPROACH, self._loop_gap(idx, p, ap), self._loop_gap(idx, ap, p))
            w = np.where(mode != _Anchor.NONE, 1.0 - _smoothstep(gap / KERB_BLEND), 0.0)
            pos = pos + (self.anchor_xy[idx] - pos) * w[:, None]
        return pos, t

    def _pose(self, idx: np.ndarray, dt: float = 0.0) -> None:
        if idx.size == 0:
            return
        old_x, old_y = self.x[idx].copy(), self.y[idx].copy()
        st = self.state[idx]
        heading = self.yaw[idx].copy()
        walk = st == PedState.WALK
        if walk.any():
            w = idx[walk]
            pos = np.empty((w.size, 2))
            t = np.empty((w.size, 2))
            todo = np.ones(w.size, bool)
            if self._walk_poses is not None:
                done_slots, done_pos, done_t = self._walk_poses
                slot_row = np.full(self.capacity, -1, np.int64)
                slot_row[done_slots] = np.arange(done_slots.size)
                row = slot_row[w]
                todo = row < 0
                pos[~todo], t[~todo] = done_pos[row[~todo]], done_t[row[~todo]]
            if todo.any():
                pos[todo], t[todo] = self._walk_frame(w[todo], self.p[w[todo]])
            self.x[w], self.y[w] = pos[:, 0], pos[:, 1]
            heading[walk] = np.arctan2(t[:, 1], t[:, 0])
        other = (st == PedState.WAIT) | (st == PedState.CROSS)
        if other.any():
            o = idx[other]
            cw = self.cw[o]
            frm = self.cw_from[o]
            start = self._cw_ends[cw, frm]
            end = self._cw_ends[cw, 1 - frm]
            f = np.where(self.state[o] == PedState.CROSS,
                         np.clip(self.q[o] / np.maximum(self.cw_length[cw], 1e-6), 0.0, 1.0), 0.0)
            pos = start + (end - start) * f[:, None]
            self.x[o], self.y[o] = pos[:, 0], pos[:, 1]
            heading[other] = np.arctan2(end[:, 1] - start[:, 1], end[:, 0] - start[:, 0])
        if dt > 0:
            turn = (heading - self.yaw[idx] + np.pi) % (2 * np.pi) - np.pi
            yaw = self.yaw[idx] + np.clip(turn, -TURN_RATE * dt, TURN_RATE * dt)
            self.yaw[idx] = (yaw + np.pi) % (2 * np.pi) - np.pi
            self.vx[idx] = (self.x[idx] - old_x) / dt
            self.vy[idx] = (self.y[idx] - old_y) / dt
        else:
            self.yaw[idx] = heading
