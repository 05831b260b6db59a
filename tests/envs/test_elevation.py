"""Towns with real elevation: the ego rides the ground, the renderer draws it, flat towns unchanged."""
from __future__ import annotations

import math

import numpy as np
import pytest

from letfuser_bench.envs.actors.ego import EgoParams, EgoState, EgoVehicle
from letfuser_bench.envs.sensors.kinematics import EgoKinematics, read_gnss, read_imu
from letfuser_bench.envs.sensors.renderer import CameraRenderer, PreparedScene, tilt_parts
from letfuser_bench.envs.sensors.shapes import expand_shapes
from letfuser_bench.envs.sensors.testing_scene import add_ground_grid
from letfuser_bench.envs.sensors.transforms import Mount, sensor_world_pose
from letfuser_bench.envs.world.geometry import SHAPE_PEDESTRIAN, SHAPE_VEHICLE, BoxSet, MeshBuilder, Tag
from letfuser_bench.envs.world.scenery import DECAL_LIFT, SURFACE_SAG, drape, surface_edge
from letfuser_bench.envs.world.sidewalks import KERB_HEIGHT
from letfuser_bench.envs.world.terrain import GRAVITY, Ground, Hill

DT = 0.05
#: a wide hill: its flank half-way out slopes at π·75 / (2·1500) ≈ 7.9 % (MAX_GRADE: 8 %) over hundreds
#: of metres, uphill towards +x
STEEP = Ground((Hill((0.0, 0.0), 1500.0, 75.0),))
FLANK = (-750.0, 0.0)


def _drive(ground: Ground | None, yaw: float, throttle: float, seconds: float, speed: float = 0.0) -> EgoVehicle:
    ego = EgoVehicle(EgoState(FLANK[0], FLANK[1], yaw, speed), EgoParams(), ground)
    for _ in range(int(round(seconds / DT))):
        ego.step(0.0, throttle, 0.0, DT)
    return ego


def test_car_rolls_down_a_hill_without_throttle():
    # from rest: the slope's pull (0.77 m/s²) beats the drivetrain's losses (0.675 m/s²), so the car
    # starts rolling and keeps gaining speed, held back by the engine braking of a released throttle
    assert _drive(None, math.pi, 0.0, 4.0).state.speed == 0.0
    ego = EgoVehicle(EgoState(FLANK[0], FLANK[1], math.pi, 0.0), EgoParams(), STEEP)  # heading −x: downhill
    speeds = [ego.step(0.0, 0.0, 0.0, DT).speed for _ in range(80)]
    assert speeds[0] > 0.0 and np.all(np.diff(speeds) > 0.0)
    assert ego.state.z < float(STEEP.height(np.array(FLANK)))
    # coasting at 10 m/s it loses less speed than on the flat: the pull adds up to ~0.8 m/s in 3 s
    flat, down = _drive(None, math.pi, 0.0, 3.0, 10.0), _drive(STEEP, math.pi, 0.0, 3.0, 10.0)
    assert down.state.speed > flat.state.speed + 0.6
    # with the throttle that holds 10 m/s on the flat it speeds up downhill
    hold = _holding_throttle(0.0)
    assert _drive(STEEP, math.pi, hold, 10.0, 10.0).state.speed > 10.5


def _holding_throttle(pull: float, v: float = 10.0) -> float:
    """Throttle at which the settled engine holds speed v [m/s] against the slope's ``pull`` [m/s²]."""
    ego = EgoVehicle(EgoState(0.0, 0.0, 0.0, v))
    lo, hi = 0.0, 1.0
    for _ in range(50):
        t = 0.5 * (lo + hi)
        lo, hi = (t, hi) if ego.longitudinal_accel(v, t, 0.0, pull) < 0.0 else (lo, t)
    return t


def test_a_climb_needs_more_throttle_for_the_same_speed():
    flat = _drive(None, 0.0, 0.6, 20.0)
    up = _drive(STEEP, 0.0, 0.6, 20.0)
    assert up.state.speed < flat.state.speed - 1.0
    assert up.state.pitch > 0.0 and up.state.z > float(STEEP.height(np.array(FLANK)))
    grade = float(STEEP.grade_along(np.array(FLANK), 0.0))
    assert _holding_throttle(GRAVITY * math.sin(math.atan(grade))) > _holding_throttle(0.0) + 0.05
    # and that throttle holds the speed on the climb
    climbing = _drive(STEEP, 0.0, _holding_throttle(GRAVITY * math.sin(math.atan(grade))), 10.0, 10.0)
    assert climbing.state.speed == pytest.approx(10.0, abs=0.3)


def test_ego_rides_the_ground_with_its_pitch_and_roll():
    ego = EgoVehicle(EgoState(FLANK[0], 0.0, 0.0, 8.0), EgoParams(), STEEP)
    for _ in range(20):
        s = ego.step(0.0, 0.5, 0.0, DT)
        xy = np.array([s.x, s.y])
        assert s.z == pytest.approx(float(STEEP.height(xy)), abs=1e-9)
        assert s.pitch == pytest.approx(math.atan(float(STEEP.grade_along(xy, s.yaw))), abs=1e-9)
        assert abs(s.roll) < 1e-6  # climbing straight up the fall line: level across
    across = EgoVehicle(EgoState(FLANK[0], 0.0, math.pi / 2, 0.0), EgoParams(), STEEP)  # heading south
    # the ground rises towards +x, which is the car's left when it faces +y: right side down
    assert across.state.roll > 0.03 and abs(across.state.pitch) < 1e-6


def test_flat_ground_changes_nothing_in_the_ego():
    a = EgoVehicle(EgoState(3.0, -2.0, 0.4, 5.0), EgoParams())
    b = EgoVehicle(EgoState(3.0, -2.0, 0.4, 5.0), EgoParams(), Ground())
    for k in range(100):
        ctrl = (0.3 * math.sin(0.1 * k), 0.6 if k < 60 else 0.0, 0.0 if k < 80 else 0.5)
        assert a.step(*ctrl, DT) == b.step(*ctrl, DT)
    assert a.boxes().z0.tolist() == b.boxes().z0.tolist() and not np.any(b.boxes().pitch)


def test_imu_and_gnss_read_the_slope():
    pitch = math.atan(0.06)
    ego = EgoKinematics(10.0, 5.0, 4.5, 0.0, pitch=pitch)
    imu = read_imu(ego)
    assert imu[0] == pytest.approx(GRAVITY * math.sin(pitch))  # gravity's share along the nose, at rest
    assert imu[2] == pytest.approx(GRAVITY * math.cos(pitch))
    assert imu[6] == pytest.approx(math.pi / 2)  # still facing east
    assert read_gnss(ego)[2] == pytest.approx(4.5)
    riding = read_imu(EgoKinematics(0.0, 0.0, 0.0, 0.0, pitch_rate=0.1))
    assert riding[4] == pytest.approx(-0.1)  # Unreal's rotator sign: nose coming up reads gy < 0
    level = EgoKinematics(1.0, 2.0, 0.0, 0.3, 5.0, 1.0, 0.5, 0.2)
    assert read_imu(level)[3:6].tolist() == [0.0, 0.0, 0.2]


def test_place_stands_boxes_on_the_ground_and_tilts_vehicles_only():
    c = np.array([list(FLANK), list(FLANK)])
    boxes = BoxSet(c, np.array([0.0, 0.15]), np.array([4.5, 0.5]), np.array([2.0, 0.5]), np.array([1.5, 1.8]),
                   np.zeros(2), np.array([Tag.VEHICLE, Tag.PEDESTRIAN], np.uint8), np.zeros((2, 3), np.uint8))
    placed = STEEP.place(boxes)
    h = float(STEEP.height(np.array(FLANK)))
    np.testing.assert_allclose(placed.z0, [h, h + 0.15])
    assert placed.pitch[0] == pytest.approx(math.atan(float(STEEP.grade_along(np.array(FLANK), 0.0))))
    assert placed.pitch[1] == 0.0 and placed.roll[1] == 0.0
    assert Ground().place(boxes) is boxes


def test_shaped_parts_turn_with_their_vehicle():
    pb = np.array([[5.0, 1.0, 2.0, 4.6, 1.9, 1.5, 0.3], [9.0, 3.0, 2.0, 0.5, 0.5, 1.7, 0.0]])
    boxes = BoxSet(pb[:, :2], pb[:, 2], pb[:, 3], pb[:, 4], pb[:, 5], pb[:, 6],
                   np.array([Tag.VEHICLE, Tag.PEDESTRIAN], np.uint8), np.full((2, 3), 100, np.uint8),
                   shape=np.array([SHAPE_VEHICLE, SHAPE_PEDESTRIAN], np.uint8), variant=np.array([7, 3]),
                   pitch=np.array([0.1, 0.0]), roll=np.zeros(2))
    args = (np.array([Tag.VEHICLE, Tag.PEDESTRIAN], np.uint8), np.full((2, 3), 100, np.float32), boxes.shape,
            boxes.variant, boxes.phase, boxes.full_height, 0.0, 0.0, np.inf)
    parts = expand_shapes(pb, *args)[0]
    tilted = tilt_parts(pb, boxes, parts, 0.0, 0.0, np.inf)
    car = np.hypot(parts[:, 0] - 5.0, parts[:, 1] - 1.0) < 3.0
    assert car.sum() > 3 and (~car).sum() > 3
    fwd = (parts[car, 0] - 5.0) * math.cos(0.3) + (parts[car, 1] - 1.0) * math.sin(0.3)
    # nose up: a part's bottom rises by sin(pitch) of its distance ahead (and its height tips back)
    dz = tilted[car, 2] - parts[car, 2]
    np.testing.assert_allclose(dz, fwd * math.sin(0.1) + (parts[car, 2] - 2.0) * (math.cos(0.1) - 1.0), atol=1e-9)
    np.testing.assert_allclose(tilted[~car, :7], parts[~car], atol=1e-12)  # the pedestrian stays upright
    assert np.all(tilted[car, 7] == 0.1) and np.all(tilted[~car, 7] == 0.0)


def _ground_depth_along_rays(ground: Ground, pos: np.ndarray, rot: np.ndarray, renderer: CameraRenderer,
                             pixels: np.ndarray, step: float = 0.5, far: float = 200.0) -> np.ndarray:
    """Planar depth [m] where the rays through pixel centres (u, v) first meet the true ground
    (marched in ``step`` [m], then bisected); inf where they do not within ``far`` [m]."""
    u = (pixels[:, 0] + 0.5 - renderer.cx) / renderer.fx
    v = -(pixels[:, 1] + 0.5 - renderer.cy) / renderer.fy
    rays = rot[:, 0][None] + u[:, None] * rot[:, 1][None] + v[:, None] * rot[:, 2][None]  # planar depth 1

    def below(t: np.ndarray) -> np.ndarray:
        p = pos[None] + t[:, None] * rays
        return p[:, 2] < ground.height(p[:, :2])

    hit = np.full(len(pixels), np.inf)
    for t in np.arange(step, far, step):
        new = np.isinf(hit) & below(np.full(len(pixels), t))
        hit[new] = t
    found = np.isfinite(hit)
    lo, hi = hit[found] - step, hit[found]
    for _ in range(40):
        mid = 0.5 * (lo + hi)
        p = pos[None] + mid[:, None] * rays[found]
        under = p[:, 2] < ground.height(p[:, :2])
        hi, lo = np.where(under, mid, hi), np.where(under, lo, mid)
    hit[found] = 0.5 * (lo + hi)
    return hit


def test_rendered_ground_on_a_hill_has_the_right_depth():
    ground = Ground((Hill((60.0, 10.0), 120.0, 6.0),))
    mb = MeshBuilder()
    add_ground_grid(mb, half=200.0)
    scene = PreparedScene(drape(mb.build(), ground))
    cam = CameraRenderer(scene, 320, 160, 60.0, appearance="flat")
    ego = EgoVehicle(EgoState(-10.0, 0.0, 0.0, 0.0), EgoParams(), ground)  # at the foot, looking uphill
    s = ego.state
    kin = EgoKinematics(s.x, s.y, s.z, s.yaw, pitch=s.pitch, roll=s.roll)
    mount = Mount(1.3, 0.0, 2.3)
    out = cam.render_mounts(kin, [mount])
    pos, rot = sensor_world_pose(s.x, s.y, s.z, s.yaw, mount, s.pitch, s.roll)
    vv, uu = np.nonzero(out.semantic[0] == Tag.ROAD)
    pix = np.column_stack([uu, vv])
    expected = _ground_depth_along_rays(ground, pos, rot, cam, pix)
    got = out.depth[0][vv, uu]
    near = expected < 100.0
    assert near.sum() > 5000
    # each rendered road point lies on the ground (within the draped surface's sag) ...
    u = (pix[:, 0] + 0.5 - cam.cx) / cam.fx
    v = -(pix[:, 1] + 0.5 - cam.cy) / cam.fy
    pts = pos[None] + got[:, None].astype(np.float64) * (rot[:, 0][None] + u[:, None] * rot[:, 1][None]
                                                           + v[:, None] * rot[:, 2][None])
    np.testing.assert_allclose(pts[near, 2], ground.height(pts[near, :2]), atol=SURFACE_SAG + 1e-3)
    # ... so its depth is the true ground's, to about sag / camera height (2.3 m), but where a ray grazes
    rel = np.abs(got[near] - expected[near]) / expected[near]
    assert np.median(rel) < SURFACE_SAG / 2.3 and np.quantile(rel, 0.999) < 5e-3
    # the ground point below the camera's axis, 20 rows down the centre column
    centre = (pix[:, 0] == 160) & (pix[:, 1] == 100)
    assert got[centre][0] == pytest.approx(expected[centre][0], rel=2e-3)


def test_drape_follows_the_ground_and_lifts_markings():
    ground = Ground((Hill((0.0, 0.0), 100.0, 5.0),))
    mb = MeshBuilder()
    mb.add_polygon(np.array([[-150.0, -150.0], [150.0, -150.0], [150.0, 150.0], [-150.0, 150.0]]), 0.0, Tag.ROAD,
                   (80, 80, 80))
    mb.add_polygon(np.array([[-40.0, -0.1], [40.0, -0.1], [40.0, 0.1], [-40.0, 0.1]]), 0.0, Tag.ROADLINE,
                   (250, 250, 250), 1)
    m = drape(mb.build(), ground)
    v = m.vertices[m.faces].astype(np.float64)
    lift = np.where(m.layer > 0, DECAL_LIFT, 0.0)[:, None]
    np.testing.assert_allclose(v[:, :, 2], ground.height(v[:, :, :2]) + lift, atol=1e-5)
    kappa = ground.curvature_bound(v[:, :, :2].min(axis=1), v[:, :, :2].max(axis=1))
    edges = np.linalg.norm(v[:, [1, 2, 0], :2] - v[:, :, :2], axis=2).max(axis=1)
    assert np.all(edges <= surface_edge(kappa, SURFACE_SAG) + 1e-3)
    assert np.isinf(surface_edge(kappa, SURFACE_SAG)).any()  # faces beyond the hill stay whole
    # the chord between vertices stays within the sag of the ground (face centroids)
    cen = v.mean(axis=1)
    road = m.layer == 0
    assert np.max(np.abs(cen[road, 2] - ground.height(cen[road, :2]))) <= SURFACE_SAG


def test_hilly_town_stands_on_its_ground():
    from letfuser_bench.envs.world.town import make_town

    town = make_town("town06")
    g = town.ground
    objs = town.scenery.objects
    bld = [o for o in objs if o.kind == "building"]
    assert any(o.z0 > 1.0 for o in bld)  # some stand on a hill
    for o in bld[::7]:
        assert o.z0 <= float(g.height(np.array(o.center))) + 0.15 + 1e-6  # never floating above the ground
    road = town.mesh.semantic == Tag.ROAD
    v = town.mesh.vertices[town.mesh.faces[road]].reshape(-1, 3).astype(np.float64)
    np.testing.assert_allclose(v[:, 2], g.height(v[:, :2]), atol=1e-4)
    assert v[:, 2].max() > 5.0


def test_flat_towns_keep_their_mesh_and_level_boxes():
    from letfuser_bench.envs.simulation import World
    from letfuser_bench.envs.world.town import make_town

    town = make_town("town05")
    assert town.ground.flat
    z = np.unique(town.mesh.vertices[:, 2].astype(np.float64))
    low = z[z < 0.2]  # terrain, road, markings, kerbs and sidewalks: the plane's three levels only
    assert np.all(np.min(np.abs(low[:, None] - np.array([-0.05, 0.0, KERB_HEIGHT])[None]), axis=1) < 1e-6)
    w = World(town, seed=3)
    lane = int(np.argmax(town.lanes.length))
    p = town.lanes.polyline(lane)
    w.reset(EgoState(float(p[2, 0]), float(p[2, 1]), math.atan2(p[3, 1] - p[2, 1], p[3, 0] - p[2, 0]), 0.0))
    b = w.boxes(include_ego=True)
    assert not np.any(b.pitch) and not np.any(b.roll)
