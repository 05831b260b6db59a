"""Lit-lamp classes: labels from the rendered lamps, their Dice loss, and ``train --lamp-classes``."""
from __future__ import annotations

import json
import types
from pathlib import Path

import numpy as np
import pytest
import torch

from envs.sensors.lighting import Lighting
from envs.sensors.renderer import CameraRenderer, PreparedScene
from envs.sensors.testing_scene import add_ground_grid
from envs.world.geometry import MeshBuilder
from envs.world.scenery import LightHead, Scenery
from envs.world.semantics import Tag
from envs.world.signals import LightState
from letfuser_bench.lamps import LAMP_CLASSES, TRAFFIC_LIGHT, lamp_dice_scores, lamp_labels, lamp_loss

_COLOUR_OF = {LightState.RED: "red", LightState.YELLOW: "yellow", LightState.GREEN: "green"}
_LIGHTINGS = {
    "default": Lighting(),
    # the lamp's face in the shade, the dimmest a route draws (ambient 0.3, a cool tint)
    "shade": Lighting(sun_azimuth=0.0, sun_elevation=15.0, ambient=0.3, diffuse=0.45, tint=(0.92, 1.0, 1.08)),
    # full sun on the face, the brightest (an unlit lamp is then brighter than a lit one in the shade)
    "sun": Lighting(sun_azimuth=180.0, sun_elevation=15.0, ambient=0.55, diffuse=0.7, tint=(1.08, 1.0, 0.92)),
    "fog": Lighting(ambient=0.3, fog_distance=150.0, fog_max=0.4),
}


@pytest.fixture(scope="module")
def camera() -> CameraRenderer:
    """The LeTFuser camera model (320x160, fov 60) over flat ground."""
    mb = MeshBuilder()
    add_ground_grid(mb)
    return CameraRenderer(PreparedScene(mb.build()), 320, 160, 60.0)


def _render_head(camera: CameraRenderer, distance: float, state: LightState, lighting: Lighting):
    """RGB and tags of a camera 1.6 m up looking along +x at a low signal head ``distance`` [m] ahead."""
    head = LightHead(0, 0, np.array([[distance, 0.0, 3.28 - 0.3 * k] for k in range(3)]), np.pi)
    boxes = Scenery.light_boxes(types.SimpleNamespace(light_heads=[head]), np.array([int(state)]))
    rot = np.column_stack([[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]])[None]  # forward, right, up
    out = camera.render(np.array([[0.0, 0.0, 1.6]]), rot, boxes, lighting)
    return out.rgb(0), out.semantic[0]


@pytest.mark.parametrize("lighting", sorted(_LIGHTINGS))
@pytest.mark.parametrize("distance", [8.0, 30.0])
def test_rendered_lit_lamp_is_labelled_by_its_colour_under_any_lighting(camera: CameraRenderer, lighting: str,
                                                                        distance: float) -> None:
    for state, colour in _COLOUR_OF.items():
        rgb, sem = _render_head(camera, distance, state, _LIGHTINGS[lighting])
        labels = lamp_labels(sem, rgb)
        found = {c: int((labels == k).sum()) for c, k in LAMP_CLASSES.items()}
        assert all(n == 0 for c, n in found.items() if c != colour), (state, found)  # never a wrong colour
        if lighting == "fog" and distance > 10.0:
            continue  # thick fog at 30 m washes the colour out: the lamp may keep its traffic-light tag
        # the lit lamp (a third of the head's face) is found; the unlit two and the housing are not
        assert found[colour] >= 0.2 * int((sem == TRAFFIC_LIGHT).sum()) > 0, (state, found)
        assert ((labels == sem) | (sem == TRAFFIC_LIGHT)).all()  # only traffic-light pixels change


def test_lamp_labels_leave_other_classes_and_dark_lamps() -> None:
    sem = np.full((4, 6), int(Tag.ROAD), np.uint8)
    rgb = np.zeros((4, 6, 3), np.uint8)
    sem[0, 0], rgb[0, 0] = int(Tag.TRAFFIC_SIGN), (200, 20, 20)  # a stop sign is red but no lamp
    sem[1, 0], rgb[1, 0] = TRAFFIC_LIGHT, (255, 40, 30)  # lit red
    sem[1, 1], rgb[1, 1] = TRAFFIC_LIGHT, (75, 19, 19)  # unlit red in full sun
    sem[1, 2], rgb[1, 2] = TRAFFIC_LIGHT, (40, 255, 80)  # lit green
    sem[1, 3], rgb[1, 3] = TRAFFIC_LIGHT, (255, 200, 0)  # lit yellow
    sem[1, 4], rgb[1, 4] = TRAFFIC_LIGHT, (44, 44, 44)  # housing
    sem[1, 5], rgb[1, 5] = TRAFFIC_LIGHT, (12, 2, 1)  # too dark to judge
    out = lamp_labels(sem, rgb)
    assert out[0, 0] == Tag.TRAFFIC_SIGN and out.dtype == sem.dtype
    assert out[1].tolist() == [LAMP_CLASSES["red"], TRAFFIC_LIGHT, LAMP_CLASSES["green"], LAMP_CLASSES["yellow"],
                               TRAFFIC_LIGHT, TRAFFIC_LIGHT]
    assert sem[1, 0] == TRAFFIC_LIGHT  # the input is not modified
    with pytest.raises(ValueError, match="differ in size"):
        lamp_labels(sem, rgb[:3])


def test_lamp_loss_rewards_the_right_colour_and_revives_a_saturated_channel() -> None:
    labels = torch.full((2, 8, 8), int(Tag.ROAD))
    labels[0, 2:4, 2:4] = LAMP_CLASSES["red"]
    labels[1, 5:7, 1:3] = LAMP_CLASSES["green"]
    right = torch.zeros(2, 23, 8, 8)
    right.scatter_(1, labels.unsqueeze(1), 1.0)
    swapped = right.clone()
    red, green = LAMP_CLASSES["red"], LAMP_CLASSES["green"]
    swapped[:, [red, green]] = right[:, [green, red]]
    scores = lamp_dice_scores(right, labels)
    assert scores[0] > 0.99 and scores[2] > 0.99 and scores[1] == pytest.approx(1.0)  # yellow absent, none predicted
    assert float(lamp_loss(right, labels)) < 0.01
    assert float(lamp_loss(swapped, labels)) > 10.0
    # every score at 1e-4, as a channel the network has never had to predict: the logit of a
    # lamp pixel still gets a pull of about 1 / (3 colours x its colour's 4 pixels)
    logits = torch.full((2, 23, 8, 8), -9.2, requires_grad=True)
    lamp_loss(logits.sigmoid(), labels).backward()
    grad = logits.grad
    assert float(grad[0, red, 2:4, 2:4].max()) < -0.07 and float(grad[1, green, 5:7, 1:3].max()) < -0.07
    dice_only = torch.full((2, 23, 8, 8), -9.2, requires_grad=True)
    (1.0 - lamp_dice_scores(dice_only.sigmoid(), labels)).mean().backward()
    assert float(dice_only.grad[0, red, 2:4, 2:4].abs().max()) < 1e-3 * float(grad[0, red, 2:4, 2:4].abs().min())
    touched = grad.abs().sum(dim=(0, 2, 3)) > 0
    assert touched.nonzero().flatten().tolist() == sorted(LAMP_CLASSES.values())  # only the lamp channels


def test_dataset_relabels_lamps_only_when_asked(tmp_path: Path) -> None:
    import cv2

    from letfuser_bench.dataset import LeTFuserDataset

    d = tmp_path / "town01_1WN_route0"
    for sub in ("rgb", "depth", "semantics", "measurements"):
        (d / sub).mkdir(parents=True)
    (d / "done").write_text(json.dumps({"status": "completed"}))
    rgb = np.zeros((160, 768, 3), np.uint8)
    sem = np.full((160, 768), int(Tag.ROAD), np.uint8)
    sem[10:13, 400:403], rgb[10:13, 400:403] = TRAFFIC_LIGHT, (220, 30, 20)
    for k in range(4):
        cv2.imwrite(str(d / "rgb" / f"{k:04d}.png"), rgb[:, :, ::-1])
        cv2.imwrite(str(d / "depth" / f"{k:04d}.png"), np.zeros((160, 768, 3), np.uint8))
        cv2.imwrite(str(d / "semantics" / f"{k:04d}.png"), sem)
        m = {"x": float(k), "y": 0.0, "theta": 0.0, "speed": 2.0, "x_command": 50.0, "y_command": 0.0,
             "command": 4, "steer": 0.0, "throttle": 0.5, "brake": 0.0}
        (d / "measurements" / f"{k:04d}.json").write_text(json.dumps(m))
    plain, lamps = LeTFuserDataset([d]), LeTFuserDataset([d], lamp_classes=True)
    assert int((plain[0]["semantics"] == TRAFFIC_LIGHT).sum()) == 9
    relabelled = lamps[0]["semantics"]
    assert int((relabelled == LAMP_CLASSES["red"]).sum()) == 9 and not (relabelled == TRAFFIC_LIGHT).any()
