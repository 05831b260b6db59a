"""DAgger rounds: drive the current network, label with the expert, aggregate, retrain, score.

Round ``r`` (from 1) of :func:`run_dagger`:

1. **drive**: the network of round ``r − 1`` (round 1: ``init``) drives every route of the data
   route sets in each scenario, mixed with the expert at β_r = β · decay^(r−1)
   (:mod:`letfuser_bench.training.mixing`); every frame it reaches is written with the expert's
   exact label (:mod:`letfuser_bench.training.dagger_frames`) under ``round_<r>/frames``;
2. **aggregate**: ``<out>/data`` links the expert data set's route folders and the frame folders
   of rounds 1..r (symbolic links: the trainer reads one folder, written by ``collect``'s layout);
3. **retrain**: ``python -m letfuser_bench.train`` on ``<out>/data`` into ``round_<r>/train``,
   from the previous round's ``best.safetensors`` (``--init``; a killed training continues from its
   ``last.pt`` with ``--resume``), for ``epochs_per_round`` epochs, with the network config of
   ``init`` and the given extra training flags; validation is the split's
   (:mod:`letfuser_bench.training.split`: validation routes only, never evaluation routes);
4. **score**: closed-loop DS of the retrained network on the validation route set
   (``python -m letfuser_bench.run`` with the run seed ``VALIDATION_SEED + seed``), resumable;
5. **log**: ``round_<r>/round.json`` (written last: the round is done), and ``<out>/dagger_log.json``
   and ``dagger_log.md`` over all rounds: frames added, recording and labelling speed, the label
   error (mean distance between the network's own waypoints and the expert's label at the frames
   it reached [m]), offline metrics of the best epoch, closed-loop DS and RC.

Every step is resumable: a killed run started again with the same options continues where it
stopped (drives by route, training by epoch, scoring by route). ``<out>/options.json`` holds the
options; a rerun may raise ``rounds`` and change ``workers``, nothing else.
"""
from __future__ import annotations

import json
import os
import sys
import time
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import Any

__all__ = ["DaggerOptions", "run_dagger", "round_jobs", "link_aggregate", "network_agent_config",
           "RESUMABLE_FIELDS", "OptionsMismatch", "DaggerError"]


class OptionsMismatch(ValueError):
    """A rerun's options differ from those the output folder was started with."""


class DaggerError(RuntimeError):
    """A step of a round failed (a route's agent crashed, training refused its data); one line."""


@dataclass(frozen=True)
class DaggerOptions:
    """Everything a DAgger run depends on (``python -m letfuser_bench.dagger`` flags).

    Attributes:
        rounds: rounds to run (a rerun may raise it).
        beta: β of round 1, in [0, 1]: share of 1 s segments the expert drives.
        beta_decay: β of round r is ``beta · beta_decay^(r−1)``, decay in [0, 1].
        routes: route files the network drives for data (resolved paths; none an evaluation set).
        val_routes: route file of the closed-loop validation (not an evaluation set).
        data: the expert data set folder (``collect``'s output) aggregated with the rounds, or None.
        out: the DAgger folder.
        epochs_per_round: training epochs of each round.
        workers: parallel route drives (and of the closed-loop validation).
        seed: run seed of the drives (:func:`~letfuser_bench.training.dagger_frames.dagger_seed`).
        init: weights file of the network that drives round 1.
        scenarios: scenarios of the data drives; val_scenarios: of the closed-loop validation.
        max_routes, val_max_routes: at most this many routes of each file (0 = all).
        train_args: extra flags of ``python -m letfuser_bench.train`` (e.g. ``--lr``, ``--epoch-frames``).
    """

    rounds: int
    beta: float
    beta_decay: float
    routes: tuple[str, ...]
    val_routes: str
    data: str | None
    out: str
    epochs_per_round: int
    workers: int = 1
    seed: int = 0
    init: str = ""
    scenarios: tuple[str, ...] = ("1WN",)
    val_scenarios: tuple[str, ...] = ("1WN",)
    max_routes: int = 0
    val_max_routes: int = 0
    train_args: tuple[str, ...] = ()

    def beta_of(self, round_number: int) -> float:
        """β of round ``round_number`` (from 1)."""
        return float(self.beta * self.beta_decay ** (round_number - 1))

    def to_dict(self) -> dict[str, Any]:
        """The options as plain JSON values."""
        d = asdict(self)
        return json.loads(json.dumps(d))


RESUMABLE_FIELDS = frozenset({"rounds", "workers"})
"""Options a rerun in the same output folder may change."""


def _check_same_run(out: Path, options: DaggerOptions) -> None:
    """Write ``<out>/options.json`` on the first run; on a rerun, an :class:`OptionsMismatch`
    naming every option that differs (but :data:`RESUMABLE_FIELDS`)."""
    path = out / "options.json"
    now = options.to_dict()
    if not path.exists():
        path.write_text(json.dumps(now, indent=1) + "\n")
        return
    stored = json.loads(path.read_text())
    diff = [f"--{k.replace('_', '-')}: {json.dumps(stored.get(k))} → {json.dumps(v)}"
            for k, v in now.items() if k not in RESUMABLE_FIELDS and stored.get(k) != v]
    if diff:
        raise OptionsMismatch(f"--out {out} holds a DAgger run with other options ({'; '.join(diff)}); give the same "
                              f"to continue it, or another --out")
    path.write_text(json.dumps(now, indent=1) + "\n")


def network_agent_config(weights: str | Path, path: Path) -> dict[str, Any]:
    """Write (and return) the LeTFuser agent config that drives ``weights`` with its own network
    config: the named config and the fields in which the file's differ (``model_options``).

    Raises:
        ValueError: the file's config is not a named config with top-level replacements.
    """
    from letfuser_bench.agents.letfuser.config import config_diff, config_to_dict, named_config
    from letfuser_bench.agents.letfuser.weights import read_weights_config

    cfg = read_weights_config(weights)
    base, mine = config_to_dict(named_config(cfg.name)), config_to_dict(cfg)
    options = {k: v for k, v in mine.items() if k != "name" and base.get(k) != v}
    try:
        rebuilt = named_config(cfg.name, **options)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{weights}: its network config cannot be rebuilt from model options ({exc})") from None
    if config_diff(rebuilt, cfg):
        raise ValueError(f"{weights}: its network config cannot be rebuilt from model options "
                         f"({'; '.join(config_diff(rebuilt, cfg)[:3])})")
    agent = {"model": cfg.name, "model_options": options, "weights": str(Path(weights).resolve())}
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(agent, indent=1) + "\n")
    return agent


def _train_flags(agent: dict[str, Any]) -> list[str]:
    """The ``train`` flags that build the network of an agent config (``--config``, ``--model-options``,
    ``--no-speed-input``)."""
    opts = dict(agent["model_options"])
    speed_input = opts.pop("speed_input", True)
    return ["--config", agent["model"], "--model-options", json.dumps(opts)] + ([] if speed_input else
                                                                                ["--no-speed-input"])


def round_dir(options: DaggerOptions, round_number: int) -> Path:
    """``<out>/round_<NN>``."""
    return Path(options.out) / f"round_{round_number:02d}"


def round_jobs(options: DaggerOptions, round_number: int, agent_config: str, agent_spec: str = "letfuser") -> list:
    """The round's :class:`~letfuser_bench.training.dagger_frames.DaggerJob` list: every route (at most
    ``max_routes`` per file) of every data route file, in each scenario."""
    from letfuser_bench.routes import parse_route_file
    from letfuser_bench.training.dagger_frames import DaggerJob
    from letfuser_bench.training.split import route_file_split

    rd = round_dir(options, round_number)
    out = []
    for f in options.routes:
        n = len(parse_route_file(f))
        split = route_file_split(f)[0]
        if split == "eval":
            raise ValueError(f"--routes {Path(f).name}: an evaluation route set never reaches DAgger data")
        for scen in options.scenarios:
            for i in range(n if options.max_routes == 0 else min(n, options.max_routes)):
                out.append(DaggerJob(f, i, scen, round_number, options.beta_of(round_number), options.seed, split,
                                     str(rd / "frames"), str(rd / "drives"), agent_spec, agent_config))
    return out


def _drive(jobs: list, workers: int) -> list[dict[str, Any]]:
    """:func:`~letfuser_bench.training.dagger_frames.drive_route` of every job, in ``workers`` processes."""
    from letfuser_bench.training.dagger_frames import drive_route

    if workers <= 1 or len(jobs) <= 1:
        return [drive_route(j) for j in jobs]
    import multiprocessing as mp

    with mp.get_context("fork").Pool(min(workers, len(jobs)), maxtasksperchild=4) as pool:
        return list(pool.imap(drive_route, jobs))


def link_aggregate(aggregate: Path, sources: list[Path]) -> int:
    """Link every finished route folder (a ``done`` file) of ``sources`` into ``aggregate`` (links
    that exist are kept); returns the number of links it holds."""
    aggregate.mkdir(parents=True, exist_ok=True)
    for src in sources:
        if not src.is_dir():
            continue
        for d in sorted(src.iterdir()):
            if d.name.startswith(".") or not (d / "done").is_file():
                continue
            link = aggregate / d.name
            if link.is_symlink() or link.exists():
                if link.resolve() != d.resolve():
                    raise DaggerError(f"{link}: links {link.resolve()}, but {d} has the same name; "
                                      f"give another --out")
                continue
            os.symlink(d.resolve(), link)
    return sum(1 for _ in aggregate.iterdir())


def _train(options: DaggerOptions, rd: Path, weights: str, agent: dict[str, Any]) -> dict[str, Any]:
    """Retrain into ``rd/train`` (module docstring, step 3); returns the best epoch's figures."""
    from letfuser_bench.train import parse_args
    from letfuser_bench.training.split import split_folders
    from letfuser_bench.training.trainer import check_inputs, train

    run = rd / "train"
    start = ["--resume", str(run / "last.pt")] if (run / "last.pt").is_file() else ["--init", str(weights)]
    argv = (_train_flags(agent) + ["--data", str(Path(options.out) / "data"), "--out", str(run),
                                   "--epochs", str(options.epochs_per_round)] + list(options.train_args) + start)
    try:
        train_options = parse_args(argv)
        check_inputs(train_options)
        train(train_options)
    except ValueError as exc:
        raise DaggerError(f"round {rd.name}: training failed: {exc}") from None
    log = [json.loads(line) for line in (run / "log.jsonl").read_text().splitlines() if line.strip()]
    best = min(log, key=lambda e: e["val_total"])
    split = split_folders(Path(options.out) / "data")
    return {"epochs": len(log), "best_epoch": best["epoch"], "val_total": best["val_total"],
            "metrics": best["metrics"], "train_frames": best["train_frames"], "val_frames": best["val_frames"],
            "val_source": split.val_source, "train_routes": len(split.train), "val_routes": len(split.val),
            "seconds": sum(e["seconds"] for e in log), "weights": str(run / "best.safetensors")}


def _closed_loop(options: DaggerOptions, rd: Path, agent_config: Path) -> dict[str, Any]:
    """Closed-loop DS and RC of the network of ``agent_config`` on the validation routes, per scenario."""
    from letfuser_bench import run as run_cli
    from letfuser_bench.routes import parse_route_file
    from letfuser_bench.training.split import VALIDATION_SEED

    n = len(parse_route_file(options.val_routes))
    k = n if options.val_max_routes == 0 else min(n, options.val_max_routes)
    out: dict[str, Any] = {}
    for scen in options.val_scenarios:
        results = rd / f"closed_loop_{scen}.json"
        argv = ["--scenario", scen, "--routes", options.val_routes, "--agent", "letfuser",
                "--agent-config", str(agent_config), "--results", str(results), "--resume",
                "--seed", str(VALIDATION_SEED + options.seed), "--workers", str(options.workers), "--quiet",
                "--routes-subset", f"0-{k - 1}", "--routes-subset-by", "position"]
        status = run_cli.main(argv)
        if status != 0:
            raise DaggerError(f"round {rd.name}: the closed-loop validation ({scen}) exited {status}; "
                              f"see its messages above, then rerun to continue it")
        data = json.loads(results.read_text())
        g = data["_checkpoint"]["global_record"]
        records = data["_checkpoint"]["records"]
        out[scen] = {"DS": g["scores"]["score_composed"], "RC": g["scores"]["score_route"],
                     "IS": g["scores"]["score_penalty"], "routes": len(records),
                     "statuses": sorted(r["status"] for r in records), "results": str(results)}
    return out


def _round_summary(options: DaggerOptions, r: int, weights: str, drives: list[dict[str, Any]], drive_wall: float,
                   links: int, trained: dict[str, Any], closed: dict[str, Any]) -> dict[str, Any]:
    """The round's log entry (module docstring, step 5)."""
    frames = sum(d["frames"] for d in drives)
    saved = frames + sum(d["unlabelled"] for d in drives)
    err_n = sum(d["label_error_frames"] for d in drives)
    wall = sum(d["wall_s"] for d in drives)
    return {
        "round": r, "beta": options.beta_of(r), "network": str(weights), "routes": len(drives),
        "frames_added": frames, "network_frames": sum(d["network_frames"] for d in drives),
        "unlabelled_frames": sum(d["unlabelled"] for d in drives),
        "fork_mismatches": sum(d["fork_mismatches"] for d in drives),
        "drive_statuses": sorted(d["status"] for d in drives),
        "drive_wall_s": drive_wall, "route_wall_s": wall, "sim_s": sum(d["sim_s"] for d in drives),
        "frames_per_s": frames / wall if wall else None,
        "fork_ms_per_frame": 1e3 * sum(d["fork_s"] for d in drives) / saved if saved else None,
        "label_ms_per_frame": 1e3 * sum(d["label_s"] for d in drives) / saved if saved else None,
        "record_ms_per_frame": 1e3 * sum(d["record_s"] for d in drives) / frames if frames else None,
        "label_error_m": sum(d["label_error_sum_m"] for d in drives) / err_n if err_n else None,
        "aggregate_folders": links, "train": trained, "closed_loop": closed,
    }


def _write_logs(out: Path) -> list[dict[str, Any]]:
    """``dagger_log.json`` and ``dagger_log.md`` from every finished round's ``round.json``."""
    rounds = [json.loads(p.read_text()) for p in sorted(out.glob("round_*/round.json"))]
    (out / "dagger_log.json").write_text(json.dumps({"options": json.loads((out / "options.json").read_text()),
                                                     "rounds": rounds}, indent=1) + "\n")

    def f(x: Any, fmt: str) -> str:
        return "–" if x is None else format(x, fmt)

    scen = sorted({s for r in rounds for s in r["closed_loop"]})
    head = ("| round | β | frames added | network frames | frames/s | fork ms/frame | label ms/frame | label error m "
            "| val loss | MAE_WP | " + " | ".join(f"DS {s} | RC {s}" for s in scen) + " |")
    lines = ["# DAgger log", "", head, "|" + "---|" * (10 + 2 * len(scen))]
    for r in rounds:
        t = r["train"]
        cl = [f"{f(r['closed_loop'][s]['DS'], '.1f')} | {f(r['closed_loop'][s]['RC'], '.1f')}" for s in scen]
        lines.append(f"| {r['round']} | {r['beta']:.3f} | {r['frames_added']} | {r['network_frames']} | "
                     f"{f(r['frames_per_s'], '.2f')} | {f(r['fork_ms_per_frame'], '.1f')} | "
                     f"{f(r['label_ms_per_frame'], '.1f')} | {f(r['label_error_m'], '.3f')} | "
                     f"{t['val_total']:.4f} | {f(t['metrics'].get('MAE_WP'), '.4f')} | " + " | ".join(cl) + " |")
    options = json.loads((out / "options.json").read_text())
    lines += ["", f"Offline validation: {rounds[-1]['train']['val_source'] if rounds else '–'}; closed loop: "
              f"{Path(options['val_routes']).name}. Evaluation routes never reach this run.", ""]
    (out / "dagger_log.md").write_text("\n".join(lines))
    return rounds


def run_dagger(options: DaggerOptions, agent_spec: str = "letfuser") -> list[dict[str, Any]]:
    """Run (or continue) the rounds; returns every round's log entry.

    Raises:
        OptionsMismatch: ``out`` holds a run with other options.
        DaggerError: a step failed (one line; a rerun continues from there).
    """
    out = Path(options.out)
    out.mkdir(parents=True, exist_ok=True)
    _check_same_run(out, options)
    for r in range(1, options.rounds + 1):
        rd = round_dir(options, r)
        if (rd / "round.json").exists():
            continue
        weights = options.init if r == 1 else str(round_dir(options, r - 1) / "train" / "best.safetensors")
        agent = network_agent_config(weights, rd / "network.json")
        jobs = round_jobs(options, r, str(rd / "network.json"), agent_spec)
        print(f"round {r}: β {options.beta_of(r):.3f}, {len(jobs)} route drives of {Path(weights).name}",
              file=sys.stderr)
        t0 = time.perf_counter()
        drives = _drive(jobs, options.workers)
        failed = [d for d in drives if "error" in d]
        if failed:
            raise DaggerError(f"round {r}: {failed[0]['key']}: {failed[0]['error']} ({len(failed)} route(s) failed; "
                              f"rerun to drive them again)")
        drive_wall = time.perf_counter() - t0
        sources = ([Path(options.data)] if options.data else []) + [round_dir(options, k) / "frames"
                                                                    for k in range(1, r + 1)]
        links = link_aggregate(out / "data", sources)
        trained = _train(options, rd, weights, agent)
        network_agent_config(trained["weights"], rd / "trained.json")
        closed = _closed_loop(options, rd, rd / "trained.json")
        summary = _round_summary(options, r, weights, drives, drive_wall, links, trained, closed)
        tmp = rd / "round.json.tmp"
        tmp.write_text(json.dumps(summary, indent=1) + "\n")
        os.replace(tmp, rd / "round.json")
        _write_logs(out)
    return _write_logs(out)
