"""Where each station's sensor stood, and its points sorted around it, for tracing rays on one storey.

A file that records its stations' poses (E57, a PCD viewpoint) gives the
sensors; the others are estimated from the points (the density peak on the
ceiling right above a scanner, :func:`~.trace_rays.estimate_sensors`), only
for the stations standing on the storey, and their heights fitted to the
ceiling once placed (:func:`~.trace_rays.fit_heights`). The traced points
are an even sample of at most ``ray_points``.
"""
import logging
from dataclasses import dataclass

import numpy as np

from .trace_rays import CHUNK, estimate_sensors, fit_heights, ray_sample, sample_stride, sort_stations, with_heights

log = logging.getLogger(__name__)


def _sensors(points, rows, station, count, sensors, floor, settings, here=None, weights=None):
    """Known sensor positions of ``count`` stations, with the unknown ones estimated from the points ``rows``
    of ``points`` (``None``: all of them; ``station`` is each point's station), and the indices of those
    estimated. Only the stations ``here`` (``None``: all) are estimated; the others stay NaN."""
    out = np.full((count, 3), np.nan)
    if sensors is not None:
        known = np.asarray(sensors, dtype=np.float64)[:count]
        out[:len(known)] = known
    unknown = ~np.isfinite(out).all(axis=1)
    if here is not None:
        standing = np.zeros(count, dtype=bool)       # a station ``here`` does not name is not here
        given = np.asarray(here, dtype=bool)[:count]
        standing[:len(given)] = given
        away = unknown & ~standing
        if away.any():
            log.info("%d station(s) stand on another storey: their sensors are not estimated here", away.sum())
        unknown &= ~away
    fill = np.zeros(0, dtype=np.int64)
    if unknown.any():
        estimated = estimate_sensors(points, station, floor=floor, settings=settings, rows=rows, weights=weights)
        fill = np.flatnonzero(unknown[:len(estimated)])
        out[fill] = estimated[fill]
        log.info("sensor positions of %d station(s) estimated from their points", len(fill))
    return out, fill


@dataclass(frozen=True)
class Located:
    """The sensors (those estimated at the assumed height), the stations' points sorted around them, which
    were estimated, and the traced sample's weights (``None``: each point stands for itself)."""

    sensors: np.ndarray
    stations: object
    estimated: np.ndarray
    weights: object


def locate_stations(points, low, high, *, station, sensors, floor, settings, here=None, weights=None):
    """The sensors and the stations' points sorted around them (:func:`.sort_stations`): a :class:`Located`.

    Unknown sensors of the stations ``here`` are estimated (:func:`_sensors`) from the points that are traced,
    those from height ``low`` to ``high``: all the storey's points when there are at most ``ray_points``, an
    even sample of them otherwise (the density peak above a sensor shows in a sample as well).
    """
    count = int(np.max(station)) + 1 if station is not None and len(station) else 1
    sample = ray_sample(points, station=station, settings=settings)
    weights = None if weights is None else np.asarray(weights)[::sample_stride(len(points), settings)]
    sensors, estimated = _sensors(sample[0], storey_rows(sample[0], low, high), sample[1], count, sensors, floor,
                                  settings, here, weights)
    stations = sort_stations(points, station=station, sensors=sensors, settings=settings, sample=sample)
    return Located(sensors, stations, estimated, weights)


def fit_located_heights(located, storey, *, settings):
    """The sensors of ``located`` with the estimated ones' heights fitted to their points on ``storey``'s
    ceiling (:func:`.trace_rays.fit_heights`), and the stations sorted around them."""
    if not len(located.estimated):
        return located.sensors, located.stations
    sensors = fit_heights(located.stations, located.sensors, floor=storey.floor, ceiling=storey.ceiling,
                          settings=settings, weights=located.weights, which=located.estimated)
    return sensors, with_heights(located.stations, sensors)


def storey_rows(points, low, high, *, slabs=(), band=0.0):
    """The rows of ``points`` from height ``low`` to ``high`` farther than ``band`` from every height in
    ``slabs`` (the floor and ceiling: the walls' points without the slabs'); ``None`` for all the rows.
    In chunks of ``CHUNK`` points, in one thread (the work is memory-bound: two threads were slower)."""
    parts = []
    kind = np.int32 if len(points) < 2 ** 31 else np.int64     # 4 bytes a row, not 8
    for start in range(0, len(points), CHUNK):
        # one strided read of the heights, then contiguous passes (each pass over the strided column took longer)
        z = np.ascontiguousarray(points[start:start + CHUNK, 2])
        keep = (z >= low) & (z <= high)
        if band > 0.0:
            for h in slabs:
                keep &= np.abs(z - h) > band
        parts.append((np.flatnonzero(keep) + start).astype(kind))
    rows = np.concatenate(parts) if parts else np.zeros(0, dtype=kind)
    return None if len(rows) == len(points) else rows
