"""Route files: parse, validate, densify.

The leaderboard 1.0 layout, with scenario triggers inside each route in the
2.0 layout::

    <routes>
      <route id="0" town="Town05" weather="ClearNoon">   (weather optional: a CARLA preset)
        <waypoint x="..." y="..." z="0.0" pitch="0.0" roll="0.0" yaw="..."/>
        ...
        <scenarios>
          <scenario name="S2_0" type="S2"><trigger_point x="..." y="..." z="0.0" yaw="..."/></scenario>
        </scenarios>
      </route>
    </routes>

Every problem raises :class:`RouteFileError` naming the file, the route id
and the fix. Files are parsed with ``defusedxml`` (``forbid_dtd=True``): a
document with a DTD, entity declarations or external references is refused in
whatever encoding it is written (UTF-8, UTF-16, ...), so hostile XML cannot
expand entities. Two consecutive keypoints closer than :data:`MIN_KEYPOINT_GAP`
are refused at parse time (the planner cannot join a point to itself).
"""
from __future__ import annotations

import re
import xml.etree.ElementTree as ET  # writing only: every parse goes through defusedxml
from dataclasses import dataclass
from pathlib import Path

import defusedxml
import defusedxml.ElementTree as SafeET
import numpy as np

from letfuser_bench.envs.scenarios.base import ScenarioEvent, canonical_event_type
from letfuser_bench.envs.sensors.weather import UnknownWeatherError, check_weather_name
from letfuser_bench.envs.world.routing import DenseRoute, RoutingError, downsample_indices, plan_route
from letfuser_bench.envs.world.town import TOWN_NAMES, make_town
from letfuser_bench.route_sets import ROUTES_DIR

__all__ = ["RouteFileError", "RouteDefinition", "PlannedRoute", "ROUTE_SETS", "resolve_route_file",
           "parse_route_file", "plan", "load_route_set", "write_route_file", "TRIGGER_SNAP", "MIN_KEYPOINT_GAP"]

ROUTE_SETS: dict[str, str] = {"short": "town05_short.xml", "long": "town05_long.xml", "smoke": "smoke.xml"}
TRIGGER_SNAP = 6.0  #: a trigger point must lie this close to the route [m]
MIN_KEYPOINT_GAP = 0.1  #: two consecutive keypoints must lie at least this far apart [m]
_MAX_BYTES = 20 * 1024 * 1024


class RouteFileError(ValueError):
    """A route file is missing, malformed or describes an impossible route."""


@dataclass(frozen=True)
class RouteDefinition:
    """One ``<route>`` as written: id, town, keypoints (K, 2) [m], first yaw [rad],
    scenario triggers (name, type, (x, y)) and the CARLA weather preset of its
    ``weather`` attribute (None when absent: the run's own lighting)."""

    id: str
    town: str
    keypoints: np.ndarray
    first_yaw: float | None
    scenarios: tuple[tuple[str, str, tuple[float, float]], ...]
    weather: str | None = None


@dataclass(frozen=True)
class PlannedRoute:
    """A route definition joined along lanes: dense route and events at dense indices."""

    definition: RouteDefinition
    dense: DenseRoute
    events: tuple[ScenarioEvent, ...]

    @property
    def id(self) -> str:
        return self.definition.id

    @property
    def town(self) -> str:
        return self.definition.town

    def global_plan_indices(self) -> list[int]:
        return downsample_indices(self.dense)


def resolve_route_file(routes: str) -> Path:
    """``short`` / ``long`` / ``smoke`` (or any shipped set name) → the shipped file; else a path."""
    if routes in ROUTE_SETS:
        return ROUTES_DIR / ROUTE_SETS[routes]
    shipped = ROUTES_DIR / f"{routes}.xml"
    if re.fullmatch(r"[a-z0-9_]+", routes) and shipped.exists():
        return shipped
    path = Path(routes)
    if not path.exists():
        raise RouteFileError(f"--routes {routes!r}: no such route set or file; use one of "
                             f"{', '.join(ROUTE_SETS)} or a path to a route XML file")
    if not path.is_file():
        raise RouteFileError(f"--routes {routes!r}: not a file")
    return path


def _float(el: ET.Element, key: str, where: str, required: bool = True) -> float | None:
    v = el.get(key)
    if v is None:
        if required:
            raise RouteFileError(f"{where}: <{el.tag}> lacks the attribute {key!r}")
        return None
    try:
        x = float(v)
    except ValueError:
        raise RouteFileError(f"{where}: <{el.tag}> attribute {key}={v!r} is not a number") from None
    if not np.isfinite(x):
        raise RouteFileError(f"{where}: <{el.tag}> attribute {key}={v!r} is not finite")
    return x


def _check_keypoint_gaps(pts: np.ndarray, where: str) -> None:
    """RouteFileError naming the keypoint if two consecutive keypoints ``pts`` (K, 2) [m]
    lie closer than :data:`MIN_KEYPOINT_GAP` (the planner cannot join a point to itself)."""
    gaps = np.linalg.norm(np.diff(pts, axis=0), axis=1)
    close = np.flatnonzero(gaps < MIN_KEYPOINT_GAP)
    if close.size:
        k = int(close[0])
        raise RouteFileError(
            f"{where}: keypoint {k + 1} ({pts[k + 1, 0]:.3f}, {pts[k + 1, 1]:.3f}) coincides with keypoint {k} "
            f"(they are {gaps[k]:.3f} m apart, less than {MIN_KEYPOINT_GAP:g} m): remove one of them")


def parse_route_file(path: str | Path) -> list[RouteDefinition]:
    """Parse and check the structure of a route file (not yet the lanes)."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except OSError as e:
        raise RouteFileError(f"{path}: cannot read the route file ({e.strerror})") from None
    if len(raw) > _MAX_BYTES:
        raise RouteFileError(f"{path}: larger than {_MAX_BYTES // (1024 * 1024)} MB; is this a route file?")
    try:
        root = SafeET.fromstring(raw, forbid_dtd=True, forbid_entities=True, forbid_external=True)
    except defusedxml.DefusedXmlException as e:
        raise RouteFileError(f"{path}: DTDs, entity declarations and external references are not allowed "
                             f"in route files ({type(e).__name__}); remove them") from None
    except ET.ParseError as e:
        raise RouteFileError(f"{path}: malformed XML ({e}); fix the file") from None
    except ValueError as e:  # expat: e.g. a UTF-16 document without its byte-order mark
        raise RouteFileError(f"{path}: cannot decode the XML ({e}); save it as UTF-8") from None
    if root.tag != "routes":
        raise RouteFileError(f"{path}: the root element must be <routes>, found <{root.tag}>")
    out: list[RouteDefinition] = []
    seen: set[str] = set()
    for n, el in enumerate(root.findall("route")):
        rid = el.get("id")
        if rid is None:
            raise RouteFileError(f"{path}: route #{n} has no id attribute")
        where = f"{path}: route {rid}"
        if rid in seen:
            raise RouteFileError(f"{where}: duplicate route id")
        seen.add(rid)
        town = (el.get("town") or "").lower()
        if town not in TOWN_NAMES:
            raise RouteFileError(f"{where}: unknown town {el.get('town')!r}; valid towns: {', '.join(TOWN_NAMES)}")
        wps = el.findall("waypoint")
        if len(wps) < 2:
            raise RouteFileError(f"{where}: a route needs at least 2 <waypoint> elements, found {len(wps)}")
        pts = np.array([[_float(w, "x", where), _float(w, "y", where)] for w in wps])
        _check_keypoint_gaps(pts, where)
        yaw = _float(wps[0], "yaw", where, required=False)
        scen = []
        sc_root = el.find("scenarios")
        for sc in (sc_root.findall("scenario") if sc_root is not None else []):
            name = sc.get("name") or ""
            try:
                stype = canonical_event_type(sc.get("type") or "")
            except ValueError as e:
                raise RouteFileError(f"{where}: scenario {name!r}: {e}") from None
            tp = sc.find("trigger_point")
            if tp is None:
                raise RouteFileError(f"{where}: scenario {name!r} has no <trigger_point>")
            scen.append((name, stype, (_float(tp, "x", where), _float(tp, "y", where))))
        weather = el.get("weather")
        if weather is not None:
            try:
                check_weather_name(weather)
            except UnknownWeatherError as e:
                raise RouteFileError(f"{where}: {e}") from None
        out.append(RouteDefinition(rid, town, pts, None if yaw is None else np.radians(yaw), tuple(scen), weather))
    if not out:
        raise RouteFileError(f"{path}: no <route> elements")
    return out


def plan(defn: RouteDefinition, source: str | Path = "") -> PlannedRoute:
    """Densify a route along lanes and place its scenario triggers on it."""
    where = f"{source}: route {defn.id}"
    town = make_town(defn.town)
    try:
        dense = plan_route(town, defn.keypoints, first_heading=defn.first_yaw)
    except RoutingError as e:
        raise RouteFileError(f"{where}: {e}") from None
    events = []
    for name, stype, (x, y) in defn.scenarios:
        d = np.linalg.norm(dense.points - np.array([x, y]), axis=1)
        k = int(np.argmin(d))
        if d[k] > TRIGGER_SNAP:
            raise RouteFileError(f"{where}: scenario {name!r} trigger ({x:.1f}, {y:.1f}) is {d[k]:.1f} m "
                                 f"from the route (more than {TRIGGER_SNAP:.0f} m): move it onto the route")
        events.append(ScenarioEvent(stype, k, name))
    return PlannedRoute(defn, dense, tuple(sorted(events, key=lambda e: e.trigger)))


def load_route_set(routes: str) -> tuple[Path, list[PlannedRoute]]:
    """Resolve, parse and plan every route of a set; the first problem raises RouteFileError."""
    path = resolve_route_file(routes)
    return path, [plan(d, path) for d in parse_route_file(path)]


def write_route_file(path: str | Path,
                     routes: list[tuple[str, str, np.ndarray, float, list[tuple[str, str, np.ndarray]]]]) -> None:
    """Write routes [(id, town, keypoints, first yaw [rad], [(name, type, xy)])] in the shipped layout."""
    root = ET.Element("routes")
    for rid, town, pts, yaw, scen in routes:
        r = ET.SubElement(root, "route", id=str(rid), town=town.capitalize())
        for k, p in enumerate(pts):
            ET.SubElement(r, "waypoint", x=f"{p[0]:.3f}", y=f"{p[1]:.3f}", z="0.0", pitch="0.0", roll="0.0",
                          yaw=f"{np.degrees(yaw) if k == 0 else 0.0:.3f}")
        if scen:
            s_el = ET.SubElement(r, "scenarios")
            for name, stype, xy in scen:
                sc = ET.SubElement(s_el, "scenario", name=name, type=stype)
                ET.SubElement(sc, "trigger_point", x=f"{xy[0]:.3f}", y=f"{xy[1]:.3f}", z="0.0", yaw="0.0")
    ET.indent(root)
    Path(path).write_text(ET.tostring(root, encoding="unicode") + "\n")
