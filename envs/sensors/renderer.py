"""Camera rendering over a prepared static scene plus per-frame boxes.

Typical use::

    scene = PreparedScene(town.mesh)                 # once per town (grid bucketing)
    cams = CameraRenderer(scene, 320, 160, 60.0)     # once per resolution/fov
    out = cams.render_mounts(ego, mounts, boxes, lighting)
    out.bgra[k], out.depth[k], out.semantic[k]       # camera k, aligned pixel for pixel

Pixel (i, j) (column i, row j) samples the ray through its centre
(i + 0.5, j + 0.5) with CARLA's intrinsics fx = fy = W / (2 tan(fov/2)),
cx = W/2, cy = H/2, as a GPU rasteriser does; planar depth at row j of a
level camera at height h over flat ground is h·fy / (j + 0.5 − cy).

Two looks (``appearance``): ``"detailed"`` (default) draws shaped actors
(:mod:`~letfuser_bench.envs.sensors.shapes`), procedural surface textures
seeded by ``PreparedScene(texture_seed=...)``, ground shadows of buildings,
trees and actors, lit lamps and rain; ``"flat"`` is the original flat-shaded
box world. Depth and semantics follow the same rules in both looks (tags per
object class); ``antialias`` softens colour edges only.

Not thread-safe: a :class:`PreparedScene` and a :class:`CameraRenderer` hold
scratch buffers; use one per worker process.
"""
from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from typing import Protocol

import numpy as np

from letfuser_bench.envs.sensors import raster
from letfuser_bench.envs.sensors.lighting import DEFAULT_LIGHTING, Lighting
from letfuser_bench.envs.sensors.raster import FAR_PLANE, MAX_LAYER, MAX_TRIANGLES, TILE_SHIFT, render_views
from letfuser_bench.envs.sensors.shapes import SHAPE_LOD_DISTANCE, expand_shapes
from letfuser_bench.envs.sensors.transforms import Mount, pinhole_intrinsics, sensor_world_pose
from letfuser_bench.envs.world.geometry import BoxSet, Mesh, Tag

__all__ = ["PreparedScene", "CameraRenderer", "RenderOutput", "Pose", "FAR_PLANE", "APPEARANCES",
           "face_materials"]

APPEARANCES: tuple[str, ...] = ("detailed", "flat")
#: the look of renderers built without an explicit ``appearance`` (benchmarks switch it to time the flat look)
DEFAULT_APPEARANCE: str = "detailed"
STATIC_SHADOW_RES: float = 0.5  #: [m] cell of the per-lighting building / tree shadow map
SHADOW_CASTER_MIN_Z: float = 1.0  #: [m] roof and canopy faces above this cast ground shadows
FLOOR_CELL: float = 8.0  #: [m] cell of the ground-height lookup that puts shadow casters on a hilly ground
HILLY_MIN_Z: float = 0.5
"""[m] a scene whose road, sidewalk or terrain faces stray farther than this from z = 0 lies on
hills: its shadow casters stand on the ground under them, not on z = 0 (flat scenes: kerbs at 0.15)."""
_CACHED_SHADOW_MAPS = 4


def face_materials(semantic: np.ndarray, normal_z: np.ndarray, layer: np.ndarray) -> np.ndarray:
    """(F,) uint8 procedural-texture material of faces from their tag, |normal z| and decal layer."""
    sem = np.asarray(semantic, np.uint8)
    up = np.abs(np.asarray(normal_z)) > 0.7
    wall = np.abs(np.asarray(normal_z)) < 0.3
    mat = np.zeros(sem.shape, np.uint8)
    mat[sem == Tag.ROAD] = raster.MAT_ASPHALT
    mat[sem == Tag.ROADLINE] = raster.MAT_MARKING
    mat[(sem == Tag.SIDEWALK) & up] = raster.MAT_PAVEMENT
    mat[(sem == Tag.SIDEWALK) & ~up] = raster.MAT_KERB
    bld = sem == Tag.BUILDING
    mat[bld & wall] = raster.MAT_FACADE
    mat[bld & up] = raster.MAT_ROOF
    mat[bld & (np.asarray(layer) > 0)] = raster.MAT_GLASS
    mat[sem == Tag.VEGETATION] = raster.MAT_FOLIAGE
    mat[(sem == Tag.TERRAIN) | (sem == Tag.GROUND)] = raster.MAT_GRASS
    return mat


class Pose(Protocol):
    """Anything with a vehicle pose: x, y, z [m], yaw [rad] (pitch, roll [rad] optional)."""

    x: float
    y: float
    z: float
    yaw: float


class PreparedScene:
    """A static :class:`Mesh` made ready for the rasteriser (built once per town).

    Faces are gathered into contiguous float64 vertex triples, reordered by
    grid cell for memory locality, given unit normals, and bucketed into a 2D
    grid of ``cell_size`` metres: a face is listed in every cell its xy
    bounding box overlaps. Per cell, faces wider than a cell come first (each
    tested on its own for occlusion); the bounds of the union of the other
    faces let the renderer skip them together when that volume is hidden.
    Preparing a 75k-face town takes about 0.1 s.

    Decal layers must be <= 127 (the layer shares the z-buffer key with the
    triangle id).

    Args:
        mesh: the static world (world frame, metres).
        cell_size: grid cell edge [m]; 10–25 m suits towns.
        texture_seed: seed of the procedural textures of the detailed look
            (same seed, same pixels).
    """

    def __init__(self, mesh: Mesh, cell_size: float = 16.0, texture_seed: int = 0) -> None:
        if cell_size <= 0:
            raise ValueError(f"cell_size must be > 0, got {cell_size}")
        self.mesh = mesh
        self.cell_size = float(cell_size)
        fv = np.asarray(mesh.vertices, np.float64)[np.asarray(mesh.faces, np.int64)]  # (F, 3, 3)
        n = fv.shape[0]
        if n:
            lo = fv[:, :, :2].min(axis=1)
            hi = fv[:, :, :2].max(axis=1)
            self.grid_x0 = float(lo[:, 0].min()) - 1.0
            self.grid_y0 = float(lo[:, 1].min()) - 1.0
            gx1 = float(hi[:, 0].max()) + 1.0
            gy1 = float(hi[:, 1].max()) + 1.0
        else:
            lo = hi = np.zeros((0, 2))
            self.grid_x0 = self.grid_y0 = 0.0
            gx1 = gy1 = 1.0
        self.nx = max(1, int(np.ceil((gx1 - self.grid_x0) / cell_size)))
        self.ny = max(1, int(np.ceil((gy1 - self.grid_y0) / cell_size)))
        # reorder faces by the cell of their centroid (locality of the per-cell lists)
        cen = fv.mean(axis=1) if n else np.zeros((0, 3))
        hx = np.clip(((cen[:, 0] - self.grid_x0) // cell_size).astype(np.int64), 0, self.nx - 1)
        hy = np.clip(((cen[:, 1] - self.grid_y0) // cell_size).astype(np.int64), 0, self.ny - 1)
        order = np.argsort(hy * self.nx + hx, kind="stable")
        self.face_order = order  # prepared face k is mesh face order[k]
        fv = np.ascontiguousarray(fv[order])
        lo, hi = lo[order], hi[order]
        self.fv = fv
        nrm = np.cross(fv[:, 1] - fv[:, 0], fv[:, 2] - fv[:, 0]) if n else np.zeros((0, 3))
        length = np.linalg.norm(nrm, axis=1, keepdims=True) if n else np.zeros((0, 1))
        self.fn = np.ascontiguousarray(np.where(length > 0, nrm / np.maximum(length, 1e-30), 0.0))
        self.falb = np.ascontiguousarray(np.asarray(mesh.color, np.float32)[order])
        self.fsem = np.ascontiguousarray(np.asarray(mesh.semantic, np.uint8)[order])
        self.flay = np.ascontiguousarray(np.asarray(mesh.layer, np.uint8)[order])
        if n and int(self.flay.max()) > MAX_LAYER:
            raise ValueError(f"decal layers must be <= {MAX_LAYER}, got {int(self.flay.max())}")
        if n >= MAX_TRIANGLES // 2:
            raise ValueError(f"{n} faces: the rasteriser handles fewer than {MAX_TRIANGLES // 2}")
        # faces wider than a cell are "big": listed first in each cell and always tested one by one;
        # the "small" rest of a cell is skipped as a group when the bounds of their union are hidden
        big = (hi - lo).max(axis=1) > cell_size if n else np.zeros(0, bool)
        self.cell_start, self.cell_mid, self.cell_items = self._bucket(lo, hi, big)
        # bounds (x0, x1, y0, y1, z0, z1) [m] of the union of each cell's small faces
        n_cells = self.nx * self.ny
        self.cell_bounds = np.zeros((n_cells, 6), np.float64)
        self.cell_bounds[:, 0::2] = np.inf
        self.cell_bounds[:, 1::2] = -np.inf
        total = self.cell_items.size
        if total:
            item_cell = np.repeat(np.arange(n_cells), np.diff(self.cell_start))
            small = np.arange(total) >= self.cell_mid[item_cell]
            if small.any():
                cells_small = item_cell[small]
                faces_small = self.cell_items[small]
                runs = np.flatnonzero(np.r_[True, cells_small[1:] != cells_small[:-1]])
                owners = cells_small[runs]
                fmin = fv.min(axis=1)[faces_small]
                fmax = fv.max(axis=1)[faces_small]
                for k in range(3):
                    self.cell_bounds[owners, 2 * k] = np.minimum.reduceat(fmin[:, k], runs)
                    self.cell_bounds[owners, 2 * k + 1] = np.maximum.reduceat(fmax[:, k], runs)
        self._stamp = np.zeros(max(n, 1), np.int32)
        self._next_stamp = 1
        self.texture_seed = int(texture_seed) & 0x7FFFFFFF
        self.fmat = np.ascontiguousarray(face_materials(self.fsem, self.fn[:, 2], self.flay))
        self.noise = raster.noise_tiles(self.texture_seed)
        self.facade = raster.facade_tile(self.texture_seed)
        # ground-shadow casters: roofs and canopy tops, standing on the ground
        cast = ((self.fsem == Tag.BUILDING) | (self.fsem == Tag.VEGETATION)) & (np.abs(self.fn[:, 2]) > 0.9)
        cast &= (self.flay == 0) & (fv[:, :, 2].max(axis=1) > SHADOW_CASTER_MIN_Z) if n else cast
        self._caster_tris = np.ascontiguousarray(fv[cast][:, :, :2]) if n else np.zeros((0, 3, 2))
        self._caster_tops = np.ascontiguousarray(fv[cast][:, :, 2].max(axis=1)) if n else np.zeros(0)
        if n:
            self._caster_tops -= self._floor_under(self._caster_tris.mean(axis=1))
        self._shadow_maps: dict[tuple[float, ...], tuple[np.ndarray, float, float]] = {}

    def _floor_under(self, xy: np.ndarray) -> np.ndarray | float:
        """Ground height [m] under points (K, 2) [m]: the lowest road, sidewalk or terrain face in
        their :data:`FLOOR_CELL` cell (0 where none, and 0 for a flat scene, unchanged)."""
        ground = np.isin(self.fsem, (Tag.ROAD, Tag.SIDEWALK, Tag.TERRAIN)) & (self.flay == 0)
        z = self.fv[ground][:, :, 2].min(axis=1)
        if z.size == 0 or np.abs(z).max() <= HILLY_MIN_Z or xy.shape[0] == 0:
            return 0.0
        cen = self.fv[ground][:, :, :2].mean(axis=1)
        lo = np.minimum(cen.min(axis=0), xy.min(axis=0))
        shape = (np.maximum(cen.max(axis=0), xy.max(axis=0)) - lo) // FLOOR_CELL + 1
        nx = int(shape[0])

        def cell(p: np.ndarray) -> np.ndarray:
            q = ((p - lo) // FLOOR_CELL).astype(np.int64)
            return q[:, 1] * nx + q[:, 0]

        floor = np.full(int(shape[0] * shape[1]), np.inf)
        np.minimum.at(floor, cell(cen), z)
        under = floor[cell(xy)]
        return np.where(np.isfinite(under), under, 0.0)

    def shadow_map(self, lighting: Lighting) -> tuple[np.ndarray, float, float, float]:
        """(grid (SY, SX) uint8, x0, y0, cell [m]) of the ground in the shadow of roofs and canopies.

        Built once per sun direction (about 10–50 ms for a town) and cached.
        """
        sun = lighting.sun_direction()
        key = tuple(np.round(sun, 9))
        if key not in self._shadow_maps:
            if self._caster_tris.shape[0] == 0 or sun[2] <= 0.02:
                grid, x0, y0 = np.zeros((1, 1), np.uint8), 0.0, 0.0
            else:
                pad = raster.MAX_SHADOW_LENGTH + 1.0
                lo = self._caster_tris.reshape(-1, 2).min(axis=0) - pad
                hi = self._caster_tris.reshape(-1, 2).max(axis=0) + pad
                shape = tuple(np.ceil((hi - lo) / STATIC_SHADOW_RES).astype(int)[::-1])
                grid = np.zeros(shape, np.uint8)
                x0, y0 = float(lo[0]), float(lo[1])
                raster.prism_shadow_map(self._caster_tris, self._caster_tops, sun, grid, x0, y0, STATIC_SHADOW_RES)
            if len(self._shadow_maps) >= _CACHED_SHADOW_MAPS:
                self._shadow_maps.pop(next(iter(self._shadow_maps)))
            self._shadow_maps[key] = (grid, x0, y0)
        grid, x0, y0 = self._shadow_maps[key]
        return grid, x0, y0, STATIC_SHADOW_RES

    def _bucket(self, lo: np.ndarray, hi: np.ndarray, big: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """CSR lists of the faces overlapping each cell: big faces first, then small ones.

        Returns (start (n_cells+1,), mid (n_cells,), items): cell c lists
        items[start[c]:mid[c]] (big) then items[mid[c]:start[c+1]] (small).
        """
        cs = self.cell_size
        n_cells = self.nx * self.ny
        ix0 = np.clip(((lo[:, 0] - self.grid_x0) // cs).astype(np.int64), 0, self.nx - 1)
        ix1 = np.clip(((hi[:, 0] - self.grid_x0) // cs).astype(np.int64), 0, self.nx - 1)
        iy0 = np.clip(((lo[:, 1] - self.grid_y0) // cs).astype(np.int64), 0, self.ny - 1)
        iy1 = np.clip(((hi[:, 1] - self.grid_y0) // cs).astype(np.int64), 0, self.ny - 1)
        wx = ix1 - ix0 + 1
        counts = wx * (iy1 - iy0 + 1)
        total = int(counts.sum())
        face = np.repeat(np.arange(lo.shape[0], dtype=np.int64), counts)
        first = np.repeat(np.cumsum(counts) - counts, counts)
        k = np.arange(total, dtype=np.int64) - first
        wxr = np.repeat(wx, counts)
        cell = (np.repeat(iy0, counts) + k // wxr) * self.nx + np.repeat(ix0, counts) + k % wxr
        small = ~big[face]
        srt = np.lexsort((face, small, cell))  # by cell, then big before small, then face order
        items = face[srt].astype(np.int32)
        start = np.zeros(n_cells + 1, np.int64)
        np.cumsum(np.bincount(cell, minlength=n_cells), out=start[1:])
        mid = start[:-1] + np.bincount(cell[~small], minlength=n_cells)
        return start, mid.astype(np.int64), items

    @property
    def n_faces(self) -> int:
        """Number of static faces."""
        return int(self.fv.shape[0])

    def take_stamps(self, n: int) -> int:
        """Reserve ``n`` consecutive de-duplication stamps; returns the first."""
        if self._next_stamp + n >= 2**31 - 1:
            self._stamp[:] = 0
            self._next_stamp = 1
        first = self._next_stamp
        self._next_stamp += n
        return first


@dataclass(frozen=True)
class RenderOutput:
    """Images of C cameras from one pass, aligned pixel for pixel.

    Attributes:
        bgra: (C, H, W, 4) uint8 colour, CARLA ``sensor.camera.rgb`` layout (BGRA).
        depth: (C, H, W) float32 planar depth along the camera axis [m];
            1000 m for sky / nothing hit.
        semantic: (C, H, W) uint8 CARLA tags (13 = sky).
    """

    bgra: np.ndarray
    depth: np.ndarray
    semantic: np.ndarray

    def rgb(self, k: int) -> np.ndarray:
        """(H, W, 3) RGB uint8 of camera k (a copy)."""
        return self.bgra[k, :, :, 2::-1].copy()


def pack_boxes(boxes: BoxSet | None) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(N, 7) float64 [cx, cy, z0, length, width, height, yaw], (N,) uint8 tags, (N, 3) float32 colours."""
    if boxes is None or len(boxes) == 0:
        return np.zeros((0, 7)), np.zeros(0, np.uint8), np.zeros((0, 3), np.float32)
    c = np.asarray(boxes.center, np.float64).reshape(-1, 2)
    packed = np.column_stack([c[:, 0], c[:, 1], boxes.z0, boxes.length, boxes.width, boxes.height, boxes.yaw])
    return (np.ascontiguousarray(packed, np.float64), np.ascontiguousarray(boxes.semantic, np.uint8),
            np.ascontiguousarray(boxes.color, np.float32).reshape(-1, 3))


_PARENT_STRIDE = 1.0e4
"""[m] spacing of the actors' stand-in bottom heights when :func:`tilt_parts` finds which actor
each shaped part belongs to (far above any part's offset from its actor's bottom)."""


def tilt_parts(packed: np.ndarray, boxes: BoxSet, parts: np.ndarray, ref_x: float, ref_y: float,
               lod_distance: float) -> np.ndarray:
    """(M, 9) the shaped parts of :func:`expand_shapes` pitched and rolled with their actors.

    Args:
        packed: (N, 7) actor boxes of :func:`pack_boxes`; ``boxes`` the same with their pitch and roll.
        parts: (M, 7) their parts; ref_x, ref_y, lod_distance: as given to ``expand_shapes``.

    Each part keeps its offset from its actor's bottom centre in the actor's frame: the offset
    is turned by the actor's attitude, and the part gets the actor's pitch and roll. Which actor
    a part belongs to comes from a second expansion with the actors' bottoms set far apart
    (parts are written actor by actor, each ``z0`` offset from its actor's).
    """
    probe = packed.copy()
    probe[:, 2] = np.arange(len(packed)) * _PARENT_STRIDE
    marked = expand_shapes(probe, np.ascontiguousarray(boxes.semantic, np.uint8),
                           np.zeros((len(packed), 3), np.float32), boxes.shape, boxes.variant, boxes.phase,
                           boxes.full_height, ref_x, ref_y, lod_distance)[0]
    owner = np.rint(marked[:, 2] / _PARENT_STRIDE).astype(np.int64)
    pitch, roll = boxes.pitch[owner], boxes.roll[owner]
    yaw = packed[owner, 6]
    cy, sy = np.cos(yaw), np.sin(yaw)
    d = parts[:, 0:3] - packed[owner, 0:3]
    # offset in the actor's (level) frame, then through the full attitude
    fx, fy, fz = cy * d[:, 0] + sy * d[:, 1], -sy * d[:, 0] + cy * d[:, 1], d[:, 2]
    cp, sp, cr, sr = np.cos(pitch), np.sin(pitch), np.cos(roll), np.sin(roll)
    out = np.empty((parts.shape[0], 9))
    out[:, 0] = packed[owner, 0] + cp * cy * fx + (cy * sp * sr - sy * cr) * fy - (cy * sp * cr + sy * sr) * fz
    out[:, 1] = packed[owner, 1] + cp * sy * fx + (sy * sp * sr + cy * cr) * fy + (cy * sr - sy * sp * cr) * fz
    out[:, 2] = packed[owner, 2] + sp * fx - cp * sr * fy + cp * cr * fz
    out[:, 3:7] = parts[:, 3:7]
    out[:, 7] = pitch
    out[:, 8] = roll
    return out


class CameraRenderer:
    """Renders any number of pinhole cameras of one resolution and fov in one njit call.

    Args:
        scene: the prepared static world.
        width, height: image size [px], 1..4096.
        fov: horizontal field of view [deg], in (0, 180).
        view_range: culling radius [m]: a static face is drawn when any grid
            cell it overlaps comes within ``view_range`` (plus half a cell
            diagonal) of the camera in xy and inside its frustum wedge, and
            then drawn whole; a box when its footprint circle does.
        near: near clipping plane [m].
        decal_tolerance: relative inverse-depth tolerance within which a
            higher decal layer wins over a coplanar lower one.
        occlusion_culling: skip cells and faces hidden behind what is already
            drawn (conservative: the images are identical either way).
        appearance: ``"detailed"`` (shaped actors, textures, shadows, lit
            lamps, rain) or ``"flat"`` (the original box world); None:
            :data:`DEFAULT_APPEARANCE`.
        antialias: soften colour edges (rgb only).
    """

    def __init__(
        self,
        scene: PreparedScene,
        width: int,
        height: int,
        fov: float,
        view_range: float = 150.0,
        near: float = 0.1,
        decal_tolerance: float = 1e-4,
        occlusion_culling: bool = True,
        appearance: str | None = None,
        antialias: bool = False,
    ) -> None:
        if not (1 <= width <= 4096 and 1 <= height <= 4096):
            raise ValueError(f"resolution {width}x{height} outside 1..4096")
        if not 0.0 < fov < 180.0:
            raise ValueError(f"fov {fov} outside (0, 180)")
        self.scene = scene
        self.width, self.height, self.fov = int(width), int(height), float(fov)
        self.fx, self.fy, self.cx, self.cy = pinhole_intrinsics(self.width, self.height, self.fov)
        self.view_range = float(view_range)
        self.near = float(near)
        self.decal_tolerance = float(decal_tolerance)
        self.occlusion_culling = bool(occlusion_culling)
        appearance = DEFAULT_APPEARANCE if appearance is None else appearance
        if appearance not in APPEARANCES:
            raise ValueError(f"appearance {appearance!r} unknown; use one of {', '.join(APPEARANCES)}")
        self.appearance = appearance
        self.antialias = bool(antialias)
        self._dmap = np.zeros((raster.DYN_SHADOW_CELLS, raster.DYN_SHADOW_CELLS) if appearance == "detailed"
                              else (1, 1), np.uint8)
        self._aa_buf = np.empty((self.height, self.width) if antialias else (1, 1), np.uint32)
        self._no_smap = np.zeros((1, 1), np.uint8)
        self._wbuf = np.empty((self.height, self.width), np.float32)
        self._kbuf = np.empty((self.height, self.width), np.int32)
        t = (1 << TILE_SHIFT) - 1
        tiles = ((self.height + t) >> TILE_SHIFT, (self.width + t) >> TILE_SHIFT)
        self._tile_minw = np.empty(tiles, np.float32)
        self._tile_dirty = np.empty(tiles, np.uint8)
        self._alloc_tri(scene.n_faces + 12 * 256)

    def _alloc_tri(self, n: int) -> None:
        self._tri_pk = np.zeros(n, np.uint32)
        self._tri_sem = np.zeros(n, np.uint8)
        self._tri_mat = np.zeros(n, np.uint8)

    @property
    def intrinsics(self) -> np.ndarray:
        """(3, 3) camera matrix K [px] (u right, v down)."""
        return np.array([[self.fx, 0.0, self.cx], [0.0, self.fy, self.cy], [0.0, 0.0, 1.0]])

    def render(
        self,
        positions: np.ndarray,
        rotations: np.ndarray,
        boxes: BoxSet | None = None,
        lighting: Lighting | None = None,
        columns: Sequence[tuple[int, int] | None] | None = None,
    ) -> RenderOutput:
        """Render C cameras given world poses.

        Args:
            positions: (C, 3) camera centres in the world [m].
            rotations: (C, 3, 3) world-from-camera rotations (columns: camera
                forward, right, up in world coordinates).
            boxes: the dynamic boxes of this frame (vehicles, walkers, lamps); boxes with a
                pitch or roll (on a hill) are drawn tilted about their bottom centre.
            lighting: frame lighting (default :data:`DEFAULT_LIGHTING`).
            columns: per camera, the pixel columns ``(lo, hi)`` (``lo`` included, ``hi``
                excluded) a caller needs, or None for all; None: every column of every camera.
                The columns asked for have the bits of a whole image (the window drawn widens
                to even columns, and by one more on each side with ``antialias``); the others
                read as sky (nothing hit: sky colour, :data:`FAR_PLANE`, tag 13). It saves the
                work of columns a crop drops (the LeTFuser strip keeps 224 of a side camera's 320).

        Returns:
            Freshly allocated images (the caller may keep or modify them).
        """
        positions = np.asarray(positions, np.float64).reshape(-1, 3)
        rotations = np.asarray(rotations, np.float64).reshape(-1, 3, 3)
        n = positions.shape[0]
        cols = self._columns(columns, n)
        cams = np.ascontiguousarray(np.concatenate([positions, rotations.reshape(n, 9)], axis=1))
        pb, bsem, balb = pack_boxes(boxes)
        detail = self.appearance == "detailed"
        lt = lighting or DEFAULT_LIGHTING
        tilted = boxes is not None and len(boxes) > 0 and bool(np.any(boxes.pitch) or np.any(boxes.roll))
        if detail and boxes is not None and len(boxes):
            ref = (float(positions[:, 0].mean()), float(positions[:, 1].mean()), SHAPE_LOD_DISTANCE)
            parts = expand_shapes(pb, bsem, balb, boxes.shape, boxes.variant, boxes.phase, boxes.full_height, *ref)
            if tilted:
                parts = (tilt_parts(pb, boxes, parts[0], *ref),) + tuple(parts[1:])
            pb, bsem, balb, emit, casters = (np.ascontiguousarray(a) for a in parts)
        elif tilted:
            pb = np.ascontiguousarray(np.column_stack([pb, boxes.pitch, boxes.roll]))
            emit = np.zeros(pb.shape[0], np.uint8)
            casters = np.zeros((0, 7))
        else:
            emit = np.zeros(pb.shape[0], np.uint8)
            casters = np.zeros((0, 7))
        if detail and lt.shadow > 0.0:
            smap, sx0, sy0, sres = self.scene.shadow_map(lt)
        else:
            smap, sx0, sy0, sres = self._no_smap, 0.0, 0.0, 1.0
        need = self.scene.n_faces + 12 * pb.shape[0]
        if need >= MAX_TRIANGLES:
            raise ValueError(f"too many boxes: {pb.shape[0]}")
        if self._tri_pk.shape[0] < need:
            self._alloc_tri(need + 12 * 256)
        light = lt.packed()
        h, w = self.height, self.width
        bgra = np.empty((n, h, w, 4), np.uint8)
        depth = np.empty((n, h, w), np.float32)
        sem = np.empty((n, h, w), np.uint8)
        s = self.scene
        base = s.take_stamps(n)
        render_views(
            s.fv, s.fn, s.falb, s.fsem, s.flay,
            s.grid_x0, s.grid_y0, s.cell_size, s.nx, s.ny, s.cell_start, s.cell_mid, s.cell_items, s.cell_bounds,
            s._stamp, base,
            pb, bsem, balb,
            cams, w, h, self.fx, self.fy, self.cx, self.cy,
            light, self.view_range, self.near, self.decal_tolerance, self.occlusion_culling,
            bgra.view(np.uint32).reshape(n, h, w), depth, sem,
            self._wbuf, self._kbuf, self._tile_minw, self._tile_dirty, self._tri_pk, self._tri_sem,
            detail, s.fmat, emit, s.texture_seed, s.noise, s.facade, self.antialias,
            smap, sx0, sy0, sres, casters, self._dmap, self._tri_mat, self._aa_buf, cols,
        )
        return RenderOutput(bgra, depth, sem)

    def _columns(self, columns: Sequence[tuple[int, int] | None] | None, n: int) -> np.ndarray:
        """(n, 2) int64 column windows [lo, hi) of :meth:`render`'s ``columns``; ValueError if malformed."""
        cols = np.empty((n, 2), np.int64)
        cols[:, 0] = 0
        cols[:, 1] = self.width
        if columns is None:
            return cols
        if len(columns) != n:
            raise ValueError(f"columns: one (lo, hi) or None per camera ({n}), got {len(columns)}")
        for k, c in enumerate(columns):
            if c is None:
                continue
            lo, hi = int(c[0]), int(c[1])
            if not 0 <= lo < hi <= self.width:
                raise ValueError(f"columns: camera {k}: ({lo}, {hi}) is not a column range within 0..{self.width}")
            cols[k] = lo, hi
        return cols

    def render_mounts(
        self,
        ego: Pose,
        mounts: Sequence[Mount],
        boxes: BoxSet | None = None,
        lighting: Lighting | None = None,
        columns: Sequence[tuple[int, int] | None] | None = None,
    ) -> RenderOutput:
        """Render cameras mounted on a vehicle at ``ego`` (x, y, z [m], yaw [rad]).

        ``ego.pitch`` / ``ego.roll`` [rad] are used when present; ``columns`` as in :meth:`render`.
        """
        pitch = float(getattr(ego, "pitch", 0.0))
        roll = float(getattr(ego, "roll", 0.0))
        poses = [sensor_world_pose(ego.x, ego.y, ego.z, ego.yaw, m, pitch, roll) for m in mounts]
        return self.render(np.array([p for p, _ in poses]), np.array([r for _, r in poses]), boxes, lighting,
                           columns)
