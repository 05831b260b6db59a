"""Train LeTFuser on a recorded set: ``python -m letfuser_bench.train``.

    python -m letfuser_bench.train --config lite|paper --data DIR [--epochs N] [--resume CKPT [--reset-best]]
        [--init WEIGHTS] [--out DIR] [--weighting mgn|gradnorm|none] [--seg-loss paper|balanced]
        [--batch-size 20] [--max-frames N]
        [--epoch-frames N] [--val-frames N] [--lr LR] [--speed-dropout P] [--no-speed-input]
        [--wait-weight W] [--start-weight S] [--model-options JSON] [--device cpu|cuda|cuda:N]
        [--workers N] [--threads N] [--seed N] [--quiet]

The flags become one :class:`~letfuser_bench.training.options.TrainOptions` (its docstring
gives each field's meaning and unit, and which may change on ``--resume``);
:func:`letfuser_bench.training.trainer.train` runs it (its module docstring: the split, the
optimiser, what ``<out>`` holds, determinism). ``--device cuda`` trains on a GPU
(``--config paper`` is a GPU job: about 66 s per step of 20 frames on 2 CPU cores).
"""
from __future__ import annotations

import argparse
import json
import math
import sys

from letfuser_bench.training.options import TrainOptions, parse_number

__all__ = ["main", "parse_args"]

_DEFAULTS = TrainOptions(config="lite", data=".")


def _build_parser() -> argparse.ArgumentParser:
    d = _DEFAULTS
    ap = argparse.ArgumentParser(prog="python -m letfuser_bench.train", description=__doc__.splitlines()[0])
    ap.add_argument("--config", default=d.config, help="lite or paper")
    ap.add_argument("--data", required=True, help="folder written by letfuser_bench.collect")
    ap.add_argument("--epochs", default=str(d.epochs))
    ap.add_argument("--resume", default=None, help="a last.pt checkpoint")
    ap.add_argument("--out", default=d.out)
    ap.add_argument("--weighting", default=d.weighting, help="mgn (as coded), gradnorm (as meant) or none")
    ap.add_argument("--seg-loss", default=d.seg_loss,
                    help="paper (BCE + Dice over the batch, as coded) or balanced (BCE + the mean of each "
                         "present class's Dice loss: the small classes count)")
    ap.add_argument("--batch-size", default=str(d.batch_size))
    ap.add_argument("--max-frames", default="0", help="train on at most this many frames (0 = all)")
    ap.add_argument("--epoch-frames", default="0",
                    help="frames per epoch, drawn at random each epoch (0 = as many as the set holds: one pass "
                         "unless --wait-weight or --start-weight makes the draw weighted)")
    ap.add_argument("--val-frames", default="0", help="validate on this many evenly spaced frames (0 = all)")
    ap.add_argument("--lr", default=str(d.lr), help="AdamW learning rate (paper: 1e-4)")
    ap.add_argument("--speed-dropout", default="0", help="share of training samples fed speed 0 (paper: 0)")
    ap.add_argument("--no-speed-input", action="store_true",
                    help="the network does not see the measured speed (the shipped weights; paper: it does)")
    ap.add_argument("--reset-best", action="store_true",
                    help="with --resume: start a new stage (clear the best validation loss and the plateau count)")
    ap.add_argument("--wait-weight", default="1",
                    help="draw weight in (0, 1000] of standing frames where the expert stays put (paper: 1)")
    ap.add_argument("--start-weight", default="1",
                    help="draw weight in (0, 1000] of standing frames where the expert moves off (paper: 1)")
    ap.add_argument("--model-options", default="{}",
                    help='JSON object of config fields to replace, as in an agent config\'s "model_options" '
                         '(e.g. \'{"decoder_channels": [64, 32, 16, 8], "final_channels": 8}\'; the speed input '
                         'has its own flag)')
    ap.add_argument("--init", default=None,
                    help="start from this weights file (.safetensors) with a fresh optimiser (fine-tuning)")
    ap.add_argument("--device", default=d.device, help="where to train: cpu, cuda or cuda:N (paper: a GPU)")
    ap.add_argument("--workers", default="0", help="data-loader processes")
    ap.add_argument("--threads", default="0", help="torch threads (0 = default)")
    ap.add_argument("--seed", default="0", help="seed of the initialisation and of every data draw")
    ap.add_argument("--quiet", action="store_true")
    return ap


def parse_args(argv: list[str] | None) -> TrainOptions:
    """The command line as :class:`TrainOptions`; ValueError naming a bad flag and its fix."""
    args = _build_parser().parse_args(argv)
    ints = {flag: parse_number(f"--{flag.replace('_', '-')}", getattr(args, flag), int) for flag in (
        "epochs", "batch_size", "max_frames", "workers", "threads", "epoch_frames", "val_frames", "seed")}
    floats = {flag: parse_number(f"--{flag.replace('_', '-')}", getattr(args, flag), float) for flag in (
        "lr", "speed_dropout", "wait_weight", "start_weight")}
    for flag, value in floats.items():
        if not math.isfinite(value):
            raise ValueError(f"--{flag.replace('_', '-')} {value}: give a finite number")
    try:
        model_options = json.loads(args.model_options)
    except ValueError:
        model_options = None
    if not isinstance(model_options, dict):
        raise ValueError(f"--model-options {args.model_options!r}: give a JSON object, "
                         f"e.g. '{{\"final_channels\": 8}}'")
    if ints["seed"] < 0:
        raise ValueError(f"--seed {ints['seed']}: give an integer >= 0")
    return TrainOptions(config=args.config, data=args.data, out=args.out, weighting=args.weighting,
                        seg_loss=args.seg_loss, resume=args.resume, reset_best=args.reset_best, init=args.init,
                        model_options=model_options,
                        speed_input=not args.no_speed_input, device=args.device, quiet=args.quiet, **ints, **floats)


def main(argv: list[str] | None = None) -> int:
    from letfuser_bench.training.trainer import check_inputs, train

    try:
        options = parse_args(argv)
        check_inputs(options)
        entry = train(options)
    except ValueError as e:
        print(f"error: {e}", file=sys.stderr)
        return 2
    print(json.dumps({k: entry.get(k) for k in ("epoch", "val_total", "best", "metrics")}, indent=1))
    return 0


if __name__ == "__main__":
    sys.exit(main())
