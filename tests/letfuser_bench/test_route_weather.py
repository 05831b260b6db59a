"""The route XML ``weather`` attribute: parsed, carried to the renderer, bad names refused."""
from __future__ import annotations

from pathlib import Path

import pytest

from letfuser_bench.envs.sensors.weather import WEATHER_NAMES, route_lighting, weather_lighting
from letfuser_bench.routes import RouteFileError, parse_route_file

ROUTE = """<routes>
  <route id="7" town="Town05"{attr}>
    <waypoint x="10.0" y="20.0" z="0.0" pitch="0.0" roll="0.0" yaw="0.0"/>
    <waypoint x="60.0" y="20.0" z="0.0" pitch="0.0" roll="0.0" yaw="0.0"/>
  </route>
</routes>
"""


def _write(tmp_path: Path, attr: str) -> Path:
    p = tmp_path / "r.xml"
    p.write_text(ROUTE.format(attr=attr))
    return p


def test_weather_attribute_is_parsed_and_absent_means_none(tmp_path: Path) -> None:
    (defn,) = parse_route_file(_write(tmp_path, ' weather="HardRainSunset"'))
    assert defn.weather == "HardRainSunset"
    (plain,) = parse_route_file(_write(tmp_path, ""))
    assert plain.weather is None
    assert route_lighting(defn.weather, None) == weather_lighting("HardRainSunset")
    assert route_lighting(None, "random") == "random"


def test_unknown_weather_is_one_line_listing_the_presets(tmp_path: Path) -> None:
    with pytest.raises(RouteFileError) as e:
        parse_route_file(_write(tmp_path, ' weather="Sunny"'))
    msg = str(e.value)
    assert "\n" not in msg and "route 7" in msg and "'Sunny'" in msg
    assert all(name in msg for name in WEATHER_NAMES)


def test_unknown_weather_exits_2_from_the_command_line(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    from letfuser_bench.run import main

    bad = _write(tmp_path, ' weather="Sunny"')
    capsys.readouterr()
    status = main(["--scenario", "1WN", "--routes", str(bad), "--results", str(tmp_path / "x.json"), "--quiet"])
    err = [line for line in capsys.readouterr().err.splitlines() if line.strip()]
    assert status == 2 and len(err) == 1 and "ClearNoon" in err[0] and "Sunny" in err[0]
