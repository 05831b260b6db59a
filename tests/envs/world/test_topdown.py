"""Top-down pictures for debugging and videos."""
from __future__ import annotations

import numpy as np

from letfuser_bench.envs.actors.ego import EgoState
from letfuser_bench.envs.simulation import World
from letfuser_bench.envs.world.topdown import TopDownRenderer


def test_topdown_shows_lights_actors_and_the_ego() -> None:
    w = World("town05", seed=0)
    j = next(j for j in w.town.graph.junctions if j.name == "J2_2")
    w.reset(EgoState(float(j.pos[0]) - 1.75, float(j.pos[1]) + 30.0, -np.pi / 2, 0.0))
    td = TopDownRenderer(w.town, 4.0)
    img = td.render(w.ego.state.position, (400, 400), w.boxes(), w.traffic.lights.lane_state,
                    (w.ego.state.x, w.ego.state.y, w.ego.state.yaw, 4.9, 2.1))
    assert img.shape == (400, 400, 3) and img.dtype == np.uint8
    colors = {tuple(c) for c in img.reshape(-1, 3)[::7]}
    assert (0, 200, 255) in colors  # the ego
    assert (230, 30, 30) in colors or (40, 220, 40) in colors  # a light bar
    assert len(colors) > 50
