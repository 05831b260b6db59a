"""CARLA's weather presets by name, rendered as appearance (sun, clouds, rain, wet roads, fog).

:data:`WEATHER_PRESETS` holds the parameters of ``carla.WeatherParameters``
presets as CARLA 0.9.10 (the leaderboard 1.0 simulator) defines them in
``LibCarla/source/carla/rpc/WeatherParameters.cpp``: cloudiness,
precipitation, precipitation deposits, wind intensity (0..100), sun azimuth
and altitude [deg], fog density (0..100), fog distance [m], fog falloff and
wetness (0..100). :func:`weather_lighting` turns them into a
:class:`~letfuser_bench.envs.sensors.lighting.Lighting`; a route picks its
preset with the route XML ``weather`` attribute, training data with
:func:`random_weather_name` (a seeded draw).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from letfuser_bench.envs.sensors.lighting import Lighting

__all__ = ["WeatherParameters", "WEATHER_PRESETS", "WEATHER_NAMES", "UnknownWeatherError", "check_weather_name",
           "weather_lighting", "random_weather_name", "route_lighting"]


@dataclass(frozen=True)
class WeatherParameters:
    """One ``carla.WeatherParameters`` value (CARLA 0.9.10 fields and units).

    Attributes:
        cloudiness, precipitation, precipitation_deposits, wind_intensity: 0..100.
        sun_azimuth_angle: [deg], CARLA's convention (0 = sunlight from +x).
        sun_altitude_angle: sun height above the horizon [deg].
        fog_density: 0..100; fog_distance: where fog starts [m]; fog_falloff: density falloff.
        wetness: 0..100.
    """

    cloudiness: float
    precipitation: float
    precipitation_deposits: float
    wind_intensity: float
    sun_azimuth_angle: float
    sun_altitude_angle: float
    fog_density: float = 0.0
    fog_distance: float = 0.0
    fog_falloff: float = 0.0
    wetness: float = 0.0


_W = WeatherParameters
#: CARLA 0.9.10's presets (WeatherParameters.cpp), in its column order.
WEATHER_PRESETS: dict[str, WeatherParameters] = {
    "ClearNoon": _W(15.0, 0.0, 0.0, 0.35, 0.0, 75.0),
    "CloudyNoon": _W(80.0, 0.0, 0.0, 0.35, 0.0, 75.0),
    "WetNoon": _W(20.0, 0.0, 50.0, 0.35, 0.0, 75.0),
    "WetCloudyNoon": _W(80.0, 0.0, 50.0, 0.35, 0.0, 75.0),
    "MidRainyNoon": _W(80.0, 30.0, 50.0, 0.40, 0.0, 75.0),
    "HardRainNoon": _W(90.0, 60.0, 100.0, 1.00, 0.0, 75.0),
    "SoftRainNoon": _W(70.0, 15.0, 50.0, 0.35, 0.0, 75.0),
    "ClearSunset": _W(15.0, 0.0, 0.0, 0.35, 0.0, 15.0),
    "CloudySunset": _W(80.0, 0.0, 0.0, 0.35, 0.0, 15.0),
    "WetSunset": _W(20.0, 0.0, 50.0, 0.35, 0.0, 15.0),
    "WetCloudySunset": _W(90.0, 0.0, 50.0, 0.35, 0.0, 15.0),
    "MidRainSunset": _W(80.0, 30.0, 50.0, 0.40, 0.0, 15.0),
    "HardRainSunset": _W(80.0, 60.0, 100.0, 1.00, 0.0, 15.0),
    "SoftRainSunset": _W(90.0, 15.0, 50.0, 0.35, 0.0, 15.0),
}
WEATHER_NAMES: tuple[str, ...] = tuple(WEATHER_PRESETS)

# Appearance model (one place for every constant; tuned by eye against CARLA pictures).
CLEAR_ZENITH = np.array([70.0, 130.0, 200.0])  #: RGB of a clear sky straight up
CLEAR_HORIZON = np.array([190.0, 210.0, 230.0])  #: RGB of a clear sky at the horizon
OVERCAST_ZENITH = np.array([135.0, 140.0, 148.0])  #: fully clouded sky, up
OVERCAST_HORIZON = np.array([178.0, 180.0, 184.0])  #: fully clouded sky, horizon
SUNSET_HORIZON = np.array([245.0, 160.0, 100.0])  #: low sun, clear horizon
SUNSET_ZENITH = np.array([85.0, 105.0, 160.0])  #: low sun, zenith
SUNSET_ALTITUDE = 35.0  #: [deg] below this the light warms up, fully at SUNSET_ALTITUDE - SUNSET_SPAN
SUNSET_SPAN = 25.0  #: [deg]
CLOUD_DIFFUSE_LOSS = 0.7  #: share of the direct sun a full overcast removes
RAIN_HAZE = 0.5  #: fog fraction reached far away in the hardest rain (precipitation 100)
RAIN_HAZE_DISTANCE = 120.0  #: [m] distance of half the rain haze
SHADOW_CLEAR = 0.7  #: share of direct light a shadow removes under a clear sky


class UnknownWeatherError(ValueError):
    """A weather preset name that CARLA does not define."""


def check_weather_name(name: str) -> str:
    """``name`` if it is a preset, else :class:`UnknownWeatherError` (one line listing the names)."""
    if name not in WEATHER_PRESETS:
        raise UnknownWeatherError(f"unknown weather preset {name!r}; use one of {', '.join(WEATHER_NAMES)}")
    return name


def weather_lighting(weather: str | WeatherParameters) -> Lighting:
    """The :class:`Lighting` that renders a CARLA weather (a preset name or parameters)."""
    w = WEATHER_PRESETS[check_weather_name(weather)] if isinstance(weather, str) else weather
    cloud = min(max(w.cloudiness / 100.0, 0.0), 1.0)
    rain = min(max(w.precipitation / 100.0, 0.0), 1.0)
    deposits = min(max(w.precipitation_deposits / 100.0, 0.0), 1.0)
    wet = min(1.0, w.wetness / 100.0 + 0.7 * rain + 0.5 * deposits)
    alt = min(max(w.sun_altitude_angle, 1.0), 90.0)
    warm = min(max((SUNSET_ALTITUDE - alt) / SUNSET_SPAN, 0.0), 1.0) * (1.0 - 0.6 * cloud)
    zenith = CLEAR_ZENITH + (OVERCAST_ZENITH - CLEAR_ZENITH) * cloud
    horizon = CLEAR_HORIZON + (OVERCAST_HORIZON - CLEAR_HORIZON) * cloud
    zenith = zenith + (SUNSET_ZENITH - zenith) * warm
    horizon = horizon + (SUNSET_HORIZON - horizon) * warm
    dim = 1.0 - 0.25 * rain
    haze = max(w.fog_density / 100.0, RAIN_HAZE * rain)
    fog_distance = 0.0
    if haze > 0.0:
        fog_distance = max(w.fog_distance, 10.0) + 100.0 if w.fog_density > 0.0 else RAIN_HAZE_DISTANCE
    return Lighting(
        sun_azimuth=float(w.sun_azimuth_angle),
        sun_elevation=float(alt),
        ambient=float((0.42 + 0.12 * cloud) * dim),
        diffuse=float(0.6 * (1.0 - CLOUD_DIFFUSE_LOSS * cloud) * dim),
        tint=(1.0 + 0.15 * warm, 1.0 - 0.03 * warm, 1.0 - 0.25 * warm),
        sky_zenith=tuple(int(round(c * dim)) for c in zenith),
        sky_horizon=tuple(int(round(c * (0.5 + 0.5 * dim))) for c in horizon),
        fog_distance=float(fog_distance),
        fog_max=float(haze),
        wetness=float(wet),
        puddles=float(deposits),
        rain=float(rain),
        shadow=float(SHADOW_CLEAR * (1.0 - 0.85 * cloud) * math.sin(math.radians(min(90.0, 3.0 * alt)))),
    )


def random_weather_name(rng: np.random.Generator) -> str:
    """A preset drawn uniformly from ``rng`` (seeded: the same seed gives the same weather)."""
    return WEATHER_NAMES[int(rng.integers(len(WEATHER_NAMES)))]


def route_lighting(weather: str | None, fallback: Lighting | str | None = None) -> Lighting | str | None:
    """The lighting of a route: its ``weather`` preset (route XML attribute) when set, else ``fallback``
    (the run's own choice: None for the fixed lighting, ``"random"`` for a seeded draw)."""
    return fallback if weather is None else weather_lighting(weather)
