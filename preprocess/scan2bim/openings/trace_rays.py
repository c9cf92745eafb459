"""Rays through wall planes: where a point was seen beyond a wall, its ray passed through the wall.

Each point lies on the ray from its station's sensor. A ray that starts on one
side of a wall's plane and ends beyond the far face crossed the plane; where
it crossed (``u`` along the wall, ``v`` above the floor) there is no wall: an
opening. Occlusion (furniture in front of the wall) leaves holes in a face's
points but no crossings, so the crossings tell openings from shadows.

Points in front of a wall (between a sensor and the wall) cast a shadow: where
their rays, carried on, would have met the wall's plane the wall is hidden, so
a hole there says nothing. The shadows let a hole grow only into cells that
were visible, and keep a shadow beside a window from joining it.

Each station's points are sorted by azimuth around its sensor once; a wall
then looks only at the wedge of azimuths it covers, so the work grows with
the points, not with points times walls.

>>> import numpy as np
>>> from scan2bim.handoff.model import Wall
>>> from scan2bim.openings.project_to_wall import wall_frame
>>> from scan2bim.openings.settings import OpeningSettings
>>> frame = wall_frame(Wall("W1", "Level 0", (0.0, 1.0), (4.0, 1.0), 0.2, 2.6), floor=0.0)
>>> pts = np.array([[2.0, 3.0, 1.0], [2.0, 0.9, 1.0]])      # beyond the wall; on its near face
>>> pts = np.vstack([pts, [[1.5, 0.0, 1.0]]])                 # in front of the wall: its shadow
>>> r, = trace_rays(pts, [frame], station=None, sensors=np.array([[2.0, -1.0, 1.0]]),
...                 settings=OpeningSettings())
>>> r.u.round(3).tolist(), r.v.round(3).tolist(), r.shadow_u.round(3).tolist()
([2.0], [1.0], [1.0])
"""
import logging
import math
from dataclasses import dataclass, field, replace

import numpy as np
import shapely

from .fit_sensor_height import fit_sensor_height
from .in_threads import largest_first

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class WallRays:
    """Rays at one wall: where they passed through its plane (``u``, ``v``) and where the rays of points in
    front of it would have met it (``shadow_u``, ``shadow_v``), in the wall's frame (m)."""

    u: np.ndarray
    v: np.ndarray
    shadow_u: np.ndarray
    shadow_v: np.ndarray
    entry_u: np.ndarray = field(default_factory=lambda: np.zeros(0))  #: where rays to points inside the wall's
    entry_v: np.ndarray = field(default_factory=lambda: np.zeros(0))  #: thickness crossed its near face
    #: per station that sent rays into an opening of the wall, unpacking as (u, v) (when first asked for:
    #: :class:`_View`): where each of its rays toward the wall met
    #: the wall's plane, whatever it hit (the face, a point beyond, in front or on another wall); cells without
    #: any are where its rays went out and returned nothing (the sky through a window): seen, not hidden
    views: tuple = ()


def estimate_sensors(points, station, *, floor, settings, rows=None, weights=None):
    """Sensor positions estimated from each station's points: ``(s, 3)`` float64.

    A scanner's rays converge above it, so its points on the ceiling are
    densest right above the sensor: the plan position is that density peak; the
    height is ``sensor_height`` above ``floor`` (:func:`fit_heights` then fits it
    where it can). ``station`` may be ``None``
    (one station). A station without points gets NaN. ``rows`` (optional,
    increasing) takes only those rows of ``points`` (and of ``station``), without copying them.
    ``weights`` (optional, per point of ``points``) is how many points each stands for: the
    voxels of a reduced cloud hold one centroid each, which evens out the density right above a
    sensor, where its rays converge, unless each counts for the points it replaced.

    >>> import numpy as np
    >>> from scan2bim.openings.settings import OpeningSettings
    >>> ang = np.linspace(0, 2 * np.pi, 60, endpoint=False)
    >>> r = np.repeat(np.geomspace(0.05, 3.0, 30), 60)
    >>> ceiling = np.column_stack([1.0 + r * np.cos(np.tile(ang, 30)), 2.0 + r * np.sin(np.tile(ang, 30)),
    ...                            np.full(r.size, 2.6)])
    >>> estimate_sensors(ceiling, None, floor=0.0, settings=OpeningSettings()).round(1).tolist()
    [[1.0, 2.0, 1.5]]
    """
    size = len(points) if rows is None else len(rows)
    station = (np.zeros(size, dtype=np.int32) if station is None else np.asarray(station) if rows is None
               else np.asarray(station)[rows])
    count = int(station.max()) + 1 if len(station) else 0
    out = np.full((count, 3), np.nan)
    # one pass over the points: sorted by station once (if they are not in station order), not a mask per station
    order = _stable_order(station) if count > 1 else None
    bounds = np.searchsorted(station if order is None else station[order], np.arange(count + 1))
    for s in range(count):
        a, b = int(bounds[s]), int(bounds[s + 1])
        if b == a:
            continue
        mine = slice(a, b) if order is None else order[a:b]
        if rows is not None:
            mine = np.asarray(rows)[mine]
        z = points[mine, 2]                      # the heights first: only the top fifth is gathered whole
        high = np.flatnonzero(z >= np.quantile(z, 0.8))
        picked = high + a if isinstance(mine, slice) else mine[high]
        top = points[picked]
        weight = None if weights is None else np.asarray(weights)[picked].astype(np.float64)   # not all converted
        ij = np.floor(top[:, :2] / settings.sensor_cell).astype(np.int64)
        base = np.array([ij[:, 0].min(), ij[:, 1].min()])
        ij -= base
        # the densest plan cell (the lowest (i, j) among equals), counted without sorting
        span = int(ij[:, 1].max()) + 1
        best = int(np.argmax(np.bincount(ij[:, 0] * span + ij[:, 1], weights=weight)))
        peak = (base + np.array(divmod(best, span)) + 0.5) * settings.sensor_cell
        # the median of the points around the densest cell, then around that median again: the first disk is
        # centred on the cell, which the sensor need not be
        for _ in range(1 + settings.sensor_recentre):
            close = np.hypot(*(top[:, :2] - peak).T) <= 2.0 * settings.sensor_cell
            peak = np.array([_median(top[close, k], None if weight is None else weight[close]) for k in (0, 1)])
        out[s, :2] = peak
        out[s, 2] = floor + settings.sensor_height
    return out


def fit_heights(stations, sensors, *, floor, ceiling, settings, weights=None, which=None):
    """``sensors`` (a copy) with the heights of the stations ``which`` (indices; ``None``: all) fitted to how
    their points in ``stations`` (:func:`sort_stations`) spread over the ``ceiling``
    (:func:`.fit_sensor_height`); where that cannot be done (too little of the ceiling seen, or a poor fit) the
    height stays. ``weights`` (optional, per point of ``stations.pts``) is how many points each stands for."""
    out = np.array(sensors, dtype=np.float64)
    wanted = set(range(len(out)) if which is None else (int(k) for k in which))
    fitted = 0
    for k, sensor, ids, rel in zip(stations.station, stations.sensors, stations.ids, stations.rel):
        if k not in wanted:
            continue
        # the offsets from the sensor are the points seen from a sensor at (0, 0, 0)
        height = fit_sensor_height(rel, (0.0, 0.0), floor=floor - sensor[2], ceiling=ceiling - sensor[2],
                                   settings=settings, weights=None if weights is None else np.asarray(weights)[ids])
        if height is not None:
            out[k, 2] = floor + height
            fitted += 1
    log.info("sensor heights of %d of %d station(s) fitted to their ceiling points", fitted, len(wanted))
    return out


def _median(values, weights):
    """The median of ``values``, each counted ``weights`` times (``None``: once).

    >>> _median(np.array([1.0, 2.0, 3.0]), np.array([1.0, 1.0, 5.0]))
    3.0
    """
    if weights is None:
        return float(np.median(values))
    order = np.argsort(values)
    cumulative = np.cumsum(weights[order])
    return float(values[order][np.searchsorted(cumulative, 0.5 * cumulative[-1])])


#: Points taken at a time by the passes over the whole cloud (:func:`_off_walls`, and the storey's rows in
#: :mod:`.detect_openings`): a chunk's few arrays stay in the cache, where whole-cloud temporaries would each
#: be read from memory again
CHUNK = 1 << 15

#: Plan cell (m) of the raster that decides most points' place on or off the walls at once (:func:`_off_walls`),
#: coarser where the walls spread so far that it would have more than ZONE_CELLS cells; the points in cells the
#: zone's edge crosses are tested exactly, so the answer does not depend on either
ZONE_CELL = 0.02
ZONE_CELLS = 4_000_000


def _off_walls(points, frames, margin):
    """Whether each of ``points`` lies off every wall of ``frames`` in plan: outside the union of their
    footprints widened by ``margin`` (:func:`_wall_zone`).

    A raster of ``ZONE_CELL`` cells, turned with the longest wall (so that the walls square to it fill few
    cells), says it for the points in cells wholly inside a footprint or wholly outside all of them; the
    points in the cells between are tested on the union itself.
    """
    off = np.ones(len(points), dtype=bool)
    if not len(points) or not len(frames):
        return off
    eps = 1e-9
    axis = max(frames, key=lambda f: f.length).direction
    turn = np.array([axis, [-axis[1], axis[0]]])              # plan -> the raster's frame
    rects = [(turn @ f.start, turn @ f.direction, turn @ f.normal, f.length, f.half + margin) for f in frames]
    corners = [[a + d * t + n * s * w for t in (0.0, length) for s in (-1.0, 1.0)] for a, d, n, length, w in rects]
    every = np.concatenate(corners)
    cell = max(ZONE_CELL, math.sqrt(float(np.prod(np.ptp(every, axis=0) + 2 * ZONE_CELL)) / ZONE_CELLS))
    half_diagonal = cell * math.sqrt(0.5)
    origin = every.min(axis=0) - cell
    shape = tuple(int(x) for x in np.floor((every.max(axis=0) + cell - origin) / cell) + 1)
    inside = np.zeros(shape, dtype=bool)        # a cell wholly inside a footprint
    near = np.zeros(shape, dtype=bool)          # a cell that may meet a footprint
    for (a, d, n, length, w), box in zip(rects, corners):
        box = np.array(box)
        i0, j0 = np.maximum(np.floor((box.min(axis=0) - origin) / cell).astype(int) - 1, 0)
        i1, j1 = np.minimum(np.floor((box.max(axis=0) - origin) / cell).astype(int) + 2, shape)
        cx = (origin[0] + (np.arange(i0, i1) + 0.5) * cell - a[0])[:, None]
        cy = (origin[1] + (np.arange(j0, j1) + 0.5) * cell - a[1])[None, :]
        along, across = cx * d[0] + cy * d[1], np.abs(cx * n[0] + cy * n[1])
        inside[i0:i1, j0:j1] |= ((along - half_diagonal > eps) & (along + half_diagonal < length - eps)
                                 & (across + half_diagonal < w - eps))
        gap = np.hypot(np.maximum(np.maximum(-along, along - length), 0.0), np.maximum(across - w, 0.0))
        near[i0:i1, j0:j1] |= gap <= half_diagonal + eps
    inside, near = inside.ravel(), near.ravel()
    edge = []
    for start in range(0, len(points), CHUNK):    # in chunks: a chunk's temporaries stay in the cache
        x, y = points[start:start + CHUNK, 0], points[start:start + CHUNK, 1]
        i = np.floor((x * turn[0, 0] + y * turn[0, 1] - origin[0]) / cell)
        j = np.floor((x * turn[1, 0] + y * turn[1, 1] - origin[1]) / cell)
        within = np.flatnonzero((i >= 0) & (i < shape[0]) & (j >= 0) & (j < shape[1]))
        key = i[within].astype(np.int64) * shape[1] + j[within].astype(np.int64)
        wholly = inside[key]
        off[start + within[wholly]] = False
        edge.append(start + within[near[key] & ~wholly])
    edge = np.concatenate(edge)
    if len(edge):
        off[edge] = ~shapely.contains_xy(_wall_zone(frames, margin), points[edge, 0], points[edge, 1])
    return off


def _stable_order(keys):
    """``np.argsort(keys, kind="stable")`` of integer keys, in their smallest type (small keys: a radix sort);
    ``None`` when they are in order already (the stations of a file one after the other)."""
    if len(keys) < 2 or bool(np.all(keys[1:] >= keys[:-1])):
        return None
    if keys.min() >= 0:
        keys = keys.astype(np.min_scalar_type(int(keys.max())))
    return np.argsort(keys, kind="stable")


def _wall_zone(frames, margin):
    """The union of ``frames``' footprints widened by ``margin``, prepared."""
    rects = []
    for f in frames:
        a, b = f.start, f.start + f.direction * f.length
        w = f.normal * (f.half + margin)
        rects.append(shapely.Polygon([a - w, b - w, b + w, a + w]))
    zone = shapely.union_all(rects)
    shapely.prepare(zone)
    return zone


def _wedges(az, lo, span):
    """Index ranges of the sorted azimuths ``az`` within [lo, lo + span] (radians, wrapping at pi)."""
    hi = lo + span
    if hi <= math.pi:
        return [(np.searchsorted(az, lo), np.searchsorted(az, hi, side="right"))]
    return [(np.searchsorted(az, lo), len(az)), (0, np.searchsorted(az, hi - 2 * math.pi, side="right"))]


@dataclass(frozen=True)
class Stations:
    """The traced sample of the points, station by station: each station's sensor and its points' rows in
    ``pts``, offsets from the sensor and azimuths around it, sorted by azimuth (:func:`sort_stations`)."""

    pts: np.ndarray
    sensors: tuple
    ids: tuple
    rel: tuple
    az: tuple
    station: tuple = ()     #: the station index of each


def with_heights(stations, sensors):
    """``stations`` around the sensors ``sensors`` (``(s, 3)``), whose plan positions are the same but heights
    may differ: only the offsets' heights change, so the order by azimuth stands."""
    moved = [(sensors[k], rel if sensors[k][2] == sensor[2] else rel - np.array([0.0, 0.0, sensors[k][2] - sensor[2]]))
             for k, sensor, rel in zip(stations.station, stations.sensors, stations.rel)]
    return replace(stations, sensors=tuple(m[0] for m in moved), rel=tuple(m[1] for m in moved))


def sample_stride(count, settings):
    """Every how many points :func:`ray_sample` takes one, of ``count``: at most ``ray_points`` in all."""
    return max(1, int(math.ceil(count / settings.ray_points)))


def ray_sample(points, *, station, settings):
    """The even sample of at most ``ray_points`` of ``points`` that :func:`trace_rays` traces, and the
    station of each of its points: ``(pts, st)``."""
    stride = sample_stride(len(points), settings)
    # every stride-th row: a view, not a copy (its rows are gathered station by station anyway)
    pts = points[::stride]
    st = np.zeros(len(pts), dtype=np.int64) if station is None else np.asarray(station)[::stride].astype(np.int64)
    return pts, st


def sort_stations(points, *, station, sensors, settings, sample=None):
    """The even sample of at most ``ray_points`` of ``points`` that :func:`trace_rays` traces, each station's
    points sorted by azimuth around its sensor: a :class:`Stations`. It needs no wall, so it can be
    made while the walls' points are gathered. ``sample`` is :func:`ray_sample` of the same points, if
    already taken."""
    pts, st = ray_sample(points, station=station, settings=settings) if sample is None else sample
    order = _stable_order(st)
    order = np.arange(len(st)) if order is None else order
    bounds = np.searchsorted(st[order], np.arange(len(sensors) + 1))
    out = ([], [], [], [], [])
    for s, sensor in enumerate(sensors):
        if not (np.all(np.isfinite(sensor)) and bounds[s + 1] > bounds[s]):
            continue
        ids = order[bounds[s]:bounds[s + 1]]
        rel = pts[ids] - sensor
        az = np.arctan2(rel[:, 1], rel[:, 0])
        by_az = np.argsort(az)
        for part, value in zip(out, (sensor, ids[by_az], rel[by_az], az[by_az], s)):
            part.append(value)
    return Stations(pts, *(tuple(part) for part in out))


def trace_rays(points, frames, *, station, sensors, settings, extend=0.0, pool=None, stations=None):
    """Where rays pass through each wall's plane, and the shadows in front of it: one :class:`WallRays` per frame.

    Parameters
    ----------
    points : (n, 3) float64
        Local coordinates (any height: rays through a window reach the ground outside).
    frames : sequence of WallFrame
    station : (n,) int or None
        Station index per point; ``None`` means one station.
    sensors : (s, 3) float64
        Sensor position per station (rows of NaN are skipped).
    extend : float
        Crossings up to this far (m) beyond a wall's ends are kept too (``u`` < 0
        or > length), to see rays through gaps between wall pieces.
    stations : Stations, optional
        :func:`sort_stations` of the same points, stations and sensors, made beforehand.

    A point deeper than ``entry_depth`` behind the near face but not beyond the
    far one (a reveal, a sill, the floor of a doorway) gives an entry, where its
    ray crossed the near face: thick walls let few rays right through an
    opening seen at an angle.

    A point casts a shadow when it lies more than ``shadow_gap`` in front of the
    face its sensor sees, up to ``shadow_reach`` (a door leaf standing in a corridor hides
    the doorway at its end as surely as a cabinet against the wall); points on
    the faces of any of ``frames`` cast none (a wall meeting this one hides it
    from some stations only, and others may see through an opening there). An
    even sample of at most ``ray_points`` points is traced. No points or no
    frames give empty arrays. ``pool`` (an executor) traces the stations in its
    threads; the results are the same.
    """
    if len(points) == 0 or not len(frames):
        return [WallRays(*(np.zeros(0),) * 6) for _ in frames]
    if stations is None:
        stations = sort_stations(points, station=station, sensors=sensors, settings=settings)
    # points on the walls cast no shadow (a wall meeting this one hides it from some stations only)
    off = _off_walls(stations.pts, frames, settings.face_outside + settings.shadow_gap)
    jobs = list(zip(stations.sensors, stations.ids, stations.rel, stations.az))
    # station by station (in threads when a pool is given, the largest first), joined in station order:
    # the same either way
    one = lambda job: _one_station(job[0], job[2], job[3], off[job[1]], frames, settings, extend)  # noqa: E731
    per_station = largest_first(pool, one, jobs, [len(job[1]) for job in jobs])
    out = []
    for k in range(len(frames)):
        parts = [p[k] for p in per_station]
        arrays = [np.concatenate([q[i] for q in parts]) if parts else np.zeros(0) for i in range(6)]
        out.append(WallRays(*arrays, views=tuple(q[6] for q in parts if q[6] is not None)))
    return out


def _one_station(sensor, rel, az, off, frames, settings, extend):
    """One station's rays at each of ``frames`` (its points' offsets ``rel`` from the sensor, azimuths ``az``
    and whether they lie off the walls, ``off``, sorted by azimuth): per frame the six arrays of
    :class:`WallRays`, and its view (``None`` unless it looked into an opening of that wall)."""
    out = []
    for f in frames:
        parts = ([], [], [], [], [], [])
        view = None
        s_rel = sensor[:2] - f.start
        n_s = float(s_rel @ f.normal)
        if abs(n_s) > f.half:
            sign = math.copysign(1.0, n_s)
            depth_s = abs(n_s)
            u_s = float(s_rel @ f.direction)
            a = f.start - f.direction * extend - sensor[:2]
            b = f.start + f.direction * (f.length + extend) - sensor[:2]
            az_a, az_b = math.atan2(a[1], a[0]), math.atan2(b[1], b[0])
            delta = (az_b - az_a + math.pi) % (2 * math.pi) - math.pi
            lo = az_a if delta > 0 else az_b
            chunks, into = [], 0
            for i0, i1 in _wedges(az, lo, abs(delta)):
                if i1 <= i0:
                    continue
                r = rel[i0:i1]
                dn = r[:, :2] @ f.normal
                # the point's depth (n_s + dn) * sign is > half in front of the near face, < -half beyond the
                # far one; the tests below are on toward = dn * sign, with the sensor's depth moved over
                toward = dn if sign > 0 else -dn
                beyond = toward < -(f.half + settings.beyond_margin) - depth_s
                # a point deep inside the thickness (a jamb, a sill, the floor in a doorway) was reached
                # through the near face: its ray entered the opening there
                # (beyond the far face by a margin of 0 or more is not inside the thickness)
                entered = (toward < f.half - settings.entry_depth - depth_s) & (toward > -f.half - depth_s)
                if settings.beyond_margin < 0:
                    entered &= ~beyond
                # any point between the sensor and the wall (toward it) hides the wall behind it, however far,
                # unless it lies on a wall
                front = ((toward > f.half + settings.shadow_gap - depth_s)
                         & (toward < min(f.half + settings.shadow_reach - depth_s, 0.0)) & off[i0:i1])
                pick = beyond | front | entered
                chunks.append(r)
                into += int(np.count_nonzero(beyond)) + int(np.count_nonzero(entered))     # disjoint
                if not pick.any():
                    continue
                picked = np.flatnonzero(pick)
                r, dn, entered, beyond = r[picked], dn[picked], entered[picked], beyond[picked]
                t = np.where(entered, (sign * f.half - n_s) / dn, -n_s / dn)
                u = u_s + t * (r[:, :2] @ f.direction)
                v = sensor[2] + t * r[:, 2] - f.floor
                keep = (u >= -extend) & (u <= f.length + extend) & (v >= 0.0) & (v <= f.height)
                shadow = keep & ~beyond & ~entered
                for i, mask in enumerate((keep & beyond, keep & beyond, shadow, shadow, keep & entered,
                                          keep & entered)):
                    parts[i].append((u if i % 2 == 0 else v)[mask])
            if into >= settings.min_through_rays:        # this station looked into an opening of the wall
                view = _View(tuple(chunks), n_s, u_s, float(sensor[2]), f, extend)
        out.append(tuple(np.concatenate(x) if x else np.zeros(0) for x in parts) + (view,))
    return out


@dataclass(frozen=True)
class _View:
    """One station's rays toward a wall (``chunks``: its offsets from the sensor, views of the sorted arrays,
    not copies), from a sensor at ``n_s``, ``u_s`` and height ``z_s`` in ``frame``'s wall frame. It unpacks
    as ``(u, v)``: where they met the wall's plane, within the wall (and ``extend`` beyond its ends),
    computed when first asked for (most walls never ask: only those where a hole may grow into a shadow)."""

    chunks: tuple
    n_s: float
    u_s: float
    z_s: float
    frame: object
    extend: float

    def __iter__(self):
        f, parts = self.frame, []
        for rel in self.chunks:
            dn = rel[:, :2] @ f.normal
            toward = dn * math.copysign(1.0, self.n_s) < 0
            r, t = rel[toward], -self.n_s / dn[toward]
            u = self.u_s + t * (r[:, :2] @ f.direction)
            v = self.z_s + t * r[:, 2] - f.floor
            keep = (u >= -self.extend) & (u <= f.length + self.extend) & (v >= 0.0) & (v <= f.height)
            parts.append((u[keep], v[keep]))
        return iter(tuple(np.concatenate(x) for x in zip(*parts)))
