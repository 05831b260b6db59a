"""DAgger for LeTFuser: ``python -m letfuser_bench.dagger``.

    python -m letfuser_bench.dagger --out DIR [--data EXPERT_DATA] [--rounds N] [--beta B] [--beta-decay D]
        [--routes train|SET,...] [--val-routes town05_val] [--epochs-per-round E] [--workers N]
        [--init WEIGHTS] [--scenario 1WN,1WA] [--val-scenario 1WN] [--max-routes N] [--val-max-routes N]
        [--seed S] [--train-args "--lr 4e-4 --epoch-frames 3000 --val-frames 600"]

Per round the current network drives the data route sets (with probability β per 1 s segment the
expert's control is applied; β decays by ``--beta-decay`` per round), every frame it reaches is
recorded in ``collect``'s layout and labelled with the expert's exact continuation from that
state, the frames of all rounds are aggregated with the expert data set, the network is retrained
from the previous round's weights, and its closed-loop DS is measured on the validation routes.
:mod:`letfuser_bench.training.dagger_loop` describes the steps, the output folder and the log;
:mod:`letfuser_bench.training.dagger_frames` the frames and labels. Evaluation route sets
(``town05_short``, ``town05_long``, ``smoke``) are refused for both ``--routes`` and
``--val-routes``. A killed run continues when started again with the same flags. Bad input exits
2 with one line naming the problem.
"""
from __future__ import annotations

import argparse
import contextlib
import io
import math
import os
import shlex
import sys
from pathlib import Path

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

__all__ = ["main", "parse_args", "RESERVED_TRAIN_FLAGS"]

RESERVED_TRAIN_FLAGS = ("--data", "--out", "--epochs", "--init", "--resume", "--reset-best", "--config",
                        "--model-options", "--no-speed-input")
"""``train`` flags DAgger sets itself (the network's config comes from ``--init``), refused in ``--train-args``."""


def _number(flag: str, text: str, kind: type, lo: float, hi: float = math.inf) -> float | int:
    """``kind(text)`` within [lo, hi], or a ValueError naming the flag and the range."""
    try:
        value = kind(text)
    except ValueError:
        value = None
    if value is None or not (lo <= value <= hi):  # NaN fails too
        span = f">= {lo:g}" if hi == math.inf else f"in [{lo:g}, {hi:g}]"
        raise ValueError(f"{flag} {text!r}: give {'an integer' if kind is int else 'a number'} {span}")
    return value


def _scenarios(flag: str, text: str) -> tuple[str, ...]:
    out = tuple(s for s in text.split(",") if s)
    bad = [s for s in out if s not in ("1WN", "1WA")]
    if bad or not out:
        raise ValueError(f"{flag} {text!r}: give a comma list of 1WN, 1WA")
    return out


def _route_files(flag: str, text: str) -> tuple[str, ...]:
    """Route files of a comma list (``train``: every training town's set), none an evaluation set."""
    from letfuser_bench.envs.world.town import TRAIN_TOWNS
    from letfuser_bench.routes import RouteFileError, resolve_route_file
    from letfuser_bench.training.split import route_file_split

    names = [f"train_{t}" for t in TRAIN_TOWNS] if text == "train" else [x for x in text.split(",") if x]
    if not names:
        raise ValueError(f"{flag} {text!r}: give route sets, e.g. train or town05_val")
    files = []
    for name in names:
        try:
            path = resolve_route_file(name)
            split, why = route_file_split(path)
        except RouteFileError as exc:  # its message names the flag as --routes
            raise ValueError(str(exc).replace("--routes", flag, 1)) from None
        if split == "eval":
            raise ValueError(f"{flag} {name}: {why}, whose routes never reach DAgger data or validation; give "
                             f"training sets or town05_val")
        files.append(str(path))
    return tuple(files)


def _train_args(text: str) -> tuple[str, ...]:
    """``--train-args`` split as a shell would, with the flags DAgger sets refused and the rest checked
    by ``train``'s own parser."""
    from letfuser_bench.train import parse_args as train_parse

    try:
        args = tuple(shlex.split(text))
    except ValueError as exc:
        raise ValueError(f"--train-args {text!r}: {exc}") from None
    reserved = [a for a in args if a.split("=", 1)[0] in RESERVED_TRAIN_FLAGS]
    if reserved:
        raise ValueError(f"--train-args: {reserved[0]} is set by DAgger itself (the network comes from --init, "
                         f"the epochs from --epochs-per-round); leave it out")
    try:
        with contextlib.redirect_stderr(io.StringIO()):  # argparse's usage lines: the one line below says it
            train_parse(["--data", ".", *args])
    except SystemExit:
        raise ValueError(f"--train-args {text!r}: not flags of python -m letfuser_bench.train") from None
    except ValueError as exc:
        raise ValueError(f"--train-args: {exc}") from None
    return args


def parse_args(argv: list[str] | None):
    """The command line as :class:`~letfuser_bench.training.dagger_loop.DaggerOptions`; a ValueError
    naming the bad flag and its fix."""
    from letfuser_bench.agents.letfuser.agent import load_agent_settings
    from letfuser_bench.agents.letfuser.weights import WeightsError, read_weights_config
    from letfuser_bench.training.dagger_loop import DaggerOptions

    ap = argparse.ArgumentParser(prog="python -m letfuser_bench.dagger", description=__doc__.splitlines()[0])
    ap.add_argument("--out", required=True, help="the DAgger folder (rounds, aggregated data, log)")
    ap.add_argument("--data", default=None, help="the expert data set (python -m letfuser_bench.collect) to aggregate")
    ap.add_argument("--rounds", default="1")
    ap.add_argument("--beta", default="0.5", help="round 1's share of 1 s segments driven by the expert, in [0, 1]")
    ap.add_argument("--beta-decay", default="0.5", help="β of round r = beta · decay^(r-1), decay in [0, 1]")
    ap.add_argument("--routes", default="train", help="route sets the network drives for data: train (every "
                    "training town) or a comma list (e.g. town05_val, train_town02, a file)")
    ap.add_argument("--val-routes", default="town05_val", help="route set of the closed-loop validation")
    ap.add_argument("--epochs-per-round", default="1")
    ap.add_argument("--workers", default="1", help="parallel route drives")
    ap.add_argument("--init", default=None, help="weights of the network that drives round 1 "
                    "(default: the shipped lite weights)")
    ap.add_argument("--scenario", default="1WN,1WA", help="scenarios of the data drives")
    ap.add_argument("--val-scenario", default="1WN", help="scenarios of the closed-loop validation")
    ap.add_argument("--max-routes", default="0", help="at most this many routes per data route set (0 = all)")
    ap.add_argument("--val-max-routes", default="0", help="at most this many validation routes (0 = all)")
    ap.add_argument("--seed", default="0", help="run seed of the drives")
    ap.add_argument("--train-args", default="", help="extra flags of python -m letfuser_bench.train, one string")
    args = ap.parse_args(argv)
    rounds = _number("--rounds", args.rounds, int, 1)
    beta = _number("--beta", args.beta, float, 0.0, 1.0)
    decay = _number("--beta-decay", args.beta_decay, float, 0.0, 1.0)
    epochs = _number("--epochs-per-round", args.epochs_per_round, int, 1)
    workers = _number("--workers", args.workers, int, 1)
    max_routes = _number("--max-routes", args.max_routes, int, 0)
    val_max = _number("--val-max-routes", args.val_max_routes, int, 0)
    seed = _number("--seed", args.seed, int, 0)
    scenarios = _scenarios("--scenario", args.scenario)
    val_scenarios = _scenarios("--val-scenario", args.val_scenario)
    routes = _route_files("--routes", args.routes)
    if "," in args.val_routes or args.val_routes == "train":
        raise ValueError(f"--val-routes {args.val_routes!r}: give one route set, e.g. town05_val")
    val_routes = _route_files("--val-routes", args.val_routes)[0]
    if args.data is not None and not Path(args.data).is_dir():
        raise ValueError(f"--data {args.data}: no such folder (give the folder python -m letfuser_bench.collect wrote)")
    init = args.init or load_agent_settings("")["weights"]
    try:
        read_weights_config(init)
    except WeightsError as exc:
        raise ValueError(f"--init: {exc}") from None
    train_args = _train_args(args.train_args)
    return DaggerOptions(rounds=rounds, beta=beta, beta_decay=decay, routes=routes, val_routes=val_routes,
                         data=str(Path(args.data).resolve()) if args.data else None, out=args.out,
                         epochs_per_round=epochs, workers=workers, seed=seed, init=str(Path(init).resolve()),
                         scenarios=scenarios, val_scenarios=val_scenarios, max_routes=max_routes,
                         val_max_routes=val_max, train_args=train_args)


def main(argv: list[str] | None = None) -> int:
    from letfuser_bench.training.dagger_loop import DaggerError, OptionsMismatch, run_dagger

    try:
        options = parse_args(argv)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    try:
        rounds = run_dagger(options)
    except OptionsMismatch as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except DaggerError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 1
    last = rounds[-1] if rounds else {}
    print(f"{len(rounds)} round(s) in {options.out}; last: {last.get('frames_added')} frames added, closed-loop "
          + ", ".join(f"{s} DS {v['DS']:.1f}" for s, v in last.get("closed_loop", {}).items())
          + f"; log: {Path(options.out) / 'dagger_log.md'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
