"""The openings stage: the windows and doors of one storey, in their host walls.

For every wall of the storey: gather the points near it in its own frame
(:mod:`.project_to_wall`), find where rays passed through its plane
(:mod:`.trace_rays`), find the holes in its faces (:mod:`.find_holes`) and
its closed doors (:mod:`.find_closed_doors`) and the open doors their own
leaf hides (:mod:`.find_hidden_doors`),
measure them (:mod:`.measure_openings`), decide what each is
(:mod:`.classify_holes`) and, for open doors, where the leaf stands
(:mod:`.door_swing`). Each opening sits at its centre on its host's
centre-line, inside its host's length and height, clear of the walls meeting
its host, and no two overlap. Rays through the gap between two collinear wall
pieces mean the wall was fragmented: the pair is logged and returned in
``merge`` for the wall stage to join, and no opening is made there.

>>> import numpy as np
>>> from scan2bim.handoff.model import Wall
>>> from scan2bim.levels.detect_levels import Storey
>>> from scan2bim.openings.settings import OpeningSettings
>>> walls = [Wall("W1", "Level 0", (0.0, 0.0), (4.0, 0.0), 0.2, 2.5)]
>>> found = detect_openings(np.zeros((0, 3)), walls, Storey("Level 0", 0.0, 2.5), settings=OpeningSettings())
>>> windows, doors = found
>>> windows, doors, found.merge
((), (), ())
"""
import logging
import math
from concurrent.futures import ThreadPoolExecutor
from contextlib import nullcontext
from dataclasses import dataclass, replace

import numpy as np
import shapely
from shapely.geometry import LineString

from ..handoff.model import DOOR, EDGE_OUTWARD, Opening
from .classify_holes import classify_hole
from .door_swing import door_swing, leaf_foot
from .find_closed_doors import find_closed_doors
from .find_fragments import find_fragments
from .find_hidden_doors import find_hidden_doors
from .find_hidden_faces import find_hidden_faces
from .find_holes import THROUGH, face_points, face_rasters, find_holes, on_either_face
from .fit_faces import fit_faces
from .in_threads import largest_first
from .locate_sensors import fit_located_heights, locate_stations, storey_rows
from .measure_openings import Measured, grow_to_minimum, measure_opening, meet
from .project_to_wall import PlanIndex, WallPoints, project_cells, wall_frame
from .trace_rays import trace_rays

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Openings:
    """The stage's result: windows and doors (tuples of Opening), wall pairs to merge, and the
    patches of wall face no station saw (``hidden``: ``(wall_id, u0, u1, v0, v1)``, m along the wall and
    above its floor, where an opening may hide: :mod:`.find_hidden_faces`).

    It unpacks as ``windows, doors = detect_openings(...)``.
    """

    windows: tuple
    doors: tuple
    merge: tuple
    hidden: tuple = ()

    def __iter__(self):
        return iter((self.windows, self.doors))


@dataclass(frozen=True)
class _Found:
    frame: object
    kind: str
    state: object
    u0: float
    u1: float
    v0: float
    v1: float
    rays: int
    swing: object
    unseen: tuple = ()
    limits: tuple = ()      #: (edge, value): how far an unseen edge can reach (:attr:`.Measured.limits`)


#: the names the hand-off gives the edges of an opening in its host's frame (u along the wall, v up)
EDGE_NAMES = {"u0": "start", "u1": "end", "v1": "head", "v0": "sill"}


def _edges(found):
    """The edges ``found`` has: a door's foot is the floor, not an edge."""
    return ("u0", "u1", "v1") if found.kind == DOOR else ("u0", "u1", "v1", "v0")


def _unseen_edges(found):
    """The hand-off's ``unseen_edges`` of ``found`` and its confidence: the share of its edges seen."""
    edges = _edges(found)
    names = tuple(EDGE_NAMES[e] for e in edges if e in found.unseen)
    return names, round(1.0 - len(names) / len(edges), 3)


def _unseen_reach(found):
    """The hand-off's ``unseen_reach`` of ``found``: for each unseen edge whose limit is known, how far (m) past
    the edge the opening may reach (outward: down for the sill, back along the wall for the start).

    >>> f = _Found(None, "window", None, 1.0, 2.0, 0.9, 2.1, 5, None, unseen=("u1", "v0"),
    ...            limits=(("u1", 2.35), ("v0", 0.0)))
    >>> _unseen_reach(f)
    (('end', 0.35), ('sill', 0.9))
    """
    at = {"u0": found.u0, "u1": found.u1, "v0": found.v0, "v1": found.v1}
    limits = dict(found.limits)
    # in the order of the hand-off's unseen_edges
    reach = {k: EDGE_OUTWARD[EDGE_NAMES[k]] * (limits[k] - at[k]) for k in _edges(found)
             if k in found.unseen and k in limits}
    return tuple((EDGE_NAMES[k], round(r, 3) if r > 0 else 0.0) for k, r in reach.items())   # never -0.0


#: how far an unseen edge can reach, as the warning says it
REACH = {"u0": "its start up to %.2f m along", "u1": "its end up to %.2f m along",
         "v1": "its head up to %.2f m high", "v0": "its sill down to %.2f m high"}


def _reach(found):
    """How far ``found``'s unseen edges can reach (its ``limits``, all of unseen edges), for its warning
    ("" if not known)."""
    parts = [REACH[k] % value for k, value in found.limits if k in _edges(found)]
    if not parts:
        return ""
    return ": %s, where the wall's faces resume, the next opening begins or a wall meets it" % ", ".join(parts)


#: hidden patches the warning names; the others are counted (all are logged at INFO)
WARN_HIDDEN = 5


def _warn_hidden(name, hidden, settings):
    """Warn of the patches of wall face no station saw on storey ``name`` (``(wall_id, u0, u1, v0, v1)``)."""
    if not hidden:
        return
    for wall_id, u0, u1, v0, v1 in hidden:
        log.info("wall %s: no station saw its face at %.2f-%.2f m along it, %.2f-%.2f m high", wall_id, u0, u1,
                 v0, v1)
    largest = sorted(hidden, key=lambda h: -(h[2] - h[1]) * (h[4] - h[3]))[:WARN_HIDDEN]
    named = "; ".join("%s at %.2f-%.2f m along, %.2f-%.2f m high" % h for h in largest)
    more = " and %d more (-v lists them)" % (len(hidden) - len(largest)) if len(hidden) > len(largest) else ""
    log.warning("%s: no station saw %s of wall face at least %.2f m wide and %.2f m high, behind furniture or "
                "open door leaves, where a window or door may hide: %s%s. Scan there again or check on site", name,
                "1 patch" if len(hidden) == 1 else "%d patches" % len(hidden), settings.hidden_min_width,
                settings.hidden_min_height, named, more)


def _blocked(frame, walls, others, settings):
    """Intervals along ``frame``'s wall covered by the walls meeting it, plus the clearance; and its ends.

    Walls within ``junction_angle`` of the host's direction are not junctions: nearly parallel pieces
    over the host are duplicates the wall stage left, and collinear ones are handled as fragments.
    """
    line = LineString([frame.plan_point(0.0), frame.plan_point(frame.length)])
    out = [(-math.inf, settings.junction_clearance), (frame.length - settings.junction_clearance, math.inf)]
    for other in others:
        if other.id == frame.wall_id:
            continue
        d = np.subtract(other.end, other.start) / max(other.length, 1e-12)
        if abs(float(d @ frame.direction)) > math.cos(math.radians(max(settings.collinear_angle,
                                                                       settings.junction_angle))):
            continue
        zone = LineString([other.start, other.end]).buffer(other.width / 2.0 + settings.junction_clearance,
                                                           cap_style="square")
        cut = line.intersection(zone)
        for part in shapely.get_parts(cut):
            if part.is_empty or part.length == 0:
                continue
            us = [(np.asarray(c) - frame.start) @ frame.direction for c in part.coords]
            out.append((min(us), max(us)))
    return out


def _sides(near, frame, seen_by, sensors):
    """The side of ``frame``'s wall each of ``near``'s points was seen from: +1 left, -1 right, 0 unknown.

    ``seen_by`` is the station of each of ``near``'s points (``None``: one station).
    """
    offset = (sensors[:, :2] - frame.start) @ frame.normal
    of_station = np.where(offset > frame.half, 1.0, np.where(offset < -frame.half, -1.0, 0.0))
    of_station[~np.isfinite(offset)] = 0.0
    if seen_by is None:
        return np.full(len(near.u), of_station[0] if len(of_station) else 0.0)
    return of_station[seen_by]


def _sensor_u(near, frame, seen_by, sensors):
    """Where along ``frame``'s wall the sensor that saw each of ``near``'s points stood (NaN unknown)."""
    along = (sensors[:, :2] - frame.start) @ frame.direction
    if seen_by is None:
        return np.full(len(near.u), along[0] if len(along) else np.nan)
    return along[seen_by]


def _gather(points, index, frame, settings):
    """The points of the index cells near ``frame`` in its frame (:func:`.project_cells`), out to where the points
    of the frame fitted to them can reach (:func:`_fit_near`). This part is memory-bound."""
    return project_cells(points, frame, index=index,
                         reach=frame.half + settings.swing_reach + 2.0 * settings.face_search)


def _fit_near(cells, frame, settings):
    """``frame`` with its faces fitted to the points ``cells`` (:func:`_gather`), and the points near it in that
    frame.

    One projection serves both: the fitted frame only moves across the wall
    (by at most ``face_search``), so its points are those of a wider band around the nominal one.
    """
    u, n, v, rows, wide = cells
    # positions among the cells' points, taken at once at the end (not first the wide band, then the kept)
    n_wide = n[wide]
    band = wide[np.abs(n_wide) <= frame.half + settings.face_search]
    fit = fit_faces(WallPoints(u[band], n[band], v[band], rows[band]), frame, settings=settings)
    n_wide -= float((fit.start - frame.start) @ frame.normal)
    if fit.tilt:
        n_wide -= fit.tilt * (u[wide] - fit.length / 2.0)
    keep = np.flatnonzero(np.abs(n_wide) <= fit.half + settings.swing_reach)
    near = wide[keep]
    return fit, WallPoints(u[near], n_wide[keep], v[near], rows[near])


def _hinge_edge(swing):
    """The edge (``"u0"`` or ``"u1"``) an open door's ``swing`` is hinged at."""
    return "u0" if swing.hinge == "start" else "u1"


def _leaf_jamb(near, frame, m, swing, settings):
    """``m`` (an open door's :class:`Measured`) with its hinge jamb where its leaf stands, and its swing.

    An open leaf hides the face beside its hinge from a station on the opening's side of it, so the face's
    edge there may lie beyond the jamb by the leaf's shadow. Where a face stopped at least ``shadow_edge``
    short of the cells rays crossed or nothing hid (``m.shadowed``) and no leaf stands beside the measured
    edges (``swing`` ``None``), a leaf found beside the shadowed ones pins the jamb there. Where a leaf stands
    beside the measured edges and the face's edge lies ``shadow_edge`` or more beyond the leaf's foot
    (:func:`.door_swing.leaf_foot`), the jamb is the foot, or the shadowed edge where that lies farther out:
    the opening reaches at least that far. (Nearer than that, the face's edge stands: the leaf's foot lies
    within a leaf's thickness of the jamb, on either side, as either of its faces was seen.)"""
    edges = dict(zip(("u0", "u1"), (m.u0, m.u1)))
    shadowed = dict(m.shadowed)
    if swing is None:
        if not shadowed:
            return m, None
        edges.update(shadowed)
        swing = door_swing(near, frame, edges["u0"], edges["u1"], settings=settings)
        if swing is None:
            return m, None
        hinge = _hinge_edge(swing)
        # the leaf pins its hinge jamb; a jamb moved on the other side stays unseen
        unseen = m.unseen + tuple(k for k in shadowed if k != hinge)
    else:
        hinge = _hinge_edge(swing)
        out = 1.0 if hinge == "u1" else -1.0             # out of the opening, along the wall
        edge = edges[hinge]
        foot = leaf_foot(near, frame, swing, tuple(sorted((edge, edge - out * settings.leaf_box))), m.u1 - m.u0,
                         settings=settings)
        if foot is None or (edge - foot) * out < settings.shadow_edge:
            return m, swing
        edges[hinge] = max(foot, shadowed.get(hinge, foot), key=lambda u: u * out)
        unseen = m.unseen
    log.info("wall %s: door at %.2f-%.2f m: its leaf stands at %.2f m, where the face's shadow ends",
             frame.wall_id, edges["u0"], edges["u1"], edges[hinge])
    return replace(m, u0=edges["u0"], u1=edges["u1"], unseen=unseen), swing


def _on_the_floor(faces, m, frame, settings):
    """``m`` (a measured opening) standing on the floor when it is a doorway whose foot no ray reached: door
    high, its foot below ``door_suspect_sill`` and no wall's face (``faces``: their ``(u, v)``) under it
    (a threshold, the floor's clutter, hid it); else ``m`` unchanged (with wall under it, it is left to
    :func:`~.classify_holes.classify_hole`, which reports neither a door nor a window)."""
    if not (settings.door_max_sill < m.v0 < settings.door_suspect_sill and m.v1 >= settings.door_min_height):
        return m
    fu, fv = faces
    c = settings.cell
    below = (fu >= m.u0 + c) & (fu <= m.u1 - c) & (fv < m.v0 - c)
    if int(np.count_nonzero(below)) >= settings.min_edge_points:
        return m
    log.info("wall %s: opening at %.2f-%.2f m: no wall under its foot at %.2f m; a doorway", frame.wall_id,
             m.u0, m.u1, m.v0)
    return replace(m, v0=0.0)


@dataclass(frozen=True)
class _Evidence:
    """What one wall shows without the rays through it (:func:`_wall_evidence`): its fitted frame, its points
    (WallPoints), which of them lie on its faces (a mask: kept for every wall at once, it takes a byte a point
    where their ``(u, v)`` would take sixteen), its closed doors (Holes) and the open doors their leaves hide
    (HiddenDoors)."""

    frame: object
    near: object
    on_faces: np.ndarray
    closed: tuple
    hidden_doors: tuple


def _wall_evidence(cells, frame, station, sensors, settings):
    """The :class:`_Evidence` of the wall of ``frame`` from its gathered points ``cells`` (:func:`_gather`);
    ``sensors`` is a callable giving the sensors (they may still be estimated in another thread)."""
    fit, near = _fit_near(cells, frame, settings)
    on_faces = on_either_face(near, fit, settings=settings)
    faces = face_points(near, fit, settings=settings, mask=on_faces)
    sensors = sensors()
    seen_by = None if station is None else np.take(np.asarray(station), near.rows)
    closed = find_closed_doors(near, _sides(near, fit, seen_by, sensors), fit, settings=settings)
    hidden = find_hidden_doors(near, fit, sensor_u=_sensor_u(near, fit, seen_by, sensors), settings=settings,
                               faces=faces)
    return _Evidence(fit, near, on_faces, closed, hidden)


def _wall_openings(evidence, crossing, walls, settings):
    """The openings of one wall from its :class:`_Evidence` and the rays through it (``crossing``): a list of
    :class:`_Found` along it, and the patches of its face no station saw (:func:`.find_hidden_faces`)."""
    near, frame, closed = evidence.near, evidence.frame, evidence.closed
    faces = face_points(near, frame, settings=settings, mask=evidence.on_faces)
    rasters = face_rasters(near, crossing, frame, settings=settings, faces=faces)
    holes = find_holes(near, crossing, frame, settings=settings, rasters=rasters)
    blocked = _blocked(frame, walls, walls, settings)
    found = []
    for hole in holes + closed:
        m = (measure_opening(near, frame, hole, crossing, settings=settings, rasters=rasters) if hole.kind == THROUGH
             else Measured(hole.u0, hole.u1, hole.v0, hole.v1, 1, unseen=hole.unseen,
                           limits=tuple((k, b) for k, b in zip(("u0", "u1"), hole.bound or ()) if k in hole.unseen)))
        if hole.kind == THROUGH:
            m = _on_the_floor(faces, m, frame, settings)
        what = classify_hole(hole, m, settings=settings)
        if what is None:
            log.debug("wall %s: hole %.2f-%.2f m x %.2f-%.2f m (%s, %d rays) is not an opening", frame.wall_id,
                      hole.u0, hole.u1, hole.v0, hole.v1, hole.kind, hole.rays)
            continue
        if any(m.u1 > lo and m.u0 < hi for lo, hi in blocked):
            log.info("wall %s: opening at %.2f-%.2f m reaches a junction or the wall's end; left out",
                     frame.wall_id, m.u0, m.u1)
            continue
        kind, state = what
        # the stretch of wall clear of junctions it stands in: its unseen jambs may move out that far at most
        span = (max([hi for lo, hi in blocked if hi <= m.u0], default=-math.inf),
                min([lo for lo, hi in blocked if lo >= m.u1], default=math.inf))
        m = grow_to_minimum(m, settings=settings, span=span)
        if m.u1 - m.u0 < settings.min_width - 1e-9 or m.v1 - m.v0 < settings.min_height - 1e-9:
            log.info("wall %s: opening at %.2f-%.2f m cannot reach an opening's size clear of the junctions; left "
                     "out", frame.wall_id, m.u0, m.u1)
            continue
        swing = door_swing(near, frame, m.u0, m.u1, settings=settings) if state == "open" else None
        if state == "open" and (m.shadowed or swing is not None):
            m, swing = _leaf_jamb(near, frame, m, swing, settings)
        m = _nearer_faces(m, kind, swing)
        found.append(_Found(frame, kind, state, m.u0, m.u1, m.v0, m.v1, hole.rays, swing,
                            m.unseen, m.limits))
    for hidden in evidence.hidden_doors:
        over = [f for f in found if f.u0 < hidden.u1 and f.u1 > hidden.u0]
        if any(f.kind == DOOR and f.u1 - f.u0 >= hidden.u1 - hidden.u0 - settings.leaf_door_slack for f in over):
            continue
        if any(hidden.u1 > lo and hidden.u0 < hi for lo, hi in blocked):
            continue
        log.info("wall %s: open door at %.2f-%.2f m found from its leaf (%d opening(s) there replaced)",
                 frame.wall_id, hidden.u0, hidden.u1, len(over))
        found = [f for f in found if all(f is not o for o in over)]
        found.append(_Found(frame, DOOR, "open", hidden.u0, hidden.u1, 0.0, hidden.v1, 0, hidden.swing,
                            hidden.unseen))
    found = _bounded(_apart(found), blocked, settings.junction_clearance)
    unseen = find_hidden_faces(rasters, settings=settings, openings=[(f.u0, f.u1, f.v0, f.v1) for f in found],
                               blocked=blocked)
    return found, unseen


def _nearer_faces(m, kind, swing):
    """``m`` with each jamb both faces measured (:attr:`.Measured.sides`) taken from the two faces' stretches
    instead of their average: no face reaches into the opening, so for a window's jambs, and an open door's
    away from its leaf's hinge, the middle of where the two stretches meet, or the edge nearer the opening
    where they do not; at the hinge, the middle of the stretch of the face on the side the leaf does not open
    to (on the leaf's side the face band takes in the leaf's points near the hinge, or the face stops at the
    leaf's shadow). A door whose leaf was not found keeps the faces' average."""
    if kind == DOOR and swing is None:
        return m
    hinge = None if swing is None else _hinge_edge(swing)
    take = {}
    for key, left, right in m.sides:
        if key == hinge:
            take[key] = sum(right if swing.side == "left" else left) / 2.0
            continue
        take[key] = meet(left, right, start=key == "u0")
    return replace(m, **take) if take else m


def _apart(found):
    """``found`` without overlaps along the wall, sorted along it: of two that overlap, the larger is the
    opening and the smaller a part of it, whose sill or head stands in where the larger's went unseen (a
    shadow split the opening, and each part saw other edges)."""
    kept = []
    for f in sorted(found, key=lambda f: -(f.u1 - f.u0) * (f.v1 - f.v0)):
        over = [i for i, k in enumerate(kept) if not (f.u1 <= k.u0 or f.u0 >= k.u1)]
        for i in over:
            k = kept[i]
            took = {e: getattr(f, e) for e in ("v0", "v1")
                    if e in _edges(k) and k.kind == f.kind and e in k.unseen and e not in f.unseen}
            if took:
                log.info("wall %s: the %s at %.2f-%.2f m takes its %s from the part of it at %.2f-%.2f m",
                         k.frame.wall_id, k.kind, k.u0, k.u1, " and ".join(EDGE_NAMES[e] for e in took), f.u0, f.u1)
                kept[i] = replace(k, **took, unseen=tuple(e for e in k.unseen if e not in took),
                                  limits=tuple(x for x in k.limits if x[0] not in took))
        if not over:
            kept.append(f)
    return sorted(kept, key=lambda f: f.u0)


def _bounded(found, blocked, clearance):
    """``found`` (sorted along the wall, apart) with each unseen jamb's limit kept short of the next opening's
    edge on that side, and of the face of a wall meeting the host there (or the host's end): the wall's faces
    may resume only beyond them (a hole is no face, nor is the wall across), but an opening runs neither into
    another one nor into a junction. ``blocked`` are the junctions' intervals along the wall, each widened by
    ``clearance`` (:func:`_blocked`).

    >>> a = _Found(None, "window", None, 1.0, 2.0, 0.9, 2.1, 5, None, unseen=("u0", "u1"),
    ...            limits=(("u0", 0.0), ("u1", 4.2)))
    >>> b = _Found(None, "door", "open", 3.6, 4.2, 0.0, 2.1, 5, None, unseen=("u0",), limits=(("u0", 1.0),))
    >>> [f.limits for f in _bounded([a, b], [(-math.inf, 0.25), (0.5, 0.75)], 0.25)]
    [(('u0', 0.5), ('u1', 3.6)), (('u0', 2.0),)]
    """
    out = []
    for i, f in enumerate(found):
        limits = dict(f.limits)
        if "u0" in f.unseen:
            walls = [float(hi) - clearance for lo, hi in blocked if hi <= f.u0]
            limits["u0"] = max([limits.get("u0", -math.inf), found[i - 1].u1 if i > 0 else -math.inf] + walls)
        if "u1" in f.unseen:
            walls = [float(lo) + clearance for lo, hi in blocked if lo >= f.u1]
            limits["u1"] = min([limits.get("u1", math.inf), found[i + 1].u0 if i + 1 < len(found) else math.inf]
                               + walls)
        limits = {k: v for k, v in limits.items() if math.isfinite(v)}
        out.append(replace(f, limits=tuple(limits.items())) if limits != dict(f.limits) else f)
    return out


def detect_openings(points, walls, storey, *, station=None, sensors=None, settings, first_ids=(1, 1), here=None,
                    weights=None):
    """The windows and doors of ``storey`` in ``walls``: an :class:`Openings`.

    Parameters
    ----------
    points : (n, 3) float64
        The building's points in local coordinates (all of them: rays through
        windows reach the outside).
    walls : sequence of Wall
        The walls; those on ``storey`` (``wall.level == storey.name``) host openings.
    storey : Storey
        Its name, floor and ceiling (local z).
    station : (n,) int, optional
        Station index per point; ``None`` treats the cloud as one station.
    sensors : (s, 3) float64, optional
        Sensor position per station (local); rows of NaN, or ``None``, are
        estimated from the points (:func:`~.trace_rays.estimate_sensors`).
    settings : OpeningSettings
    first_ids : (int, int)
        The first window and door numbers (ids ``N<k>`` and ``D<k>``), so that
        several storeys get unique ids.
    here : (s,) bool, optional
        Which stations stand on this storey (:func:`.station_storeys`); the
        unknown sensors of the others are not estimated, nor their rays traced,
        here: their few points in this storey's heights do not locate them.
        ``None``: all of them.
    weights : (n,) int, optional
        How many points each of ``points`` stands for (a voxel centroid's
        count: :attr:`~scan2bim.io.read_cloud.Cloud.counts`), for estimating
        the sensors from the density of their points.

    Walls, and the stations tracing their rays, are handled ``threads`` at a time (the
    same results in the same order).

    An empty cloud or a storey without walls gives no openings.
    """
    mine = [w for w in walls if w.level == storey.name and w.length > 0]
    if len(points) == 0 or not mine:
        return Openings((), (), ())
    frames = [wall_frame(w, floor=storey.floor) for w in mine]
    top = max(f.floor + f.height for f in frames)
    with ThreadPoolExecutor(max_workers=settings.threads) if settings.threads > 1 else nullcontext() as pool:
        low, high = storey.floor - settings.face_outside, top + settings.face_outside
        # the sensors are estimated, and each station's points sorted around its sensor, in the pool while the
        # walls' points are taken, indexed and gathered in this thread
        ahead = lambda: locate_stations(points, low, high, station=station, sensors=sensors,  # noqa: E731
                                        floor=storey.floor, settings=settings, here=here, weights=weights)
        known = pool.submit(ahead) if pool is not None else None
        # the estimated sensors' heights are fitted once they are placed, while the walls' evidence (which needs
        # their plan positions only) is worked out; the rays need them
        fitted = (pool.submit(lambda: fit_located_heights(known.result(), storey, settings=settings))
                  if pool is not None else None)
        # the rows of the walls' points (None: all of them), indexed without a copy
        index = PlanIndex(points, cell=settings.index_cell,
                          rows=storey_rows(points, low, high, slabs=(storey.floor, storey.ceiling),
                                            band=settings.slab_band))
        # the faces where the points are: openings are measured in these frames, placed on the walls' own lines.
        # The points are gathered in this thread (the work is memory-bound: two threads at it took twice as long
        # as one); the rest of what each wall shows without rays (its faces fitted, its recesses and leaves) is
        # worked out in the pool meanwhile, each job waiting for the sensors (their job, queued first, is running)
        if pool is None:
            located = ahead()
            evidence = [_wall_evidence(_gather(points, index, f, settings), f, station, lambda: located.sensors,
                                       settings) for f in frames]
            del index
            sensors, stations = fit_located_heights(located, storey, settings=settings)
        else:
            sensors_of = lambda: known.result().sensors  # noqa: E731
            pending = []
            for f in frames:
                # a gathered wall waits in the queue with all its cells' points: at most one a thread waits
                if len(pending) >= settings.threads:
                    pending[-settings.threads].result()
                pending.append(pool.submit(_wall_evidence, _gather(points, index, f, settings), f, station,
                                           sensors_of, settings))
            del index           # its sorted rows are not needed any more
            evidence = [p.result() for p in pending]
            sensors, stations = fitted.result()
        crossings = trace_rays(points, [e.frame for e in evidence], station=station, sensors=sensors,
                               settings=settings, extend=settings.max_fragment_gap, pool=pool, stations=stations)
        found = largest_first(pool, lambda w: _wall_openings(*w, mine, settings), list(zip(evidence, crossings)),
                              [len(e.near.u) for e in evidence])
    windows, doors = [], []
    window_no, door_no = first_ids
    hidden = tuple((frame.wall_id,) + patch for frame, (_, patches) in zip(frames, found) for patch in patches)
    _warn_hidden(storey.name, hidden, settings)
    for frame, (openings, _) in zip(frames, found):
        for f in openings:
            position = frame.plan_point((f.u0 + f.u1) / 2.0)
            unseen, confidence = _unseen_edges(f)
            if unseen and f.state == "closed":
                log.warning("wall %s: no station saw the %s edge of the closed door at %.2f-%.2f m along it; its "
                            "size is where its leaf's points stopped (it may be larger there%s): check it on site",
                            frame.wall_id, " and ".join(unseen), f.u0, f.u1, _reach(f))
            elif unseen:
                log.warning("wall %s: no station saw the %s edge of the %s at %.2f-%.2f m along it; its size "
                            "is where the rays through it stopped, and at least %.2f by %.2f m (it may be larger "
                            "there%s): check it on site", frame.wall_id, " and ".join(unseen), f.kind, f.u0, f.u1,
                            settings.min_width, settings.min_height, _reach(f))
            if f.kind == DOOR:
                doors.append(Opening("D%d" % door_no, DOOR, frame.wall_id, storey.name, position, f.u1 - f.u0,
                                     f.v1, 0.0, confidence=confidence, state=f.state, swing=f.swing,
                                     unseen_edges=unseen, unseen_reach=_unseen_reach(f)))
                door_no += 1
            else:
                windows.append(Opening("N%d" % window_no, f.kind, frame.wall_id, storey.name, position,
                                       f.u1 - f.u0, f.v1 - f.v0, f.v0, confidence=confidence,
                                       unseen_edges=unseen, unseen_reach=_unseen_reach(f)))
                window_no += 1
    merge = find_fragments(frames, mine, crossings, settings=settings)
    log.info("%s: %d windows, %d doors (%d closed) in %d walls", storey.name, len(windows), len(doors),
             sum(d.state == "closed" for d in doors), len(frames))
    return Openings(tuple(windows), tuple(doors), merge, hidden)
