"""Record expert driving as a training set: ``python -m letfuser_bench.collect``.

    python -m letfuser_bench.collect --towns train --scenario 1WN,1WA --out data/ [--routes ...] [--workers N]
    python -m letfuser_bench.collect ... --backend ray [--address auto|HOST:PORT]   # one Ray task per route

The privileged expert drives every route of the chosen route sets; every 10th
tick (2 Hz) the LeTFuser rig is rendered and saved in the TransFuser 2022
layout, one folder per route::

    <out>/<town>_<scenario>_route<id>[_s<seed>][_noise<percent>]/
        rgb/%04d.png          160×768 RGB strip (left | front | right)
        depth/%04d.png        160×768 depth strip, CARLA's 24-bit encoding in R, G, B
        semantics/%04d.png    160×768 CARLA tags (0..22)
        measurements/%04d.json
        done                  written last: the route is complete (a rerun skips it)

Measurement keys: ``x, y, theta`` (ego pose [m, m, rad], CARLA world frame),
``speed`` [m/s], ``target_speed`` [m/s], ``x_command, y_command`` (the next
global-plan point [m]), ``command`` (RoadOption value), ``waypoints`` (ego
positions of the next 3 saved frames in the current ego frame, x forward, y
right [m]), ``steer, throttle, brake``, ``junction``, ``vehicle_hazard``,
``light_hazard``, ``walker_hazard``, ``stop_sign_hazard``, ``light_state``
(of the light governing the ego's lane: 0 green, 1 yellow, 2 red, 3 none),
``red_light`` (1 when that light is red or yellow and within 15 m), ``angle``
(the expert's steering angle input, normalised), ``route_offset`` (signed
lateral distance of the ego from the route, right positive [m]). Lighting,
traffic density and seeds vary per route.

With ``--noise SHARE`` (e.g. 0.2) the executed steering is perturbed in short
seeded bursts covering about that share of the drive (:mod:`letfuser_bench.training.noise`);
the recorded ``steer``/``throttle``/``brake`` stay the expert's own, ``steer_noise``
is the offset applied at the frame (``steer_executed`` what the car got), and
``perturbed`` marks frames whose label horizon a burst overlaps (the loader skips
them; at 0.2 that is about 45 % of a noisy route's frames). Such routes go to folders
suffixed ``_noise<percent>``, and a non-zero ``--seed`` adds ``_s<seed>``, so
they sit beside the clean recordings.

The split (:mod:`letfuser_bench.training.split`): each route folder's ``done`` file names its
``split`` (``train``, ``val`` or ``eval``) and ``route_set``. ``town05_val.xml`` (``--towns town05``)
records validation data; the training sets training data. Evaluation route sets
(``town05_short``, ``town05_long``, ``smoke``, or any file holding one of their routes) are
refused (exit 2) unless ``--for-evaluation-analysis`` is given: their folders are then marked
``eval`` and the trainer never reads them. In town05, recordings other than evaluation analysis
run with the seed ``31 + --seed`` (``VALIDATION_SEED``), never the evaluation's seed 0.

The expert drives through THE drive loop (:func:`letfuser_bench.evaluator.run_route`);
the recorder is a callback of it (:mod:`letfuser_bench.training.collection`). This module
only parses the command line.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
import time
from collections.abc import Iterator
from pathlib import Path

os.environ.setdefault("SDL_VIDEODRIVER", "dummy")

from letfuser_bench.training.collection import (  # noqa: E402 - after the SDL setting
    SAVE_EVERY,
    CollectJob,
    collect_route,
    lateral_offset,
    route_directions,
    route_folder,
)
from letfuser_bench.training.options import CollectOptions  # noqa: E402

__all__ = ["CollectJob", "CollectOptions", "collect_route", "jobs", "lateral_offset", "main", "parse_args",
           "route_directions", "route_folder", "SAVE_EVERY"]


def _route_files(towns: str, routes: str | None) -> list[Path]:
    from letfuser_bench.envs.world.town import TOWN_NAMES, TRAIN_TOWNS
    from letfuser_bench.routes import resolve_route_file

    if routes:
        return [resolve_route_file(r) for r in routes.split(",") if r]
    names = TRAIN_TOWNS if towns == "train" else tuple(t for t in towns.split(",") if t)
    files = []
    for t in names:
        if t not in TOWN_NAMES:
            raise ValueError(f"--towns: unknown town {t!r}; valid: train or a comma list of {', '.join(TOWN_NAMES)}")
        files.append(resolve_route_file("town05_val" if t == "town05" else f"train_{t}"))
    return files


def _integer(flag: str, value: str) -> int:
    """``value`` as an int, or a ValueError that names ``flag``."""
    try:
        return int(value)
    except ValueError:
        raise ValueError(f"{flag} must be an integer, got {value!r}") from None


def parse_args(argv: list[str] | None) -> CollectOptions:
    """The command line as :class:`CollectOptions`; ValueError (or RouteFileError) naming a bad flag."""
    ap = argparse.ArgumentParser(prog="python -m letfuser_bench.collect", description=__doc__.splitlines()[0])
    ap.add_argument("--towns", default="train", help="'train' (all training towns) or a comma list, e.g. town05")
    ap.add_argument("--scenario", default="1WN,1WA", help="comma list of 1WN, 1WA")
    ap.add_argument("--out", required=True, help="dataset folder")
    ap.add_argument("--routes", default=None, help="comma list of route sets or files (overrides --towns)")
    ap.add_argument("--workers", default="1")
    ap.add_argument("--seed", default="0", help="run seed; town05 recordings other than evaluation analysis use "
                    "31 + SEED (never the evaluation's seed 0; letfuser_bench.training.split)")
    ap.add_argument("--max-routes", default="0", help="at most this many routes per set and scenario (0 = all)")
    ap.add_argument("--noise", default="0", help="share of the drive under seeded steering bursts, 0 <= x < 1 "
                    "(recovery data; e.g. 0.2); 0 = the clean expert")
    ap.add_argument("--backend", default="local", choices=("local", "ray"),
                    help="local (--workers processes) or ray (one Ray task per route; pip install -e '.[ray]'; "
                         "--out must be a folder every node sees)")
    ap.add_argument("--address", default=None, metavar="auto|HOST:PORT",
                    help="--backend ray: the cluster; default: a local Ray instance sized to this machine's cores")
    ap.add_argument("--for-evaluation-analysis", action="store_true",
                    help="allow evaluation route sets (town05_short, town05_long, smoke): their folders are marked "
                         "eval and never train or validate")
    args = ap.parse_args(argv)
    scenarios = tuple(s for s in args.scenario.split(",") if s)
    for s in scenarios:
        if s not in ("1WN", "1WA"):
            raise ValueError(f"--scenario: unknown scenario {s!r}; valid: 1WN, 1WA")
    workers, seed, max_routes = (_integer(flag, value) for flag, value in (
        ("--workers", args.workers), ("--seed", args.seed), ("--max-routes", args.max_routes)))
    if workers < 1 or seed < 0 or max_routes < 0:
        raise ValueError("--workers must be >= 1, --seed and --max-routes >= 0")
    try:
        noise = float(args.noise)
    except ValueError:
        noise = math.nan
    if not 0.0 <= noise < 1.0 or abs(noise * 100 - round(noise * 100)) > 1e-9:
        raise ValueError(f"--noise must be a share in [0, 1) in whole percent, e.g. 0.2; got {args.noise}")
    address = _backend_address(args.backend, args.address)
    files = tuple(str(f) for f in _route_files(args.towns, args.routes))
    _check_splits(files, args.for_evaluation_analysis)
    return CollectOptions(route_files=files, scenarios=scenarios, out=args.out, workers=workers, seed=seed,
                          max_routes=max_routes, noise=noise, backend=args.backend, address=address)


def _check_splits(files: tuple[str, ...], for_evaluation_analysis: bool) -> None:
    """A ValueError naming the first evaluation route file among ``files`` unless the recording is for
    evaluation analysis (:func:`letfuser_bench.training.split.route_file_split`)."""
    from letfuser_bench.training.split import route_file_split

    if for_evaluation_analysis:
        return
    for f in files:
        split, why = route_file_split(f)
        if split == "eval":
            raise ValueError(f"--routes {Path(f).name}: {why}, whose routes must never reach training or validation "
                             f"data; record town05_val or training sets, or give --for-evaluation-analysis "
                             f"(its folders are marked eval and never train or validate)")


def _backend_address(backend: str, address: str | None) -> str | None:
    """``--address`` checked against ``--backend`` (ValueError naming the problem); with
    ``ray``, Ray must be importable."""
    from letfuser_bench.backends import BackendError, check_address

    try:
        if backend != "ray":
            if address is not None:
                raise BackendError(f"--address {address}: only --backend ray reaches a cluster; add --backend ray")
            return None
        from letfuser_bench.backends.ray_backend import import_ray

        import_ray()
        return check_address(address) if address is not None else None
    except BackendError as e:
        raise ValueError(str(e)) from None


def _results(options: CollectOptions, todo: list[CollectJob]) -> Iterator[tuple[str, int, str]]:
    """``collect_route`` of every job, on the chosen backend, as each route finishes."""
    if options.backend == "ray":
        from letfuser_bench.backends import BackendOptions
        from letfuser_bench.backends.ray_backend import LostTask, ray_map

        for position, result in ray_map(collect_route, todo, BackendOptions("ray", address=options.address)):
            if isinstance(result, LostTask):
                job = todo[position]
                yield f"{Path(job.route_file).stem} route {job.route_index} {job.scenario}", 0, "crashed"
                print(f"warning: {Path(job.route_file).name} route {job.route_index} ({job.scenario}) not recorded: "
                      f"{result.detail}; run the command again to record it", file=sys.stderr)
            else:
                yield result
        return
    if options.workers == 1:
        yield from map(collect_route, todo)
        return
    import multiprocessing as mp

    with mp.get_context("fork").Pool(options.workers, maxtasksperchild=4) as pool:
        yield from pool.imap_unordered(collect_route, todo)


def jobs(options: CollectOptions) -> list[CollectJob]:
    """One job per route of each route file and scenario (at most ``max_routes`` of each), marked with
    the file's split and run with the split's seed (:mod:`letfuser_bench.training.split`)."""
    from letfuser_bench.routes import parse_route_file
    from letfuser_bench.training.split import recording_seed, route_file_split

    out = []
    for f in options.route_files:
        defs = parse_route_file(f)
        n = len(defs)
        split = route_file_split(f)[0]
        seed = recording_seed(options.seed, defs[0].town, split)
        for scen in options.scenarios:
            for i in range(n if options.max_routes == 0 else min(n, options.max_routes)):
                out.append(CollectJob(f, i, scen, options.out, seed, options.noise, split))
    return out


def main(argv: list[str] | None = None) -> int:
    from tqdm import tqdm

    from letfuser_bench.routes import RouteFileError

    try:
        options = parse_args(argv)
        todo = jobs(options)
    except (ValueError, RouteFileError) as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    if options.backend == "ray":
        from letfuser_bench.backends import BackendError, BackendOptions, prepare

        try:
            prepare(BackendOptions("ray", address=options.address))  # the cluster reached before any folder
        except BackendError as e:
            print(f"error: {e}", file=sys.stderr)
            return 2
    Path(options.out).mkdir(parents=True, exist_ok=True)
    t0 = time.perf_counter()
    frames = 0
    statuses: dict[str, int] = {}
    bar = tqdm(total=len(todo), unit="route", file=sys.stderr, dynamic_ncols=True)
    for folder, n, status in _results(options, todo):
        frames += n
        statuses[status] = statuses.get(status, 0) + 1
        bar.set_postfix_str(f"{Path(folder).name}: {n} frames, {status}")
        bar.update(1)
    bar.close()
    size = sum(p.stat().st_size for p in Path(options.out).rglob("*") if p.is_file())
    print(f"{len(todo)} routes ({', '.join(f'{v} {k}' for k, v in sorted(statuses.items()))}), {frames} frames, "
          f"{size / 1e6:.1f} MB in {options.out}, {time.perf_counter() - t0:.0f} s")
    return 1 if statuses.get("crashed") else 0


if __name__ == "__main__":
    sys.exit(main())
