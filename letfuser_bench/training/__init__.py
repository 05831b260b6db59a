"""LeTFuser's training pipeline (the harness never imports it).

* :mod:`~letfuser_bench.training.collection` — expert data collection, a recorder callback of the drive loop;
* :mod:`~letfuser_bench.training.noise` — seeded steering bursts (a control hook of the loop);
* :mod:`~letfuser_bench.training.dataset` — the recorded set as the network's inputs and labels;
* :mod:`~letfuser_bench.training.losses` — task losses (numba seg-loss kernels) and task weightings;
* :mod:`~letfuser_bench.training.options` — :class:`TrainOptions`, :class:`CollectOptions`;
* :mod:`~letfuser_bench.training.trainer` — the training loop; :mod:`~letfuser_bench.training.checkpoints`;
* :mod:`~letfuser_bench.training.metrics` — Table 3 task metrics, segmentation IoU;
* :mod:`~letfuser_bench.training.sampling` — the epoch draw by frame kind; :mod:`~letfuser_bench.training.curves`.

The command lines are :mod:`letfuser_bench.collect`, :mod:`letfuser_bench.train` and
:mod:`letfuser_bench.validate`.
"""
from letfuser_bench.training.options import CollectOptions, TrainOptions

__all__ = ["CollectOptions", "TrainOptions"]
