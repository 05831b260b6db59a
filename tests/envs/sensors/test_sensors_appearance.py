"""The detailed look: shaped actors, textures, shadows, lit lamps, weather, anti-aliasing."""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from letfuser_bench.envs.sensors.lighting import Lighting
from letfuser_bench.envs.sensors.renderer import CameraRenderer, PreparedScene
from letfuser_bench.envs.sensors.shapes import BODY_NAMES, shaped_boxes, vehicle_body
from letfuser_bench.envs.sensors.testing_scene import add_ground_grid, make_test_town
from letfuser_bench.envs.sensors.weather import WEATHER_NAMES, WEATHER_PRESETS, UnknownWeatherError, weather_lighting
from letfuser_bench.envs.world.geometry import (
    SHAPE_FLAT_ONLY,
    SHAPE_PEDESTRIAN,
    SHAPE_VEHICLE,
    BoxSet,
    MeshBuilder,
)
from letfuser_bench.envs.world.semantics import Tag

W, H, FOV = 320, 160, 60.0
RED = (220, 30, 30)
NO_SHADOW = Lighting(shadow=0.0)


def one_box(x, y, z0, length, width, height, yaw, tag, color, shape=0, variant=0, phase=0.0, full_height=0.0):
    return BoxSet(np.array([[x, y]], float), np.array([z0], float), np.array([length], float),
                  np.array([width], float), np.array([height], float), np.array([yaw], float),
                  np.array([tag], np.uint8), np.array([color], np.uint8), shape=np.array([shape], np.uint8),
                  variant=np.array([variant], np.uint32), phase=np.array([phase]),
                  full_height=np.array([full_height]))


def look_at(cam, target):
    """(1, 3) position, (1, 3, 3) world-from-camera rotation looking from cam to target (level up)."""
    f = np.asarray(target, float) - np.asarray(cam, float)
    f /= np.linalg.norm(f)
    r = np.cross(f, [0.0, 0.0, -1.0])  # CARLA frame: right = forward x down (y south, z up)
    r /= np.linalg.norm(r)
    u = np.cross(f, r)
    return np.array([cam], float), np.stack([f, r, u], axis=1)[None]


@pytest.fixture(scope="module")
def ground():
    mb = MeshBuilder()
    add_ground_grid(mb)
    return PreparedScene(mb.build())


def render(scene, cam, target, boxes, lighting=NO_SHADOW, **kw):
    pos, rot = look_at(cam, target)
    return CameraRenderer(scene, W, H, FOV, **kw).render(pos, rot, boxes, lighting)


def test_vehicle_is_drawn_with_glass_above_the_hood(ground):
    """Seen from the front, the centre column shows dark glass over a body-coloured hood."""
    sedan = one_box(0.0, 0.0, 0.0, 4.7, 1.85, 1.45, math.pi, Tag.VEHICLE, RED, SHAPE_VEHICLE, variant=4)
    assert vehicle_body(4.7, 1.45, 4) == "sedan"
    out = render(ground, (-9.0, 0.0, 2.2), (0.0, 0.0, 0.8), sedan)
    sem, rgb = out.semantic[0], out.rgb(0).astype(int)
    col = W // 2
    rows = np.flatnonzero(sem[:, col] == Tag.VEHICLE)
    assert rows.size > 20
    r, b = rgb[rows, col, 0], rgb[rows, col, 2]
    red = (r > 2 * b) & (r > 80)
    glass = (b >= r) & (r < 90)
    assert red.any() and glass.any()
    assert rows[glass].min() < rows[red].max(), "glass lies above body paint (the hood)"
    # the flat look draws the same envelope as one colour family (no glass)
    flat = render(ground, (-9.0, 0.0, 2.2), (0.0, 0.0, 0.8), sedan, appearance="flat").rgb(0).astype(int)
    fr = flat[rows, col]
    assert not ((fr[:, 2] >= fr[:, 0]) & (fr[:, 0] < 90)).any()


def test_vehicle_silhouette_is_not_a_box_and_wheels_are_darker(ground):
    """From the side the cabin is shorter than the body, and the wheels are the darkest parts."""
    car = one_box(0.0, 0.0, 0.0, 4.5, 1.8, 1.5, 0.0, Tag.VEHICLE, (200, 200, 200), SHAPE_VEHICLE, variant=1)
    out = render(ground, (0.0, -8.0, 1.0), (0.0, 0.0, 0.75), car)
    veh = out.semantic[0] == Tag.VEHICLE
    cols = np.flatnonzero(veh.any(axis=0))
    tops = np.array([np.flatnonzero(veh[:, c]).min() for c in cols])
    assert tops.max() - tops.min() > 8, "roof line and hood line differ: not a box"
    lum = out.rgb(0).astype(int).sum(axis=2)
    dark = veh & (lum < 0.4 * np.median(lum[veh]))
    rows = np.flatnonzero(veh.any(axis=1))
    assert dark.sum() > 30, "the tyres are much darker than the body"
    assert np.flatnonzero(dark.any(axis=1)).mean() > rows.mean(), "and sit low"


def test_pedestrian_has_a_head_narrower_than_the_shoulders(ground):
    ped = one_box(0.0, 0.0, 0.0, 0.3, 0.4, 0.8, math.pi, Tag.PEDESTRIAN, (40, 90, 200), SHAPE_PEDESTRIAN,
                  variant=3, full_height=1.8)
    out = render(ground, (-4.0, 0.0, 1.0), (0.0, 0.0, 1.0), ped)
    mask = out.semantic[0] == Tag.PEDESTRIAN
    rows = np.flatnonzero(mask.any(axis=1))
    widths = mask[rows].sum(axis=1)
    top = widths[: max(3, len(rows) // 10)]
    shoulders = widths[len(rows) // 5: len(rows) // 3]
    assert top.max() < 0.6 * shoulders.max()
    assert len(rows) > 0.9 * (1.8 / (2 * 4.0 * math.tan(math.radians(FOV / 2)) / W))  # the full 1.8 m height


def test_walk_cycle_moves_the_legs(ground):
    base = dict(x=0.0, y=0.0, z0=0.0, length=0.3, width=0.4, height=0.8, yaw=0.0, tag=Tag.PEDESTRIAN,
                color=(40, 90, 200), shape=SHAPE_PEDESTRIAN, variant=2, full_height=1.75)
    a = render(ground, (0.0, -5.0, 1.0), (0.0, 0.0, 0.9), one_box(**base, phase=0.0))
    b = render(ground, (0.0, -5.0, 1.0), (0.0, 0.0, 0.9), one_box(**base, phase=math.pi / 2))
    lower = slice(H // 2 + 5, H)
    wa = (a.semantic[0][lower] == Tag.PEDESTRIAN).any(axis=0).sum()
    wb = (b.semantic[0][lower] == Tag.PEDESTRIAN).any(axis=0).sum()
    assert wb > wa + 3, "mid-stride the legs spread along the heading"


def test_shapes_keep_the_class_tags_and_flat_only_parts_vanish():
    town = make_test_town(0)
    parts = shaped_boxes(town.boxes)
    assert set(np.unique(parts.semantic)) == set(np.unique(town.boxes.semantic[town.boxes.shape != SHAPE_FLAT_ONLY]))
    scene = PreparedScene(town.mesh)
    pos = np.array([[town.ego.x + 1.3, town.ego.y, 2.3]])
    det = CameraRenderer(scene, W, H, FOV).render(pos, np.eye(3)[None], town.boxes)
    flat = CameraRenderer(scene, W, H, FOV, appearance="flat").render(pos, np.eye(3)[None], town.boxes)
    assert set(np.unique(det.semantic)) == set(np.unique(flat.semantic))
    # static world identical in depth and tags where no actor is drawn in either look
    actor = np.isin(det.semantic, (Tag.VEHICLE, Tag.PEDESTRIAN)) | np.isin(flat.semantic, (Tag.VEHICLE, Tag.PEDESTRIAN))
    np.testing.assert_array_equal(det.depth[~actor], flat.depth[~actor])
    np.testing.assert_array_equal(det.semantic[~actor], flat.semantic[~actor])
    assert set(BODY_NAMES) == {vehicle_body(ln, ht, v) for ln, ht in ((4.6, 1.5), (3.9, 1.45), (5.2, 2.1),
                                                                      (8.5, 3.3)) for v in range(40)}


def test_textures_are_deterministic_per_seed_and_change_rgb_only():
    town = make_test_town(0)
    pos = np.array([[town.ego.x + 1.3, town.ego.y, 2.3]])
    outs = [CameraRenderer(PreparedScene(town.mesh, texture_seed=s), W, H, FOV).render(pos, np.eye(3)[None],
                                                                                        town.boxes)
            for s in (1, 1, 2)]
    np.testing.assert_array_equal(outs[0].bgra, outs[1].bgra)
    assert np.mean(np.any(outs[0].bgra != outs[2].bgra, axis=-1)) > 0.2
    np.testing.assert_array_equal(outs[0].depth, outs[2].depth)
    np.testing.assert_array_equal(outs[0].semantic, outs[2].semantic)
    road = outs[0].semantic[0] == Tag.ROAD
    assert outs[0].rgb(0)[road].std(axis=0).max() > 3.0, "asphalt has grain"


def test_shadow_darkens_the_ground_beside_an_actor_only(ground):
    sun = Lighting(sun_azimuth=0.0, sun_elevation=40.0, shadow=0.7)  # light from +x: shadow towards -x
    van = one_box(0.0, 0.0, 0.0, 2.0, 2.0, 2.5, 0.0, Tag.STATIC, (150, 150, 150))
    cam, target = (-6.0, -6.0, 6.0), (-2.0, 0.0, 0.0)
    with_box = render(ground, cam, target, van, sun)
    without = render(ground, cam, target, None, sun)
    road = (with_box.semantic[0] == Tag.ROAD) & (without.semantic[0] == Tag.ROAD)
    lum_a = with_box.rgb(0).astype(int).sum(axis=2)
    lum_b = without.rgb(0).astype(int).sum(axis=2)
    darker = road & (lum_a < 0.8 * lum_b)
    assert darker.sum() > 200
    # elsewhere the ground keeps its brightness (up to the grain: textures are evaluated per pixel pair)
    assert not np.any(road & (lum_a > 1.25 * lum_b))
    np.testing.assert_array_equal(with_box.depth[0][road], without.depth[0][road])
    # no shadow in the flat look, nor without sun shadows
    flat = render(ground, cam, target, van, sun, appearance="flat").rgb(0)
    np.testing.assert_array_equal(flat[road], render(ground, cam, target, None, sun, appearance="flat").rgb(0)[road])


def test_buildings_cast_ground_shadows():
    mb = MeshBuilder()
    add_ground_grid(mb)
    mb.add_box(0.0, 0.0, 0.0, 10.0, 10.0, 20.0, 0.0, Tag.BUILDING, (160, 150, 140))
    scene = PreparedScene(mb.build())
    cam, target = (-20.0, -25.0, 8.0), (-12.0, 0.0, 0.0)
    lit = dataclasses.replace(Lighting(sun_azimuth=0.0, sun_elevation=45.0), shadow=0.7)
    a = render(scene, cam, target, None, lit)
    b = render(scene, cam, target, None, dataclasses.replace(lit, shadow=0.0))
    road = a.semantic[0] == Tag.ROAD
    ratio = a.rgb(0).astype(float).sum(axis=2)[road] / np.maximum(1.0, b.rgb(0).astype(float).sum(axis=2)[road])
    assert np.sum(ratio < 0.8) > 300


def test_traffic_light_lamps_are_lit(ground):
    lamp = one_box(10.0, 0.0, 1.5, 0.4, 0.4, 0.4, 0.0, Tag.TRAFFIC_LIGHT, (40, 220, 60))
    for light in (Lighting(), Lighting(ambient=0.2, diffuse=0.2)):
        out = render(ground, (0.0, 0.0, 1.7), (10.0, 0.0, 1.7), lamp, light)
        px = out.rgb(0)[out.semantic[0] == Tag.TRAFFIC_LIGHT]
        assert px.size and np.all(px == (40, 220, 60))


def test_weather_presets_are_carlas_and_change_the_look():
    assert WEATHER_PRESETS["HardRainNoon"].precipitation == 60.0
    assert WEATHER_PRESETS["HardRainNoon"].precipitation_deposits == 100.0
    assert WEATHER_PRESETS["ClearSunset"].sun_altitude_angle == 15.0
    assert WEATHER_PRESETS["CloudyNoon"].cloudiness == 80.0
    assert len(WEATHER_NAMES) == 14
    town = make_test_town(0)
    scene = PreparedScene(town.mesh)
    pos = np.array([[town.ego.x + 1.3, town.ego.y, 2.3]])
    renderer = CameraRenderer(scene, W, H, FOV)
    looks = {n: renderer.render(pos, np.eye(3)[None], town.boxes, weather_lighting(n))
             for n in ("ClearNoon", "HardRainNoon", "ClearSunset", "CloudyNoon")}
    sem = looks["ClearNoon"].semantic[0]
    sky, road = sem == Tag.SKY, sem == Tag.ROAD

    def mean(name, mask):
        return looks[name].rgb(0)[mask].astype(float).mean(axis=0)

    clear, cloudy = mean("ClearNoon", sky), mean("CloudyNoon", sky)
    assert clear[2] - clear[0] > 2 * (cloudy[2] - cloudy[0]), "clouds grey the blue sky"
    assert mean("HardRainNoon", road).sum() < mean("ClearNoon", road).sum(), "wet roads are darker"
    sunset = mean("ClearSunset", sky)
    assert sunset[0] > clear[0] + 20, "a low sun reddens the sky"
    for out in looks.values():
        np.testing.assert_array_equal(out.depth, looks["ClearNoon"].depth)
        np.testing.assert_array_equal(out.semantic, looks["ClearNoon"].semantic)
    with pytest.raises(UnknownWeatherError, match="ClearNoon, CloudyNoon"):
        weather_lighting("Sunny")


def test_antialias_softens_rgb_only():
    town = make_test_town(0)
    scene = PreparedScene(town.mesh)
    pos = np.array([[town.ego.x + 1.3, town.ego.y, 2.3]])
    a = CameraRenderer(scene, W, H, FOV).render(pos, np.eye(3)[None], town.boxes)
    b = CameraRenderer(scene, W, H, FOV, antialias=True).render(pos, np.eye(3)[None], town.boxes)
    np.testing.assert_array_equal(a.depth, b.depth)
    np.testing.assert_array_equal(a.semantic, b.semantic)
    changed = np.any(a.bgra != b.bgra, axis=-1)
    assert 0.01 < changed.mean() < 0.5


def test_unknown_appearance_is_refused(ground):
    with pytest.raises(ValueError, match="detailed, flat"):
        CameraRenderer(ground, W, H, FOV, appearance="fancy")
