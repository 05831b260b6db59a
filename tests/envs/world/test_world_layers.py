"""envs.world stands below envs.actors: nothing in world imports actors; make_town is exported."""
from __future__ import annotations

import subprocess
import sys

import letfuser_bench.envs.actors.collision as actors_collision
import letfuser_bench.envs.world.footprints as footprints


def test_world_does_not_import_actors() -> None:
    code = ("import sys, letfuser_bench.envs.world.scenery, letfuser_bench.envs.world.routing, "
            "letfuser_bench.envs.world.town; "
            "print(sorted(m for m in sys.modules if m.startswith('letfuser_bench.envs.actors')))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_collision_types_are_re_exported_from_their_world_home() -> None:
    for name in actors_collision.__all__:
        assert getattr(actors_collision, name) is getattr(footprints, name)


def test_make_town_is_exported_by_envs_world() -> None:
    from letfuser_bench.envs.world import Town, make_town
    from letfuser_bench.envs.world import town as town_module

    assert make_town is town_module.make_town and Town is town_module.Town
    assert make_town("town05").name == "town05"


def test_light_world_modules_do_not_build_the_network() -> None:
    code = ("import sys, letfuser_bench.envs.world.commands, letfuser_bench.envs.world.semantics; "
            "print('letfuser_bench.envs.world.network' in sys.modules)")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"
