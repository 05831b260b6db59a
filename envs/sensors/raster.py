"""The njit rasteriser kernel: rgb + planar depth + semantics in one pass.

This module holds the compiled code only; :mod:`letfuser_bench.envs.sensors.renderer` wraps
it (scene preparation, camera poses, output allocation). Everything runs on
one core (``parallel=False``) and is compiled once (``cache=True``).

Algorithm, per camera (all cameras of one call share resolution and fov):

1. **Cull.** The static mesh is bucketed in a 2D grid (x, y) once. A camera
   visits only the cells whose bounding circle lies within ``view_range`` and
   inside the horizontal wedge of its frustum (the xy projection of the four
   corner rays: exact for any roll/pitch unless the camera looks steeply
   down, in which case the wedge test is skipped). Cells are visited front to
   back; a per-face stamp stops a face listed in several cells from being
   drawn twice. Boxes (convex, closed) are drawn first and back-face culled.
2. **Occlusion.** A coarse buffer keeps, per 8×8 pixel tile, the farthest
   stored inverse depth (recomputed lazily for tiles written since). A cell
   (its xy square × the z range of its faces) or a face whose nearest point is
   behind every pixel of the tiles it covers is skipped. Conservative: it
   never removes a visible face.
3. **Clip.** Faces entirely outside a side plane are dropped; faces crossing
   the near plane (``x_cam = near``) are clipped to a triangle or quad (the
   ground extends under the camera). The intersection on an edge is computed
   from its inside end, so faces sharing an edge get bit-identical vertices.
4. **Rasterise.** Scanline spans from edge functions: per pixel row the span is
   the intersection of the three edges' crossing abscissae; pixel centres
   (i + 0.5, j + 0.5) on an edge are included by both neighbours (edges use a
   canonical vertex order, so a shared edge crosses each row at the same
   abscissa in both faces: no cracks). The inverse depth ``w = 1/x_cam`` is
   evaluated from the face plane in camera space; it is exactly affine in
   screen space (perspective-correct), so depth is exact per pixel. The
   z-buffer keeps ``w`` (float32) and a key ``triangle id | layer << 24``.
   A camera may be given a window of pixel columns (``columns``): spans are
   cut to it, each still stepping ``w`` from its whole-image start, so the
   window's pixels keep their bits and the rest is left as sky.
5. **Decals.** When an incoming fragment and the stored one agree in ``w`` to
   within ``decal_tol`` (relative) the higher layer wins; otherwise the
   nearer one does. Depth is never offset.
6. **Resolve.** Per pixel: the triangle's colour (Lambert from the sun +
   ambient, tinted; computed per face and camera with the normal turned
   towards the camera), optional fog by distance, or the sky gradient
   (semantic 13, depth 1000 m) where nothing was hit. Writes BGRA uint8,
   float32 planar depth [m] and uint8 tags, aligned pixel for pixel.
7. **Detailed look** (``detail``; colour only, depth and tags untouched):
   lamps and vehicle lights are unshaded (lit); then, per pixel, the surface
   point is rebuilt from depth and ray and textured by its face's material
   (asphalt grain, wear and repair patches, standing water; worn markings;
   paving tiles; kerb stones; facades with floors, windows, doors and shop
   windows from a wrapping pattern tile; foliage and grass variation) from
   seeded noise tiles, evaluated once per 2x2 block and face; level ground
   in the shadow of roofs and canopies (a per-sun map) or of actors (a
   per-frame map around the cameras) loses ``light.shadow`` of the sun;
   fog; rain streaks. Optional edge anti-aliasing softens colour edges.
"""
from __future__ import annotations

import math

import numpy as np
from numba import njit

FAR_PLANE: float = 1000.0
SKY_TAG: int = 13
# Surface materials of the detailed look (procedural textures in the resolve; see _texture).
MAT_NONE, MAT_ASPHALT, MAT_MARKING, MAT_PAVEMENT, MAT_KERB, MAT_FACADE, MAT_GLASS, MAT_FOLIAGE, MAT_GRASS, \
    MAT_ROOF = range(10)
FLOOR_HEIGHT: float = 3.5  #: [m] storey height of the procedural facades
WINDOW_PITCH: float = 3.0  #: [m] distance between facade window columns
PAVING_TILE: float = 0.6  #: [m] sidewalk tile edge
KERB_STONE: float = 1.0  #: [m] kerb stone length
TEXTURE_RANGE: float = 60.0  #: [m] beyond this only facades are textured (finer patterns are sub-pixel)
GRAIN_DISTANCE: float = 20.0  #: [m] distance at which the fine grain has faded to half (no shimmer far away)
DYN_SHADOW_RES: float = 0.2  #: [m] cell of the per-frame actor shadow map
DYN_SHADOW_CELLS: int = 400  #: cells per side of that map (80 m around the first camera)
MAX_SHADOW_LENGTH: float = 40.0  #: [m] longest shadow offset drawn (low sun)
TEX_SIZE: int = 256  #: texels per side of the wrapping noise tiles (64 KB each: they stay in cache)
TEX_MASK: int = TEX_SIZE - 1
SMOOTH_FEATURE: int = 32  #: texels between the random values of the smooth noise tile
FACADE_TEXELS: int = 16  #: texels per window column and per storey in the facade tile
FACADE_COLUMNS: int = 8  #: window columns in the facade tile (it wraps along the wall; a power of two)
FACADE_FLOORS: int = 8  #: storeys in the facade tile (the ground floor, then upper floors; a power of two)
TILE_SHIFT: int = 3  # 8x8 pixel occlusion tiles
MAX_LAYER: int = 127
MAX_TRIANGLES: int = 1 << 24

# Box quads: corner indices (bottom fl, fr, rr, rl = 0..3; top = 4..7) and the
# outward normal in the box frame as (forward, right, up) signs.
BOX_QUADS = np.array(
    [
        [0, 1, 5, 4],  # front
        [1, 2, 6, 5],  # right
        [2, 3, 7, 6],  # rear
        [3, 0, 4, 7],  # left
        [4, 5, 6, 7],  # top
        [0, 3, 2, 1],  # bottom
    ],
    np.int64,
)
BOX_NORMALS = np.array(
    [[1, 0, 0], [0, 1, 0], [-1, 0, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], np.float64
)


@njit(cache=True, inline="always")
def _edge_setup(pu, pv, qu, qv, ru, rv):
    """Span bound of one edge: (kind, Pu, Pv, k); kind 0 none, 1 lower, 2 upper.

    The edge is taken in a canonical vertex order so that the two faces
    sharing it compute the same crossing ``x = Pu + k (y - Pv)``.
    """
    if pu > qu or (pu == qu and pv > qv):
        pu, pv, qu, qv = qu, qv, pu, pv
    a = qv - pv
    b = qu - pu
    if a == 0.0:
        return 0, pu, pv, 0.0
    side = a * (ru - pu) - b * (rv - pv)
    k = b / a
    if side * a > 0.0:
        return 1, pu, pv, k
    return 2, pu, pv, k


@njit(cache=True, inline="always")
def _pixel_range(lo, hi, n):
    """Indices of pixel centres (k + 0.5) within [lo, hi], clamped to [0, n - 1]."""
    k0 = max(0, math.ceil(max(lo, -1.0) - 0.5))
    k1 = min(n - 1, math.floor(min(hi, n + 1.0) - 0.5))
    return k0, k1


@njit(cache=True)
def _occluded(i0, i1, j0, j1, wmax, tile_minw, tile_dirty, wbuf, width, height):
    """True if every 8x8 tile overlapping pixels [i0..i1] x [j0..j1] is nearer than ``wmax``.

    Dirty tiles get their farthest inverse depth recomputed first.
    """
    for ty in range(j0 >> TILE_SHIFT, (j1 >> TILE_SHIFT) + 1):
        for tx in range(i0 >> TILE_SHIFT, (i1 >> TILE_SHIFT) + 1):
            if tile_dirty[ty, tx]:
                m = np.inf
                for j in range(ty << TILE_SHIFT, min(height, (ty + 1) << TILE_SHIFT)):
                    for i in range(tx << TILE_SHIFT, min(width, (tx + 1) << TILE_SHIFT)):
                        if wbuf[j, i] < m:
                            m = wbuf[j, i]
                tile_minw[ty, tx] = m
                tile_dirty[ty, tx] = 0
            if tile_minw[ty, tx] <= wmax:
                return False
    return True


@njit(cache=True)
def _raster_tri(u0, v0, u1, v1, u2, v2, wa, wb, wc, key, layer, tol,
                wbuf, kbuf, tile_dirty, width, height, col_lo, col_hi):
    """Scan-convert one screen triangle into the w / key buffers, columns [col_lo, col_hi) only.

    Each span starts at the same pixel as on the whole image and ``w`` steps along it in
    the same additions, so a pixel gets the same bits whatever the column window.
    """
    area = (u1 - u0) * (v2 - v0) - (u2 - u0) * (v1 - v0)
    if area == 0.0:
        return
    j0, j1 = _pixel_range(min(v0, min(v1, v2)), max(v0, max(v1, v2)), height)
    ib0, ib1 = _pixel_range(min(u0, min(u1, u2)), max(u0, max(u1, u2)), width)
    if j0 > j1 or max(ib0, col_lo) > min(ib1, col_hi - 1):
        return
    # the tiles this triangle may write to need their farthest depth recomputed before the next test
    for ty in range(j0 >> TILE_SHIFT, (j1 >> TILE_SHIFT) + 1):
        for tx in range(max(ib0, col_lo) >> TILE_SHIFT, (min(ib1, col_hi - 1) >> TILE_SHIFT) + 1):
            tile_dirty[ty, tx] = 1
    t0, a0u, a0v, k0 = _edge_setup(u0, v0, u1, v1, u2, v2)
    t1, a1u, a1v, k1 = _edge_setup(u1, v1, u2, v2, u0, v0)
    t2, a2u, a2v, k2 = _edge_setup(u2, v2, u0, v0, u1, v1)
    lo_clamp = -1.0
    hi_clamp = width + 1.0
    tol_hi = 1.0 + tol
    tol_lo = 1.0 - tol
    for j in range(j0, j1 + 1):
        y = j + 0.5
        i0 = ib0
        i1 = ib1
        if t0 != 0:
            xb = min(max(a0u + k0 * (y - a0v), lo_clamp), hi_clamp)
            if t0 == 1:
                i0 = max(i0, math.ceil(xb - 0.5))
            else:
                i1 = min(i1, math.floor(xb - 0.5))
        if t1 != 0:
            xb = min(max(a1u + k1 * (y - a1v), lo_clamp), hi_clamp)
            if t1 == 1:
                i0 = max(i0, math.ceil(xb - 0.5))
            else:
                i1 = min(i1, math.floor(xb - 0.5))
        if t2 != 0:
            xb = min(max(a2u + k2 * (y - a2v), lo_clamp), hi_clamp)
            if t2 == 1:
                i0 = max(i0, math.ceil(xb - 0.5))
            else:
                i1 = min(i1, math.floor(xb - 0.5))
        i1 = min(i1, col_hi - 1)
        if max(i0, col_lo) > i1:
            continue
        w = wa * (i0 + 0.5) + wb * y + wc
        while i0 < col_lo:
            w += wa
            i0 += 1
        for i in range(i0, i1 + 1):
            wold = wbuf[j, i]
            if w > wold:
                if w > wold * tol_hi or layer >= (kbuf[j, i] >> 24):
                    wbuf[j, i] = w
                    kbuf[j, i] = key
            elif layer > 0 and w >= wold * tol_lo and layer > (kbuf[j, i] >> 24):
                wbuf[j, i] = w
                kbuf[j, i] = key
            w += wa


@njit(cache=True)
def _draw_face(x0, y0, z0, x1, y1, z1, x2, y2, z2, key, layer,
               fx, fy, cx, cy, width, height, near, tol,
               wbuf, kbuf, tile_minw, tile_dirty, occlusion, col_lo, col_hi):
    """Cull, near-clip, project and rasterise one camera-space triangle (pixel columns
    [col_lo, col_hi) only).

    Camera space: x forward (depth), y right, z up [m]. Returns True if the
    face was handed to the scan converter (it may still cover no pixel centre).
    """
    # side planes through the camera centre: all three vertices outside one -> cull
    if cx * x0 + fx * y0 < 0.0 and cx * x1 + fx * y1 < 0.0 and cx * x2 + fx * y2 < 0.0:
        return False
    rw = width - cx
    if rw * x0 - fx * y0 < 0.0 and rw * x1 - fx * y1 < 0.0 and rw * x2 - fx * y2 < 0.0:
        return False
    if cy * x0 - fy * z0 < 0.0 and cy * x1 - fy * z1 < 0.0 and cy * x2 - fy * z2 < 0.0:
        return False
    bh = height - cy
    if bh * x0 + fy * z0 < 0.0 and bh * x1 + fy * z1 < 0.0 and bh * x2 + fy * z2 < 0.0:
        return False
    in0 = x0 >= near
    in1 = x1 >= near
    in2 = x2 >= near
    if not (in0 or in1 or in2):
        return False
    if x0 > FAR_PLANE and x1 > FAR_PLANE and x2 > FAR_PLANE:
        return False
    all_in = in0 and in1 and in2
    u0 = v0 = u1 = v1 = u2 = v2 = 0.0
    if all_in:
        iw0 = 1.0 / x0
        iw1 = 1.0 / x1
        iw2 = 1.0 / x2
        u0 = cx + fx * y0 * iw0
        v0 = cy - fy * z0 * iw0
        u1 = cx + fx * y1 * iw1
        v1 = cy - fy * z1 * iw1
        u2 = cx + fx * y2 * iw2
        v2 = cy - fy * z2 * iw2
        j0, j1 = _pixel_range(min(v0, min(v1, v2)), max(v0, max(v1, v2)), height)
        i0, i1 = _pixel_range(min(u0, min(u1, u2)), max(u0, max(u1, u2)), width)
        i0 = max(i0, col_lo)
        i1 = min(i1, col_hi - 1)
        if j0 > j1 or i0 > i1:
            return False
        wmax = max(iw0, max(iw1, iw2)) * (1.0 + tol)
        if occlusion and _occluded(i0, i1, j0, j1, wmax, tile_minw, tile_dirty, wbuf, width, height):
            return False
    # plane of the face in camera space: n . p = d ; w = 1/x is affine in (u, v)
    ex1, ey1, ez1 = x1 - x0, y1 - y0, z1 - z0
    ex2, ey2, ez2 = x2 - x0, y2 - y0, z2 - z0
    nx = ey1 * ez2 - ez1 * ey2
    ny = ez1 * ex2 - ex1 * ez2
    nz = ex1 * ey2 - ey1 * ex2
    d = nx * x0 + ny * y0 + nz * z0
    nn2 = nx * nx + ny * ny + nz * nz
    if nn2 == 0.0 or d * d <= 1e-14 * nn2:
        return False  # degenerate, or seen exactly edge-on (plane within 0.1 um of the eye)
    inv_d = 1.0 / d
    wa = ny * inv_d / fx
    wb = -nz * inv_d / fy
    wc = (nx - ny * cx / fx + nz * cy / fy) * inv_d
    if all_in:
        _raster_tri(u0, v0, u1, v1, u2, v2, wa, wb, wc, key, layer, tol,
                    wbuf, kbuf, tile_dirty, width, height, col_lo, col_hi)
        return True
    # near clipping (Sutherland-Hodgman on x >= near) into <= 4 vertices
    n_out = 0
    qx = qy = qz = 0.0
    px0 = py0 = pz0 = px1 = py1 = pz1 = px2 = py2 = pz2 = px3 = py3 = pz3 = 0.0
    for e in range(3):
        if e == 0:
            ax, ay, az, a_in = x0, y0, z0, in0
            bx, by, bz, b_in = x1, y1, z1, in1
        elif e == 1:
            ax, ay, az, a_in = x1, y1, z1, in1
            bx, by, bz, b_in = x2, y2, z2, in2
        else:
            ax, ay, az, a_in = x2, y2, z2, in2
            bx, by, bz, b_in = x0, y0, z0, in0
        for step in range(2):
            emit = False
            if step == 0:
                if a_in:
                    qx, qy, qz = ax, ay, az
                    emit = True
            elif a_in != b_in:
                # intersection computed from the inside end: same bits for a shared edge
                if a_in:
                    sx, sy, sz, ox, oy, oz = ax, ay, az, bx, by, bz
                else:
                    sx, sy, sz, ox, oy, oz = bx, by, bz, ax, ay, az
                t = (near - sx) / (ox - sx)
                qx = near
                qy = sy + t * (oy - sy)
                qz = sz + t * (oz - sz)
                emit = True
            if emit:
                if n_out == 0:
                    px0, py0, pz0 = qx, qy, qz
                elif n_out == 1:
                    px1, py1, pz1 = qx, qy, qz
                elif n_out == 2:
                    px2, py2, pz2 = qx, qy, qz
                else:
                    px3, py3, pz3 = qx, qy, qz
                n_out += 1
    u0 = cx + fx * py0 / px0
    v0 = cy - fy * pz0 / px0
    u1 = cx + fx * py1 / px1
    v1 = cy - fy * pz1 / px1
    u2 = cx + fx * py2 / px2
    v2 = cy - fy * pz2 / px2
    _raster_tri(u0, v0, u1, v1, u2, v2, wa, wb, wc, key, layer, tol,
                wbuf, kbuf, tile_dirty, width, height, col_lo, col_hi)
    if n_out == 4:
        u3 = cx + fx * py3 / px3
        v3 = cy - fy * pz3 / px3
        _raster_tri(u0, v0, u2, v2, u3, v3, wa, wb, wc, key, layer, tol,
                    wbuf, kbuf, tile_dirty, width, height, col_lo, col_hi)
    return True


@njit(cache=True, inline="always")
def _shade(nx, ny, nz, vx, vy, vz, camx, camy, camz, r, g, b, light):
    """Packed BGRA (uint32, little-endian B first) of a lit face with world normal n.

    Lambert term from the sun on the side of the face the camera sees, plus ambient, tinted.
    """
    if nx * (camx - vx) + ny * (camy - vy) + nz * (camz - vz) < 0.0:
        nx, ny, nz = -nx, -ny, -nz
    lam = nx * light[0] + ny * light[1] + nz * light[2]
    if lam < 0.0:
        lam = 0.0
    s = light[3] + light[4] * lam
    cr = np.uint32(min(255.0, r * s * light[5]) + 0.5)
    cg = np.uint32(min(255.0, g * s * light[6]) + 0.5)
    cb = np.uint32(min(255.0, b * s * light[7]) + 0.5)
    return cb | (cg << np.uint32(8)) | (cr << np.uint32(16)) | np.uint32(0xFF000000)


@njit(cache=True)
def box_geometry(boxes):
    """World corners (N, 8, 3) and quad normals (N, 6, 3) of oriented boxes.

    ``boxes`` is (N, 7): centre x, centre y, bottom z, length, width, height,
    yaw [m, rad]; or (N, 9) with pitch and roll [rad] (CARLA signs, about the
    bottom centre) added: a box on a slope.
    """
    n = boxes.shape[0]
    corners = np.empty((n, 8, 3), np.float64)
    normals = np.empty((n, 6, 3), np.float64)
    sl = (1.0, 1.0, -1.0, -1.0)
    sw = (-1.0, 1.0, 1.0, -1.0)
    tilted = boxes.shape[1] >= 9
    for b in range(n):
        bx, by, bz, ln, wd, ht, yaw = (boxes[b, 0], boxes[b, 1], boxes[b, 2], boxes[b, 3],
                                       boxes[b, 4], boxes[b, 5], boxes[b, 6])
        c = math.cos(yaw)
        s = math.sin(yaw)
        if tilted and (boxes[b, 7] != 0.0 or boxes[b, 8] != 0.0):
            _tilted_box(bx, by, bz, ln, wd, ht, c, s, boxes[b, 7], boxes[b, 8], corners[b], normals[b])
            continue
        for k in range(4):
            lx = sl[k] * 0.5 * ln
            ly = sw[k] * 0.5 * wd
            wx = bx + c * lx - s * ly
            wy = by + s * lx + c * ly
            corners[b, k, 0] = wx
            corners[b, k, 1] = wy
            corners[b, k, 2] = bz
            corners[b, k + 4, 0] = wx
            corners[b, k + 4, 1] = wy
            corners[b, k + 4, 2] = bz + ht
        for q in range(6):
            f = BOX_NORMALS[q, 0]
            rr = BOX_NORMALS[q, 1]
            normals[b, q, 0] = c * f - s * rr
            normals[b, q, 1] = s * f + c * rr
            normals[b, q, 2] = BOX_NORMALS[q, 2]
    return corners, normals


@njit(cache=True)
def _tilted_box(bx, by, bz, ln, wd, ht, cy, sy, pitch, roll, corners, normals):
    """Corners (8, 3) and quad normals (6, 3) of one box pitched and rolled about its bottom centre
    (the rotation of :func:`~letfuser_bench.envs.sensors.transforms.rotation_matrix_rad`)."""
    cp = math.cos(pitch)
    sp = math.sin(pitch)
    cr = math.cos(roll)
    sr = math.sin(roll)
    r00, r01, r02 = cp * cy, cy * sp * sr - sy * cr, -(cy * sp * cr + sy * sr)
    r10, r11, r12 = cp * sy, sy * sp * sr + cy * cr, cy * sr - sy * sp * cr
    r20, r21, r22 = sp, -cp * sr, cp * cr
    sl = (1.0, 1.0, -1.0, -1.0)
    sw = (-1.0, 1.0, 1.0, -1.0)
    for k in range(4):
        lx = sl[k] * 0.5 * ln
        ly = sw[k] * 0.5 * wd
        for top in range(2):
            lz = ht if top else 0.0
            corners[k + 4 * top, 0] = bx + r00 * lx + r01 * ly + r02 * lz
            corners[k + 4 * top, 1] = by + r10 * lx + r11 * ly + r12 * lz
            corners[k + 4 * top, 2] = bz + r20 * lx + r21 * ly + r22 * lz
    for q in range(6):
        f = BOX_NORMALS[q, 0]
        rr = BOX_NORMALS[q, 1]
        u = BOX_NORMALS[q, 2]
        normals[q, 0] = r00 * f + r01 * rr + r02 * u
        normals[q, 1] = r10 * f + r11 * rr + r12 * u
        normals[q, 2] = r20 * f + r21 * rr + r22 * u


@njit(cache=True, inline="always")
def _to_cam(wx, wy, wz, px, py, pz, r00, r01, r02, r10, r11, r12, r20, r21, r22):
    dx = wx - px
    dy = wy - py
    dz = wz - pz
    return (r00 * dx + r10 * dy + r20 * dz,
            r01 * dx + r11 * dy + r21 * dz,
            r02 * dx + r12 * dy + r22 * dz)


@njit(cache=True)
def _volume_occluded(xa, xb, ya, yb, za, zb, px, py, pz, r00, r01, r02, r10, r11, r12, r20, r21, r22,
                     fx, fy, cx, cy, width, height, near, tol, wbuf, tile_minw, tile_dirty, col_lo, col_hi):
    """True if the axis-aligned world box [xa,xb]x[ya,yb]x[za,zb] is hidden or off-screen
    (outside pixel columns [col_lo, col_hi) counts as off-screen)."""
    umin = vmin = np.inf
    umax = vmax = -np.inf
    wmax = 0.0
    for k in range(8):
        wx = xa if (k & 1) == 0 else xb
        wy = ya if (k & 2) == 0 else yb
        wz = za if (k & 4) == 0 else zb
        x, y, z = _to_cam(wx, wy, wz, px, py, pz, r00, r01, r02, r10, r11, r12, r20, r21, r22)
        if x < near:
            return False  # reaches the near plane: cannot bound its projection
        iw = 1.0 / x
        u = cx + fx * y * iw
        v = cy - fy * z * iw
        umin = min(umin, u)
        umax = max(umax, u)
        vmin = min(vmin, v)
        vmax = max(vmax, v)
        wmax = max(wmax, iw)
    j0, j1 = _pixel_range(vmin, vmax, height)
    i0, i1 = _pixel_range(umin, umax, width)
    i0 = max(i0, col_lo)
    i1 = min(i1, col_hi - 1)
    if j0 > j1 or i0 > i1:
        return True
    return _occluded(i0, i1, j0, j1, wmax * (1.0 + tol), tile_minw, tile_dirty, wbuf, width, height)


@njit(cache=True, inline="always")
def _h(ix, iy, seed):
    """Hash of an integer lattice point and a seed to [0, 1)."""
    h = (ix * 374761393 + iy * 668265263 + seed * 1442695041) & 0xFFFFFFFF
    h = ((h ^ (h >> 13)) * 1274126177) & 0xFFFFFFFF
    h ^= h >> 16
    return h * 2.3283064365386963e-10


@njit(cache=True, inline="always")
def _t0(tex, u, v):
    """White-noise texel (0..1) at integer-ish coordinates (u, v) (wraps every TEX_SIZE)."""
    return tex[0, np.int64(v) & TEX_MASK, np.int64(u) & TEX_MASK] * (1.0 / 255.0)


@njit(cache=True, inline="always")
def _t1(tex, u, v):
    """Smooth-noise texel (0..1, features about SMOOTH_FEATURE texels wide) at (u, v) (wraps every TEX_SIZE)."""
    return tex[1, np.int64(v) & TEX_MASK, np.int64(u) & TEX_MASK] * (1.0 / 255.0)


@njit(cache=True, inline="always")
def _texture(mat, wx, wy, wz, nx, ny, dist, tex, ftile, light):
    """Procedural texture of a surface point: per-channel multipliers and a mix colour.

    Returns (mr, mg, mb, f, xr, xg, xb): the pixel becomes c * m * (1 - f) + x * f.
    ``(nx, ny)`` is the horizontal part of the face normal (walls), ``dist`` the
    depth [m]; ``tex`` the seeded noise tiles of :func:`noise_tiles`, ``ftile``
    the facade pattern of :func:`facade_tile`.
    """
    lod = 1.0 / (1.0 + dist * (1.0 / GRAIN_DISTANCE))
    wet = light[18]
    m = 1.0
    mr = mg = mb = 1.0
    f = 0.0
    xr = xg = xb = 0.0
    if mat == MAT_ASPHALT:
        m = 1.0 + 0.2 * (_t0(tex, wx * 8.0, wy * 8.0) - 0.5) * lod + 0.26 * (_t1(tex, wx * 4.8, wy * 4.8) - 0.5)
        patch = _t1(tex, wx * 10.0 + 97.0, wy * 10.0 + 41.0)
        if patch > 0.78:
            m *= 0.86  # repair patches
        m *= 1.0 - 0.3 * wet
        if light[19] > 0.0 and patch < 0.3 * light[19]:
            f = 0.35  # standing water mirrors the sky
        elif wet > 0.0:
            f = 0.1 * wet
        xr, xg, xb = light[11] * 0.8, light[12] * 0.8, light[13] * 0.8
    elif mat == MAT_MARKING:
        worn = min(0.75, max(0.0, (0.42 - _t1(tex, wx * 40.0 + 13.0, wy * 40.0)) * 3.0))
        m = (1.0 - 0.62 * worn) * (1.0 + 0.1 * (_t0(tex, wx * 8.0, wy * 8.0) - 0.5) * lod) * (1.0 - 0.15 * wet)
    elif mat == MAT_PAVEMENT:
        ux = wx * (1.0 / PAVING_TILE) + 4096.0
        uy = wy * (1.0 / PAVING_TILE) + 4096.0
        iu = np.int64(ux)
        iv = np.int64(uy)
        m = 0.92 + 0.14 * _t0(tex, iu + 77, iv)
        if lod > 0.35:
            if ux - iu < 0.07 or uy - iv < 0.07:
                m *= 0.78
        else:
            m *= 0.97
        m *= 1.0 - 0.25 * wet
    elif mat == MAT_KERB or mat == MAT_FACADE or mat == MAT_GLASS:
        t = wy * nx - wx * ny + 4096.0  # along the wall (unit normal, level for walls)
        if mat == MAT_KERB:
            u = t * (1.0 / KERB_STONE)
            iu = np.int64(u)
            m = 0.88 + 0.16 * _t0(tex, iu, 31)
            if u - iu < 0.05:
                m *= 0.7
            m *= 1.0 - 0.25 * wet
        elif mat == MAT_GLASS:
            m = 0.85 + 0.3 * _t0(tex, t * (1.0 / 1.5), wz * (1.0 / FLOOR_HEIGHT) + 57.0)
        else:
            # the facade pattern tile: FACADE_COLUMNS window columns x FACADE_FLOORS storeys, wrapping
            v = np.int64(max(0.0, (wz - 0.15) * (FACADE_TEXELS / FLOOR_HEIGHT)))
            if v >= FACADE_FLOORS * FACADE_TEXELS:  # higher storeys repeat the upper floors (no modulo: slow)
                v &= FACADE_FLOORS * FACADE_TEXELS - 1
                if v < FACADE_TEXELS:
                    v += FACADE_TEXELS
            u = np.int64(t * (FACADE_TEXELS / WINDOW_PITCH)) & (FACADE_COLUMNS * FACADE_TEXELS - 1)
            mr = ftile[v, u, 0] * (1.0 / 100.0)
            mg = ftile[v, u, 1] * (1.0 / 100.0)
            mb = ftile[v, u, 2] * (1.0 / 100.0)
    elif mat == MAT_FOLIAGE:
        n1 = _t1(tex, (wx + wz) * 48.0, (wy - wz) * 48.0)
        m = 0.72 + 0.55 * n1 + 0.16 * (_t0(tex, (wx + wz) * 6.0, (wy - wz) * 6.0) - 0.5) * lod
        mr = 1.0 + 0.3 * (n1 - 0.5)
    elif mat == MAT_GRASS:
        n1 = _t1(tex, wx * 12.0 + 151.0, wy * 12.0)
        m = 0.82 + 0.32 * n1 + 0.14 * (_t0(tex, wx * 6.0, wy * 6.0) - 0.5) * lod
        mr = 1.0 + 0.2 * (n1 - 0.5)
    elif mat == MAT_ROOF:
        m = 0.88 + 0.16 * _t0(tex, wx * 0.5 + 3.0, wy * 0.5)
    return mr * m, mg * m, mb * m, f, xr, xg, xb


def noise_tiles(seed: int) -> np.ndarray:
    """(2, TEX_SIZE, TEX_SIZE) uint8 noise tiles of a texture seed: white noise, and smooth
    noise (smoothstep upsampling of a SMOOTH_FEATURE-times coarser white noise, wrapping), both 0..255."""
    rng = np.random.default_rng(seed)
    white = rng.random((TEX_SIZE, TEX_SIZE))
    coarse = rng.random((TEX_SIZE // SMOOTH_FEATURE, TEX_SIZE // SMOOTH_FEATURE))
    k = (np.arange(TEX_SIZE) + 0.5) / SMOOTH_FEATURE - 0.5
    i0 = np.floor(k).astype(int)
    t = k - i0
    t = t * t * (3.0 - 2.0 * t)
    n = TEX_SIZE // SMOOTH_FEATURE
    a0, a1 = i0 % n, (i0 + 1) % n
    rows = coarse[a0] * (1 - t)[:, None] + coarse[a1] * t[:, None]
    smooth = rows[:, a0] * (1 - t)[None, :] + rows[:, a1] * t[None, :]
    return np.ascontiguousarray(np.clip(np.stack([white, smooth]) * 256.0, 0, 255).astype(np.uint8))


def facade_tile(seed: int) -> np.ndarray:
    """(FLOORS·T, COLUMNS·T, 3) uint8 colour multipliers ×100 of a wrapping facade pattern (T = FACADE_TEXELS).

    Storey 0 is the ground floor: doors (dark brown) in some columns, shop
    windows in the others; upper storeys have one window per column (dark
    blue glass, brightness varying per window); a darker band marks each
    floor; the wall itself carries a faint panel noise. Deterministic from ``seed``.
    """
    rng = np.random.default_rng(seed + 1_000_003)
    t = FACADE_TEXELS
    v, u = np.mgrid[0:FACADE_FLOORS * t, 0:FACADE_COLUMNS * t]
    floor = v // t
    col = u // t
    rz = ((v % t) + 0.5) / t * FLOOR_HEIGHT  # [m] above the storey's floor
    rt = ((u % t) + 0.5) / t * WINDOW_PITCH  # [m] along the column
    panel = rng.random((FACADE_FLOORS * 4, FACADE_COLUMNS * 2))[v * 4 // t, u * 2 // t]
    m = (0.93 + 0.1 * panel) * np.where(rz < 0.18, 0.8, 1.0)
    mult = np.repeat(m[..., None], 3, axis=2)
    door_col = rng.random(FACADE_COLUMNS) < 0.35
    lit = 0.1 * rng.random((FACADE_FLOORS, FACADE_COLUMNS))[floor, col]
    ground = floor == 0
    door = ground & door_col[col] & (rt > 0.9) & (rt < 2.1) & (rz < 2.4)
    shop = ground & ~door_col[col] & (rt > 0.35) & (rt < 2.65) & (rz > 0.6) & (rz < 2.7)
    win = ~ground & (rt > 0.8) & (rt < 2.2) & (rz > 0.9) & (rz < 2.6)
    for mask, rgb in ((door, (0.45, 0.32, 0.24)), (shop, (0.36, 0.44, 0.56))):
        mult[mask] = rgb
    mult[win] = np.stack([0.3 + lit, 0.38 + lit, 0.5 + lit], axis=-1)[win]
    return np.ascontiguousarray(np.clip(np.round(mult * 100.0), 0, 255).astype(np.uint8))


@njit(cache=True, inline="always")
def _clip_slab(t0: float, t1: float, p: float, d: float, half: float) -> tuple[float, float]:
    """The part [t0, t1] of the segment ``p - t·d`` that lies in the slab ``|x| <= half``
    (empty: t0 > t1)."""
    if d == 0.0:
        return (t0, t1) if abs(p) <= half else (1.0, 0.0)
    ta = (p - half) / d
    tb = (p + half) / d
    return max(t0, min(ta, tb)), min(t1, max(ta, tb))


@njit(cache=True)
def box_shadow_map(casters, sun, grid, x0, y0, res):
    """Mark the cells of ``grid`` (ny, nx) uint8 in the ground shadow of oriented boxes.

    casters: (K, 7) [cx, cy, z0, length, width, height, yaw] [m, rad]; a box
    shades the ground at its base height. ``sun``: unit vector towards the sun.
    Cell (iy, ix) has its centre at (x0 + (ix + .5) res, y0 + (iy + .5) res).
    """
    if sun[2] <= 0.02:
        return
    ny, nx = grid.shape
    kx = -sun[0] / sun[2]
    ky = -sun[1] / sun[2]
    for b in range(casters.shape[0]):
        h = casters[b, 5]
        ox = kx * h
        oy = ky * h
        ol = math.sqrt(ox * ox + oy * oy)
        if ol > MAX_SHADOW_LENGTH:
            ox *= MAX_SHADOW_LENGTH / ol
            oy *= MAX_SHADOW_LENGTH / ol
        cx, cy = casters[b, 0], casters[b, 1]
        hl = 0.5 * casters[b, 3]
        hw = 0.5 * casters[b, 4]
        c = math.cos(casters[b, 6])
        s = math.sin(casters[b, 6])
        ext = abs(c) * hl + abs(s) * hw
        eyt = abs(s) * hl + abs(c) * hw
        bx0 = min(cx, cx + ox) - ext
        bx1 = max(cx, cx + ox) + ext
        by0 = min(cy, cy + oy) - eyt
        by1 = max(cy, cy + oy) + eyt
        i0 = max(0, int(math.floor((bx0 - x0) / res)))
        i1 = min(nx - 1, int(math.floor((bx1 - x0) / res)))
        j0 = max(0, int(math.floor((by0 - y0) / res)))
        j1 = min(ny - 1, int(math.floor((by1 - y0) / res)))
        ou = c * ox + s * oy
        ov = -s * ox + c * oy
        for j in range(j0, j1 + 1):
            qy = y0 + (j + 0.5) * res - cy
            for i in range(i0, i1 + 1):
                qx = x0 + (i + 0.5) * res - cx
                u = c * qx + s * qy
                v = -s * qx + c * qy
                # does the segment (u, v) - t (ou, ov), t in [0, 1], meet |u| <= hl, |v| <= hw?
                t0, t1 = _clip_slab(0.0, 1.0, u, ou, hl)
                t0, t1 = _clip_slab(t0, t1, v, ov, hw)
                if t0 <= t1:
                    grid[j, i] = 1


@njit(cache=True)
def prism_shadow_map(tris, tops, sun, grid, x0, y0, res):
    """Mark the cells of ``grid`` in the ground shadow of vertical prisms over triangles.

    tris: (K, 3, 2) footprints [m]; tops: (K,) prism heights above the ground
    [m] (the prisms stand on z = 0, e.g. buildings under their roof faces).
    """
    if sun[2] <= 0.02:
        return
    ny, nx = grid.shape
    kx = -sun[0] / sun[2]
    ky = -sun[1] / sun[2]
    for b in range(tris.shape[0]):
        ox = kx * tops[b]
        oy = ky * tops[b]
        ol = math.sqrt(ox * ox + oy * oy)
        if ol > MAX_SHADOW_LENGTH:
            ox *= MAX_SHADOW_LENGTH / ol
            oy *= MAX_SHADOW_LENGTH / ol
        ax, ay = tris[b, 0, 0], tris[b, 0, 1]
        bx, by = tris[b, 1, 0], tris[b, 1, 1]
        cx, cy = tris[b, 2, 0], tris[b, 2, 1]
        orient = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax)
        if orient == 0.0:
            continue
        sg = 1.0 if orient > 0 else -1.0
        lo_x = min(ax, min(bx, cx))
        hi_x = max(ax, max(bx, cx))
        lo_y = min(ay, min(by, cy))
        hi_y = max(ay, max(by, cy))
        i0 = max(0, int(math.floor((min(lo_x, lo_x + ox) - x0) / res)))
        i1 = min(nx - 1, int(math.floor((max(hi_x, hi_x + ox) - x0) / res)))
        j0 = max(0, int(math.floor((min(lo_y, lo_y + oy) - y0) / res)))
        j1 = min(ny - 1, int(math.floor((max(hi_y, hi_y + oy) - y0) / res)))
        for j in range(j0, j1 + 1):
            qy = y0 + (j + 0.5) * res
            for i in range(i0, i1 + 1):
                qx = x0 + (i + 0.5) * res
                if grid[j, i]:
                    continue
                # P(t) = q - t o, t in [0, 1] inside the triangle: three half planes linear in t
                t0 = 0.0
                t1 = 1.0
                for e in range(3):
                    if e == 0:
                        px, py, rx, ry = ax, ay, bx, by
                    elif e == 1:
                        px, py, rx, ry = bx, by, cx, cy
                    else:
                        px, py, rx, ry = cx, cy, ax, ay
                    ex = rx - px
                    ey = ry - py
                    e0 = sg * (ex * (qy - py) - ey * (qx - px))
                    e1 = sg * (ex * oy - ey * ox)  # e(t) = e0 - t e1 >= 0
                    if e1 == 0.0:
                        if e0 < 0.0:
                            t0 = 2.0
                            break
                    elif e1 > 0.0:
                        t1 = min(t1, e0 / e1)
                    else:
                        t0 = max(t0, e0 / e1)
                if t0 <= t1:
                    grid[j, i] = 1


@njit(cache=True, inline="always")
def _unpack(pk):
    return (np.float64((pk >> np.uint32(16)) & np.uint32(255)), np.float64((pk >> np.uint32(8)) & np.uint32(255)),
            np.float64(pk & np.uint32(255)))


@njit(cache=True, inline="always")
def _pack(r, g, b):
    r = min(255.0, max(0.0, r))
    g = min(255.0, max(0.0, g))
    b = min(255.0, max(0.0, b))
    return (np.uint32(b + 0.5) | (np.uint32(g + 0.5) << np.uint32(8)) | (np.uint32(r + 0.5) << np.uint32(16))
            | np.uint32(0xFF000000))


@njit(cache=True)
def _antialias(img, kbuf, scratch):
    """Soften colour edges where the visible triangle changes (rgb only; depth and tags untouched)."""
    h, w = img.shape
    scratch[:, :] = img
    for j in range(1, h - 1):
        for i in range(1, w - 1):
            k = kbuf[j, i]
            if k == kbuf[j, i + 1] and k == kbuf[j, i - 1] and k == kbuf[j + 1, i] and k == kbuf[j - 1, i]:
                continue
            r, g, b = _unpack(scratch[j, i])
            r *= 4.0
            g *= 4.0
            b *= 4.0
            for dj, di in ((0, 1), (0, -1), (1, 0), (-1, 0)):
                r2, g2, b2 = _unpack(scratch[j + dj, i + di])
                r += r2
                g += g2
                b += b2
            img[j, i] = _pack(r * 0.125, g * 0.125, b * 0.125)


@njit(cache=True)
def _rain(img, rain, seed):
    """Falling-rain streaks: a share of the columns gets short light dashes (deterministic)."""
    h, w = img.shape
    for i in range(w):
        hc = _h(np.int64(i), 911, seed + 17)
        if hc >= 0.12 * rain:
            continue
        off = np.int64(hc * 1e5)
        for j in range(h):
            if _h(np.int64(i), (j + off) // 9, seed + 18) < 0.4:
                r, g, b = _unpack(img[j, i])
                img[j, i] = _pack(r + (235.0 - r) * 0.22, g + (235.0 - g) * 0.22, b + (240.0 - b) * 0.22)


@njit(cache=True)
def _surface_pass(img, kbuf, wbuf, tri_mat, fn, px, py, pz, r00, r01, r02, r10, r11, r12, r20, r21, r22,
                  fx, fy, cx, cy, tex, ftile, light, use_static, smap, smap_x0, smap_y0, smap_res,
                  use_dyn, dmap, dyn_x0, dyn_y0):
    """Detailed look, per pixel of one camera: procedural textures, ground shadows, then fog.

    The surface point of a pixel is rebuilt from its planar depth and ray;
    static faces carry a material (``tri_mat``), boxes none.
    """
    h, w = img.shape
    shadow_f = light[21]
    fog_d = light[14]
    fog_m = light[15]
    hz_r, hz_g, hz_b = light[11], light[12], light[13]
    smy, smx = smap.shape
    inv_sres = 1.0 / smap_res
    inv_dres = 1.0 / DYN_SHADOW_RES
    # the texture is evaluated once per 2x2 pixel block and face: at its first pixel on that face
    nb = (w + 1) >> 1
    c_key = np.full(nb, -1, np.int32)
    c_val = np.empty((nb, 7), np.float64)
    c_in = np.zeros(nb, np.uint32)  # the block's first (untextured) colour and its textured result:
    c_out = np.zeros(nb, np.uint32)  # faces are flat-shaded, so without fog a match reuses the result
    for j in range(h):
        if (j & 1) == 0:
            c_key[:] = -1
        bq = -(j + 0.5 - cy) / fy
        rdx0 = r00 + r02 * bq
        rdy0 = r10 + r12 * bq
        rdz0 = r20 + r22 * bq
        for i in range(w):
            key = kbuf[j, i]
            if key < 0:
                continue
            tid = key & 0xFFFFFF
            mat = tri_mat[tid]
            if mat == MAT_NONE and fog_d <= 0.0:
                continue
            base = img[j, i]
            blk = i >> 1
            if fog_d <= 0.0 and c_key[blk] == key and c_in[blk] == base:
                img[j, i] = c_out[blk]
                continue
            d = 1.0 / np.float64(wbuf[j, i])
            if d > TEXTURE_RANGE and mat != MAT_FACADE and mat != MAT_GLASS:
                mat = MAT_NONE  # fine texture is sub-pixel there; facades keep their windows
                if fog_d <= 0.0:
                    continue
            cr, cg, cb = _unpack(base)
            first = False
            if mat != MAT_NONE:
                if c_key[blk] == key:
                    mr, mg, mb = c_val[blk, 0], c_val[blk, 1], c_val[blk, 2]
                    fm, xr, xg, xb = c_val[blk, 3], c_val[blk, 4], c_val[blk, 5], c_val[blk, 6]
                else:
                    a = (i + 0.5 - cx) / fx
                    wx = px + d * (rdx0 + r01 * a)
                    wy = py + d * (rdy0 + r11 * a)
                    wz = pz + d * (rdz0 + r21 * a)
                    nx = ny = 0.0
                    if mat == MAT_KERB or mat == MAT_FACADE or mat == MAT_GLASS:
                        nx = fn[tid, 0]
                        ny = fn[tid, 1]
                    mr, mg, mb, fm, xr, xg, xb = _texture(mat, wx, wy, wz, nx, ny, d, tex, ftile, light)
                    if mat == MAT_ASPHALT or mat == MAT_MARKING or mat == MAT_PAVEMENT or mat == MAT_GRASS:
                        shaded = False
                        if use_static:
                            u = (wx - smap_x0) * inv_sres
                            v = (wy - smap_y0) * inv_sres
                            if 0.0 <= u < smx and 0.0 <= v < smy:
                                shaded = smap[np.int64(v), np.int64(u)] != 0
                        if use_dyn and not shaded:
                            u = (wx - dyn_x0) * inv_dres
                            v = (wy - dyn_y0) * inv_dres
                            if 0.0 <= u < DYN_SHADOW_CELLS and 0.0 <= v < DYN_SHADOW_CELLS:
                                shaded = dmap[np.int64(v), np.int64(u)] != 0
                        if shaded:
                            mr *= shadow_f
                            mg *= shadow_f
                            mb *= shadow_f
                    if c_key[blk] < 0:
                        first = True
                        c_key[blk] = key
                        c_in[blk] = base
                        c_val[blk, 0] = mr
                        c_val[blk, 1] = mg
                        c_val[blk, 2] = mb
                        c_val[blk, 3] = fm
                        c_val[blk, 4] = xr
                        c_val[blk, 5] = xg
                        c_val[blk, 6] = xb
                g1 = 1.0 - fm
                cr = cr * mr * g1 + xr * fm
                cg = cg * mg * g1 + xg * fm
                cb = cb * mb * g1 + xb * fm
            if fog_d > 0.0:
                fg = fog_m * d / (d + fog_d)
                cr += (hz_r - cr) * fg
                cg += (hz_g - cg) * fg
                cb += (hz_b - cb) * fg
            out = _pack(cr, cg, cb)
            img[j, i] = out
            if first:
                c_out[blk] = out


@njit(cache=True)
def render_views(
    fv, fn, falb, fsem, flay,
    grid_x0, grid_y0, cell, nx_cells, ny_cells, cell_start, cell_mid, cell_items, cell_bounds,
    stamp, stamp_base,
    boxes, box_sem, box_alb,
    cams, width, height, fx, fy, cx, cy,
    light, view_range, near, decal_tol, occlusion,
    out_bgra32, out_depth, out_sem,
    wbuf, kbuf, tile_minw, tile_dirty, tri_pk, tri_sem,
    detail, fmat, box_emit, tex_seed, tex, ftile, antialias,
    smap, smap_x0, smap_y0, smap_res, casters, dmap, tri_mat, aa_buf, columns,
):
    """Render C cameras (same resolution and intrinsics) of a mesh + boxes.

    Args:
        fv: (F, 3, 3) float64 face vertices, world [m].
        fn: (F, 3) float64 unit face normals (any sign).
        falb: (F, 3) float32 albedo RGB 0..255.
        fsem, flay: (F,) uint8 semantic tag and decal layer (<= 127).
        grid_x0, grid_y0, cell: grid origin and cell size [m]; nx_cells,
            ny_cells: grid shape; cell index = iy*nx + ix; cell c lists the
            int32 face ids cell_items[cell_start[c]:cell_mid[c]] (faces wider
            than a cell, tested one by one) then
            cell_items[cell_mid[c]:cell_start[c+1]] (small faces, skipped
            together when the cell_bounds[c] volume is hidden);
            cell_bounds: (nx*ny, 6) x0, x1, y0, y1, z0, z1 [m] of the union of
            each cell's small faces.
        stamp: (F,) int32 scratch; stamp_base: first stamp value to use
            (the caller advances it by C after the call).
        boxes: (N, 7) float64 [cx, cy, z0, length, width, height, yaw];
            box_sem: (N,) uint8; box_alb: (N, 3) float32 0..255.
        cams: (C, 12) float64: world position (3) then the world-from-camera
            rotation, row-major (9); camera axes x forward, y right, z up.
        width, height: image size [px]; fx, fy, cx, cy: intrinsics [px].
        light: packed :class:`~envs.sensors.lighting.Lighting`.
        view_range: culling radius [m]; near: near plane [m];
        decal_tol: relative w tolerance inside which decal layers decide.
        occlusion: enable the tile occlusion culling (False only to verify it).
        out_bgra32: (C, H, W) uint32 view of the (C, H, W, 4) BGRA output;
        out_depth: (C, H, W) float32 [m]; out_sem: (C, H, W) uint8 (outputs).
        wbuf (H, W) float32, kbuf (H, W) int32, tile_minw (TH, TW) float32,
        tile_dirty (TH, TW) uint8, tri_pk (F + 12 N,) uint32 and tri_sem
        (F + 12 N,) uint8: scratch.
        detail: the detailed look: procedural textures by ``fmat`` (F,) uint8
            material, lit (unshaded) boxes where ``box_emit`` (N,) uint8 is set,
            ground shadows from the static map ``smap`` (SY, SX) uint8 (cell
            ``smap_res`` m, origin ``smap_x0, smap_y0``) and from ``casters``
            (K, 7) boxes drawn into the scratch ``dmap`` (DYN_SHADOW_CELLS²
            uint8), rain streaks; ``tex`` and ``ftile`` the noise and facade
            tiles of :func:`noise_tiles` and :func:`facade_tile`
            (``tex_seed`` seeds the rain streaks); scratch
            ``tri_mat`` (F + 12 N,) uint8.
        antialias: soften colour edges (scratch ``aa_buf`` (H, W) uint32).
        columns: (C, 2) int64 pixel columns [lo, hi) of each camera that are drawn; the
            others show what a camera sees where nothing is hit (sky, far depth, sky tag).
            Drawn columns have the same bits as in a whole image (the window is widened to
            even columns, whole texture blocks, and with ``antialias`` by one more column on
            each side for the edge filter).
        The flat look (``detail`` False, no antialias) is the original box world.
    """
    n_faces = fv.shape[0]
    n_boxes = boxes.shape[0]
    n_cams = cams.shape[0]
    corners, bnorm = box_geometry(boxes)
    inv_far = np.float32(1.0 / FAR_PLANE)
    fog_d = light[14]
    fog_m = light[15]
    hz_r, hz_g, hz_b = light[11], light[12], light[13]
    # sky gradient lookup (horizon -> zenith), packed BGRA
    n_lut = 64
    sky_lut = np.empty(n_lut, np.uint32)
    for k in range(n_lut):
        t = k / (n_lut - 1.0)
        t = t * (2.0 - t)
        sr = np.uint32(hz_r + (light[8] - hz_r) * t + 0.5)
        sg = np.uint32(hz_g + (light[9] - hz_g) * t + 0.5)
        sb = np.uint32(hz_b + (light[10] - hz_b) * t + 0.5)
        sky_lut[k] = sb | (sg << np.uint32(8)) | (sr << np.uint32(16)) | np.uint32(0xFF000000)
    for b in range(n_boxes):
        for k in range(12):
            tri_sem[n_faces + 12 * b + k] = box_sem[b]
            if detail:
                tri_mat[n_faces + 12 * b + k] = MAT_NONE
    shadow_f = light[21]
    sun = light[0:3]
    use_dyn = False
    dyn_x0 = 0.0
    dyn_y0 = 0.0
    if detail and shadow_f < 1.0 and casters.shape[0] > 0 and n_cams > 0:
        use_dyn = True
        dyn_x0 = cams[0, 0] - 0.5 * DYN_SHADOW_CELLS * DYN_SHADOW_RES
        dyn_y0 = cams[0, 1] - 0.5 * DYN_SHADOW_CELLS * DYN_SHADOW_RES
        dmap[:, :] = 0
        box_shadow_map(casters, sun, dmap, dyn_x0, dyn_y0, DYN_SHADOW_RES)
    use_static = detail and shadow_f < 1.0 and smap.shape[0] > 1
    seed = np.int64(tex_seed)
    rc = cell * 0.7071067811865476
    max_cells = (int(2.0 * view_range / cell) + 3) ** 2
    cell_ids = np.empty(max_cells, np.int64)
    cell_dist = np.empty(max_cells, np.float64)
    for c in range(n_cams):
        px, py, pz = cams[c, 0], cams[c, 1], cams[c, 2]
        r00, r01, r02 = cams[c, 3], cams[c, 4], cams[c, 5]
        r10, r11, r12 = cams[c, 6], cams[c, 7], cams[c, 8]
        r20, r21, r22 = cams[c, 9], cams[c, 10], cams[c, 11]
        cur = stamp_base + c
        # whole 2x2 texture blocks (the texture of a block is evaluated at its first pixel on a face)
        # and, for the anti-aliasing filter, the neighbours of the edge columns
        col_lo = max(0, (columns[c, 0] - (1 if antialias else 0)) & ~1)
        col_hi = min(width, (columns[c, 1] + (2 if antialias else 1)) & ~1)
        wbuf[:, :] = inv_far
        kbuf[:, :] = -1
        tile_minw[:, :] = inv_far
        tile_dirty[:, :] = 0
        # horizontal wedge of the frustum (xy projection of the corner rays)
        fh = math.sqrt(r00 * r00 + r10 * r10)
        use_wedge = fh > 1e-6
        half = 0.0
        fdx = 0.0
        fdy = 0.0
        if use_wedge:
            fdx = r00 / fh
            fdy = r10 / fh
            for corner in range(4):
                a = (cx if corner < 2 else -cx) / fx
                b = (cy if corner % 2 == 0 else -cy) / fy
                rx = r00 + r01 * a + r02 * b
                ry = r10 + r11 * a + r12 * b
                dot = rx * fdx + ry * fdy
                if dot <= 1e-6:
                    use_wedge = False
                    break
                ang = abs(math.atan2(fdx * ry - fdy * rx, dot))
                if ang > half:
                    half = ang
            half += 0.02
        # dynamic boxes first (near occluders), back faces culled
        for bi in range(n_boxes):
            bdx = boxes[bi, 0] - px
            bdy = boxes[bi, 1] - py
            br = 0.5 * math.sqrt(boxes[bi, 3] ** 2 + boxes[bi, 4] ** 2)
            dist = math.sqrt(bdx * bdx + bdy * bdy)
            if dist > view_range + br:
                continue
            if use_wedge and dist > br:
                lim = half + math.asin(br / dist)
                if lim < math.pi and (bdx * fdx + bdy * fdy) < dist * math.cos(lim):
                    continue
            for q in range(6):
                if q == 5 and boxes[bi, 2] < 0.05:
                    continue  # bottom on the ground: never visible
                nwx, nwy, nwz = bnorm[bi, q, 0], bnorm[bi, q, 1], bnorm[bi, q, 2]
                ka = BOX_QUADS[q, 0]
                if (nwx * (px - corners[bi, ka, 0]) + nwy * (py - corners[bi, ka, 1])
                        + nwz * (pz - corners[bi, ka, 2])) <= 0.0:
                    continue
                if detail and box_emit[bi]:
                    pk = _pack(box_alb[bi, 0], box_alb[bi, 1], box_alb[bi, 2])
                else:
                    pk = _shade(nwx, nwy, nwz, corners[bi, ka, 0], corners[bi, ka, 1], corners[bi, ka, 2],
                                px, py, pz, box_alb[bi, 0], box_alb[bi, 1], box_alb[bi, 2], light)
                x0, y0, z0 = _to_cam(corners[bi, ka, 0], corners[bi, ka, 1], corners[bi, ka, 2],
                                     px, py, pz, r00, r01, r02, r10, r11, r12, r20, r21, r22)
                for t in range(2):
                    tid = n_faces + 12 * bi + 2 * q + t
                    kb = BOX_QUADS[q, 1 + t]
                    kc = BOX_QUADS[q, 2 + t]
                    x1, y1, z1 = _to_cam(corners[bi, kb, 0], corners[bi, kb, 1], corners[bi, kb, 2],
                                         px, py, pz, r00, r01, r02, r10, r11, r12, r20, r21, r22)
                    x2, y2, z2 = _to_cam(corners[bi, kc, 0], corners[bi, kc, 1], corners[bi, kc, 2],
                                         px, py, pz, r00, r01, r02, r10, r11, r12, r20, r21, r22)
                    tri_pk[tid] = pk
                    _draw_face(x0, y0, z0, x1, y1, z1, x2, y2, z2, tid, 0,
                               fx, fy, cx, cy, width, height, near, decal_tol,
                               wbuf, kbuf, tile_minw, tile_dirty, occlusion, col_lo, col_hi)
        # static mesh: cells in range and wedge, front to back
        ix0 = max(0, int(math.floor((px - view_range - grid_x0) / cell)))
        ix1 = min(nx_cells - 1, int(math.floor((px + view_range - grid_x0) / cell)))
        iy0 = max(0, int(math.floor((py - view_range - grid_y0) / cell)))
        iy1 = min(ny_cells - 1, int(math.floor((py + view_range - grid_y0) / cell)))
        n_sel = 0
        for iy in range(iy0, iy1 + 1):
            ccy = grid_y0 + (iy + 0.5) * cell - py
            for ix in range(ix0, ix1 + 1):
                cidx = iy * nx_cells + ix
                if cell_start[cidx] == cell_start[cidx + 1]:
                    continue
                ccx = grid_x0 + (ix + 0.5) * cell - px
                dist = math.sqrt(ccx * ccx + ccy * ccy)
                if dist > view_range + rc:
                    continue
                if use_wedge and dist > rc:
                    lim = half + math.asin(rc / dist)
                    if lim < math.pi and (ccx * fdx + ccy * fdy) < dist * math.cos(lim):
                        continue
                if n_sel < max_cells:
                    cell_ids[n_sel] = cidx
                    cell_dist[n_sel] = dist
                    n_sel += 1
        order = np.argsort(cell_dist[:n_sel])
        for oi in range(n_sel):
            cidx = cell_ids[order[oi]]
            it0 = cell_start[cidx]
            it1 = cell_start[cidx + 1]
            # big faces always; small ones unless the volume of their union is hidden
            if occlusion and cell_mid[cidx] < it1 and _volume_occluded(
                    cell_bounds[cidx, 0], cell_bounds[cidx, 1], cell_bounds[cidx, 2],
                    cell_bounds[cidx, 3], cell_bounds[cidx, 4], cell_bounds[cidx, 5],
                    px, py, pz, r00, r01, r02, r10, r11, r12, r20, r21, r22,
                    fx, fy, cx, cy, width, height, near, decal_tol, wbuf, tile_minw, tile_dirty,
                    col_lo, col_hi):
                it1 = cell_mid[cidx]
            for it in range(it0, it1):
                f = cell_items[it]
                if stamp[f] == cur:
                    continue
                stamp[f] = cur
                x0, y0, z0 = _to_cam(fv[f, 0, 0], fv[f, 0, 1], fv[f, 0, 2],
                                     px, py, pz, r00, r01, r02, r10, r11, r12, r20, r21, r22)
                x1, y1, z1 = _to_cam(fv[f, 1, 0], fv[f, 1, 1], fv[f, 1, 2],
                                     px, py, pz, r00, r01, r02, r10, r11, r12, r20, r21, r22)
                x2, y2, z2 = _to_cam(fv[f, 2, 0], fv[f, 2, 1], fv[f, 2, 2],
                                     px, py, pz, r00, r01, r02, r10, r11, r12, r20, r21, r22)
                lay = np.int32(flay[f])
                if _draw_face(x0, y0, z0, x1, y1, z1, x2, y2, z2, f | (lay << 24), lay,
                              fx, fy, cx, cy, width, height, near, decal_tol,
                              wbuf, kbuf, tile_minw, tile_dirty, occlusion, col_lo, col_hi):
                    tri_pk[f] = _shade(fn[f, 0], fn[f, 1], fn[f, 2], fv[f, 0, 0], fv[f, 0, 1], fv[f, 0, 2],
                                       px, py, pz, falb[f, 0], falb[f, 1], falb[f, 2], light)
                    tri_sem[f] = fsem[f]
                    if detail:
                        tri_mat[f] = fmat[f]
        # resolve: colour / sky, depth, semantics
        for j in range(height):
            bq = -(j + 0.5 - cy) / fy
            rowz = r20 + r22 * bq
            row_norm = 1.6 / math.sqrt(1.0 + bq * bq)
            for i in range(width):
                key = kbuf[j, i]
                if key < 0:
                    e = (rowz + r21 * ((i + 0.5 - cx) / fx)) * row_norm
                    k = int(min(1.0, max(0.0, e)) * (n_lut - 1) + 0.5)
                    out_bgra32[c, j, i] = sky_lut[k]
                    out_depth[c, j, i] = FAR_PLANE
                    out_sem[c, j, i] = SKY_TAG
                else:
                    tid = key & 0xFFFFFF
                    d = np.float32(1.0) / wbuf[j, i]
                    pk = tri_pk[tid]
                    if fog_d > 0.0 and not detail:  # the detailed look fogs after texturing
                        fg = fog_m * d / (d + fog_d)
                        cb = np.float64(pk & np.uint32(255))
                        cg = np.float64((pk >> np.uint32(8)) & np.uint32(255))
                        cr = np.float64((pk >> np.uint32(16)) & np.uint32(255))
                        cb += (hz_b - cb) * fg
                        cg += (hz_g - cg) * fg
                        cr += (hz_r - cr) * fg
                        pk = (np.uint32(cb + 0.5) | (np.uint32(cg + 0.5) << np.uint32(8))
                              | (np.uint32(cr + 0.5) << np.uint32(16)) | np.uint32(0xFF000000))
                    out_bgra32[c, j, i] = pk
                    out_depth[c, j, i] = min(d, np.float32(FAR_PLANE))
                    out_sem[c, j, i] = tri_sem[tid]
        if detail:
            _surface_pass(out_bgra32[c], kbuf, wbuf, tri_mat, fn, px, py, pz, r00, r01, r02, r10, r11, r12,
                          r20, r21, r22, fx, fy, cx, cy, tex, ftile, light, use_static, smap, smap_x0, smap_y0,
                          smap_res,
                          use_dyn, dmap, dyn_x0, dyn_y0)
        if antialias:
            _antialias(out_bgra32[c], kbuf, aa_buf)
        if detail and light[20] > 0.0:
            _rain(out_bgra32[c], light[20], seed)
