"""Top-down ``rgb_array`` pictures of a town for debugging and videos.

The static layer (roads, sidewalks, crosswalks, lane lines) is drawn once per
town and scale; each frame crops it around a centre and draws the lights with
their state and every actor on top. A picture of a whole town (as in
``docs/towns/``)::

    python -m letfuser_bench.envs.world.topdown --town town02 --out docs/towns/town02.png
"""
from __future__ import annotations

import argparse
import sys
from pathlib import Path

import cv2
import numpy as np

from letfuser_bench.envs.world.geometry import BoxSet, box_corners_2d
from letfuser_bench.envs.world.signals import LightState
from letfuser_bench.envs.world.town import Town

__all__ = ["TopDownRenderer", "main"]

OVERVIEW_PIXELS_PER_METRE = 1.5  #: scale of a whole-town picture [px/m]

_ROAD = (70, 70, 74)
_JUNCTION = (80, 80, 86)
_SIDEWALK = (170, 165, 155)
_GROUND = (95, 120, 80)
_LINE = (235, 235, 235)
_OBJECT_COLORS = {"building": None, "parked_car": None, "tree": (60, 110, 40), "lamp": (90, 90, 90),
                  "light_pole": (40, 40, 40), "stop_sign": (200, 20, 20), "guard_rail": (190, 190, 195),
                  "fence": (120, 90, 70)}
_LIGHT_RGB = {LightState.GREEN: (40, 220, 40), LightState.YELLOW: (240, 200, 20), LightState.RED: (230, 30, 30)}


class TopDownRenderer:
    """Renders a town from above.

    Args:
        town: the town.
        pixels_per_metre: scale [px/m].
    """

    def __init__(self, town: Town, pixels_per_metre: float = 3.0) -> None:
        self.town = town
        self.ppm = float(pixels_per_metre)
        x0, y0, x1, y1 = town.bounds
        self.origin = np.array([x0, y0])
        w = int(np.ceil((x1 - x0) * self.ppm))
        h = int(np.ceil((y1 - y0) * self.ppm))
        self.static = np.empty((h, w, 3), np.uint8)
        self.static[:] = _GROUND
        self._draw_static()

    def _px(self, xy: np.ndarray) -> np.ndarray:
        return np.round((np.asarray(xy) - self.origin) * self.ppm * 4).astype(np.int32)  # 2 fractional bits

    def _draw_static(self) -> None:
        img = self.static
        town = self.town
        lanes = town.graph.lanes
        sh = 2
        for lane in range(lanes.n):
            poly = lanes.polyline(lane)
            thick = max(int(round(lanes.width[lane] * self.ppm)), 1)
            color = _JUNCTION if lanes.junction[lane] >= 0 else _ROAD
            cv2.polylines(img, [self._px(poly)], False, color, thick, cv2.LINE_AA, sh)
        for j in town.graph.junctions:
            if j.is_intersection:
                cv2.fillConvexPoly(img, self._px(j.box_polygon()), _JUNCTION, cv2.LINE_AA, sh)
        for b in town.sidewalks.blocks:
            cv2.fillPoly(img, [self._px(b.outline)], _SIDEWALK, cv2.LINE_AA, sh)
            cv2.fillPoly(img, [self._px(b.inner)], tuple(int(c * 0.9) for c in _GROUND), cv2.LINE_AA, sh)
        for cw in town.sidewalks.crosswalks:
            cv2.polylines(img, [self._px(cw.corners)], True, _LINE, 1, cv2.LINE_AA, sh)
        objs = [o for o in town.scenery.objects if o.kind in _OBJECT_COLORS]
        if objs:
            corners = box_corners_2d(np.array([o.center for o in objs]), np.array([o.length for o in objs]),
                                     np.array([o.width for o in objs]), np.array([o.yaw for o in objs]))
            for o, c in zip(objs, corners):
                color = o.color if o.kind in ("building", "parked_car") else _OBJECT_COLORS[o.kind]
                cv2.fillConvexPoly(img, self._px(c), tuple(int(v) for v in color), cv2.LINE_AA, sh)
                if o.kind == "tree":
                    cv2.circle(img, tuple(self._px(o.center)), int(1.6 * self.ppm * 4), (60, 110, 40), -1,
                               cv2.LINE_AA, sh)
        # lane lines between parallel lanes
        for street in town.graph.streets:
            for ids in (street.lanes_ab, street.lanes_ba):
                for a in ids[1:]:
                    poly = lanes.polyline(a)
                    h = np.arctan2(np.gradient(poly[:, 1]), np.gradient(poly[:, 0]))
                    edge = poly - 0.5 * lanes.width[a] * np.column_stack([-np.sin(h), np.cos(h)])
                    for k in range(0, len(edge) - 6, 12):
                        cv2.line(img, tuple(self._px(edge[k])), tuple(self._px(edge[k + 6])), _LINE, 1, cv2.LINE_AA, sh)

    def render(
        self,
        centre: np.ndarray,
        size_px: tuple[int, int] = (400, 400),
        boxes: BoxSet | None = None,
        lane_state: np.ndarray | None = None,
        ego_box: tuple[float, float, float, float, float] | None = None,
        route: np.ndarray | None = None,
    ) -> np.ndarray:
        """An (H, W, 3) uint8 RGB picture centred on ``centre`` [m].

        Args:
            boxes: actors to draw (their colour).
            lane_state: (n_lanes,) light states, drawn as bars at the stop lines.
            ego_box: (x, y, yaw, length, width) of the ego [m, m, rad, m, m].
            route: (N, 2) route polyline to draw [m].
        """
        w, h = size_px
        c = (np.asarray(centre, np.float64) - self.origin) * self.ppm
        x0, y0 = int(round(c[0] - w / 2)), int(round(c[1] - h / 2))
        out = np.empty((h, w, 3), np.uint8)
        out[:] = _GROUND
        sy0, sx0 = max(y0, 0), max(x0, 0)
        sy1, sx1 = min(y0 + h, self.static.shape[0]), min(x0 + w, self.static.shape[1])
        if sy1 > sy0 and sx1 > sx0:
            out[sy0 - y0 : sy1 - y0, sx0 - x0 : sx1 - x0] = self.static[sy0:sy1, sx0:sx1]
        shift = np.array([x0, y0]) / self.ppm

        def px(xy: np.ndarray) -> np.ndarray:
            return np.round((np.asarray(xy) - self.origin - shift) * self.ppm * 4).astype(np.int32)

        lanes = self.town.graph.lanes
        if route is not None and len(route) > 1:
            cv2.polylines(out, [px(route)], False, (60, 140, 255), max(1, int(self.ppm)), cv2.LINE_AA, 2)
        if lane_state is not None:
            for lane in np.flatnonzero(lane_state != LightState.OFF):
                end = lanes.polyline(lane)[-1]
                hd = lanes.heading(np.array([lane]), np.array([lanes.length[lane]]))[0]
                n = np.array([-np.sin(hd), np.cos(hd)]) * 0.5 * lanes.width[lane]
                cv2.line(out, tuple(px(end - n)), tuple(px(end + n)), _LIGHT_RGB[LightState(int(lane_state[lane]))],
                         max(2, int(self.ppm)), cv2.LINE_AA, 2)
        if boxes is not None and len(boxes):
            corners = boxes.corners_2d()
            order = np.argsort(boxes.z0, kind="stable")
            for k in order:
                col = tuple(int(v) for v in boxes.color[k])
                cv2.fillConvexPoly(out, px(corners[k]), col, cv2.LINE_AA, 2)
        if ego_box is not None:
            x, y, yaw, length, width = ego_box
            corners = box_corners_2d(np.array([[x, y]]), np.array([length]), np.array([width]), np.array([yaw]))[0]
            cv2.fillConvexPoly(out, px(corners), (0, 200, 255), cv2.LINE_AA, 2)
            nose = np.array([x, y]) + 0.5 * length * np.array([np.cos(yaw), np.sin(yaw)])
            cv2.line(out, tuple(px([x, y])), tuple(px(nose)), (0, 0, 0), 1, cv2.LINE_AA, 2)
        return out


def main(argv: list[str] | None = None) -> int:
    """Write a PNG of a whole town's static layer (roads, blocks, crosswalks, scenery)."""
    from letfuser_bench.envs.world.town import TOWN_NAMES, make_town

    ap = argparse.ArgumentParser(description="Draw a whole town from above into a PNG.")
    ap.add_argument("--town", required=True, help=f"one of {', '.join(TOWN_NAMES)}")
    ap.add_argument("--out", required=True, help="PNG file to write")
    ap.add_argument("--ppm", default=str(OVERVIEW_PIXELS_PER_METRE), help="pixels per metre (more than 0, at most 10)")
    args = ap.parse_args(argv)
    try:
        ppm = float(args.ppm)
        if not 0.0 < ppm <= 10.0:
            raise ValueError
    except ValueError:
        print(f"error: --ppm {args.ppm!r}: give a number of pixels per metre in (0, 10]", file=sys.stderr)
        return 2
    try:
        town = make_town(args.town)
    except ValueError as exc:
        print(f"error: --town: {exc}", file=sys.stderr)
        return 2
    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    if not cv2.imwrite(str(out), TopDownRenderer(town, ppm).static[:, :, ::-1]):
        print(f"error: --out {out}: could not write a PNG there; give a writable path ending in .png",
              file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
