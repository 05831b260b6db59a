"""3D scene geometry shared by the renderer and the collision checker.

Everything is in the CARLA world frame: x east [m], y south [m], z up [m];
yaw [rad] positive from +x towards +y (clockwise seen from above), which is
also highway-env's heading convention.

Two kinds of geometry exist:

* a static :class:`Mesh` of triangles built once per town (road surface, lane
  markings, sidewalks and kerbs, buildings, poles, ...), each face carrying a
  CARLA semantic tag, a base colour and a decal layer;
* per-frame :class:`BoxSet` arrays of oriented boxes for everything that moves
  or changes colour (vehicles, cyclists, pedestrians, traffic-light lamps).

Decals (lane markings, stop lines, crosswalk stripes) are coplanar with the
surface below them; they carry ``layer > 0`` and the renderer resolves them by
layer priority rather than by a depth offset, so depth stays exact.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from letfuser_bench.envs.world.semantics import Tag

__all__ = ["Mesh", "MeshBuilder", "BoxSet", "box_corners_2d", "Tag",
           "SHAPE_BOX", "SHAPE_VEHICLE", "SHAPE_CYCLIST", "SHAPE_PEDESTRIAN", "SHAPE_FLAT_ONLY"]

#: :attr:`BoxSet.shape` codes (how the cameras draw a box).
SHAPE_BOX: int = 0
SHAPE_VEHICLE: int = 1
SHAPE_CYCLIST: int = 2
SHAPE_PEDESTRIAN: int = 3
SHAPE_FLAT_ONLY: int = 255


@dataclass(frozen=True)
class Mesh:
    """An immutable triangle soup with per-face attributes.

    Attributes:
        vertices: (V, 3) float32 world coordinates [m].
        faces: (F, 3) int32 vertex indices, any winding (no back-face culling).
        semantic: (F,) uint8 CARLA semantic tag per face (see :class:`Tag`).
        color: (F, 3) uint8 base RGB albedo per face.
        layer: (F,) uint8 decal layer: 0 for solid surfaces, 1.. for markings
            lying on a coplanar surface (higher wins).
    """

    vertices: np.ndarray
    faces: np.ndarray
    semantic: np.ndarray
    color: np.ndarray
    layer: np.ndarray

    @property
    def n_faces(self) -> int:
        return int(self.faces.shape[0])

    def face_centroids(self) -> np.ndarray:
        """(F, 3) centroid of every face [m]."""
        return self.vertices[self.faces].mean(axis=1)

    @staticmethod
    def empty() -> Mesh:
        return Mesh(
            np.zeros((0, 3), np.float32),
            np.zeros((0, 3), np.int32),
            np.zeros((0,), np.uint8),
            np.zeros((0, 3), np.uint8),
            np.zeros((0,), np.uint8),
        )


@dataclass
class MeshBuilder:
    """Accumulates faces; :meth:`build` freezes them into a :class:`Mesh`."""

    _verts: list[np.ndarray] = field(default_factory=list)
    _faces: list[np.ndarray] = field(default_factory=list)
    _sem: list[np.ndarray] = field(default_factory=list)
    _col: list[np.ndarray] = field(default_factory=list)
    _layer: list[np.ndarray] = field(default_factory=list)
    _n: int = 0

    def add_triangles(
        self,
        vertices: np.ndarray,
        faces: np.ndarray,
        semantic: int,
        color: tuple[int, int, int] | np.ndarray,
        layer: int = 0,
    ) -> None:
        """Add faces over new vertices (indices local to ``vertices``)."""
        vertices = np.asarray(vertices, np.float32).reshape(-1, 3)
        faces = np.asarray(faces, np.int32).reshape(-1, 3)
        if faces.size == 0:
            return
        self._verts.append(vertices)
        self._faces.append(faces + self._n)
        nf = faces.shape[0]
        self._sem.append(np.full(nf, semantic, np.uint8))
        col = np.asarray(color, np.uint8).reshape(-1, 3)
        self._col.append(np.broadcast_to(col, (nf, 3)).copy())
        self._layer.append(np.full(nf, layer, np.uint8))
        self._n += vertices.shape[0]

    def add_polygon(
        self,
        xy: np.ndarray,
        z: float,
        semantic: int,
        color: tuple[int, int, int],
        layer: int = 0,
    ) -> None:
        """Add a flat, convex, horizontal polygon at height ``z`` [m] (fan)."""
        xy = np.asarray(xy, np.float64).reshape(-1, 2)
        n = xy.shape[0]
        if n < 3:
            return
        verts = np.column_stack([xy, np.full(n, z)])
        faces = np.stack([np.zeros(n - 2, int), np.arange(1, n - 1), np.arange(2, n)], 1)
        self.add_triangles(verts, faces, semantic, color, layer)

    def add_quad_strip(
        self,
        left: np.ndarray,
        right: np.ndarray,
        semantic: int,
        color: tuple[int, int, int],
        layer: int = 0,
    ) -> None:
        """Add a ribbon between two (N, 3) polylines of equal length."""
        left = np.asarray(left, np.float64).reshape(-1, 3)
        right = np.asarray(right, np.float64).reshape(-1, 3)
        n = left.shape[0]
        if n < 2:
            return
        verts = np.concatenate([left, right])
        i = np.arange(n - 1)
        f1 = np.stack([i, i + 1, n + i], 1)
        f2 = np.stack([i + 1, n + i + 1, n + i], 1)
        self.add_triangles(verts, np.concatenate([f1, f2]), semantic, color, layer)

    def add_prism(
        self,
        xy: np.ndarray,
        z0: float,
        z1: float,
        semantic: int,
        color: tuple[int, int, int],
        top_color: tuple[int, int, int] | None = None,
    ) -> None:
        """Add a vertical extrusion of a convex footprint from z0 to z1 [m]."""
        xy = np.asarray(xy, np.float64).reshape(-1, 2)
        n = xy.shape[0]
        bottom = np.column_stack([xy, np.full(n, z0)])
        top = np.column_stack([xy, np.full(n, z1)])
        verts = np.concatenate([bottom, top])
        i = np.arange(n)
        j = (i + 1) % n
        sides = np.concatenate([np.stack([i, j, n + i], 1), np.stack([j, n + j, n + i], 1)])
        self.add_triangles(verts, sides, semantic, color)
        self.add_polygon(xy, z1, semantic, top_color if top_color is not None else color)

    def add_box(
        self,
        x: float,
        y: float,
        z0: float,
        length: float,
        width: float,
        height: float,
        yaw: float,
        semantic: int,
        color: tuple[int, int, int],
    ) -> None:
        """Add an oriented box: centre (x, y) [m], bottom z0 [m], yaw [rad]."""
        corners = box_corners_2d(np.array([[x, y]]), np.array([length]), np.array([width]), np.array([yaw]))[0]
        self.add_prism(corners, z0, z0 + height, semantic, color)

    def build(self) -> Mesh:
        if not self._faces:
            return Mesh.empty()
        return Mesh(
            np.concatenate(self._verts).astype(np.float32),
            np.concatenate(self._faces).astype(np.int32),
            np.concatenate(self._sem),
            np.concatenate(self._col),
            np.concatenate(self._layer),
        )


@dataclass
class BoxSet:
    """Oriented boxes for one frame (struct of arrays, N boxes).

    Attributes:
        center: (N, 2) float64 footprint centre [m].
        z0: (N,) float64 bottom height [m].
        length: (N,) float64 extent along the heading [m].
        width: (N,) float64 lateral extent [m].
        height: (N,) float64 vertical extent [m].
        yaw: (N,) float64 heading [rad].
        semantic: (N,) uint8 CARLA tag.
        color: (N, 3) uint8 RGB albedo.
        shape: (N,) uint8 appearance of the box in the cameras (optional,
            default 0): 0 a plain box; :data:`SHAPE_VEHICLE`,
            :data:`SHAPE_CYCLIST`, :data:`SHAPE_PEDESTRIAN` an actor's
            envelope that the renderer draws as a shaped body (wheels, glass,
            limbs, ...); :data:`SHAPE_FLAT_ONLY` a part of an actor whose
            shaped envelope replaces it (drawn only in the flat look).
        variant: (N,) uint32 per-actor seed (e.g. its id) choosing the body
            model and colours deterministically (optional, default 0).
        phase: (N,) float64 walk / pedal cycle phase [rad] (optional, default 0).
        full_height: (N,) float64 height of a shaped actor's envelope above
            ``z0`` [m]; 0 means ``height`` (optional, default 0).
        pitch, roll: (N,) float64 attitude [rad], CARLA signs (nose up, right
            side down), about the bottom centre: a vehicle on a hill
            (optional, default 0: level).
    """

    center: np.ndarray
    z0: np.ndarray
    length: np.ndarray
    width: np.ndarray
    height: np.ndarray
    yaw: np.ndarray
    semantic: np.ndarray
    color: np.ndarray
    shape: np.ndarray | None = None
    variant: np.ndarray | None = None
    phase: np.ndarray | None = None
    full_height: np.ndarray | None = None
    pitch: np.ndarray | None = None
    roll: np.ndarray | None = None

    def __post_init__(self) -> None:
        n = int(np.asarray(self.center).reshape(-1, 2).shape[0])
        self.shape = np.zeros(n, np.uint8) if self.shape is None else np.asarray(self.shape, np.uint8)
        self.variant = np.zeros(n, np.uint32) if self.variant is None else np.asarray(self.variant, np.uint32)
        self.phase = np.zeros(n, np.float64) if self.phase is None else np.asarray(self.phase, np.float64)
        self.full_height = (np.zeros(n, np.float64) if self.full_height is None
                            else np.asarray(self.full_height, np.float64))
        self.pitch = np.zeros(n, np.float64) if self.pitch is None else np.asarray(self.pitch, np.float64)
        self.roll = np.zeros(n, np.float64) if self.roll is None else np.asarray(self.roll, np.float64)

    def __len__(self) -> int:
        return int(self.center.shape[0])

    @staticmethod
    def empty() -> BoxSet:
        z = np.zeros(0)
        return BoxSet(np.zeros((0, 2)), z, z, z, z, z, np.zeros(0, np.uint8), np.zeros((0, 3), np.uint8))

    @staticmethod
    def concat(sets: list[BoxSet]) -> BoxSet:
        sets = [s for s in sets if len(s)]
        if not sets:
            return BoxSet.empty()
        return BoxSet(
            *(np.concatenate([getattr(s, f) for s in sets]) for f in
              ("center", "z0", "length", "width", "height", "yaw", "semantic", "color",
               "shape", "variant", "phase", "full_height", "pitch", "roll"))
        )

    def corners_2d(self) -> np.ndarray:
        """(N, 4, 2) footprint corners [m], counter-clockwise in the x-right/y-down frame."""
        return box_corners_2d(self.center, self.length, self.width, self.yaw)


def box_corners_2d(center: np.ndarray, length: np.ndarray, width: np.ndarray, yaw: np.ndarray) -> np.ndarray:
    """Corners (N, 4, 2) of oriented rectangles [m]: front-left, front-right, rear-right, rear-left
    as seen with x forward, y right (the vehicle frame)."""
    center = np.asarray(center, np.float64).reshape(-1, 2)
    c, s = np.cos(yaw), np.sin(yaw)
    hl, hw = 0.5 * np.asarray(length, np.float64), 0.5 * np.asarray(width, np.float64)
    local = np.array([[1.0, -1.0], [1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0]])  # (x fwd, y right) signs
    lx = local[None, :, 0] * hl[:, None]
    ly = local[None, :, 1] * hw[:, None]
    wx = center[:, None, 0] + c[:, None] * lx - s[:, None] * ly
    wy = center[:, None, 1] + s[:, None] * lx + c[:, None] * ly
    return np.stack([wx, wy], axis=-1)
