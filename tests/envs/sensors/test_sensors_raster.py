"""Rasteriser geometry: depth, occlusion, clipping, decals, semantics, camera frames."""
from __future__ import annotations

import math

import numpy as np
import pytest

from letfuser_bench.envs.sensors.lighting import Lighting, random_lighting
from letfuser_bench.envs.sensors.renderer import CameraRenderer, PreparedScene
from letfuser_bench.envs.sensors.testing_scene import EgoPose, add_ground_grid, box_set
from letfuser_bench.envs.sensors.transforms import Mount, sensor_world_pose
from letfuser_bench.envs.world.geometry import BoxSet, MeshBuilder
from letfuser_bench.envs.world.semantics import Tag

W, H, FOV = 320, 160, 60.0
F = W / (2 * math.tan(math.radians(FOV) / 2))  # 277.13 px
CX, CY = W / 2, H / 2
ORIGIN = EgoPose(0.0, 0.0, 0.0, 0.0)
RIG = [Mount(1.3, 0.0, 2.3, 0.0, 0.0, yaw) for yaw in (-60.0, 0.0, 60.0)]


def scene_with(*adders, ground_first: bool = True) -> PreparedScene:
    mb = MeshBuilder()
    if ground_first:
        add_ground_grid(mb)
    for add in adders:
        add(mb)
    if not ground_first:
        add_ground_grid(mb)
    return PreparedScene(mb.build())


def render(scene: PreparedScene, mounts, ego=ORIGIN, boxes: BoxSet | None = None, **kw):
    return CameraRenderer(scene, W, H, FOV, **kw).render_mounts(ego, mounts, boxes)


def centroid(mask: np.ndarray) -> tuple[float, float]:
    """(u, v) centre of a pixel mask, in continuous image coordinates (pixel centres at +0.5)."""
    js, is_ = np.nonzero(mask)
    assert js.size, "mask is empty"
    return float(is_.mean() + 0.5), float(js.mean() + 0.5)


# ---------------------------------------------------------------- depth


def test_flat_ground_depth_follows_h_fy_over_v(cam320):
    h = 2.0
    out = cam320.render_mounts(ORIGIN, [Mount(0.0, 0.0, h)])
    depth, sem = out.depth[0], out.semantic[0]
    # above the horizon: sky, 1000 m
    assert np.all(sem[: int(CY)] == Tag.SKY) and np.all(depth[: int(CY)] == 1000.0)
    for v in range(int(CY) + 1, H):
        expected = h * F / (v + 0.5 - CY)  # ray through the pixel centre
        if expected > 140.0:  # beyond the 150 m view range the ground is culled
            continue
        np.testing.assert_allclose(depth[v], expected, rtol=1e-5)
        assert np.all(sem[v] == Tag.ROAD)
        if v - CY >= 50:  # the integer-pixel formula agrees within 1 % away from the horizon
            np.testing.assert_allclose(depth[v], h * F / (v - CY), rtol=0.01)


def test_ground_to_the_horizon_with_long_view_range(ground_scene):
    out = render(ground_scene, [Mount(0.0, 0.0, 2.0)], view_range=800.0)
    for v in range(int(CY) + 1, H):
        expected = 2.0 * F / (v + 0.5 - CY)
        if expected < 480.0:  # the ground ends 500 m away
            np.testing.assert_allclose(out.depth[0, v], expected, rtol=1e-5)
            assert np.all(out.semantic[0, v] == Tag.ROAD), f"hole in the ground at row {v}"


@pytest.mark.parametrize("pitch, roll, yaw", [(-30.0, 0.0, 0.0), (-12.0, 8.0, 37.0), (-60.0, -20.0, 200.0)])
def test_ground_depth_is_perspective_correct_for_any_attitude(cam320, pitch, roll, yaw):
    """Every ground pixel's depth equals the ray/plane intersection through its centre (near-clipped ground)."""
    ego = EgoPose(3.7, -2.1, 0.0, 0.4)
    mount = Mount(0.5, 0.2, 1.8, roll, pitch, yaw)
    out = cam320.render_mounts(ego, [mount])
    pos, rot = sensor_world_pose(ego.x, ego.y, ego.z, ego.yaw, mount)
    jj, ii = np.mgrid[0:H, 0:W]
    a = (ii + 0.5 - CX) / F
    b = -(jj + 0.5 - CY) / F
    dz = rot[2, 0] + rot[2, 1] * a + rot[2, 2] * b  # world z of the ray (1, a, b)
    with np.errstate(divide="ignore"):
        expected = np.where(dz < 0, -pos[2] / dz, np.inf)
    ground = expected < 140.0
    assert ground.sum() > 1000
    np.testing.assert_allclose(out.depth[0][ground], expected[ground], rtol=1e-5)
    assert np.all(out.semantic[0][ground] == Tag.ROAD)


def test_camera_looking_straight_down_sees_ground_everywhere(cam320):
    out = cam320.render_mounts(ORIGIN, [Mount(0.0, 0.0, 10.0, 0.0, -90.0, 0.0)])
    np.testing.assert_allclose(out.depth[0], 10.0, rtol=1e-5)
    assert np.all(out.semantic[0] == Tag.ROAD)


def test_wall_reads_its_distance():
    scene = scene_with(lambda mb: mb.add_box(20.25, 0.0, 0.0, 0.5, 60.0, 20.0, 0.0, Tag.BUILDING, (150, 120, 90)))
    out = render(scene, [Mount(0.0, 0.0, 2.0)])
    wall = out.semantic[0] == Tag.BUILDING
    assert wall[: int(CY) + 5].all(), "the wall fills the upper image"
    np.testing.assert_allclose(out.depth[0][wall], 20.0, rtol=1e-6)
    # below the wall's foot the ground is nearer than 20 m
    assert np.all(out.depth[0][out.semantic[0] == Tag.ROAD] < 20.0)


def test_vehicle_box_reads_its_distance(ground_scene):
    car = box_set([(15.0 + 2.25, 0.0, 0.0, 4.5, 1.9, 1.5, 0.0, Tag.VEHICLE, (200, 30, 30))])
    out = render(ground_scene, [Mount(0.0, 0.0, 1.0)], boxes=car)
    veh = out.semantic[0] == Tag.VEHICLE
    assert veh[int(CY), int(CX)]
    np.testing.assert_allclose(out.depth[0][veh], 15.0, rtol=1e-6)  # only the rear face is visible


def test_slanted_wall_depth_is_exact_per_pixel():
    """A wall at 35 deg to the view: per-pixel planar depth equals the ray/plane intersection."""
    yaw = math.radians(35.0)
    scene = scene_with(lambda mb: mb.add_box(25.0, 0.0, 0.0, 0.2, 80.0, 30.0, yaw, Tag.WALL, (120, 120, 160)))
    out = render(scene, [Mount(0.0, 0.0, 2.0)])
    # front face plane: normal (cos yaw, sin yaw, 0), through the box centre minus half its thickness
    n = np.array([math.cos(yaw), math.sin(yaw), 0.0])
    p0 = np.array([25.0, 0.0, 0.0]) - 0.1 * n
    jj, ii = np.mgrid[0:H, 0:W]
    rays = np.stack([np.ones_like(ii, float), (ii + 0.5 - CX) / F, -(jj + 0.5 - CY) / F], -1)
    cam = np.array([0.0, 0.0, 2.0])
    expected = (n @ (p0 - cam)) / (rays @ n)
    wall = out.semantic[0] == Tag.WALL
    assert wall.sum() > 0.3 * W * H
    np.testing.assert_allclose(out.depth[0][wall], expected[wall], rtol=1e-5)


# ---------------------------------------------------------------- semantics and alignment


def test_road_under_the_ego_and_sky_above_the_horizon(ground_scene):
    out = render(ground_scene, [RIG[1]])
    sem = out.semantic[0]
    assert np.all(sem[-20:] == Tag.ROAD)
    assert np.all(sem[:70] == Tag.SKY)
    assert np.all(out.depth[0][:70] == 1000.0)


def test_vehicle_class_where_its_rgb_and_depth_edges_are(ground_scene):
    car = box_set([(12.0, 1.0, 0.0, 4.6, 1.9, 1.5, 0.6, Tag.VEHICLE, (200, 30, 30))])
    # the flat look: only the box changes pixels (the detailed look adds its shadow on the road)
    with_car = render(ground_scene, [RIG[1]], boxes=car, appearance="flat")
    without = render(ground_scene, [RIG[1]], appearance="flat")
    sem_mask = with_car.semantic[0] == Tag.VEHICLE
    depth_mask = with_car.depth[0] != without.depth[0]
    rgb_mask = np.any(with_car.bgra[0] != without.bgra[0], axis=-1)
    assert sem_mask.sum() > 500
    np.testing.assert_array_equal(sem_mask, depth_mask)
    np.testing.assert_array_equal(sem_mask, rgb_mask)
    # shaded, not flat: the visible faces of the box differ in brightness
    colours = np.unique(with_car.bgra[0][sem_mask].reshape(-1, 4), axis=0)
    assert len(colours) >= 2


def test_nearer_geometry_occludes_farther(ground_scene):
    near_car = (10.0, 0.0, 0.0, 4.0, 2.0, 1.6, 0.0, Tag.VEHICLE, (20, 200, 20))
    far_ped = (20.0, 0.0, 0.0, 0.5, 0.5, 1.8, 0.0, Tag.PEDESTRIAN, (20, 20, 200))
    out = render(ground_scene, [Mount(0.0, 0.0, 1.0)], boxes=box_set([far_ped, near_car]))
    assert out.semantic[0, int(CY), int(CX)] == Tag.VEHICLE
    assert not np.any(out.semantic[0] == Tag.PEDESTRIAN), "hidden behind the car"


# ---------------------------------------------------------------- decals


def _decal(x0, x1, y0, y1, layer=1, tag=Tag.ROADLINE, color=(240, 240, 240)):
    def add(mb: MeshBuilder) -> None:
        mb.add_polygon(np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]]), 0.0, tag, color, layer=layer)
    return add


@pytest.mark.parametrize("ground_first", [True, False])
def test_decal_wins_over_coplanar_road_with_exact_depth(ground_first):
    scene = scene_with(_decal(6.0, 14.0, -1.0, 1.0), _decal(9.0, 10.0, -2.0, 2.0, layer=2, tag=Tag.STATIC,
                                                             color=(250, 200, 0)), ground_first=ground_first)
    out = render(scene, [Mount(0.0, 0.0, 2.0)])
    sem, depth = out.semantic[0], out.depth[0]
    line = sem == Tag.ROADLINE
    top = sem == Tag.STATIC
    assert line.sum() > 100 and top.sum() > 20
    # inside the layer-1 patch at the image centre column, the layer-2 stripe wins where they overlap
    v_of = lambda x: CY + 2.0 * F / x  # noqa: E731  row of ground distance x
    assert sem[int(v_of(9.5)), int(CX)] == Tag.STATIC
    assert sem[int(v_of(12.0)), int(CX)] == Tag.ROADLINE
    assert sem[int(v_of(20.0)), int(CX)] == Tag.ROAD
    # depth is the ground's, exactly (no offset)
    jj = np.nonzero(line | top)[0]
    np.testing.assert_allclose(depth[line | top], 2.0 * F / (jj + 0.5 - CY), rtol=1e-5)
    # and the decal colour shows
    assert out.bgra[0][line][:, 2].mean() > 150


def test_decal_order_does_not_matter():
    a = render(scene_with(_decal(6.0, 14.0, -1.0, 1.0), ground_first=True), [Mount(0.0, 0.0, 2.0)])
    b = render(scene_with(_decal(6.0, 14.0, -1.0, 1.0), ground_first=False), [Mount(0.0, 0.0, 2.0)])
    np.testing.assert_array_equal(a.semantic, b.semantic)
    np.testing.assert_array_equal(a.depth, b.depth)
    np.testing.assert_array_equal(a.bgra, b.bgra)


def test_decal_does_not_show_through_nearer_geometry():
    scene = scene_with(_decal(6.0, 14.0, -1.0, 1.0))
    blocker = box_set([(4.0, 0.0, 0.0, 0.5, 6.0, 3.0, 0.0, Tag.VEHICLE, (10, 10, 200))])
    out = render(scene, [Mount(0.0, 0.0, 2.0)], boxes=blocker)
    assert not np.any(out.semantic[0] == Tag.ROADLINE)


def test_vertical_decal_on_a_facade():
    def add(mb: MeshBuilder) -> None:
        mb.add_box(20.25, 0.0, 0.0, 0.5, 40.0, 20.0, 0.0, Tag.BUILDING, (150, 120, 90))
        verts = np.array([[20.0, -1.0, 1.0], [20.0, 1.0, 1.0], [20.0, 1.0, 3.0], [20.0, -1.0, 3.0]])
        mb.add_triangles(verts, np.array([[0, 1, 2], [0, 2, 3]]), Tag.TRAFFIC_SIGN, (250, 250, 0), layer=1)
    out = render(scene_with(add), [Mount(0.0, 0.0, 2.0)])
    sign = out.semantic[0] == Tag.TRAFFIC_SIGN
    assert sign[int(CY), int(CX)]
    assert sign.sum() == pytest.approx((2 * F / 20) ** 2, rel=0.1)
    np.testing.assert_allclose(out.depth[0][sign], 20.0, rtol=1e-6)


# ---------------------------------------------------------------- camera frames


def test_left_camera_sees_what_is_left(ground_scene):
    for ego_yaw in (0.0, 0.7, -2.5):
        ego = EgoPose(5.0, -3.0, 0.0, ego_yaw)
        cam_pos, _ = sensor_world_pose(ego.x, ego.y, 0.0, ego.yaw, RIG[0])
        a = ego_yaw + math.radians(-60.0)
        marker = box_set([(cam_pos[0] + 30 * math.cos(a), cam_pos[1] + 30 * math.sin(a), 0.0, 0.4, 0.4, 6.0, a,
                           Tag.POLE, (255, 0, 255))])
        out = render(ground_scene, RIG, ego=ego, boxes=marker)
        left, front, right = (out.semantic[k] == Tag.POLE for k in range(3))
        u, _ = centroid(left)
        assert u == pytest.approx(CX, abs=1.0)
        assert left[int(CY)].any()
        assert not front.any() and not right.any()


def _marker_centroid(ground_scene, mount, marker_xy=(21.3, 0.0), z_centre=2.3, size=0.3):
    m = box_set([(marker_xy[0], marker_xy[1], z_centre - size / 2, size, size, size, 0.0, Tag.POLE, (255, 0, 255))])
    out = render(ground_scene, [mount], boxes=m)
    mask = out.semantic[0] == Tag.POLE
    return centroid(mask), int(mask.sum())


def test_yaw_pitch_roll_and_offsets_move_the_image_the_right_way(ground_scene):
    base = Mount(1.3, 0.0, 2.3)
    (u0, v0), n0 = _marker_centroid(ground_scene, base)  # marker 20 m straight ahead at camera height
    assert (u0, v0) == pytest.approx((CX, CY), abs=0.5)
    # yaw right: the world moves left
    (u, v), _ = _marker_centroid(ground_scene, Mount(1.3, 0.0, 2.3, 0.0, 0.0, 10.0))
    assert u == pytest.approx(CX - F * math.tan(math.radians(10.0)), abs=1.0) and v == pytest.approx(CY, abs=0.5)
    # pitch up: the world moves down
    (u, v), _ = _marker_centroid(ground_scene, Mount(1.3, 0.0, 2.3, 0.0, 10.0, 0.0))
    assert v == pytest.approx(CY + F * math.tan(math.radians(10.0)), abs=1.0) and u == pytest.approx(CX, abs=0.5)
    # mount 1 m to the right: the marker shifts left by f / 20
    (u, v), _ = _marker_centroid(ground_scene, Mount(1.3, 1.0, 2.3))
    assert u == pytest.approx(CX - F / 20.0, abs=0.5)
    # mount 1 m higher: the marker shifts down by f / 20
    (u, v), _ = _marker_centroid(ground_scene, Mount(1.3, 0.0, 3.3))
    assert v == pytest.approx(CY + F / 20.0, abs=0.5)
    # mount 5 m forward: marker at 15 m, larger by (20/15)^2
    _, n0 = _marker_centroid(ground_scene, base, size=1.2)
    (u, v), n = _marker_centroid(ground_scene, Mount(6.3, 0.0, 2.3), size=1.2)
    assert n / n0 == pytest.approx((20 / 15) ** 2, rel=0.15)
    # roll right side down: a marker to the right rises, one to the left sinks
    roll = Mount(1.3, 0.0, 2.3, 10.0, 0.0, 0.0)
    (ur, vr), _ = _marker_centroid(ground_scene, roll, marker_xy=(21.3, 5.0))
    (ul, vl), _ = _marker_centroid(ground_scene, roll, marker_xy=(21.3, -5.0))
    assert ur > CX and vr < CY - 5 and ul < CX and vl > CY + 5


def test_ego_pose_moves_the_view(ground_scene):
    """Moving the ego 5 m forward brings a fixed marker closer: it grows and drops in the image."""
    (u0, v0), n0 = _marker_centroid(ground_scene, RIG[1], marker_xy=(31.3, 0.0), z_centre=1.0)
    m = box_set([(31.3, 0.0, 0.85, 0.3, 0.3, 0.3, 0.0, Tag.POLE, (255, 0, 255))])
    out = render(ground_scene, [RIG[1]], ego=EgoPose(5.0, 0.0, 0.0, 0.0), boxes=m)
    (u1, v1) = centroid(out.semantic[0] == Tag.POLE)
    assert v1 > v0 and u1 == pytest.approx(u0, abs=0.5)


# ---------------------------------------------------------------- determinism, culling, lighting


def test_same_inputs_give_identical_images(town, town_scene):
    a = CameraRenderer(town_scene, W, H, FOV).render_mounts(town.ego, RIG, town.boxes)
    b = CameraRenderer(town_scene, W, H, FOV).render_mounts(town.ego, RIG, town.boxes)
    c = CameraRenderer(PreparedScene(town.mesh), W, H, FOV).render_mounts(town.ego, RIG, town.boxes)
    for o in (b, c):
        np.testing.assert_array_equal(a.bgra, o.bgra)
        np.testing.assert_array_equal(a.depth, o.depth)
        np.testing.assert_array_equal(a.semantic, o.semantic)


def test_occlusion_culling_does_not_change_the_images(town, town_scene):
    rng = np.random.default_rng(5)
    mounts = RIG + [Mount(0.0, 0.0, 2.0, 0.0, -15.0, 180.0), Mount(0.0, 0.0, 8.0, 10.0, -35.0, 30.0)]
    fast = CameraRenderer(town_scene, W, H, FOV)
    exact = CameraRenderer(town_scene, W, H, FOV, occlusion_culling=False)
    coarse = CameraRenderer(PreparedScene(town.mesh, cell_size=40.0), W, H, FOV)
    for _ in range(4):
        ego = EgoPose(float(rng.uniform(0, 500)), float(rng.uniform(0, 500)), 0.0, float(rng.uniform(-3, 3)))
        ref = exact.render_mounts(ego, mounts, town.boxes)
        o = fast.render_mounts(ego, mounts, town.boxes)
        np.testing.assert_array_equal(ref.depth, o.depth)
        np.testing.assert_array_equal(ref.semantic, o.semantic)
        np.testing.assert_array_equal(ref.bgra, o.bgra)
        # another grid only changes what lies beyond the view range (culling is per cell)
        c = coarse.render_mounts(ego, mounts, town.boxes)
        differ = (c.depth != ref.depth) | (c.semantic != ref.semantic)
        assert np.all(np.minimum(c.depth, ref.depth)[differ] > 0.75 * 150.0)


def test_town_view_is_rich(town, town_scene):
    out = CameraRenderer(town_scene, W, H, FOV).render_mounts(town.ego, RIG, town.boxes)
    tags = set(np.unique(out.semantic).tolist())
    assert {Tag.ROAD, Tag.ROADLINE, Tag.SIDEWALK, Tag.BUILDING, Tag.SKY, Tag.VEHICLE, Tag.VEGETATION} <= tags
    assert len(np.unique(out.bgra.reshape(-1, 4), axis=0)) > 100


def test_lighting_changes_rgb_only(town, town_scene):
    r = CameraRenderer(town_scene, W, H, FOV)
    la = random_lighting(np.random.default_rng(3))
    assert la == random_lighting(np.random.default_rng(3))
    lb = Lighting(sun_azimuth=-40.0, sun_elevation=20.0, ambient=0.3, tint=(1.05, 1.0, 0.9))
    a = r.render_mounts(town.ego, RIG, town.boxes, la)
    b = r.render_mounts(town.ego, RIG, town.boxes, lb)
    np.testing.assert_array_equal(a.depth, b.depth)
    np.testing.assert_array_equal(a.semantic, b.semantic)
    assert np.any(a.bgra != b.bgra)


def test_fog_mixes_distant_pixels_towards_the_horizon_colour(ground_scene):
    clear = Lighting()
    foggy = Lighting(fog_distance=30.0, fog_max=0.8)
    r = CameraRenderer(ground_scene, W, H, FOV)
    a = r.render_mounts(ORIGIN, [Mount(0.0, 0.0, 2.0)], None, clear)
    b = r.render_mounts(ORIGIN, [Mount(0.0, 0.0, 2.0)], None, foggy)
    horizon = np.array(foggy.sky_horizon[::-1], float)  # BGR
    near_row, far_row = H - 1, int(CY + 2.0 * F / 100.0)
    gap = lambda out, row: np.abs(out.bgra[0, row, :, :3].astype(float) - horizon).mean()  # noqa: E731
    assert gap(b, far_row) < gap(a, far_row) - 20
    assert gap(b, far_row) < gap(b, near_row)
    np.testing.assert_array_equal(a.depth, b.depth)


def test_sky_gradient_from_horizon_to_zenith(cam320):
    light = Lighting(sky_zenith=(20, 60, 200), sky_horizon=(200, 210, 220))
    out = cam320.render_mounts(ORIGIN, [Mount(0.0, 0.0, 2.0, 0.0, 12.0, 0.0)], None, light)
    top = out.bgra[0, 0, int(CX), :3].astype(int)
    low = out.bgra[0, int(CY + F * math.tan(math.radians(12))) - 2, int(CX), :3].astype(int)
    assert out.semantic[0, 0, 0] == Tag.SKY
    assert top[2] < low[2] and top[0] > 150  # bluer, darker red up high
    assert abs(low[2] - 200) < 15  # near the horizon colour


def test_empty_scene_is_all_sky():
    from letfuser_bench.envs.world.geometry import Mesh

    out = CameraRenderer(PreparedScene(Mesh.empty()), 64, 32, 90.0).render_mounts(ORIGIN, [Mount(z=2.0)])
    assert np.all(out.semantic == Tag.SKY) and np.all(out.depth == 1000.0) and np.all(out.bgra[..., 3] == 255)


def test_renderer_rejects_bad_cameras(ground_scene):
    with pytest.raises(ValueError, match="resolution"):
        CameraRenderer(ground_scene, 0, 160, 60.0)
    with pytest.raises(ValueError, match="fov"):
        CameraRenderer(ground_scene, 320, 160, 180.0)


def test_ego_pitch_tilts_the_cameras(cam320):
    """A nose-up ego (pitch > 0) moves the horizon down in a level-mounted camera."""
    from letfuser_bench.envs.sensors.kinematics import EgoKinematics

    flat = cam320.render_mounts(EgoKinematics(0, 0, 0, 0), [RIG[1]])
    up = cam320.render_mounts(EgoKinematics(0, 0, 0, 0, pitch=math.radians(5.0)), [RIG[1]])
    first_ground = lambda o: int(np.argmax(o.semantic[0, :, int(CX)] != Tag.SKY))  # noqa: E731
    assert first_ground(up) > first_ground(flat) + 15
