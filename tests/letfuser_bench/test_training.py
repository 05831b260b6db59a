"""Training pieces: dataset labels, loss weightings, one optimisation step, checkpoint resume."""
from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest
import torch

from letfuser_bench.route_sets import ROUTES_DIR
from letfuser_bench.training.collection import CollectJob
from letfuser_bench.training.dataset import LeTFuserDataset, route_folders, to_code_frame
from letfuser_bench.training.losses import INITIAL_WEIGHTS, TASKS, TaskWeighting, task_losses


@pytest.fixture(scope="module")
def tiny_set(tmp_path_factory, smoke_recordings) -> Path:
    """The expert's clean recording of smoke route 2 in 1WN (conftest.py), once as itself and
    once filed under a training town, so the set has a training and a validation split."""
    import shutil

    rec = smoke_recordings["clean"]
    assert rec.job == CollectJob(str(ROUTES_DIR / "smoke.xml"), 2, "1WN", rec.job.out, 0)
    assert rec.status == "completed"
    root = tmp_path_factory.mktemp("data")
    shutil.copytree(rec.folder, root / rec.folder.name)
    shutil.copytree(rec.folder, root / rec.folder.name.replace("town05", "town02"))
    return root


def test_dataset_items_have_the_model_shapes_and_labels(tiny_set: Path) -> None:
    ds = LeTFuserDataset(route_folders(tiny_set, towns={"town05"}))
    item = ds[4]
    assert item["rgb"].shape == (3, 160, 768) and item["depth"].shape == (1, 160, 768)
    assert item["semantics"].shape == (160, 768) and int(item["semantics"].max()) <= 22
    assert 0 <= int(item["command"]) < 6
    d, k, meas = ds.items[4]
    m, nxt = meas[k], meas[k + 1]
    expect = to_code_frame(nxt["x"] - m["x"], nxt["y"] - m["y"], m["theta"])
    assert np.allclose(item["waypoints"][0].numpy(), expect, atol=1e-5)
    # driving forward: the next position lies ahead, i.e. at negative y in the code's frame
    if m["speed"] > 1.0:
        assert item["waypoints"][0, 1] < 0
    tp = to_code_frame(m["x_command"] - m["x"], m["y_command"] - m["y"], m["theta"])
    assert np.allclose(item["target_point"].numpy(), tp)


def test_code_frame_convention() -> None:
    # facing east (theta 0): a point 10 m ahead → (0, −10); 3 m to the right (+y, south) → (3, 0)
    assert np.allclose(to_code_frame(10.0, 0.0, 0.0), (0.0, -10.0))
    assert np.allclose(to_code_frame(0.0, 3.0, 0.0), (3.0, 0.0))
    assert np.allclose(to_code_frame(0.0, -10.0, -math.pi / 2), (0.0, -10.0))  # facing north


class _Toy(torch.nn.Module):
    """A tiny two-head network with the shared parameters the weightings look for."""

    def __init__(self) -> None:
        super().__init__()
        self.cvt = torch.nn.Module()
        self.cvt.mlp = torch.nn.Linear(4, 4)
        self.necks_net = torch.nn.Sequential(torch.nn.Conv2d(4, 4, 1))
        self.head = torch.nn.Linear(4, 8)

    def forward(self, x: torch.Tensor) -> dict[str, torch.Tensor]:
        h = self.cvt.mlp(x)
        n = self.necks_net(h[:, :, None, None])[:, :, 0, 0]
        return {"a": self.head(h), "b": self.head(n)}


def _toy_losses(model: _Toy, x: torch.Tensor) -> dict[str, torch.Tensor]:
    o = model(x)
    backbone = {"seg", "red_light", "speed"}
    return {t: ((o["a"] if t in backbone else o["b"])[:, i] - (i + 1)).abs().mean() * (1 + 3 * i)
            for i, t in enumerate(TASKS)}


def test_mgn_as_coded_barely_moves_the_weights_but_gradnorm_does() -> None:
    torch.manual_seed(0)
    x = torch.randn(16, 4)
    out = {}
    for mode in ("mgn", "gradnorm"):
        model = _Toy()
        mtl = TaskWeighting(mode, model, lr=0.05)
        opt = torch.optim.SGD(model.parameters(), lr=0.01)
        for step in range(20):
            losses = _toy_losses(model, x)
            opt.zero_grad()
            mtl.total(losses).backward(retain_graph=True)
            mtl.step(losses, first_batch=step == 0, last_batch=step % 5 == 4)
            opt.step()
        out[mode] = mtl.weights.detach().numpy()
        assert out[mode].sum() == pytest.approx(sum(INITIAL_WEIGHTS), rel=1e-5)  # renormalised
        assert out[mode][TASKS.index("stop_sign")] == 0.0
    assert np.allclose(out["mgn"], INITIAL_WEIGHTS, atol=1e-6), "as coded, L_grad has no gradient to w"
    assert np.abs(out["gradnorm"] - np.array(INITIAL_WEIGHTS)).max() > 1e-3, "GradNorm moves the weights"


@pytest.mark.parametrize("config", ["lite", "paper"])
def test_one_step_lowers_the_loss_on_a_fixed_batch(tiny_set: Path, config: str) -> None:
    from torch.utils.data import DataLoader

    from letfuser_bench.agents.letfuser import build_model

    torch.manual_seed(0)
    ds = LeTFuserDataset(route_folders(tiny_set))
    batch = next(iter(DataLoader(ds, batch_size=2, shuffle=False)))
    model = build_model(config)
    model.train()
    opt = torch.optim.SGD(model.parameters(), lr=1e-4)
    w = torch.tensor(INITIAL_WEIGHTS)

    def loss() -> torch.Tensor:
        ls = task_losses(model(batch["rgb"], batch["depth"], batch["target_point"], batch["speed"], batch["command"]),
                         batch)
        return sum(w[i] * ls[t] for i, t in enumerate(TASKS))

    before = loss()
    opt.zero_grad()
    before.backward()
    opt.step()
    with torch.no_grad():
        after = loss()
    assert float(after) < float(before.detach())


def test_train_cli_checkpoints_and_resumes(tiny_set: Path, tmp_path: Path) -> None:
    from letfuser_bench.train import main

    out = tmp_path / "run"
    # validation on 4 evenly spaced frames: the whole smoke recording takes most of a minute per epoch
    common = ["--config", "lite", "--data", str(tiny_set), "--out", str(out), "--max-frames", "8",
              "--val-frames", "4", "--batch-size", "4", "--quiet"]
    assert main(common + ["--epochs", "1"]) == 0
    assert (out / "best.safetensors").exists() and (out / "last.pt").exists() and (out / "curves.png").exists()
    assert main(common + ["--epochs", "2", "--resume", str(out / "last.pt")]) == 0
    log = [json.loads(l) for l in (out / "log.jsonl").read_text().splitlines()]
    assert [r["epoch"] for r in log] == [1, 2]
    assert set(log[-1]["metrics"]) == {"Acc_TL", "MAE_SP", "BCE_SEG", "MAE_WP", "MAE_ST", "MAE_TH", "MAE_BR",
                                       "mIoU_SEG", "IoU_road", "IoU_vehicle", "IoU_pedestrian", "IoU_traffic_light",
                                       "recall_TL", "precision_TL"}
    assert 0.0 <= log[-1]["metrics"]["mIoU_SEG"] <= 1.0
    assert main(["--config", "huge", "--data", str(tiny_set)]) == 2


@pytest.mark.parametrize("twice", [False, True])
def test_segmentation_loss_equals_bce_plus_dice_on_the_one_hot_map(twice: bool) -> None:
    """The fast loss (no one-hot map, hand-written backward) has the paper's value and gradient."""
    import torch.nn.functional as F

    from letfuser_bench.training.losses import dice_loss, segmentation_loss

    torch.manual_seed(0)
    p = torch.rand(2, 23, 6, 10, dtype=torch.float64)
    p[0, 0, 0, 0], p[1, 2, 3, 4], p[0, 3, 3, 3] = 0.0, 1.0, 1e-8  # outside the clamp: no gradient
    labels = torch.randint(0, 23, (2, 6, 10))
    ref_p = p.clone().requires_grad_()
    clamped = ref_p.clamp(1e-6, 1 - 1e-6)
    onehot = F.one_hot(labels, 23).permute(0, 3, 1, 2).double()
    ref = F.binary_cross_entropy(clamped, onehot) + dice_loss(clamped, onehot)
    (3.7 * ref).backward()
    ours_p = p.clone().requires_grad_()
    ours = segmentation_loss(ours_p, labels, twice_differentiable=twice)
    (3.7 * ours).backward()  # a task weight: the incoming gradient must scale the result
    assert float(ours.detach()) == pytest.approx(float(ref.detach()), rel=1e-12)
    assert torch.allclose(ours_p.grad, ref_p.grad, rtol=1e-10, atol=1e-14)
    assert ours_p.grad[0, 0, 0, 0] == 0.0 and ours_p.grad[1, 2, 3, 4] == 0.0


def test_numba_segmentation_loss_matches_the_paper_loss_and_the_thread_count_does_not_matter() -> None:
    """The numba kernels (train's CPU path for float32 scores) give the one-hot BCE + Dice's value
    and gradient, the torch ops' to float32 rounding, and the same bits on 1, 2 or 3 threads."""
    import torch.nn.functional as F

    from letfuser_bench.training.losses import dice_loss, segmentation_loss

    torch.manual_seed(1)
    p = torch.rand(3, 23, 7, 11)
    p[0, 0, 0, 0], p[1, 2, 3, 4], p[2, 3, 3, 3] = 0.0, 1.0, 1e-8  # outside the clamp: no gradient
    labels = torch.randint(0, 23, (3, 7, 11))
    labels[0, 0, :3] = torch.tensor([-1, 23, 40])  # out of range: clamped to 0 and 22, as the torch path does
    ref_p = p.double().requires_grad_()
    lo, hi = (float(np.float32(v)) for v in (1e-6, 1 - 1e-6))  # float32 scores are clamped in float32
    clamped = ref_p.clamp(lo, hi)
    onehot = F.one_hot(labels.clamp(0, 22), 23).permute(0, 3, 1, 2).double()
    ref = F.binary_cross_entropy(clamped, onehot) + dice_loss(clamped, onehot)
    (2.5 * ref).backward()

    def run(backend: str, threads: int) -> tuple[float, torch.Tensor]:
        before = torch.get_num_threads()
        torch.set_num_threads(threads)
        try:
            x = p.clone().requires_grad_()
            loss = segmentation_loss(x, labels, backend=backend)
            (2.5 * loss).backward()
            return float(loss.detach()), x.grad
        finally:
            torch.set_num_threads(before)

    value, grad = run("numba", 2)
    assert value == pytest.approx(float(ref.detach()), rel=1e-6)
    assert torch.allclose(grad.double(), ref_p.grad, rtol=1e-5, atol=1e-12)
    assert grad[0, 0, 0, 0] == 0.0 and grad[1, 2, 3, 4] == 0.0 and grad[2, 3, 3, 3] == 0.0
    t_value, t_grad = run("torch", 2)
    assert value == pytest.approx(t_value, rel=1e-6) and torch.allclose(grad, t_grad, rtol=1e-5, atol=1e-12)
    for threads in (1, 3):
        v, g = run("numba", threads)
        assert v == value and torch.equal(g, grad), threads
    assert float(segmentation_loss(p, labels).detach()) == value  # auto picks numba for float32 CPU scores
    from letfuser_bench.training.losses import segmentation_bce, segmentation_bce_total

    bce = float(segmentation_bce(p.double().clamp(lo, hi), labels)[0].sum())  # validation's BCE_SEG sum
    assert segmentation_bce_total(p, labels) == pytest.approx(bce, rel=1e-9)
    assert segmentation_bce_total(p.double(), labels) == pytest.approx(
        float(segmentation_bce(p.double(), labels)[0].sum()))
    with pytest.raises(ValueError, match="float32 CPU scores"):
        segmentation_loss(p.double(), labels, backend="numba")
    with pytest.raises(ValueError, match="auto, numba, torch"):
        segmentation_loss(p, labels, backend="fast")


def test_numba_segmentation_loss_keeps_a_weighted_gradient_in_the_graph() -> None:
    """GradNorm differentiates ‖∂(w·L)/∂θ‖ by the task weight w (create_graph): the numba backward
    must keep w in that graph as the torch one does, or the segmentation weight never moves. NaN
    scores keep a NaN gradient on both paths, and an empty batch takes the torch path."""
    from letfuser_bench.training.losses import segmentation_loss

    torch.manual_seed(2)
    p = torch.rand(2, 23, 5, 7)
    labels = torch.randint(0, 23, (2, 5, 7))
    grads = {}
    for backend in ("numba", "torch"):
        w = torch.tensor(1.3, requires_grad=True)
        x = p.clone().requires_grad_()
        (g,) = torch.autograd.grad(w * segmentation_loss(x, labels, backend=backend), x, create_graph=True)
        (dw,) = torch.autograd.grad(g.norm(), w)  # as TaskWeighting.step takes it: with respect to w only
        grads[backend] = float(dw)
    assert grads["numba"] != 0.0 and grads["numba"] == pytest.approx(grads["torch"], rel=1e-5)
    nan = p.clone()
    nan[0, 1, 2, 3] = float("nan")
    for backend in ("numba", "torch"):
        x = nan.clone().requires_grad_()
        segmentation_loss(x, labels, backend=backend).backward()
        assert math.isnan(float(x.grad[0, 1, 2, 3])), backend
    empty = torch.rand(0, 23, 5, 7, requires_grad=True)
    assert math.isnan(float(segmentation_loss(empty, labels[:0]).detach()))
    with pytest.raises(ValueError, match="auto, numba, torch"):
        segmentation_loss(p, labels, twice_differentiable=True, backend="fast")


def test_routes_the_expert_did_not_complete_are_left_out(tiny_set: Path, tmp_path: Path) -> None:
    import shutil

    src = next(d for d in sorted(tiny_set.iterdir()) if d.name.startswith("town02"))
    blocked = tmp_path / "town03_1WN_route9"
    shutil.copytree(src, blocked)
    done = json.loads((blocked / "done").read_text())
    (blocked / "done").write_text(json.dumps(done | {"status": "Agent got blocked"}))
    assert route_folders(tmp_path) == []
    assert route_folders(tmp_path, completed_only=False) == [blocked]


def test_resumed_training_equals_an_uninterrupted_run(tiny_set: Path, tmp_path: Path) -> None:
    """Epochs of random draws (--epoch-frames), a validation subset, and resume bit for bit."""
    from letfuser_bench.agents.letfuser import build_model, load_weights
    from letfuser_bench.train import main

    common = ["--config", "lite", "--data", str(tiny_set), "--batch-size", "2", "--epoch-frames", "4",
              "--val-frames", "3", "--lr", "3e-4", "--quiet"]
    assert main(common + ["--epochs", "2", "--out", str(tmp_path / "straight")]) == 0
    assert main(common + ["--epochs", "1", "--out", str(tmp_path / "resumed")]) == 0
    assert main(common + ["--epochs", "2", "--out", str(tmp_path / "resumed"),
                          "--resume", str(tmp_path / "resumed" / "last.pt")]) == 0
    logs = {k: [json.loads(l) for l in (tmp_path / k / "log.jsonl").read_text().splitlines()]
            for k in ("straight", "resumed")}
    assert [r["val_total"] for r in logs["straight"]] == [r["val_total"] for r in logs["resumed"]]
    assert logs["straight"][-1]["epoch_frames"] == 4 and logs["straight"][-1]["val_frames"] == 3
    a, b = build_model("lite"), build_model("lite")
    load_weights(a, tmp_path / "straight" / "best.safetensors")
    load_weights(b, tmp_path / "resumed" / "best.safetensors")
    for (name, x), (_, y) in zip(a.state_dict().items(), b.state_dict().items()):
        assert torch.equal(x, y), name
    assert main(common + ["--epochs", "1", "--lr", "7", "--out", str(tmp_path / "bad")]) == 2
    assert not (tmp_path / "bad").exists()


def _measurement_folder(root: Path, track: list[tuple[float, float]], thetas: list[float] | None = None,
                        light: list[bool] | None = None, states: list[int] | None = None,
                        targets: list[tuple[float, float]] | None = None) -> Path:
    """A route folder holding only measurements: (x [m], speed [m/s]) per saved frame, with
    optional headings [rad], ``light_hazard`` flags, ``light_state`` values (default 3, off) and
    target points as world offsets (dx, dy) [m] from the ego (default 20 m along +x)."""
    folder = root / "town02_1WN_route0"
    (folder / "measurements").mkdir(parents=True)
    for k, (x, speed) in enumerate(track):
        dx, dy = targets[k] if targets else (20.0, 0.0)
        m = {"x": x, "y": 10.0, "theta": thetas[k] if thetas else 0.0, "speed": speed, "x_command": x + dx,
             "y_command": 10.0 + dy, "light_hazard": bool(light[k]) if light else False,
             "light_state": states[k] if states else 3}
        (folder / "measurements" / f"{k:04d}.json").write_text(json.dumps(m))
    return folder


def test_frame_kinds_tell_waiting_from_starting(tmp_path: Path) -> None:
    """Standing frames are "starting" exactly when the last label frame lies ≥ 0.5 m away."""
    from letfuser_bench.training.dataset import FRAME_KINDS

    #          0 stand     1 stand     2 stand     3 stand     4 moving    5 moving    6 moving
    track = [(0.0, 0.0), (0.0, 0.0), (0.0, 0.05), (0.0, 0.0), (0.1, 0.3), (0.6, 1.2), (1.5, 2.0),
             (2.9, 2.8), (4.8, 3.6), (6.8, 4.0)]
    ds = LeTFuserDataset([_measurement_folder(tmp_path, track)])
    kinds = ds.frame_kinds()
    # frame k's last label is frame k + 3: frame 0 → x 0.0 (waits), 1 → 0.1 (waits), 2 → 0.6 (starts),
    # 3 → 1.5 (starts); 4 (0.3 m/s) and later frames move
    assert [FRAME_KINDS[c] for c in kinds] == ["waiting", "waiting", "starting", "starting", "moving",
                                               "moving", "moving"]
    # --max-frames trains on a Subset: its kinds follow the subset's order
    from torch.utils.data import Subset

    from letfuser_bench.training.sampling import dataset_kinds

    assert dataset_kinds(Subset(ds, [3, 0, 6, 2])).tolist() == [2, 1, 0, 2]


def test_weighted_epoch_draw_follows_the_kind_weights() -> None:
    from letfuser_bench.training.sampling import epoch_sampler, kind_sampling_weights

    kinds = np.array([0] * 80 + [1] * 15 + [2] * 5)
    gen = torch.Generator()
    gen.manual_seed(3)
    plain = list(epoch_sampler(kind_sampling_weights(kinds, 1.0, 1.0), 50, gen))
    assert len(plain) == len(set(plain)) == 50  # as recorded: a draw without replacement
    gen.manual_seed(3)
    weights = kind_sampling_weights(kinds, 0.5, 4.0)
    assert weights[[0, 80, 95]].tolist() == [1.0, 0.5, 4.0]
    drawn = kinds[list(epoch_sampler(weights, 40000, gen))]
    expected = np.array([80.0, 15 * 0.5, 5 * 4.0]) / (80 + 7.5 + 20)
    assert np.allclose(np.bincount(drawn, minlength=3) / drawn.size, expected, atol=0.01)
    gen.manual_seed(3)
    assert (kinds[list(epoch_sampler(weights, 40000, gen))] == drawn).all()  # seeded


def test_train_cli_kind_weights_are_logged_and_checked(tiny_set: Path, tmp_path: Path,
                                                       capsys: pytest.CaptureFixture) -> None:
    from letfuser_bench.train import main

    out = tmp_path / "run"
    assert main(["--config", "lite", "--data", str(tiny_set), "--epochs", "1", "--out", str(out),
                 "--epoch-frames", "4", "--val-frames", "2", "--batch-size", "2", "--quiet",
                 "--wait-weight", "0.5", "--start-weight", "4"]) == 0
    entry = json.loads((out / "log.jsonl").read_text().splitlines()[-1])
    assert entry["options"]["wait_weight"] == 0.5 and entry["options"]["start_weight"] == 4.0
    train_set = LeTFuserDataset(route_folders(tiny_set, exclude={"town05"}))
    kinds = train_set.frame_kinds()
    weights = np.array([1.0, 0.5, 4.0])[kinds]
    assert (kinds > 0).any()  # the smoke drive starts from a standstill
    expected = {name: weights[kinds == code].sum() / weights.sum()
                for code, name in enumerate(("moving", "waiting", "starting"))}
    assert entry["kind_shares"] == pytest.approx(expected, abs=1e-4)
    capsys.readouterr()
    for flag, value in (("--start-weight", "0"), ("--wait-weight", "abc"), ("--start-weight", "inf"),
                        ("--wait-weight", "-1"), ("--start-weight", "1001"), ("--wait-weight", "nan")):
        bad = tmp_path / f"bad{flag}{value}"
        assert main(["--config", "lite", "--data", str(tiny_set), "--out", str(bad), flag, value]) == 2
        err = capsys.readouterr().err
        assert err.startswith(f"error: {flag} ") and err.count("\n") == 1 and not bad.exists()


@pytest.mark.parametrize("flag", ["--light-weight", "--turn-weight", "--red-start-weight", "--bend-weight",
                                  "--target-jitter", "--light-loss", "--tls-pool", "--lamp-weight",
                                  "--seg-balance"])
def test_the_flags_of_retired_trials_are_gone(tmp_path: Path, flag: str) -> None:
    from letfuser_bench.train import main

    with pytest.raises(SystemExit) as exit_:  # argparse: "unrecognized arguments", status 2
        main(["--data", str(tmp_path), "--out", str(tmp_path / "run"), flag, "1"])
    assert exit_.value.code == 2 and not (tmp_path / "run").exists()
    with pytest.raises(SystemExit):
        main(["--data", str(tmp_path), "--out", str(tmp_path / "run"), "--lamp-classes"])


def test_train_cli_without_the_speed_input_records_it_in_the_weights(tiny_set: Path, tmp_path: Path) -> None:
    from letfuser_bench.agents.letfuser import build_model
    from letfuser_bench.agents.letfuser.weights import WeightsError, load_weights, read_weights_config
    from letfuser_bench.train import main

    out = tmp_path / "run"
    assert main(["--config", "lite", "--data", str(tiny_set), "--epochs", "1", "--out", str(out),
                 "--epoch-frames", "4", "--val-frames", "2", "--batch-size", "2", "--quiet", "--no-speed-input"]) == 0
    assert json.loads((out / "log.jsonl").read_text().splitlines()[-1])["options"]["speed_input"] is False
    assert read_weights_config(out / "best.safetensors").speed_input is False
    load_weights(build_model("lite", speed_input=False), out / "best.safetensors")
    with pytest.raises(WeightsError, match="speed_input"):  # an agent must ask for the same network
        load_weights(build_model("lite"), out / "best.safetensors")


def test_reset_best_starts_a_new_stage_from_a_checkpoint(tiny_set: Path, tmp_path: Path,
                                                         capsys: pytest.CaptureFixture) -> None:
    from letfuser_bench.train import main

    out = tmp_path / "run"
    common = ["--config", "lite", "--data", str(tiny_set), "--out", str(out), "--epoch-frames", "4",
              "--val-frames", "2", "--batch-size", "2", "--quiet"]
    assert main(common + ["--epochs", "1"]) == 0
    ckpt = torch.load(out / "last.pt", weights_only=True)
    ckpt["best"] = 0.0  # a record no epoch can beat: without --reset-best nothing new would be kept
    ckpt["scheduler"]["best"], ckpt["scheduler"]["num_bad_epochs"] = 0.0, 3  # one more bad epoch halves the lr
    torch.save(ckpt, out / "last.pt")
    assert main(common + ["--epochs", "2", "--resume", str(out / "last.pt"), "--reset-best"]) == 0
    entry = json.loads((out / "log.jsonl").read_text().splitlines()[-1])
    assert entry["epoch"] == 2 and entry["best"] == entry["val_total"] > 0.0
    assert entry["lr"] == entry["options"]["lr"]  # the plateau record was cleared too
    info = json.loads((out / "best.json").read_text())
    assert info["extra"]["epoch"] == 2
    lines = (out / "log.jsonl").read_text()
    assert main(common + ["--epochs", "3", "--reset-best"]) == 2  # nothing to start from
    # a stage that drops the speed input must say so: resuming across the switch needs --reset-best
    assert main(common + ["--epochs", "3", "--resume", str(out / "last.pt"), "--no-speed-input"]) == 2
    assert "--reset-best" in capsys.readouterr().err
    assert (out / "log.jsonl").read_text() == lines  # nothing written
    junk = tmp_path / "junk.pt"
    junk.write_bytes(b"not a checkpoint")
    assert main(common + ["--epochs", "3", "--resume", str(junk)]) == 2
    assert "not a readable training checkpoint" in capsys.readouterr().err
    torch.save({"model": {}}, junk)
    assert main(common + ["--epochs", "3", "--resume", str(junk)]) == 2
    assert "missing optimizer" in capsys.readouterr().err
    assert (out / "log.jsonl").read_text() == lines
    bad = tmp_path / "bad"
    assert main(["--config", "lite", "--data", str(tiny_set), "--out", str(bad), "--no-speed-input",
                 "--speed-dropout", "0.3"]) == 2
    assert not bad.exists()


@pytest.mark.parametrize("flag, value", [("--lr", "fast"), ("--epochs", "2.5"), ("--speed-dropout", "half"),
                                         ("--batch-size", "x"), ("--val-frames", "")])
def test_a_non_numeric_flag_is_named(tmp_path: Path, capsys: pytest.CaptureFixture, flag: str, value: str) -> None:
    from letfuser_bench.train import main

    out = tmp_path / "run"
    assert main(["--data", str(tmp_path), "--out", str(out), flag, value]) == 2
    message = capsys.readouterr().err
    assert message.startswith(f"error: {flag} ") and "give a" in message and not out.exists()


def test_train_cli_init_from_a_weights_file(tiny_set: Path, tmp_path: Path,
                                                               capsys: pytest.CaptureFixture) -> None:
    from letfuser_bench.agents.letfuser import build_model
    from letfuser_bench.agents.letfuser.weights import load_weights, save_weights
    from letfuser_bench.train import main

    first, tuned = tmp_path / "first", tmp_path / "tuned"
    common = ["--config", "lite", "--data", str(tiny_set), "--epoch-frames", "4", "--val-frames", "2",
              "--batch-size", "2", "--quiet", "--no-speed-input"]
    assert main(common + ["--out", str(first), "--epochs", "1"]) == 0
    start = dict(load_weights(build_model("lite", speed_input=False), first / "best.safetensors").named_parameters())
    # --init with --epochs 1 and a tiny lr: epoch 1 of a new run whose network starts from the file's
    assert main(common + ["--out", str(tuned), "--epochs", "1", "--lr", "1e-9",
                          "--init", str(first / "best.safetensors")]) == 0
    entry = json.loads((tuned / "log.jsonl").read_text().splitlines()[-1])
    assert entry["epoch"] == 1 and entry["options"]["init"] == str(first / "best.safetensors")
    after = load_weights(build_model("lite", speed_input=False), tuned / "best.safetensors")
    tuned_params = dict(after.named_parameters())
    drift = max(float((tuned_params[k] - v).detach().abs().max()) for k, v in start.items())
    assert drift < 1e-5  # started from the file's parameters, not from a fresh initialisation
    fresh = dict(build_model("lite", speed_input=False).named_parameters())
    assert max(float((fresh[k] - v).detach().abs().max()) for k, v in start.items()) > 1e-2
    other = tmp_path / "pid_only.safetensors"  # a network without the control branch: other tensors
    save_weights(build_model("lite", no_control_branch=True), other)
    for extra, problem in ((["--init", str(other), "--no-speed-input"], "tensors do not fit"),
                           (["--init", str(first / "best.safetensors"), "--no-speed-input", "--resume",
                             str(first / "last.pt")], "exclude each other"),
                           (["--init", str(tmp_path / "none.safetensors"), "--no-speed-input"],
                            "no such weights file")):
        bad = tmp_path / "bad"
        args = ["--config", "lite", "--data", str(tiny_set), "--out", str(bad), "--quiet", "--epochs", "1"] + extra
        assert main(args) == 2
        assert problem in capsys.readouterr().err
        assert not bad.exists()


def test_segmentation_iou_names_the_classes_a_decoder_never_predicts() -> None:
    from letfuser_bench.training.metrics import segmentation_confusion, segmentation_iou

    labels = torch.full((1, 4, 4), 7)  # road, with a 2x2 vehicle and one traffic-light pixel
    labels[0, :2, :2] = 10
    labels[0, 3, 3] = 18
    exact = torch.zeros(1, 23, 4, 4).scatter_(1, labels.unsqueeze(1), 1.0)
    iou = segmentation_iou(segmentation_confusion(exact, labels))
    assert iou["mIoU_SEG"] == 1.0 and iou["IoU_vehicle"] == 1.0 and iou["IoU_traffic_light"] == 1.0
    assert math.isnan(iou["IoU_pedestrian"])  # no pedestrian pixel: not counted in the mean either
    road_only = torch.zeros(1, 23, 4, 4)
    road_only[:, 7] = 1.0  # a decoder that paints everything road
    iou = segmentation_iou(segmentation_confusion(road_only, labels))
    assert iou["IoU_vehicle"] == 0.0 and iou["IoU_traffic_light"] == 0.0
    assert iou["IoU_road"] == pytest.approx(11 / 16) and iou["mIoU_SEG"] == pytest.approx(11 / 48)


def test_validate_cli_reproduces_the_training_log_and_names_bad_input(tiny_set: Path, tmp_path: Path,
                                                                      capsys: pytest.CaptureFixture) -> None:
    from letfuser_bench.train import main as train_main
    from letfuser_bench.validate import main

    run = tmp_path / "run"
    assert train_main(["--config", "lite", "--data", str(tiny_set), "--out", str(run), "--epochs", "1",
                       "--epoch-frames", "2", "--val-frames", "3", "--batch-size", "2", "--quiet"]) == 0
    capsys.readouterr()
    logged = json.loads((run / "log.jsonl").read_text().splitlines()[-1])
    assert main([str(run / "best.safetensors"), "--data", str(tiny_set), "--val-frames", "3", "--batch-size", "2",
                 "--quiet"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["val_frames"] == 3 and out["val_total"] == pytest.approx(logged["val_total"], rel=1e-5)
    for k, v in logged["metrics"].items():  # None: a class without labelled pixels (strict JSON, no NaN)
        assert ((out["metrics"][k] is None) if v is None
                else out["metrics"][k] == pytest.approx(v, rel=1e-5, abs=1e-7)), k
    (tmp_path / "junk.safetensors").write_bytes(b"not a weights file")
    for args, problem in (([str(tmp_path / "junk.safetensors"), "--data", str(tiny_set)], "junk.safetensors"),
                          ([str(run / "best.safetensors"), "--data", str(tmp_path / "none")], "no such folder"),
                          ([str(run / "best.safetensors"), "--data", str(tiny_set), "--val-frames", "x"],
                           "--val-frames 'x': give an integer")):
        assert main(args + ["--quiet"]) == 2
        err = capsys.readouterr().err
        assert problem in err and err.count("\n") == 1


def test_train_cli_model_options_widen_the_decoder_from_a_weights_file(tiny_set: Path, tmp_path: Path,
                                                                       capsys: pytest.CaptureFixture) -> None:
    """``--model-options`` builds another network; ``--init`` loads every tensor that still fits,
    leaves the rest fresh and lists them; the weights file records the config, so it loads as is."""
    from letfuser_bench.agents.letfuser import build_model
    from letfuser_bench.agents.letfuser.weights import load_weights, read_weights_config, save_weights
    from letfuser_bench.train import main

    first, wide = tmp_path / "first", tmp_path / "wide"
    common = ["--config", "lite", "--data", str(tiny_set), "--epoch-frames", "2", "--val-frames", "2",
              "--batch-size", "2", "--quiet"]
    options = '{"decoder_channels": [64, 32, 16, 8], "final_channels": 8}'
    assert main(common + ["--out", str(first), "--epochs", "1"]) == 0
    assert main(common + ["--out", str(wide), "--epochs", "1", "--lr", "1e-9", "--model-options", options,
                          "--init", str(first / "best.safetensors")]) == 0
    entry = json.loads((wide / "log.jsonl").read_text().splitlines()[-1])
    assert entry["options"]["model_options"] == {"decoder_channels": [64, 32, 16, 8], "final_channels": 8}
    fresh = set(entry["init_fresh"])
    assert fresh and all(k.split(".")[0] in ("conv1_ss_f", "conv0_ss_f", "final_ss_f") for k in fresh)
    assert any(k.startswith("final_ss_f") for k in fresh) and not any(k.startswith("conv3_ss_f") for k in fresh)
    cfg = read_weights_config(wide / "best.safetensors")
    assert cfg.decoder_channels == (64, 32, 16, 8) and cfg.final_width == 8
    tuned = dict(load_weights(build_model(cfg), wide / "best.safetensors").named_parameters())
    start = dict(load_weights(build_model("lite"), first / "best.safetensors").named_parameters())
    kept = [k for k in start if k not in fresh]
    assert kept and max(float((tuned[k] - start[k]).detach().abs().max()) for k in kept) < 1e-5
    # as an agent builds it
    assert build_model("lite", decoder_channels=[64, 32, 16, 8], final_channels=8).config == cfg
    capsys.readouterr()
    lines = (wide / "log.jsonl").read_text()
    resume = ["--out", str(wide), "--epochs", "2", "--lr", "1e-9", "--resume", str(wide / "last.pt")]
    assert main(common + resume) == 2
    assert "--model-options" in capsys.readouterr().err and (wide / "log.jsonl").read_text() == lines
    # the run's own --lr (its optimiser state holds it); --init only started the run
    assert main(common + resume + ["--model-options", options]) == 0
    assert len((wide / "log.jsonl").read_text().splitlines()) == 2
    other = tmp_path / "pid_only.safetensors"  # another network: only the options' fields may differ
    save_weights(build_model("lite", no_control_branch=True), other)
    for value, init, problem in (("not json", None, "give a JSON object"), ("[8]", None, "give a JSON object"),
                                 ('{"decoder_width": 8}', None, "unknown LeTFuserConfig field"),
                                 ('{"name": "paper"}', None, "its own flag (--config)"),
                                 ('{"speed_input": false}', None, "--no-speed-input"),
                                 ('{"decoder_channels": [64, 32]}', None, "4 positive integers"),
                                 ('{"final_channels": 0}', None, "positive integer"),
                                 ('{"rgb_effnet": {"width_mult": 2}}', None, "nested configs"),
                                 (options, other, "differs in control_branch")):
        bad = tmp_path / "bad"
        assert main(common + ["--out", str(bad), "--epochs", "1", "--model-options", value]
                    + (["--init", str(init)] if init else [])) == 2
        err = capsys.readouterr().err
        assert problem in err and err.count("\n") == 1 and not bad.exists()


def test_init_into_a_deeper_cvt_starts_as_the_files_network(tmp_path: Path) -> None:
    """Blocks added by ``"cvt_stages"`` options start as the identity (zeroed residual outputs),
    so the deeper network computes the file's function exactly, and gradients still reach them."""
    from letfuser_bench.agents.letfuser import build_model
    from letfuser_bench.agents.letfuser.weights import save_weights
    from letfuser_bench.training.checkpoints import init_from as _init_from

    torch.manual_seed(0)
    source = build_model("lite", speed_input=False)
    for p in source.parameters():  # away from any zero init, so a copied block cannot pass as identity
        p.data.add_(0.01 * torch.randn_like(p))
    path = tmp_path / "source.safetensors"
    save_weights(source, path)
    options = {"cvt_stages": [{}, {"depth": 2}, {"depth": 3}]}
    deep = build_model("lite", speed_input=False, **options)
    changes, fresh = _init_from(deep, str(path), tuple(options))
    assert changes == ["cvt_stages[1].depth: 1 != 2", "cvt_stages[2].depth: 1 != 3"]
    assert {k.split(".attn.")[0].split(".mlp.")[0].split(".norm")[0] for k in fresh} == {
        "cvt.stages.1.layers.1", "cvt.stages.2.layers.1", "cvt.stages.2.layers.2"}
    g = torch.Generator().manual_seed(1)
    rgb, depth = torch.rand(2, 3, 160, 768, generator=g) * 255, torch.rand(2, 1, 160, 768, generator=g) * 40
    tp, speed, cmd = torch.tensor([[0.5, 20.0], [-3.0, 12.0]]), torch.zeros(2, 1), torch.tensor([3, 1])
    source.eval(), deep.eval()
    with torch.no_grad():
        want, got = source(rgb, depth, tp, speed, cmd), deep(rgb, depth, tp, speed, cmd)
    for key in ("segmentation", "waypoints", "red_light", "speed", "steer", "throttle", "brake"):
        assert torch.equal(want[key], got[key]), key
    deep.train()
    out = deep(rgb[:1], depth[:1], tp[:1], speed[:1], cmd[:1])
    (out["waypoints"].sum() + out["segmentation"].mean()).backward()
    new_output = dict(deep.named_parameters())["cvt.stages.2.layers.2.mlp.fc2.weight"]
    assert float(new_output.detach().abs().max()) == 0.0 and float(new_output.grad.abs().max()) > 0.0


def test_train_cli_cvt_stage_options_from_a_weights_file(tiny_set: Path, tmp_path: Path,
                                                        capsys: pytest.CaptureFixture) -> None:
    """``--model-options '{"cvt_stages": ...}'`` with ``--init``: the log names the changed stages,
    the weights file records the deeper encoder, and bad stage options exit 2 with one line."""
    from letfuser_bench.agents.letfuser import build_model
    from letfuser_bench.agents.letfuser.weights import load_weights, read_weights_config
    from letfuser_bench.train import main

    first, deep = tmp_path / "first", tmp_path / "deep"
    common = ["--config", "lite", "--data", str(tiny_set), "--epoch-frames", "2", "--val-frames", "2",
              "--batch-size", "2", "--quiet"]
    options = '{"cvt_stages": [{}, {"depth": 2}, {}]}'
    assert main(common + ["--out", str(first), "--epochs", "1"]) == 0
    assert main(common + ["--out", str(deep), "--epochs", "1", "--model-options", options,
                          "--init", str(first / "best.safetensors")]) == 0
    entry = json.loads((deep / "log.jsonl").read_text().splitlines()[-1])
    assert entry["init_changes"] == ["cvt_stages[1].depth: 1 != 2"]
    assert entry["init_fresh"] and all(k.startswith("cvt.stages.1.layers.1.") for k in entry["init_fresh"])
    cfg = read_weights_config(deep / "best.safetensors")
    assert [s.depth for s in cfg.cvt_stages] == [0, 2, 1]
    load_weights(build_model("lite", cvt_stages=[{}, {"depth": 2}, {}]), deep / "best.safetensors")
    capsys.readouterr()
    for value, problem in (('{"cvt_stages": [{}, {"depth": 2}]}', "give a list of 3 objects"),
                           ('{"cvt_stages": [{}, {"heads": 2}, {}]}', "unknown field(s) ['heads']")):
        bad = tmp_path / "bad"
        assert main(common + ["--out", str(bad), "--epochs", "1", "--model-options", value]) == 2
        err = capsys.readouterr().err
        assert problem in err and err.count("\n") == 1 and not bad.exists()


def test_train_cli_device_flag_trains_where_it_is_told_and_names_an_unreachable_device(
        tiny_set: Path, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    """``--device cpu`` is the default run bit for bit and is logged; a device this machine cannot
    reach (no CUDA here, or an unknown name) exits 2 with the fix, before anything is written."""
    from letfuser_bench.train import main
    from letfuser_bench.training.trainer import resolve_device

    common = ["--config", "lite", "--data", str(tiny_set), "--batch-size", "2", "--epoch-frames", "2",
              "--val-frames", "2", "--epochs", "1", "--quiet"]
    assert main(common + ["--out", str(tmp_path / "default")]) == 0
    assert main(common + ["--out", str(tmp_path / "cpu"), "--device", "cpu"]) == 0
    logs = [json.loads((tmp_path / k / "log.jsonl").read_text()) for k in ("default", "cpu")]
    assert logs[0]["device"] == logs[1]["device"] == "cpu"
    assert logs[0]["val_total"] == logs[1]["val_total"]
    from letfuser_bench.agents.letfuser.weights import read_weights

    a, b = (read_weights(tmp_path / k / "best.safetensors")[0] for k in ("default", "cpu"))
    assert a.keys() == b.keys() and all(torch.equal(a[k], b[k]) for k in a)
    capsys.readouterr()
    bad = [("tpu", "give cpu, cuda or cuda:N"), ("cuda:x", "give cpu, cuda or cuda:N")]
    if not torch.cuda.is_available():
        bad.append(("cuda", "--device cpu"))
    else:
        bad.append((f"cuda:{torch.cuda.device_count()}", "CUDA device(s)"))
    for device, fix in bad:
        out = tmp_path / f"bad_{device.replace(':', '_')}"
        assert main(common + ["--out", str(out), "--device", device]) == 2
        err = capsys.readouterr().err
        assert f"--device {device}" in err.replace("'", "") and fix in err and err.count("\n") == 1, err
        assert not out.exists()
        with pytest.raises(ValueError):
            resolve_device(device)
    assert resolve_device("cpu") == torch.device("cpu")


def test_validate_cli_names_an_unreachable_device(tiny_set: Path, tmp_path: Path,
                                                  capsys: pytest.CaptureFixture) -> None:
    from letfuser_bench.agents.letfuser import build_model, save_weights
    from letfuser_bench.validate import main

    weights = save_weights(build_model("lite"), tmp_path / "w.safetensors")
    assert main([str(weights), "--data", str(tiny_set), "--val-frames", "2", "--device", "tpu", "--quiet"]) == 2
    err = capsys.readouterr().err
    assert "--device 'tpu'" in err and err.count("\n") == 1


def test_task_weights_live_on_the_networks_device() -> None:
    """The MGN / GradNorm weights are made beside the network, so a GPU run never mixes devices
    (the meta device stands in for a GPU here: it refuses to mix with CPU tensors as CUDA does)."""
    from letfuser_bench.agents.letfuser import build_model

    model = build_model("lite").to("meta")
    for mode in ("mgn", "gradnorm", "none"):
        w = TaskWeighting(mode, model, lr=1e-4)
        assert w.weights.device.type == "meta" and w.device.type == "meta"
    assert TaskWeighting("mgn", build_model("lite"), lr=1e-4).weights.device.type == "cpu"


def test_batches_move_to_the_device_and_checkpoints_come_back_to_the_cpu() -> None:
    from letfuser_bench.training.checkpoints import to_cpu as _to_cpu
    from letfuser_bench.training.trainer import batch_to

    batch = {"rgb": torch.zeros(1, 3, 2, 2), "command": torch.tensor([1]), "name": "route0"}
    moved = batch_to(batch, torch.device("meta"))
    assert moved["rgb"].device.type == "meta" and moved["command"].device.type == "meta"
    assert moved["name"] == "route0" and batch["rgb"].device.type == "cpu"
    state = {"model": {"w": torch.ones(2, device="meta")}, "opt": [torch.zeros(1)], "epoch": 3}
    with pytest.raises(NotImplementedError):  # a meta tensor holds no data to copy; the walk reaches it
        _to_cpu(state)
    plain = {"model": {"w": torch.ones(2)}, "opt": (torch.zeros(1),), "epoch": 3}
    back = _to_cpu(plain)
    assert back["epoch"] == 3 and isinstance(back["opt"], tuple) and torch.equal(back["model"]["w"], torch.ones(2))


def test_train_options_are_frozen_checked_and_name_every_field_that_differs_on_resume() -> None:
    import dataclasses

    from letfuser_bench.training.options import RESUME_FREE, TrainOptions, resume_conflicts

    o = TrainOptions(config="lite", data="D", lr=4e-4, epoch_frames=3000, model_options={"final_channels": 8})
    with pytest.raises(dataclasses.FrozenInstanceError):
        o.lr = 1e-3  # type: ignore[misc]
    stored = o.to_dict()
    assert json.loads(json.dumps(stored)) == stored  # plain values: torch.load(weights_only=True) and JSON hold them
    # the stages of the shipped recipe change these on --resume
    stage = dataclasses.replace(o, epochs=80, resume="last.pt", data="D2", speed_dropout=0.3, wait_weight=0.5,
                                start_weight=4.0, device="cpu", workers=2, threads=1, quiet=True)
    assert resume_conflicts(stored, stage) == []
    changed = dataclasses.replace(o, resume="last.pt", lr=1e-4, batch_size=4, model_options={})
    assert resume_conflicts(stored, changed) == [
        '--model-options: {"final_channels": 8} → {}', "--batch-size: 20 → 4", "--lr: 0.0004 → 0.0001"]
    no_speed = dataclasses.replace(o, resume="last.pt", speed_input=False)
    assert resume_conflicts(stored, no_speed) == ["--no-speed-input: true → false"]
    assert resume_conflicts(stored, dataclasses.replace(no_speed, reset_best=True)) == []  # a new stage
    assert resume_conflicts({"speed_input": True, "model_options": {}}, dataclasses.replace(o, resume="x")) == [
        '--model-options: {} → {"final_channels": 8}']  # a checkpoint from before the options were stored
    assert RESUME_FREE <= set(TrainOptions.field_names())
    for bad, problem in (({"config": "huge"}, "--config"), ({"weighting": "max"}, "--weighting"),
                         ({"lr": 2.0}, "--lr"), ({"wait_weight": 0.0}, "--wait-weight"),
                         ({"speed_dropout": 1.0}, "--speed-dropout"), ({"reset_best": True}, "--reset-best needs"),
                         ({"init": "w", "resume": "c"}, "exclude each other"),
                         ({"model_options": {"speed_input": False}}, "--no-speed-input")):
        with pytest.raises(ValueError, match=problem):
            TrainOptions(**{"config": "lite", "data": "D", **bad})
