"""The leaderboard's command line on ``python -m letfuser_bench.run``: its flags, the
``run_evaluation.sh`` variables, route subsets by id, and what is refused or ignored."""
from __future__ import annotations

from pathlib import Path

import pytest

from letfuser_bench.run import BadInput, main, parse_args, select_routes


def _main(capsys: pytest.CaptureFixture[str], *args: str) -> tuple[int, str]:
    capsys.readouterr()
    try:
        status = main([*args, "--quiet"])
    except SystemExit as e:
        status = int(e.code)
    return status, capsys.readouterr().err


def test_checkpoint_is_results_and_resume_takes_a_value() -> None:
    args = parse_args(["--scenario", "1WN", "--checkpoint", "out.json", "--resume=True"], environ={})
    assert args.results == "out.json" and args.resume is True
    assert parse_args(["--scenario", "1WN", "--resume=False"], environ={}).resume is False
    assert parse_args(["--scenario", "1WN", "--resume"], environ={}).resume is True
    assert parse_args(["--scenario", "1WN"], environ={}).resume is False
    with pytest.raises(BadInput, match="True or False"):
        parse_args(["--scenario", "1WN", "--resume=maybe"], environ={})


def test_run_evaluation_variables_stand_in_for_absent_flags() -> None:
    env = {"ROUTES": "smoke", "TEAM_AGENT": "expert", "TEAM_CONFIG": "cfg.json", "CHECKPOINT_ENDPOINT": "cp.json",
           "CHALLENGE_TRACK_CODENAME": "SENSORS", "REPETITIONS": "3", "RESUME": "1", "DEBUG_CHALLENGE": "1",
           "RECORD_PATH": ""}
    args = parse_args(["--scenario", "1WA"], environ=env)
    assert (args.routes, args.agent, args.agent_config, args.results, args.track, args.repetitions, args.resume,
            args.debug, args.record) == ("smoke", "expert", "cfg.json", "cp.json", "SENSORS", "3", True, 1, None)
    flags = parse_args(["--scenario", "1WA", "--routes", "long", "--agent", "blind"], environ=env)
    assert (flags.routes, flags.agent) == ("long", "blind"), "a flag wins over the variable"
    plain = parse_args(["--scenario", "1WA"], environ={})
    assert (plain.routes, plain.agent, plain.results, plain.repetitions, plain.debug) == ("short", "letfuser", None,
                                                                                            "1", 0)


def test_carla_server_flags_are_ignored_with_a_note(capsys: pytest.CaptureFixture[str]) -> None:
    args = parse_args(["--scenario", "1WN", "--host", "localhost", "--port=2000", "--trafficManagerPort", "8000",
                       "--scenarios", "all_towns_traffic_scenarios_public.json"], environ={})
    err = capsys.readouterr().err
    assert args.scenario == "1WN"
    assert all(f"note: {flag} ignored" in err for flag in ("--host", "--port", "--trafficManagerPort", "--scenarios"))


def test_routes_subset_takes_route_ids_as_the_leaderboard_does() -> None:
    ids = ["10", "11", "12", "20", "alpha"]
    assert select_routes("11-12,alpha", "id", ids) == [1, 2, 4]
    assert select_routes("20", "id", ids) == [3]
    assert select_routes("1-2", "position", ids) == [1, 2]
    assert select_routes(None, "id", ids) == [0, 1, 2, 3, 4]
    with pytest.raises(BadInput, match="route id 13 is not in the file"):
        select_routes("10-13", "id", ids)
    with pytest.raises(BadInput, match="route id 'beta' is not in the file"):
        select_routes("beta", "id", ids)
    with pytest.raises(BadInput, match="is not in the file"):
        select_routes("0-999999999999", "id", ids)  # bounded work: no list of a trillion ids


@pytest.mark.parametrize("args, needle", [
    (["--track", "MAP"], "no MAP track"),
    (["--track", "DRIVING"], "valid tracks"),
    (["--debug", "x"], "--debug"),
    (["--routes-subset", "77"], "route id '77'"),
])
def test_leaderboard_flag_values_exit_2_with_one_line(args: list[str], needle: str, tmp_path: Path,
                                                      capsys: pytest.CaptureFixture[str]) -> None:
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", *args, "--results",
                        str(tmp_path / "x.json"))
    lines = [line for line in err.strip().splitlines() if line.strip()]
    assert status == 2 and len(lines) == 1 and needle in lines[0], err
    assert not (tmp_path / "x.json").exists()


def test_an_agent_asking_for_the_map_track_exits_2_on_the_terminal(tmp_path: Path,
                                                                   capsys: pytest.CaptureFixture[str]) -> None:
    """The leaderboard's dummy agent asks for Track.MAP: one line names it, exit status 2."""
    agent = Path(__file__).resolve().parent / "leaderboard_agents" / "map_track_agent.py"
    status, err = _main(capsys, "--scenario", "1WN", "--routes", "smoke", "--routes-subset", "0", "--agent",
                        str(agent), "--results", str(tmp_path / "x.json"))
    lines = [line for line in err.strip().splitlines() if line.strip()]
    assert status == 2 and len(lines) == 1 and "MAP" in lines[0], err
