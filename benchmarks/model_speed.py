"""Speed and memory of the LeTFuser networks and agent on this machine's CPU.

For each model config ("paper", "lite") it prints: parameters; forward
latency at batch 1 on a synthetic scene (median of ``--runs`` after
``--warmup``, under ``torch.inference_mode``); one training step at batch ``--train-batch``
(forward + multi-task loss + backward + AdamW step; time and peak RSS growth,
measured in a fresh child process so that each figure stands alone); and the
agent's full ``run_step`` on synthetic sensor data, with its overhead beyond
the network forward (same calls).

    python benchmarks/model_speed.py                     # everything (paper training is slow)
    python benchmarks/model_speed.py --skip-paper-train  # the usual run
    python benchmarks/model_speed.py --models lite --json out.json
    python benchmarks/model_speed.py --models lite --skip-train \
        --lite-options '{"decoder_channels": [64, 32, 16, 16], "final_channels": 8}'  # side by side

``--lite-options JSON`` adds a "lite+options" row: ``lite`` with those config fields replaced
(as ``train --model-options`` and an agent config's ``"model_options"``), measured in the
same run as ``lite``.

Targets: lite forward ≤ 20 ms on 2 threads; agent overhead ≤ 2 ms.
"""
from __future__ import annotations

import argparse
import json
import multiprocessing as mp
import os
import resource
import statistics
import sys
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))

import torch  # noqa: E402
import torch.nn.functional as F  # noqa: E402

from letfuser_bench.agents.letfuser import build_model  # noqa: E402
from letfuser_bench.agents.letfuser.runtime import tune_cpu_allocator  # noqa: E402

LITE_FORWARD_TARGET_MS = 20.0
AGENT_OVERHEAD_TARGET_MS = 2.0


def _inputs(batch: int, seed: int = 0) -> tuple[torch.Tensor, ...]:
    """Model inputs from the synthetic scene (noisy ground under sky, ground-plane depth)."""
    from letfuser_bench.agents.letfuser.sensors import depth_strip, rgb_strip
    from letfuser_bench.agents.letfuser.synthetic import synthetic_input_data

    g = torch.Generator().manual_seed(seed)
    frames = [synthetic_input_data(seed=seed + i) for i in range(batch)]
    rgb = torch.stack([torch.from_numpy(rgb_strip(f)).permute(2, 0, 1) for f in frames]).float()
    depth = torch.stack([torch.from_numpy(depth_strip(f)) for f in frames]).unsqueeze(1)
    return (
        rgb.contiguous(),
        depth,
        torch.randn(batch, 2, generator=g) * 10.0,
        torch.rand(batch, 1, generator=g) * 5.0,
        torch.randint(0, 6, (batch,), generator=g),
    )


def _setup(threads: int, tune: bool) -> None:
    torch.set_num_threads(threads)
    if tune:
        tune_cpu_allocator()


def _stats(samples_s: list[float]) -> dict[str, float]:
    ms = sorted(s * 1e3 for s in samples_s)
    return {"median_ms": statistics.median(ms), "min_ms": ms[0], "p90_ms": ms[int(0.9 * (len(ms) - 1))]}


def forward_latency(name: str, runs: int, warmup: int, options: dict[str, Any] | None = None) -> dict[str, Any]:
    """Parameters and batch-1 forward latency of a named model (with config ``options``)."""
    torch.manual_seed(0)
    model = build_model(name, **(options or {}))
    inputs = _inputs(1)
    samples = []
    with torch.inference_mode():
        for _ in range(warmup):
            model(*inputs)
        for _ in range(runs):
            t = time.perf_counter()
            model(*inputs)
            samples.append(time.perf_counter() - t)
    return {"parameters": sum(p.numel() for p in model.parameters()), **_stats(samples)}


def _rss_bytes() -> int:
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE")


def _multitask_loss(out: dict[str, torch.Tensor], batch: int) -> torch.Tensor:
    """A stand-in for the training loss: BCE + Dice on segmentation, L1 on the rest."""
    seg = out["segmentation"]
    target = torch.zeros_like(seg)
    target[:, 7] = 1.0
    bce = F.binary_cross_entropy(seg.clamp(1e-7, 1 - 1e-7), target)
    dice = 1 - (2 * (seg * target).sum() + 1e-7) / (seg.sum() + target.sum() + 1e-7)
    l1 = sum(out[k].abs().mean() for k in ("waypoints", "steer", "throttle", "brake", "red_light", "speed"))
    return bce + dice + l1


def _train_child(name: str, batch: int, steps: int, threads: int, tune: bool, queue: Any,
                 options: dict[str, Any] | None = None) -> None:
    try:
        _setup(threads, tune)
        torch.manual_seed(0)
        model = build_model(name, **(options or {})).train()
        opt = torch.optim.AdamW(model.parameters(), lr=1e-4, weight_decay=1e-3)
        inputs = _inputs(batch, seed=1)
        rss0 = _rss_bytes()
        peak0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
        times = []
        for _ in range(steps):
            t = time.perf_counter()
            opt.zero_grad(set_to_none=True)
            loss = _multitask_loss(model(*inputs), batch)
            loss.backward()
            opt.step()
            times.append(time.perf_counter() - t)
        peak = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024
        queue.put({
            "batch": batch, "steps": steps, "first_step_s": times[0],
            "step_s": statistics.median(times[1:]) if len(times) > 1 else times[0],
            "peak_rss_growth_mb": (max(peak, peak0) - rss0) / 2**20, "rss_before_mb": rss0 / 2**20,
        })
    except BaseException as exc:  # report, don't hang the parent
        queue.put({"error": repr(exc)})


def train_step(name: str, batch: int, steps: int, threads: int, tune: bool,
               options: dict[str, Any] | None = None) -> dict[str, Any]:
    """Training step time and peak RSS growth, in a fresh (spawned) process."""
    ctx = mp.get_context("spawn")
    queue = ctx.Queue()
    proc = ctx.Process(target=_train_child, args=(name, batch, steps, threads, tune, queue, options))
    proc.start()
    result = queue.get()
    proc.join()
    return result


class _TimedModel(torch.nn.Module):
    """Wraps a model and records the duration of each forward [s]."""

    def __init__(self, model: torch.nn.Module) -> None:
        super().__init__()
        self.inner = model
        self.times: list[float] = []

    @property
    def config(self) -> Any:
        return self.inner.config

    def forward(self, *args: torch.Tensor) -> dict[str, torch.Tensor]:
        t = time.perf_counter()
        out = self.inner(*args)
        self.times.append(time.perf_counter() - t)
        return out


def agent_latency(name: str, runs: int, warmup: int, tmp: Path, options: dict[str, Any] | None = None,
                  label: str | None = None) -> dict[str, Any]:
    """Full ``run_step`` latency on synthetic data and its overhead beyond the forward."""
    from letfuser_bench.agents.base import RoadOption
    from letfuser_bench.agents.letfuser import LeTFuserAgent
    from letfuser_bench.agents.letfuser.synthetic import synthetic_input_data, world_to_gnss

    cfg_path = tmp / f"agent_{label or name}.json"
    cfg_path.write_text(json.dumps({"model": name, "model_options": options or {}, "weights": None,
                                    "allow_random_init": True, "tune_allocator": False}))
    agent = LeTFuserAgent(str(cfg_path))
    plan = []
    for x, y in ((0.0, 0.0), (0.0, -50.0), (0.0, -100.0)):
        lat, lon = world_to_gnss(x, y)
        plan.append(({"lat": lat, "lon": lon, "z": 0.0}, RoadOption.LANEFOLLOW))
    agent.set_global_plan(plan, [])
    timed = _TimedModel(agent.model)
    agent.model = timed  # type: ignore[assignment]
    frames = [synthetic_input_data(0.0, -0.1 * i, 0.0, speed=3.0, frame=i, seed=i) for i in range(warmup + runs)]
    total = []
    for i, data in enumerate(frames):
        t = time.perf_counter()
        control = agent.run_step(data, timestamp=0.05 * (i + 1))
        total.append(time.perf_counter() - t)
        assert control.validation_error() is None, control
    total, fwd = total[warmup:], timed.times[warmup:]
    overhead = [a - b for a, b in zip(total, fwd)]
    return {"run_step": _stats(total), "forward": _stats(fwd), "overhead": _stats(overhead)}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--models", nargs="+", default=["paper", "lite"], choices=["paper", "lite"])
    parser.add_argument("--threads", type=int, default=2, help="torch intra-op threads (default 2)")
    parser.add_argument("--runs", type=int, default=20, help="timed forwards / run_steps (default 20)")
    parser.add_argument("--warmup", type=int, default=3, help="untimed calls first (default 3)")
    parser.add_argument("--train-batch", type=int, default=20)
    parser.add_argument("--train-steps", type=int, default=2, help="steps; the first one is a warm-up if > 1")
    parser.add_argument("--skip-train", action="store_true", help="no training-step measurement")
    parser.add_argument("--skip-paper-train", action="store_true", help="no training step for 'paper' (slow on CPU)")
    parser.add_argument("--skip-agent", action="store_true", help="no agent run_step measurement")
    parser.add_argument("--no-tune-allocator", action="store_true",
                        help="leave glibc's allocator defaults (slower: page faults on large maps)")
    parser.add_argument("--lite-options", default=None,
                        help='also measure lite with these config fields replaced (JSON object, e.g. '
                             '\'{"final_channels": 8}\'), as row "lite+options"')
    parser.add_argument("--json", type=Path, help="also write the figures to this JSON file")
    args = parser.parse_args(argv)
    runs: list[tuple[str, str, dict[str, Any]]] = [(name, name, {}) for name in args.models]
    if args.lite_options is not None:
        try:
            options = json.loads(args.lite_options)
            if not isinstance(options, dict):
                raise ValueError("not an object")
            build_model("lite", **options)
        except (ValueError, TypeError) as exc:
            print(f"error: --lite-options {args.lite_options!r}: {exc}; give a JSON object of "
                  f"LeTFuserConfig fields", file=sys.stderr)
            return 2
        runs.append(("lite+options", "lite", options))
        report_options = options
    else:
        report_options = None
    tune = not args.no_tune_allocator
    _setup(args.threads, tune)
    import tempfile

    report: dict[str, Any] = {"threads": args.threads, "tuned_allocator": tune, "torch": torch.__version__,
                              "lite_options": report_options, "models": {}}
    print(f"LeTFuser speed: torch {torch.__version__}, {args.threads} threads, allocator "
          f"{'tuned' if tune else 'default'}; medians of {args.runs} after {args.warmup} warm-up")
    with tempfile.TemporaryDirectory() as tmp:
        for label, name, options in runs:
            r: dict[str, Any] = {}
            r["forward"] = fwd = forward_latency(name, args.runs, args.warmup, options)
            line = f"[{label}] parameters {fwd['parameters']:,}; forward b1 median {fwd['median_ms']:.1f} ms " \
                   f"(min {fwd['min_ms']:.1f}, p90 {fwd['p90_ms']:.1f})"
            if label == "lite":
                line += f"  target ≤ {LITE_FORWARD_TARGET_MS:.0f} ms: " \
                        f"{'ok' if fwd['median_ms'] <= LITE_FORWARD_TARGET_MS else 'MISSED'}"
            print(line, flush=True)
            if not args.skip_train and not (name == "paper" and args.skip_paper_train):
                r["train"] = tr = train_step(name, args.train_batch, args.train_steps, args.threads, tune, options)
                if "error" in tr:
                    print(f"[{label}] training step failed: {tr['error']}", flush=True)
                else:
                    print(f"[{label}] train step b{tr['batch']}: {tr['step_s']:.2f} s "
                          f"(first {tr['first_step_s']:.2f} s), "
                          f"peak RSS growth {tr['peak_rss_growth_mb']:.0f} MB", flush=True)
            if not args.skip_agent:
                r["agent"] = ag = agent_latency(name, args.runs, args.warmup, Path(tmp), options, label)
                ok = ag["overhead"]["median_ms"] <= AGENT_OVERHEAD_TARGET_MS
                print(f"[{label}] agent run_step median {ag['run_step']['median_ms']:.1f} ms = forward "
                      f"{ag['forward']['median_ms']:.1f} + overhead {ag['overhead']['median_ms']:.2f} ms  "
                      f"target ≤ {AGENT_OVERHEAD_TARGET_MS:.0f} ms: {'ok' if ok else 'MISSED'}", flush=True)
            report["models"][label] = r
    if args.json:
        args.json.write_text(json.dumps(report, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
