"""Scan a scene mesh from terrestrial stations with open3d's ray caster.

Stations stand in every room (more in large rooms and corridors), clear of
furniture and door swings, 1.2 to 1.8 m above the floor. Each sends rays on a
spherical grid (azimuth by elevation, from ``lowest_elevation`` up to the
zenith) and keeps hits within the range limits. Ranges get Gaussian noise
(a sigma per station), a share of outliers (a random shorter range, as mixed
pixels), and each station's points a small rigid registration error.
"""
import logging
import math
from dataclasses import dataclass

import numpy as np
import open3d as o3d
import shapely
from shapely.geometry import Point, Polygon

log = logging.getLogger(__name__)

#: Least distance (m) of a station from walls and from obstacles.
WALL_CLEARANCE = 0.6
OBSTACLE_CLEARANCE = 0.3
#: Free candidate positions drawn per station; the one farthest from the others wins.
_CANDIDATES = 30
#: Most draws per station: a room with little free floor gives fewer candidates.
_MAX_DRAWS = 3000
#: Stations a room gets beyond its count while its stations see less than ``station_coverage`` of its walls.
_EXTRA = 2
#: Step (m) of the points along a room's walls whose visibility is counted, and their inset (m) from them.
_OUTLINE_STEP = 0.25
_OUTLINE_INSET = 0.05
#: Typical range (m) over which a registration error's turn is scaled to its size.
_LEVER = 5.0


@dataclass(frozen=True)
class Station:
    """A scanner position (local metres), its heading (radians), storey and room."""

    position: tuple
    heading: float
    level: int
    room: str


@dataclass(frozen=True)
class ScanPoints:
    """The scanned points (local metres, float64), per point its station and scene object."""

    points: np.ndarray
    station: np.ndarray
    label: np.ndarray
    stations: tuple


class _Floor:
    """Where a room's stations may stand: ``inner`` (clear of the walls) outside ``blocked``.

    Candidates are drawn in the bounding box of the room's own axes (those of its longest
    edge): a thin room at an angle, such as a corridor in a turned building, fills little of
    its bounding box in plan axes, and too few draws would land in it.
    """

    def __init__(self, room, inner, blocked):
        self.room, self.inner, self.blocked = room, inner, blocked
        ring = np.asarray(room.outline, dtype=np.float64)
        edges = np.diff(np.vstack([ring, ring[:1]]), axis=0)
        ux, uy = edges[int(np.argmax(np.hypot(*edges.T)))]
        self.axes = np.array([[ux, uy], [-uy, ux]]) / math.hypot(ux, uy)
        #: The room's extent along its own axes, in metres.
        self.length = float(np.ptp(ring @ self.axes.T, axis=0).max())
        own = shapely.get_coordinates(inner) @ self.axes.T
        self.box = (own.min(axis=0), own.max(axis=0)) if len(own) else None

    def draw(self, rng):
        """One candidate: a free :class:`Point`, or ``None`` where it fell on a wall band or an obstacle."""
        if self.box is None:
            return None
        p = Point(rng.uniform(*self.box) @ self.axes)
        if not self.inner.contains(p) or any(b.contains(p) for b in self.blocked):
            return None
        return p

    def fallback(self):
        """Where a station stands when no draw was free: the free floor's representative point."""
        free = self.inner.difference(shapely.union_all(self.blocked)) if self.blocked else self.inner
        if not free.is_empty:
            return free.representative_point()
        log.warning("room %s has no free floor %.1f m from its walls and %.1f m from furniture and door swings: "
                    "its station stands in an obstacle", self.room.id, WALL_CLEARANCE, OBSTACLE_CLEARANCE)
        return (self.inner if not self.inner.is_empty else Polygon(self.room.outline)).representative_point()


class _Outline:
    """Points along a room's walls (``_OUTLINE_STEP`` apart, just inside it) and which a position sees.

    A position sees a point when the straight line between them stays in the room (furniture aside): in
    a convex room every position sees them all.
    """

    def __init__(self, room_poly):
        self.room = room_poly.buffer(1e-6)
        self.convex = room_poly.convex_hull.area - room_poly.area <= 1e-6 * room_poly.area
        inset = room_poly.buffer(-_OUTLINE_INSET)
        ring = room_poly.exterior if inset.is_empty or inset.geom_type != "Polygon" else inset.exterior
        along = np.arange(0.0, ring.length, _OUTLINE_STEP)
        self.points = shapely.get_coordinates(shapely.line_interpolate_point(ring, along))
        shapely.prepare(self.room)

    def __len__(self):
        return len(self.points)

    def sees(self, p):
        """Which of the points the position ``p`` (a Point) sees: an ``(n,)`` bool array."""
        if self.convex:
            return np.ones(len(self.points), dtype=bool)
        lines = shapely.linestrings(np.stack([np.broadcast_to([p.x, p.y], self.points.shape), self.points], axis=1))
        return shapely.within(lines, self.room)


def place_stations(plan, obstacles, *, rng, settings):
    """The stations of ``plan``: about one per ``station_area`` m² of each room, at least one.

    A long room, such as a corridor, gets at least one per ``station_spacing`` of its length,
    whatever its area: one station cannot see the far end of a corridor past open door leaves.
    Each station draws positions in the room (see :class:`_Floor`) until ``_CANDIDATES`` are
    free (clear of the walls and of furniture and door swings), or ``_MAX_DRAWS`` were drawn;
    the free one that sees most of the room's walls the others do not (:class:`_Outline`), then
    the one farthest from them, wins. Where none is free, the station takes the free floor's
    representative point. A room whose stations see less than ``station_coverage`` of its walls
    (an L-shaped room) gets up to ``_EXTRA`` more, while a free spot sees more of them.
    """
    out = []
    for level in plan.levels:
        blocked = [Polygon(f).buffer(OBSTACLE_CLEARANCE) for f in obstacles[level.index]]
        for room in level.rooms:
            room_poly = Polygon(room.outline)
            floor = _Floor(room, room_poly.buffer(-WALL_CLEARANCE), blocked)
            count = max(1, int(round(room_poly.area / settings.station_area)),
                        int(math.ceil(floor.length / settings.station_spacing)))
            outline = _Outline(room_poly)
            seen = np.zeros(len(outline), dtype=bool)
            mine = []
            while len(mine) < count or (seen.mean() < settings.station_coverage and len(mine) < count + _EXTRA):
                best, best_key, free = None, None, 0
                for _try in range(_MAX_DRAWS):
                    p = floor.draw(rng)
                    if p is None:
                        continue
                    # first what it adds to the walls seen, then its distance from the others
                    key = (int((outline.sees(p) & ~seen).sum()), min([p.distance(q) for q in mine], default=1e9))
                    if best_key is None or key > best_key:
                        best, best_key = p, key
                    free += 1
                    if free == _CANDIDATES:
                        break
                if len(mine) >= count and (best is None or best_key[0] == 0):
                    break           # no free spot sees more of the room's walls
                if best is None:
                    best = floor.fallback()
                seen |= outline.sees(best)
                mine.append(best)
                z = level.elevation + float(rng.uniform(settings.station_height_min, settings.station_height_max))
                out.append(Station((best.x, best.y, z), float(rng.uniform(0.0, 2.0 * math.pi)), level.index, room.id))
    return tuple(out)


def ray_directions(step_deg, lowest_deg, phase):
    """Unit ray directions on an azimuth-by-elevation grid, float64 ``(n, 3)``.

    >>> ray_directions(10.0, -60.0, 0.0).shape  # 36 azimuths by 15 elevations (-55 to 85 degrees)
    (540, 3)
    """
    step = math.radians(step_deg)
    az = phase + np.arange(0.0, 2.0 * math.pi - 1e-9, step)
    el = np.arange(math.radians(lowest_deg), math.pi / 2.0 - 1e-9, step) + step / 2.0
    el = el[el < math.pi / 2.0]
    a, e = np.meshgrid(az, el, indexing="ij")
    a, e = a.ravel(), e.ravel()
    return np.column_stack([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


def _rotation(axis, angle):
    axis = axis / np.linalg.norm(axis)
    k = np.array([[0, -axis[2], axis[1]], [axis[2], 0, -axis[0]], [-axis[1], axis[0], 0]])
    return np.eye(3) + math.sin(angle) * k + (1 - math.cos(angle)) * k @ k


def scan_scene(scene, stations, *, rng, step_deg, settings, progress=None):
    """Cast every station's rays against ``scene``; a :class:`ScanPoints` in local metres.

    ``progress`` (optional) is called with each station's index once it is done.
    A scene with no stations gives no points.
    """
    raycaster = o3d.t.geometry.RaycastingScene()
    raycaster.add_triangles(o3d.core.Tensor(scene.vertices.astype(np.float32)),
                            o3d.core.Tensor(scene.triangles.astype(np.uint32)))
    chunks, labels, ids = [], [], []
    for index, station in enumerate(stations):
        dirs = ray_directions(step_deg, settings.lowest_elevation, float(rng.uniform(0.0, math.radians(step_deg))))
        origin = np.asarray(station.position, dtype=np.float64)
        rays = np.hstack([np.broadcast_to(origin, dirs.shape), dirs]).astype(np.float32)
        hits = raycaster.cast_rays(o3d.core.Tensor(rays))
        t = hits["t_hit"].numpy().astype(np.float64)
        tri = hits["primitive_ids"].numpy()
        keep = np.isfinite(t) & (t >= settings.min_range) & (t <= settings.range_limit)
        t, tri, dirs = t[keep], tri[keep].astype(np.int64), dirs[keep]
        sigma = float(rng.uniform(settings.noise_sigma_min, settings.noise_sigma_max))
        t = t + rng.normal(0.0, sigma, len(t))
        outlier = rng.uniform(size=len(t)) < settings.outlier_share
        t[outlier] *= rng.uniform(0.2, 0.95, int(outlier.sum()))
        local = dirs * t[:, None]
        error = float(rng.uniform(settings.registration_error_min, settings.registration_error_max))
        turn = _rotation(rng.normal(size=3), error / _LEVER)
        shift = rng.normal(size=3)
        shift *= error / np.linalg.norm(shift)
        chunks.append(origin + local @ turn.T + shift)
        labels.append(scene.triangle_object[tri])
        ids.append(np.full(len(t), index, dtype=np.int32))
        log.debug("station %d: %d rays, %d points, sigma %.4f m", index, len(rays), len(t), sigma)
        if progress is not None:
            progress(index)
    if not chunks:
        return ScanPoints(np.zeros((0, 3)), np.zeros(0, np.int32), np.zeros(0, np.int32), tuple(stations))
    return ScanPoints(np.vstack(chunks), np.concatenate(ids), np.concatenate(labels).astype(np.int32),
                      tuple(stations))
