"""Static scenery of a town: one list of objects, read by the renderer (as a
triangle mesh) and by the collision checker (as footprints).

Each :class:`StaticObject` is the single source of truth for one thing in the
world (a building, a pole, a guard-rail segment, a parked car); the mesh adds
the ground-level surfaces that nothing can collide with (road, lane markings,
sidewalks with kerbs, crosswalks, stop lines, terrain).

On a town with hills (``Town.ground``) the surfaces are laid out in the plane,
then split where they reach into a hill until the flat triangles stay within
:data:`SURFACE_SAG` (the grass of the terrain and block interiors within
:data:`TERRAIN_SAG`) of the ground, and draped over it; markings stand
:data:`DECAL_LIFT` above the draped road. Objects stand level on the ground:
each is raised by the lowest ground height under its footprint (a signal's
pole, span, heads and lamps together, by the height at the pole). A flat town's
mesh is built exactly as without a ground.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from letfuser_bench.envs.world.footprints import CollisionClass, Footprints, StaticFootprints, boxes_overlap
from letfuser_bench.envs.world.geometry import BoxSet, Mesh, MeshBuilder, box_corners_2d
from letfuser_bench.envs.world.lanes import resample_polyline
from letfuser_bench.envs.world.network import SIGNAL, STOP, offset_polyline
from letfuser_bench.envs.world.semantics import Tag
from letfuser_bench.envs.world.sidewalks import KERB_HEIGHT, SIDEWALK_WIDTH
from letfuser_bench.envs.world.signals import LightState
from letfuser_bench.envs.world.terrain import Ground

__all__ = ["StaticObject", "LightHead", "Scenery", "build_scenery"]

DECAL = 1  #: layer of lane markings and crosswalk stripes
_WHITE = (235, 235, 230)
_YELLOW = (230, 190, 40)
_KERB = (130, 128, 122)
_POLE = (110, 112, 115)
_RAIL = (175, 178, 182)
_TRUNK = (90, 65, 40)
TERRAIN_Z = -0.05  #: [m] the open terrain lies this far below the road, under everything
SURFACE_SAG = 0.004
"""[m] how far a draped road, sidewalk or kerb triangle may stray from the ground between its
vertices (sets the longest edge on hills, :func:`surface_edge`: about 4.9 m on town06's 8 m hill)."""
TERRAIN_SAG = 0.03
"""[m] the same for the grass: the open terrain (3 cm, within its 5 cm below the road less the
road's sag) and the block interiors (mostly under buildings); about 13.5 m edges."""
COLLINEAR_TOL = 1e-3
"""[m] an outline vertex closer than this to the line through its neighbours is dropped from a
block interior's fill on hills (found blocks are sampled every 2 m, straight sides included)."""
DECAL_LIFT = 0.01
"""[m] markings stand this far above the draped road on hills (more than both surfaces' sags, so
they win by depth; about a thermoplastic marking's thickness). 0 on flat towns, where they are
coplanar and win by layer."""


@dataclass(frozen=True)
class StaticObject:
    """An oriented box in the world.

    Attributes:
        kind: 'building', 'tree', 'lamp', 'light_pole', 'stop_sign', 'guard_rail', 'fence', 'parked_car'.
        semantic: CARLA tag of its main body.
        center: (x, y) of the footprint [m]; length/width [m] along/across ``yaw`` [rad].
        z0, z1: bottom and top [m].
        color: RGB.
        collidable: whether it has a collision footprint (layout).
    """

    kind: str
    semantic: int
    center: tuple[float, float]
    length: float
    width: float
    yaw: float
    z0: float
    z1: float
    color: tuple[int, int, int]
    collidable: bool = True


@dataclass(frozen=True)
class LightHead:
    """A signal head facing one approach: three lamp centres (red, yellow, green) [m]."""

    junction: int
    lane: int  # one in-lane of the approach (its light state drives the lamps)
    lamps: np.ndarray  # (3, 3)
    yaw: float


@dataclass
class Scenery:
    """Static objects, the render mesh, lamps of the traffic lights, collision footprints."""

    objects: list[StaticObject]
    mesh: Mesh
    light_heads: list[LightHead]
    collision: StaticFootprints
    collidable: list[StaticObject]  # index = footprint id in ``collision``

    def light_boxes(self, lane_state: np.ndarray) -> BoxSet:
        """Lamp boxes coloured by the current light states (lit lamp bright, others dark)."""
        if not self.light_heads:
            return BoxSet.empty()
        n = len(self.light_heads)
        # the lamps' places do not change: gathered once (fresh copies are handed out below)
        lamps = self.__dict__.get("_lamp_layout")
        if lamps is None or lamps[0] != n:
            lamps = (n, np.concatenate([h.lamps[:, :2] for h in self.light_heads]),
                     np.concatenate([h.lamps[:, 2] for h in self.light_heads]) - 0.13,
                     np.repeat([h.yaw for h in self.light_heads], 3),
                     np.array([h.lane for h in self.light_heads], np.int64))
            self.__dict__["_lamp_layout"] = lamps
        _, centers, z, yaw, head_lanes = lamps
        centers, z, yaw = centers.copy(), z.copy(), yaw.copy()
        state = lane_state[head_lanes]
        lit = np.array([(255, 40, 30), (255, 200, 0), (40, 255, 80)], np.uint8)
        dark = np.array([(60, 15, 15), (60, 50, 10), (15, 50, 20)], np.uint8)
        colors = np.empty((n, 3, 3), np.uint8)
        for k, (lit_state) in enumerate((LightState.RED, LightState.YELLOW, LightState.GREEN)):
            on = state == lit_state
            colors[:, k] = np.where(on[:, None], lit[k], dark[k])
        m = 3 * n
        return BoxSet(centers, z, np.full(m, 0.12), np.full(m, 0.26), np.full(m, 0.26), yaw,
                      np.full(m, Tag.TRAFFIC_LIGHT, np.uint8), colors.reshape(-1, 3))


# --------------------------------------------------------------------------- helpers
def _shade(color: tuple[int, int, int], f: float) -> tuple[int, int, int]:
    return tuple(int(np.clip(c * f, 0, 255)) for c in color)


def _inside_convex(poly: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Points (N, 2) inside a convex polygon of positive signed area (x right, y down)."""
    a = poly
    b = np.roll(poly, -1, axis=0)
    cross = (b[None, :, 0] - a[None, :, 0]) * (pts[:, None, 1] - a[None, :, 1]) - \
            (b[None, :, 1] - a[None, :, 1]) * (pts[:, None, 0] - a[None, :, 0])
    return np.all(cross >= -1e-9, axis=1)


def _add_object(builder: MeshBuilder, obj: StaticObject, top: tuple[int, int, int] | None = None) -> None:
    corners = box_corners_2d(np.array([obj.center]), np.array([obj.length]), np.array([obj.width]),
                             np.array([obj.yaw]))[0]
    builder.add_prism(corners, obj.z0, obj.z1, obj.semantic, obj.color, top)


def _dashes(poly: np.ndarray, dash: float, gap: float) -> list[np.ndarray]:
    pts = resample_polyline(poly, 0.5)
    out = []
    period = int((dash + gap) / 0.5)
    n_dash = int(dash / 0.5)
    for k in range(0, len(pts) - n_dash, period):
        out.append(pts[k : k + n_dash + 1])
    return out


def _ribbon(builder: MeshBuilder, poly: np.ndarray, width: float, z: float, semantic: int, color,
            layer: int = 0) -> None:
    if len(poly) < 2:
        return
    left = offset_polyline(poly, -0.5 * width)
    right = offset_polyline(poly, 0.5 * width)
    zz = np.full((len(poly), 1), z)
    builder.add_quad_strip(np.hstack([left, zz]), np.hstack([right, zz]), semantic, color, layer)


# --------------------------------------------------------------------------- builder
def build_scenery(town) -> Scenery:
    """Build every static object and the render mesh of a town (deterministic)."""
    spec = town.spec
    look = spec.look
    rng = np.random.default_rng(10_000 + spec.seed)
    g = town.graph
    lanes = g.lanes
    b = MeshBuilder()
    objects: list[StaticObject] = []
    heads: list[LightHead] = []

    # ---- terrain
    x0, y0, x1, y1 = town.bounds
    pad = 300.0
    b.add_polygon(np.array([[x0 - pad, y0 - pad], [x1 + pad, y0 - pad], [x1 + pad, y1 + pad], [x0 - pad, y1 + pad]]),
                  TERRAIN_Z, Tag.TERRAIN, look.terrain_color)
    ground: Ground = town.ground
    #: (first object, end object, first head, end head, pole xy) of each signal or sign assembly
    assemblies: list[tuple[int, int, int, int, np.ndarray]] = []

    # ---- road surfaces and markings of streets
    for st in g.streets:
        plan = st.plan
        c = resample_polyline(st.centerline, 2.0)
        w = plan.lane_width
        one_way = plan.lanes_ab == 0 or plan.lanes_ba == 0
        if one_way:
            n = max(plan.lanes_ab, plan.lanes_ba)
            _ribbon(b, c, n * w + 0.6, 0.0, Tag.ROAD, look.road_color)
            for side in (-1, 1):
                _ribbon(b, offset_polyline(c, side * 0.5 * n * w), 0.15, 0.0, Tag.ROADLINE, _WHITE, DECAL)
            continue
        for sign, n in ((1, plan.lanes_ab), (-1, plan.lanes_ba)):
            inner = 0.5 * plan.median
            mid = offset_polyline(c, sign * (inner + 0.5 * n * w))
            _ribbon(b, mid, n * w + (0.6 if plan.kind == "highway" else 0.0), 0.0, Tag.ROAD, look.road_color)
            edge = offset_polyline(c, sign * (inner + n * w - 0.2))
            _ribbon(b, edge, 0.15, 0.0, Tag.ROADLINE, _WHITE, DECAL)
            for k in range(1, n):
                for d in _dashes(offset_polyline(c, sign * (inner + k * w)), 3.0, 6.0):
                    _ribbon(b, d, 0.15, 0.0, Tag.ROADLINE, _WHITE, DECAL)
            if plan.median > 0:
                _ribbon(b, offset_polyline(c, sign * (inner + 0.2)), 0.15, 0.0, Tag.ROADLINE, _YELLOW, DECAL)
        if plan.median == 0:
            for side in (-0.12, 0.12):
                _ribbon(b, offset_polyline(c, side), 0.12, 0.0, Tag.ROADLINE, _YELLOW, DECAL)
        if plan.kind == "highway":
            _add_rails(objects, c, [-(plan.half_width + 0.6), 0.0, plan.half_width + 0.6])

    # ---- junction surfaces, stop lines, lights and signs
    for j in g.junctions:
        if j.is_intersection:
            b.add_polygon(j.box_polygon(), 0.0, Tag.ROAD, look.road_color)
        for c in j.connectors:
            _ribbon(b, resample_polyline(lanes.polyline(c), 2.0), lanes.width[c] + 0.4, 0.0, Tag.ROAD, look.road_color)
        if not j.is_intersection:
            continue
        for arm in j.arms:
            if not arm.in_lanes:
                continue
            d = arm.direction
            n = np.array([-d[1], d[0]])  # right of the arm's outward direction = left of incoming traffic
            # the in-lanes lie on the right of incoming traffic (heading -d): right of -d is -n
            lane_offs = [float(np.dot(lanes.polyline(l)[-1] - arm.point, -n)) for l in arm.in_lanes]
            lo = min(lane_offs) - 0.5 * lanes.width[arm.in_lanes[0]]
            hi = max(lane_offs) + 0.5 * lanes.width[arm.in_lanes[0]]
            p_lo, p_hi = arm.point - n * lo, arm.point - n * hi
            sl = np.array([p_lo + d * 0.2, p_hi + d * 0.2, p_hi + d * 0.6, p_lo + d * 0.6])
            b.add_polygon(_ccw(sl), 0.0, Tag.ROADLINE, _WHITE, DECAL)
            side_pt = arm.point - n * (arm.half_width + 0.5) + d * 0.8
            yaw_face = math.atan2(d[1], d[0])  # faces the approaching traffic
            first_obj, first_head = len(objects), len(heads)
            if j.kind == SIGNAL:
                height = 5.2
                objects.append(StaticObject("light_pole", Tag.POLE, tuple(side_pt), 0.25, 0.25, 0.0, 0.0, height + 0.4,
                                            _POLE))
                span_end = arm.point - n * (0.5 * (lo + hi)) + d * 0.8
                mid = 0.5 * (side_pt + span_end)
                span = float(np.linalg.norm(span_end - side_pt))
                objects.append(StaticObject("light_pole", Tag.POLE, tuple(mid), 0.15, span + 0.2,
                                            math.atan2(d[1], d[0]), height + 0.1, height + 0.3, _POLE,
                                            collidable=False))
                head_c = span_end
                objects.append(StaticObject("light_head", Tag.TRAFFIC_LIGHT, tuple(head_c), 0.35, 0.45, yaw_face,
                                            height - 1.0, height + 0.1, (35, 35, 35), collidable=False))
                face = head_c + d * 0.2
                lamps = np.array([[face[0], face[1], height - 0.12 - 0.3 * k] for k in range(3)])
                heads.append(LightHead(j.id, arm.in_lanes[0], lamps, yaw_face))
                # a second, low head on the pole for the near lane
                objects.append(StaticObject("light_head", Tag.TRAFFIC_LIGHT, tuple(side_pt + d * 0.3), 0.3, 0.4,
                                            yaw_face, 2.4, 3.4, (35, 35, 35), collidable=False))
                face2 = side_pt + d * 0.48
                heads.append(LightHead(j.id, arm.in_lanes[-1],
                                       np.array([[face2[0], face2[1], 3.28 - 0.3 * k] for k in range(3)]), yaw_face))
            elif j.kind == STOP:
                objects.append(StaticObject("stop_sign", Tag.POLE, tuple(side_pt), 0.1, 0.1, 0.0, 0.0, 2.6, _POLE))
                objects.append(StaticObject("stop_sign", Tag.TRAFFIC_SIGN, tuple(side_pt + d * 0.08), 0.06, 0.75,
                                            yaw_face, 1.9, 2.65, (200, 20, 20), collidable=False))
            assemblies.append((first_obj, len(objects), first_head, len(heads), side_pt))

    # ---- crosswalk stripes
    for cw in town.sidewalks.crosswalks:
        p0, p1 = cw.corners[0], cw.corners[3]  # along one long side, end 0 → end 1
        q0, q1 = cw.corners[1], cw.corners[2]
        length = float(np.linalg.norm(p1 - p0))
        k = 0.3
        while k + 0.5 < length:
            f0, f1 = k / length, (k + 0.5) / length
            quad = np.array([p0 + (p1 - p0) * f0, q0 + (q1 - q0) * f0, q0 + (q1 - q0) * f1, p0 + (p1 - p0) * f1])
            b.add_polygon(_ccw(quad), 0.0, Tag.ROADLINE, _WHITE, DECAL)
            k += 1.0

    # ---- sidewalks, kerbs, block interiors, buildings, trees, lamps, parked cars
    for blk in town.sidewalks.blocks:
        outer = blk.outline
        inner = blk.inner
        zz = np.full((len(outer) + 1, 1), KERB_HEIGHT)
        oc = np.vstack([outer, outer[:1]])
        ic = np.vstack([inner, inner[:1]])
        b.add_quad_strip(np.hstack([oc, zz]), np.hstack([ic, zz]), Tag.SIDEWALK, look.sidewalk_color)
        b.add_quad_strip(np.hstack([oc, np.zeros_like(zz)]), np.hstack([oc, zz]), Tag.SIDEWALK, _KERB)
        if blk.frontage is None:
            b.add_polygon(inner, KERB_HEIGHT, Tag.TERRAIN, _shade(look.terrain_color, 1.08))
        else:  # a found block may be concave: a fan would spill over the sidewalk
            # on hills, without its outline's collinear points: fewer slivers to split in the draping
            fill = inner if ground.flat else drop_collinear(inner, COLLINEAR_TOL)
            verts = np.column_stack([fill, np.full(len(fill), KERB_HEIGHT)])
            b.add_triangles(verts, triangulate_polygon(fill), Tag.TERRAIN, _shade(look.terrain_color, 1.08))
        _furnish_block(objects, blk, look, rng)

    # ---- fences along the outside of the grid, trees outside
    _fences_and_outer_trees(objects, town, rng)

    if not ground.flat:
        objects, heads = _stand_on_ground(objects, heads, assemblies, ground)
    ob = b if ground.flat else MeshBuilder()  # hills: the objects stay out of the draping
    for obj in objects:
        top = _shade(obj.color, 0.7) if obj.kind == "building" else None
        _add_object(ob, obj, top)
        if obj.kind == "tree":
            # canopy
            ob.add_box(obj.center[0], obj.center[1], obj.z1, 3.2, 3.2, 3.0, obj.yaw + 0.4, Tag.VEGETATION,
                       _shade((70, 120, 45), 0.9 + 0.02 * (int(abs(7 * obj.center[0] + 13 * obj.center[1])) % 10)))
        if obj.kind == "lamp":
            ob.add_box(obj.center[0], obj.center[1], obj.z1 - 0.2, 0.6, 0.3, 0.2, obj.yaw, Tag.POLE, (200, 200, 180))
    mesh = b.build() if ground.flat else concat_meshes([drape(b.build(), ground), ob.build()])
    coll = [o for o in objects if o.collidable]
    fp = Footprints(
        np.array([o.center for o in coll]).reshape(-1, 2), np.array([o.length for o in coll]),
        np.array([o.width for o in coll]), np.array([o.yaw for o in coll]),
        np.full(len(coll), CollisionClass.LAYOUT, np.int8), np.arange(len(coll), dtype=np.int64),
    )
    return Scenery(objects, mesh, heads, StaticFootprints(fp), coll)


def _stand_on_ground(objects: list[StaticObject], heads: list[LightHead],
                     assemblies: list[tuple[int, int, int, int, np.ndarray]],
                     ground: Ground) -> tuple[list[StaticObject], list[LightHead]]:
    """Objects and lamp heads raised onto the ground: each object by the lowest ground height
    under its footprint (corners and centre; level, never floating), each signal or sign
    assembly together by the height at its pole."""
    if not objects:
        return objects, heads
    centers = np.array([o.center for o in objects], np.float64)
    corners = box_corners_2d(centers, np.array([o.length for o in objects]), np.array([o.width for o in objects]),
                             np.array([o.yaw for o in objects]))
    pts = np.concatenate([corners, centers[:, None]], axis=1)  # (N, 5, 2)
    dz = ground.height(pts).min(axis=1)
    heads = list(heads)
    for o0, o1, h0, h1, pole in assemblies:
        z = float(ground.height(np.asarray(pole, np.float64)))
        dz[o0:o1] = z
        for k in range(h0, h1):
            h = heads[k]
            heads[k] = replace(h, lamps=h.lamps + np.array([0.0, 0.0, z]))
    return [replace(o, z0=o.z0 + float(d), z1=o.z1 + float(d)) for o, d in zip(objects, dz)], heads


def surface_edge(curvature: np.ndarray | float, sag: np.ndarray | float) -> np.ndarray:
    """Longest triangle edge [m] whose flat triangle strays at most ``sag`` [m] from a ground of
    ``curvature`` [1/m] (inf where it is 0): a triangle of longest edge L under curvature κ strays
    at most κ·L²/6 (κ·R²/2 with R the circumradius, at most L/√3 for an equilateral triangle)."""
    k = np.asarray(curvature, np.float64)
    return np.sqrt(6.0 * sag / np.where(k > 0.0, k, 1.0)) + np.where(k > 0.0, 0.0, np.inf)


def drape(mesh: Mesh, ground: Ground, sag: float = SURFACE_SAG, terrain_sag: float = TERRAIN_SAG,
          decal_lift: float = DECAL_LIFT) -> Mesh:
    """Ground-level surfaces laid out in the plane, draped over ``ground``.

    Faces reaching into a hill are split at the midpoint of their longest edge until that edge
    is no longer than :func:`surface_edge` for ``sag`` (``terrain_sag`` for the faces tagged
    terrain: the open terrain and the block interiors) and the hills the face reaches; then every vertex is raised
    by the ground height under it (decals, ``layer > 0``, by ``decal_lift`` more). Splitting an
    edge at its midpoint, a shared edge splits alike in both faces when it is the longest of each.

    Returns:
        A triangle soup (three vertices per face); faces keep their tag, colour and layer.
    """
    fv = np.asarray(mesh.vertices, np.float64)[np.asarray(mesh.faces, np.int64)]
    src = np.arange(fv.shape[0])
    face_sag = np.where(np.asarray(mesh.semantic) == Tag.TERRAIN, terrain_sag, sag)
    done_v, done_s = [], []
    while fv.shape[0]:
        e = np.linalg.norm(fv[:, [1, 2, 0]] - fv, axis=2)  # edge k: vertex k to k+1
        longest = np.argmax(e, axis=1)
        kappa = ground.curvature_bound(fv[:, :, :2].min(axis=1), fv[:, :, :2].max(axis=1))
        split = e.max(axis=1) > surface_edge(kappa, face_sag[src])
        done_v.append(fv[~split])
        done_s.append(src[~split])
        fv, src, longest = fv[split], src[split], longest[split]
        rows = np.arange(fv.shape[0])
        a = fv[rows, longest]
        b = fv[rows, (longest + 1) % 3]
        c = fv[rows, (longest + 2) % 3]
        m = 0.5 * (a + b)
        fv = np.concatenate([np.stack([a, m, c], axis=1), np.stack([m, b, c], axis=1)])
        src = np.concatenate([src, src])
    fv = np.concatenate(done_v)
    src = np.concatenate(done_s)
    layer = np.asarray(mesh.layer)[src]
    fv[:, :, 2] += ground.height(fv[:, :, :2]) + np.where(layer > 0, decal_lift, 0.0)[:, None]
    n = fv.shape[0]
    return Mesh(fv.reshape(-1, 3).astype(np.float32), np.arange(3 * n, dtype=np.int32).reshape(n, 3),
                np.asarray(mesh.semantic)[src], np.asarray(mesh.color)[src], layer)


def drop_collinear(poly: np.ndarray, tol: float) -> np.ndarray:
    """A closed polygon (N, 2) [m] without the vertices that lie within ``tol`` [m] of the line
    through their neighbours (dropped in passes over the even, then the odd positions, so that
    no two neighbours go at once, until none is left to drop)."""
    poly = np.asarray(poly, np.float64)
    idle = 0
    parity = 0
    while len(poly) > 3 and idle < 2:
        a, c = np.roll(poly, 1, axis=0), np.roll(poly, -1, axis=0)
        ac = c - a
        dist = np.abs(ac[:, 0] * (poly[:, 1] - a[:, 1]) - ac[:, 1] * (poly[:, 0] - a[:, 0])) / np.maximum(
            np.linalg.norm(ac, axis=1), 1e-12)
        k = np.arange(len(poly))
        drop = (dist < tol) & (k % 2 == parity) & (k < len(poly) - len(poly) % 2)  # the last odd one neighbours 0
        parity ^= 1
        if not drop.any() or len(poly) - int(drop.sum()) < 3:
            idle += 1
            continue
        idle = 0
        poly = poly[~drop]
    return poly


def concat_meshes(meshes: list[Mesh]) -> Mesh:
    """One mesh of several (faces in order)."""
    offsets = np.cumsum([0] + [m.vertices.shape[0] for m in meshes[:-1]])
    return Mesh(np.concatenate([m.vertices for m in meshes]).astype(np.float32),
                np.concatenate([m.faces + o for m, o in zip(meshes, offsets)]).astype(np.int32),
                np.concatenate([m.semantic for m in meshes]), np.concatenate([m.color for m in meshes]),
                np.concatenate([m.layer for m in meshes]))


def _ccw(quad: np.ndarray) -> np.ndarray:
    """Order a convex quad by angle (any orientation is fine for the renderer)."""
    c = quad.mean(0)
    a = np.arctan2(quad[:, 1] - c[1], quad[:, 0] - c[0])
    return quad[np.argsort(a)]


def _add_rails(objects: list[StaticObject], centre: np.ndarray, offsets: list[float]) -> None:
    for off in offsets:
        line = resample_polyline(offset_polyline(centre, off), 4.0)
        for k in range(len(line) - 1):
            p, q = line[k], line[k + 1]
            d = q - p
            objects.append(StaticObject("guard_rail", Tag.GUARD_RAIL, tuple(0.5 * (p + q)),
                                        float(np.linalg.norm(d)) + 0.05, 0.25, math.atan2(d[1], d[0]), 0.3, 0.85,
                                        _RAIL))


def _furnish_block(objects: list[StaticObject], blk, look, rng: np.random.Generator) -> None:
    inner = blk.inner
    # a grid block is convex and lines its buildings up along ``inner``; a found block along its
    # frontage polygon, with containment tested against the exact (possibly concave) ``inner``
    sides = inner if blk.frontage is None else blk.frontage
    corner_pts = None if blk.frontage is None else _corner_points(blk.frontage)

    def far_from_corners(pos: np.ndarray) -> bool:
        if corner_pts is None:
            return _far_from_corners(pos, blk.outline, corner_keep)
        return bool(np.min(np.linalg.norm(corner_pts - pos, axis=1)) >= corner_keep)

    def inside(corners: np.ndarray) -> bool:
        if blk.frontage is None:
            return bool(_inside_convex(inner, corners).all())
        return bool(_inside_polygon(inner, _rectangle_samples(corners)).all())
    # sidewalk furniture along the loop: trees at the back edge, lamps at the kerb
    loop = blk.walk_loop
    closed = np.vstack([loop, loop[:1]])
    cum = blk.walk_cum

    def at(p: float, across: float) -> tuple[np.ndarray, float]:
        x = np.interp(p % cum[-1], cum, closed[:, 0])
        y = np.interp(p % cum[-1], cum, closed[:, 1])
        x2 = np.interp((p + 0.5) % cum[-1], cum, closed[:, 0])
        y2 = np.interp((p + 0.5) % cum[-1], cum, closed[:, 1])
        t = np.array([x2 - x, y2 - y])
        t /= max(np.linalg.norm(t), 1e-9)
        n = np.array([-t[1], t[0]])  # points into the block (positive-area loop)
        return np.array([x, y]) + n * across, math.atan2(t[1], t[0])

    corner_keep = 9.0
    crosswalk_params = [p for p, _, _ in []]
    del crosswalk_params
    if look.tree_spacing > 0:
        p = rng.uniform(0, look.tree_spacing)
        while p < blk.loop_length:
            pos, yaw = at(p, 0.5 * SIDEWALK_WIDTH - 0.35)
            if far_from_corners(pos):
                objects.append(StaticObject("tree", Tag.VEGETATION, tuple(pos), 0.35, 0.35, yaw, KERB_HEIGHT, 2.6,
                                            _TRUNK))
            p += look.tree_spacing
    p = rng.uniform(0, look.lamp_spacing)
    while p < blk.loop_length:
        pos, yaw = at(p, -(0.5 * SIDEWALK_WIDTH - 0.5))
        if far_from_corners(pos):
            objects.append(StaticObject("lamp", Tag.POLE, tuple(pos), 0.2, 0.2, yaw, KERB_HEIGHT, 6.5, _POLE))
        p += look.lamp_spacing
    # buildings along each side of the interior, parked cars on some sides
    placed: list[np.ndarray] = []
    n = len(sides)
    for k in range(n):
        a, c = sides[k], sides[(k + 1) % n]
        side = c - a
        length = float(np.linalg.norm(side))
        if length < 12.0:
            continue
        t = side / length
        nrm = np.array([-t[1], t[0]])  # into the block
        yaw = math.atan2(t[1], t[0])
        parking = rng.random() < 0.25
        pos = 2.0
        while pos < length - 2.0:
            if parking:
                lot_w, depth = 4.6, 1.9
                centre = a + t * (pos + 0.5 * lot_w) + nrm * (1.2 + 0.5 * depth)
                corners = box_corners_2d(centre[None], np.array([lot_w]), np.array([depth]), np.array([yaw]))[0]
                if inside(corners) and not _overlaps(corners, placed) and rng.random() < 0.7:
                    color = tuple(int(v) for v in rng.integers(20, 235, 3))
                    objects.append(StaticObject("parked_car", Tag.VEHICLE, tuple(centre), lot_w, depth, yaw,
                                                0.0 + KERB_HEIGHT, KERB_HEIGHT + 1.45, color))
                    placed.append(corners)
                pos += lot_w + 1.5
                continue
            lot_w = float(rng.uniform(10.0, 24.0))
            depth = float(rng.uniform(10.0, 18.0))
            centre = a + t * (pos + 0.5 * lot_w) + nrm * (2.0 + 0.5 * depth)
            corners = box_corners_2d(centre[None], np.array([lot_w]), np.array([depth]), np.array([yaw]))[0]
            if inside(corners) and not _overlaps(corners, placed):
                h = float(rng.uniform(*look.building_height))
                base = look.building_colors[int(rng.integers(len(look.building_colors)))]
                color = _shade(base, float(rng.uniform(0.85, 1.1)))
                objects.append(StaticObject("building", Tag.BUILDING, tuple(centre), lot_w, depth, yaw, KERB_HEIGHT, h,
                                            color))
                placed.append(corners)
            pos += lot_w + look.building_gap


CORNER_TURN = math.radians(30.0)  #: a frontage vertex turning more than this is a block corner [rad]


def _corner_points(poly: np.ndarray) -> np.ndarray:
    """Vertices (K, 2) of a closed polygon where its outline turns by more than CORNER_TURN."""
    d_in = poly - np.roll(poly, 1, axis=0)
    d_out = np.roll(poly, -1, axis=0) - poly
    turn = np.abs(np.arctan2(d_in[:, 0] * d_out[:, 1] - d_in[:, 1] * d_out[:, 0], (d_in * d_out).sum(1)))
    pts = poly[turn > CORNER_TURN]
    return pts if len(pts) else poly[:1]


def _inside_polygon(poly: np.ndarray, pts: np.ndarray) -> np.ndarray:
    """Points (N, 2) inside a simple polygon (even-odd rule, any orientation)."""
    a = poly[None, :, :]
    b = np.roll(poly, -1, axis=0)[None, :, :]
    p = pts[:, None, :]
    straddle = (a[..., 1] > p[..., 1]) != (b[..., 1] > p[..., 1])
    x_cross = a[..., 0] + (p[..., 1] - a[..., 1]) * (b[..., 0] - a[..., 0]) / np.where(
        b[..., 1] == a[..., 1], 1e-12, b[..., 1] - a[..., 1])
    return (np.count_nonzero(straddle & (p[..., 0] < x_cross), axis=1) % 2) == 1


def _rectangle_samples(corners: np.ndarray, step: float = 1.0) -> np.ndarray:
    """Points along the outline of a (4, 2) rectangle, at most ``step`` [m] apart."""
    out = []
    for k in range(4):
        p, q = corners[k], corners[(k + 1) % 4]
        n = max(int(math.ceil(np.linalg.norm(q - p) / step)), 1)
        out.append(p + (q - p) * (np.arange(n) / n)[:, None])
    return np.concatenate(out)


def triangulate_polygon(poly: np.ndarray) -> np.ndarray:
    """Triangles (M, 3) of vertex indices covering a simple polygon (N, 2), by ear clipping
    (any orientation; M = N − 2)."""
    poly = np.asarray(poly, np.float64)
    sign = 1.0 if _signed_area_xy(poly) > 0 else -1.0
    idx = list(range(len(poly)))
    alive = np.ones(len(poly), bool)
    px, py = poly[:, 0], poly[:, 1]
    tris: list[tuple[int, int, int]] = []
    k = 0
    misses = 0
    while len(idx) > 3:
        m = len(idx)
        i0, i1, i2 = idx[(k - 1) % m], idx[k % m], idx[(k + 1) % m]
        (ax, ay), (bx, by), (cx, cy) = poly[i0], poly[i1], poly[i2]
        ear = misses > m  # after a full fruitless pass, clip what is left
        if not ear and sign * ((bx - ax) * (cy - ay) - (by - ay) * (cx - ax)) > 1e-12:
            alive[[i0, i1, i2]] = False
            d1 = sign * ((bx - ax) * (py - ay) - (by - ay) * (px - ax))
            d2 = sign * ((cx - bx) * (py - by) - (cy - by) * (px - bx))
            d3 = sign * ((ax - cx) * (py - cy) - (ay - cy) * (px - cx))
            ear = not bool(np.any(alive & (d1 > -1e-9) & (d2 > -1e-9) & (d3 > -1e-9)))
            alive[[i0, i2]] = True
            alive[i1] = not ear
        if ear:
            tris.append((i0, i1, i2))
            alive[i1] = False
            idx.pop(k % m)
            k = max(k - 1, 0)
            misses = 0
        else:
            k += 1
            misses += 1
    tris.append(tuple(idx))
    return np.array(tris, np.int64)


def _signed_area_xy(loop: np.ndarray) -> float:
    x, y = loop[:, 0], loop[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def _overlaps(corners: np.ndarray, placed: list[np.ndarray]) -> bool:
    """Whether rectangle ``corners`` (4, 2) overlaps any of the ``placed`` ones."""
    if not placed:
        return False
    arr = np.array(placed)
    return bool(boxes_overlap(np.repeat(corners[None], len(arr), 0), arr).any())


def _far_from_corners(pos: np.ndarray, outline: np.ndarray, keep: float) -> bool:
    """Keep furniture away from block corners (crosswalk landings) [m]."""
    x0, y0 = outline.min(0)
    x1, y1 = outline.max(0)
    near_x = min(abs(pos[0] - x0), abs(pos[0] - x1)) < keep
    near_y = min(abs(pos[1] - y0), abs(pos[1] - y1)) < keep
    return not (near_x and near_y)


def _fences_and_outer_trees(objects: list[StaticObject], town, rng: np.random.Generator) -> None:
    g = town.graph
    lanes = g.lanes
    spec = town.spec
    grid_c = np.array([(spec.n_cols - 1) * spec.block_x / 2, (spec.n_rows - 1) * spec.block_y / 2])
    for st in g.streets:
        name = st.plan.id
        if not (name.startswith("H") or name.startswith("V") or name.startswith("C")):
            continue
        c = st.centerline
        on_edge = name.startswith("C") or (name.startswith("H") and name.endswith(("_0", f"_{spec.n_rows - 1}"))) or \
            (name.startswith("V") and name[1:].split("_")[0] in ("0", str(spec.n_cols - 1)))
        if not on_edge:
            continue
        off = st.plan.half_width + 3.0
        for sign in (-1.0, 1.0):
            line = offset_polyline(c, sign * off)
            if np.linalg.norm(line.mean(0) - grid_c) < np.linalg.norm(c.mean(0) - grid_c):
                continue  # that side faces the grid
            pts = resample_polyline(line, 3.0)[1:-1]
            for k in range(len(pts) - 1):
                p, q = pts[k], pts[k + 1]
                d = q - p
                objects.append(StaticObject("fence", Tag.FENCE, tuple(0.5 * (p + q)), float(np.linalg.norm(d)), 0.1,
                                            math.atan2(d[1], d[0]), 0.0, 1.4, town.spec.look.fence_color))
    # scattered trees on open ground, away from every lane
    x0, y0, x1, y1 = town.bounds
    n_trees = int((x1 - x0) * (y1 - y0) / 900.0)
    pts = np.column_stack([rng.uniform(x0, x1, n_trees), rng.uniform(y0, y1, n_trees)])
    inside_grid = (pts[:, 0] > -5) & (pts[:, 0] < (spec.n_cols - 1) * spec.block_x + 5) & \
                  (pts[:, 1] > -5) & (pts[:, 1] < (spec.n_rows - 1) * spec.block_y + 5)
    for p in pts[~inside_grid]:
        near = lanes.lanes_near(p, 12.0)
        if near.size:
            continue
        objects.append(StaticObject("tree", Tag.VEGETATION, (float(p[0]), float(p[1])), 0.4, 0.4,
                                    float(rng.uniform(0, 3)), -0.05, 2.8, _TRUNK))
