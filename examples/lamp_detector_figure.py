"""Draw what the lamp detector sees on town05 recordings (``agents/letfuser/lamp_detector.png``).

    python examples/lamp_detector_figure.py DETECTOR.safetensors DATA OUT.png [--seed 3]

Three strips of DATA's town05 frames, drawn at random with the seed: one whose own light is red
within 15 m and on which the detector fires (p ≥ 0.9), one at a green light on which it does not
(p < 0.1), and one whose own light is red farther off, labelled 0, on which it fires. Boxes
outline the stride-2 cells it scores as a lit lamp (red, yellow, green boxes for the colours); the
band above each strip names the frame, its labels and the detector's red-light probability.
"""
from __future__ import annotations

import argparse

import cv2
import numpy as np
import torch

from agents.letfuser.lamp_detector import load_lamp_detector
from letfuser_bench.train_lamps import VAL_TOWN, lamp_frames, load_frame

_BOX = [(0, 0, 255), (0, 200, 255), (0, 255, 0)]  # BGR: red, yellow, green lamps
_STATES = ["green", "yellow", "red", "none"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("detector")
    ap.add_argument("data")
    ap.add_argument("out")
    ap.add_argument("--seed", type=int, default=3)
    args = ap.parse_args()
    model, _ = load_lamp_detector(args.detector)
    frames = [f for f in lamp_frames(args.data) if f.town == VAL_TOWN]
    scores = np.empty(len(frames))
    with torch.inference_mode():
        for i, f in enumerate(frames):
            scores[i] = float(model(torch.from_numpy(load_frame(f)[0][None]))["red_light"][0])
    label = np.array([f.red_light for f in frames])
    state = np.array([f.light_state for f in frames])
    rng = np.random.default_rng(args.seed)
    wanted = [(label == 1) & (scores >= 0.9), (state == 0) & (scores < 0.1), (state == 2) & (label == 0) & (scores >= 0.9)]
    rows = []
    for mask in wanted:
        if not mask.any():
            continue
        i = int(rng.choice(np.nonzero(mask)[0]))
        rgb, _ = load_frame(frames[i])
        with torch.inference_mode():
            prob = torch.sigmoid(model.lamp_logits(torch.from_numpy(rgb[None]))[0]).numpy()
        img = cv2.resize(np.ascontiguousarray(rgb.transpose(1, 2, 0)[:, :, ::-1]), None, fx=2, fy=2,
                         interpolation=cv2.INTER_NEAREST)
        for k, colour in enumerate(_BOX):
            _, _, stats, _ = cv2.connectedComponentsWithStats((prob[k] > 0.5).astype(np.uint8))
            for x, y, w, h, _ in stats[1:] * np.array([4, 4, 4, 4, 1]):
                cv2.rectangle(img, (int(x) - 6, int(y) - 6), (int(x + w) + 6, int(y + h) + 6), colour, 2)
        f = frames[i]
        text = (f"{f.rgb.split('/')[-3]} frame {i}: red_light label {f.red_light}, own light "
                f"{_STATES[f.light_state]}, detector p = {scores[i]:.2f}")
        band = np.full((28, img.shape[1], 3), 255, np.uint8)
        cv2.putText(band, text, (6, 20), cv2.FONT_HERSHEY_SIMPLEX, 0.6, (0, 0, 0), 1, cv2.LINE_AA)
        rows.append(np.vstack([band, img]))
    cv2.imwrite(args.out, np.vstack(rows))


if __name__ == "__main__":
    main()
