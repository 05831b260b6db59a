"""Shaped actors: a vehicle, cyclist or pedestrian envelope box drawn as a body of parts.

The actors hand the renderer one envelope box per actor
(:attr:`BoxSet.shape` > 0, see :mod:`letfuser_bench.envs.world.geometry`);
:func:`expand_shapes` turns each into oriented part boxes in the envelope's
frame (x forward, y right, z up) with the actor's semantic tag on every part,
so the tags stay per object class:

* vehicles: one of six bodies (sedan, hatchback, SUV, van, truck, bus), the
  size class from the envelope (length, height), the model within it and the
  glass / trim colours from the actor's ``variant``: wheels, lower body with
  the hood, glass cabin, roof, head and tail lights (lights are emissive);
* cyclists: two wheels, frame, handlebar, a rider with pedalling legs
  (``phase``), torso, arms and head;
* pedestrians: legs and arms swinging with the walk cycle (``phase``), hips,
  torso, neck, head and hair; proportions scale with the envelope height,
  trousers, skin and hair colours come from ``variant``.

Deterministic: parts depend only on the box arrays.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

from letfuser_bench.envs.world.geometry import (
    SHAPE_BOX,
    SHAPE_CYCLIST,
    SHAPE_FLAT_ONLY,
    SHAPE_PEDESTRIAN,
    SHAPE_VEHICLE,
    BoxSet,
    Tag,
)

__all__ = ["MAX_PARTS", "BODY_NAMES", "vehicle_body", "expand_shapes", "shaped_boxes"]

MAX_PARTS: int = 14  #: most part boxes one actor expands to
BODY_NAMES: tuple[str, ...] = ("sedan", "hatchback", "suv", "van", "truck", "bus")
SEDAN, HATCHBACK, SUV, VAN, TRUCK, BUS = range(6)
LARGE_LENGTH = 6.5  #: [m] envelopes at least this long are trucks or buses
TALL_HEIGHT = 1.9  #: [m] shorter-than-large envelopes at least this tall are vans or SUVs
SHORT_LENGTH = 4.3  #: [m] shorter cars are hatchbacks
LAMP_TAG: int = int(Tag.TRAFFIC_LIGHT)  #: plain boxes with this tag are lamps: lit, casting no shadow
SHAPE_LOD_DISTANCE: float = 30.0  #: [m] beyond this from the cameras actors are drawn with their coarse body
STRIDE = 0.17  #: [fraction of height] half a step: how far a foot swings from the hip

_TYRE = (24.0, 24.0, 26.0)
_HEADLIGHT = (250.0, 246.0, 225.0)
_TAILLIGHT = (205.0, 25.0, 25.0)
_GLASS = np.array([[38, 50, 64], [30, 36, 44], [55, 70, 84], [44, 58, 62]], np.float64)
_SKIN = np.array([[236, 196, 164], [198, 150, 112], [150, 102, 70], [98, 64, 44], [224, 172, 130]], np.float64)
_HAIR = np.array([[30, 22, 18], [70, 45, 25], [150, 110, 60], [110, 110, 110], [20, 20, 20]], np.float64)
_TROUSERS = np.array([[35, 40, 70], [40, 40, 42], [90, 80, 60], [20, 22, 30], [110, 110, 115], [60, 70, 50]],
                     np.float64)
_BIKE = np.array([[180, 30, 30], [30, 30, 34], [30, 80, 170], [200, 200, 200], [40, 130, 60]], np.float64)


@njit(cache=True, inline="always")
def _mix(v, k):
    """Deterministic 32-bit hash of (variant, k)."""
    h = (v * np.uint64(2654435761) + np.uint64(k) * np.uint64(40503) + np.uint64(0x9E3779B9)) & np.uint64(0xFFFFFFFF)
    h ^= h >> np.uint64(15)
    h = (h * np.uint64(2246822519)) & np.uint64(0xFFFFFFFF)
    h ^= h >> np.uint64(13)
    return h


@njit(cache=True)
def _body(length, height, v):
    """Body index (see :data:`BODY_NAMES`) of a vehicle envelope and its variant."""
    r = _mix(v, 1) % np.uint64(6)
    if length >= LARGE_LENGTH:
        return TRUCK if r < 3 else BUS
    if height >= TALL_HEIGHT:
        return VAN if r < 3 else SUV
    if length < SHORT_LENGTH:
        return HATCHBACK
    if height >= 1.6 and r < 2:
        return SUV
    return SEDAN if r < 4 else HATCHBACK


def vehicle_body(length: float, height: float, variant: int) -> str:
    """Name of the body a vehicle envelope (length, height [m]) and variant is drawn as."""
    return BODY_NAMES[_body(float(length), float(height), np.uint64(variant))]


@njit(cache=True, inline="always")
def _put(ob, osem, oalb, oemit, m, cx, cy, cz, c, s, x0, x1, y0, y1, z0, z1, yaw, sem, r, g, b, emit):
    """Write part m: local extent [x0,x1] x [y0,y1] x [z0,z1] of an envelope at (cx, cy, cz), yaw (c, s)."""
    lx = 0.5 * (x0 + x1)
    ly = 0.5 * (y0 + y1)
    ob[m, 0] = cx + c * lx - s * ly
    ob[m, 1] = cy + s * lx + c * ly
    ob[m, 2] = cz + z0
    ob[m, 3] = x1 - x0
    ob[m, 4] = y1 - y0
    ob[m, 5] = z1 - z0
    ob[m, 6] = yaw
    osem[m] = sem
    oalb[m, 0] = r
    oalb[m, 1] = g
    oalb[m, 2] = b
    oemit[m] = emit
    return m + 1


@njit(cache=True)
def _vehicle(ob, osem, oalb, oemit, m, bx, by, bz, L, W, H, yaw, sem, cr, cg, cb, v, far):
    c = math.cos(yaw)
    s = math.sin(yaw)
    kind = _body(L, H, v)
    gl = _GLASS[_mix(v, 2) % np.uint64(_GLASS.shape[0])]
    hl = 0.5 * L
    hw = 0.5 * W
    big = kind == TRUCK or kind == BUS
    r = 0.5 if big else min(0.36, max(0.28, 0.21 * H))
    ax = hl - (0.18 * L if big else max(0.7, 0.19 * L))  # axle distance from the centre
    tw = 0.3 if big else 0.22
    for sx in (-1.0, 1.0):
        if far:
            break  # far away: no wheels or lights (a few pixels; the body keeps the silhouette)
        for sy in (-1.0, 1.0):
            yc = sy * (hw - 0.5 * tw + 0.015)
            m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, sx * ax - r, sx * ax + r, yc - 0.5 * tw,
                     yc + 0.5 * tw, 0.0, 2.0 * r, yaw, sem, _TYRE[0], _TYRE[1], _TYRE[2], 0)
    bw = hw - 0.02  # body half width: the tyres stand out 3.5 cm
    zc = 0.55 * r  # bottom of the body (the wheels fill the clearance)
    if kind == SEDAN or kind == HATCHBACK or kind == SUV:
        belt = (0.55 if kind == SUV else 0.52) * H
        hood = 0.25 * L if kind == SUV else 0.28 * L
        rear = 0.22 * L if kind == SEDAN else 0.05 * L
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -hl, hl, -bw, bw, zc, belt, yaw, sem, cr, cg, cb, 0)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -hl + rear, hl - hood, -0.9 * hw, 0.9 * hw, belt,
                 0.92 * H, yaw, sem, gl[0], gl[1], gl[2], 0)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -hl + rear + 0.03 * L, hl - hood - 0.07 * L,
                 -0.87 * hw, 0.87 * hw, 0.9 * H, H, yaw, sem, cr, cg, cb, 0)
        lz = belt - 0.14
    elif kind == VAN:
        belt = 0.45 * H
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -hl, hl, -bw, bw, zc, belt, yaw, sem, cr, cg, cb, 0)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, hl - 0.4 * L, hl - 0.12 * L, -0.92 * hw, 0.92 * hw,
                 belt, 0.86 * H, yaw, sem, gl[0], gl[1], gl[2], 0)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -hl, hl - 0.36 * L, -bw, bw, belt, H, yaw, sem,
                 cr, cg, cb, 0)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, hl - 0.4 * L, hl - 0.16 * L, -0.9 * hw, 0.9 * hw,
                 0.84 * H, 0.95 * H, yaw, sem, cr, cg, cb, 0)
        lz = belt - 0.16
    elif kind == TRUCK:
        cab = 0.28 * L
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, hl - cab, hl, -bw, bw, zc, 0.5 * H, yaw, sem,
                 cr, cg, cb, 0)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, hl - cab + 0.1, hl - 0.06, -0.94 * hw, 0.94 * hw,
                 0.5 * H, 0.8 * H, yaw, sem, gl[0], gl[1], gl[2], 0)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, hl - cab + 0.1, hl - 0.1, -0.92 * hw, 0.92 * hw,
                 0.78 * H, 0.85 * H, yaw, sem, cr, cg, cb, 0)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -hl, hl - cab - 0.15, -0.8 * hw, 0.8 * hw,
                 0.5 * r, 1.3 * r, yaw, sem, 40.0, 40.0, 44.0, 0)
        shade = 250.0 if (_mix(v, 3) % np.uint64(2)) == 0 else 150.0
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -hl, hl - cab - 0.15, -hw, hw, 1.3 * r, H, yaw, sem,
                 shade, shade, shade * 0.97, 0)
        lz = 0.5 * H - 0.2
    else:  # bus
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -hl, hl, -bw, bw, zc, 0.42 * H, yaw, sem,
                 cr, cg, cb, 0)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -hl + 0.03, hl - 0.02, -bw + 0.03, bw - 0.03,
                 0.42 * H, 0.82 * H, yaw, sem, gl[0], gl[1], gl[2], 0)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -hl, hl - 0.05, -bw, bw, 0.82 * H, H, yaw, sem,
                 cr, cg, cb, 0)
        lz = 0.42 * H - 0.2
    for sy in (-1.0, 1.0):
        if far:
            break
        yl = sy * (hw - 0.3)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, hl - 0.05, hl + 0.01, yl - 0.14, yl + 0.14, lz,
                 lz + 0.1, yaw, sem, _HEADLIGHT[0], _HEADLIGHT[1], _HEADLIGHT[2], 1)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -hl - 0.01, -hl + 0.05, yl - 0.12, yl + 0.12, lz,
                 lz + 0.12, yaw, sem, _TAILLIGHT[0], _TAILLIGHT[1], _TAILLIGHT[2], 1)
    return m


@njit(cache=True)
def _pedestrian(ob, osem, oalb, oemit, m, bx, by, bz, h, yaw, sem, cr, cg, cb, v, phase, far):
    c = math.cos(yaw)
    s = math.sin(yaw)
    k = h / 1.75
    skin = _SKIN[_mix(v, 4) % np.uint64(_SKIN.shape[0])]
    hair = _HAIR[_mix(v, 5) % np.uint64(_HAIR.shape[0])]
    legs = _TROUSERS[_mix(v, 6) % np.uint64(_TROUSERS.shape[0])]
    sw = STRIDE * h * math.sin(phase)
    lift = 0.05 * h * max(0.0, math.cos(phase))
    hip = 0.5 * h
    if far:  # legs, torso with arms, head
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.08 * k - abs(sw), 0.08 * k + abs(sw), -0.165 * k,
                 0.165 * k, 0.0, hip + 0.02 * h, yaw, sem, legs[0], legs[1], legs[2], 0)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.12 * k, 0.12 * k, -0.29 * k, 0.29 * k, 0.5 * h,
                 0.82 * h, yaw, sem, cr, cg, cb, 0)
        return _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.1 * k, 0.11 * k, -0.09 * k, 0.09 * k, 0.82 * h,
                    h, yaw, sem, skin[0], skin[1], skin[2], 0)
    for side in (-1.0, 1.0):
        x = side * sw
        lz = lift if side > 0 else 0.05 * h * max(0.0, -math.cos(phase))
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, x - 0.08 * k, x + 0.08 * k, side * 0.1 * k - 0.065 * k,
                 side * 0.1 * k + 0.065 * k, lz, hip + 0.02 * h, yaw, sem, legs[0], legs[1], legs[2], 0)
        xa = -0.7 * side * sw
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, xa - 0.05 * k, xa + 0.05 * k, side * 0.245 * k - 0.045 * k,
                 side * 0.245 * k + 0.045 * k, 0.47 * h, 0.8 * h, yaw, sem, cr * 0.9, cg * 0.9, cb * 0.9, 0)
    m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.1 * k, 0.1 * k, -0.17 * k, 0.17 * k, 0.47 * h, 0.56 * h,
             yaw, sem, legs[0], legs[1], legs[2], 0)
    m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.12 * k, 0.12 * k, -0.2 * k, 0.2 * k, 0.56 * h, 0.82 * h,
             yaw, sem, cr, cg, cb, 0)
    m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.05 * k, 0.05 * k, -0.05 * k, 0.05 * k, 0.82 * h, 0.865 * h,
             yaw, sem, skin[0], skin[1], skin[2], 0)
    m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.1 * k, 0.11 * k, -0.09 * k, 0.09 * k, 0.865 * h, 0.965 * h,
             yaw, sem, skin[0], skin[1], skin[2], 0)
    m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.11 * k, 0.08 * k, -0.095 * k, 0.095 * k, 0.95 * h, h,
             yaw, sem, hair[0], hair[1], hair[2], 0)
    return m


@njit(cache=True)
def _cyclist(ob, osem, oalb, oemit, m, bx, by, bz, L, h, yaw, sem, cr, cg, cb, v, phase, far):
    c = math.cos(yaw)
    s = math.sin(yaw)
    k = h / 1.75
    frame = _BIKE[_mix(v, 7) % np.uint64(_BIKE.shape[0])]
    skin = _SKIN[_mix(v, 4) % np.uint64(_SKIN.shape[0])]
    legs = _TROUSERS[_mix(v, 6) % np.uint64(_TROUSERS.shape[0])]
    wr = 0.34
    wx = 0.5 * L - wr
    if far:  # bicycle, rider, head
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.5 * L, 0.5 * L, -0.03, 0.03, 0.0, 0.95 * k, yaw, sem,
                 _TYRE[0], _TYRE[1], _TYRE[2], 0)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.2, 0.08, -0.18 * k, 0.18 * k, 0.3, 1.45 * k, yaw,
                 sem, cr, cg, cb, 0)
        return _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.04, 0.16, -0.09 * k, 0.09 * k, 1.48 * k,
                    1.72 * k, yaw, sem, skin[0], skin[1], skin[2], 0)
    for sx in (-1.0, 1.0):
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, sx * wx - wr, sx * wx + wr, -0.025, 0.025, 0.0, 2 * wr,
                 yaw, sem, _TYRE[0], _TYRE[1], _TYRE[2], 0)
    m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -wx, wx, -0.03, 0.03, 0.45, 0.6, yaw, sem,
             frame[0], frame[1], frame[2], 0)
    m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, wx - 0.12, wx - 0.06, -0.26, 0.26, 0.95 * k, 1.0 * k, yaw,
             sem, 40.0, 40.0, 40.0, 0)
    for side in (-1.0, 1.0):
        x = -0.1 + side * 0.12 * math.sin(phase)
        m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, x - 0.07, x + 0.07, side * 0.1 - 0.06, side * 0.1 + 0.06,
                 0.3 + 0.08 * side * math.cos(phase), 0.98 * k, yaw, sem, legs[0], legs[1], legs[2], 0)
    m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.2, 0.08, -0.18 * k, 0.18 * k, 0.98 * k, 1.45 * k, yaw,
             sem, cr, cg, cb, 0)
    m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, 0.02, wx - 0.08, -0.22 * k, 0.22 * k, 1.2 * k, 1.3 * k, yaw,
             sem, cr * 0.9, cg * 0.9, cb * 0.9, 0)
    m = _put(ob, osem, oalb, oemit, m, bx, by, bz, c, s, -0.04, 0.16, -0.09 * k, 0.09 * k, 1.48 * k, 1.72 * k, yaw,
             sem, skin[0], skin[1], skin[2], 0)
    return m


@njit(cache=True)
def expand_shapes(boxes, sem, alb, shape, variant, phase, full_height, ref_x=0.0, ref_y=0.0, lod_distance=np.inf):
    """Part boxes of a frame in the detailed look.

    Args:
        boxes: (N, 7) float64 [cx, cy, z0, length, width, height, yaw] [m, rad];
            sem (N,) uint8; alb (N, 3) float32; shape (N,) uint8; variant
            (N,) uint32; phase (N,) float64 [rad]; full_height (N,) float64 [m].
        ref_x, ref_y: the viewer [m]; actors farther than ``lod_distance`` [m]
            get their coarse body (no wheels, lights or separate limbs).

    Returns:
        (M, 7) part boxes, (M,) tags, (M, 3) float32 colours, (M,) uint8
        emissive flags (lamps and lights), (K, 7) shadow casters (the
        envelopes of shaped actors and the plain boxes, not lamps).
    """
    n = boxes.shape[0]
    cap = 0
    for b in range(n):
        cap += MAX_PARTS if (shape[b] != SHAPE_BOX and shape[b] != SHAPE_FLAT_ONLY) else 1
    ob = np.empty((cap, 7), np.float64)
    osem = np.empty(cap, np.uint8)
    oalb = np.empty((cap, 3), np.float32)
    oemit = np.zeros(cap, np.uint8)
    cast = np.empty((n, 7), np.float64)
    m = 0
    nc = 0
    for b in range(n):
        sh = shape[b]
        if sh == SHAPE_FLAT_ONLY:
            continue
        bx, by, bz = boxes[b, 0], boxes[b, 1], boxes[b, 2]
        L, W, H, yaw = boxes[b, 3], boxes[b, 4], boxes[b, 5], boxes[b, 6]
        if full_height[b] > 0.0:
            H = full_height[b]
        v = np.uint64(variant[b])
        far = (bx - ref_x) ** 2 + (by - ref_y) ** 2 > lod_distance * lod_distance
        if sh == SHAPE_VEHICLE:
            m = _vehicle(ob, osem, oalb, oemit, m, bx, by, bz, L, W, H, yaw, sem[b],
                         alb[b, 0], alb[b, 1], alb[b, 2], v, far)
        elif sh == SHAPE_PEDESTRIAN:
            m = _pedestrian(ob, osem, oalb, oemit, m, bx, by, bz, H, yaw, sem[b],
                            alb[b, 0], alb[b, 1], alb[b, 2], v, phase[b], far)
        elif sh == SHAPE_CYCLIST:
            m = _cyclist(ob, osem, oalb, oemit, m, bx, by, bz, L, H, yaw, sem[b],
                         alb[b, 0], alb[b, 1], alb[b, 2], v, phase[b], far)
        else:
            for q in range(7):
                ob[m, q] = boxes[b, q]
            osem[m] = sem[b]
            oalb[m, 0] = alb[b, 0]
            oalb[m, 1] = alb[b, 1]
            oalb[m, 2] = alb[b, 2]
            oemit[m] = 1 if sem[b] == LAMP_TAG else 0
            m += 1
            if sem[b] == LAMP_TAG:
                continue
        for q in range(7):
            cast[nc, q] = boxes[b, q]
        cast[nc, 5] = H
        nc += 1
    return ob[:m], osem[:m], oalb[:m], oemit[:m], cast[:nc]


def shaped_boxes(boxes: BoxSet) -> BoxSet:
    """The part boxes of :func:`expand_shapes` as a plain :class:`BoxSet` (inspection, tests)."""
    from letfuser_bench.envs.sensors.renderer import pack_boxes

    pb, sem, alb = pack_boxes(boxes)
    ob, osem, oalb, _, _ = expand_shapes(pb, sem, alb, boxes.shape, boxes.variant, boxes.phase, boxes.full_height)
    return BoxSet(ob[:, 0:2].copy(), ob[:, 2].copy(), ob[:, 3].copy(), ob[:, 4].copy(), ob[:, 5].copy(),
                  ob[:, 6].copy(), osem, np.clip(oalb + 0.5, 0, 255).astype(np.uint8))

