"""Clear sizes of openings, measured on their reveals or where the wall's faces stop.

Each edge of a hole is measured on its reveal (the jambs, the sill, the
soffit: a plane inside the wall's thickness) or where the face points stop:
the last points of a face beside (or above, below) the hole, measured on each
face that was scanned and averaged over the faces. A face scanned from afar
shows its points in columns, so its edge lies between the last one and where
the next would have fallen: half way is taken (:func:`column_gap`). A jamb
both faces measured also gives each face's stretch, :attr:`Measured.sides`,
for the caller to choose from: where the two meet, no face reaching into the
opening (:func:`meet`), or beside an open leaf's hinge the face the leaf does
not stand in front of. The rectangle
:func:`~.find_holes.find_holes` gives only says where to look. (The wall
stage takes an exterior wall's thickness from the reveals itself:
:mod:`scan2bim.walls.pair_faces`.)

>>> import numpy as np
>>> from scan2bim.handoff.model import Wall
>>> from scan2bim.openings.project_to_wall import WallPoints, wall_frame
>>> from scan2bim.openings.find_holes import Hole
>>> from scan2bim.openings.settings import OpeningSettings
>>> frame = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (4.0, 0.0), 0.2, 2.5), floor=0.0)
>>> u, v = np.meshgrid(np.arange(0.0025, 4.0, 0.005), np.arange(0.0025, 2.5, 0.005))
>>> wall = ~((u > 1.0) & (u < 2.2) & (v > 0.9) & (v < 2.0))
>>> near = WallPoints(u[wall], np.full(wall.sum(), 0.1), v[wall], np.zeros(wall.sum(), int))
>>> m = measure_opening(near, frame, Hole("through", 1.04, 2.16, 0.96, 1.96, 100, 1.0),
...                     settings=OpeningSettings())
>>> [round(x, 2) for x in (m.u0, m.u1, m.v0, m.v1)], m.faces
([1.0, 2.2, 0.9, 2.0], 1)
"""
import logging
import math
from dataclasses import dataclass, replace

import numpy as np

from .find_holes import THROUGH, face_masks, inside_thickness
from .project_to_wall import WallPoints
from .row_ends import row_ends

log = logging.getLogger(__name__)

#: per edge, whether the wall's face lies below it (the start jamb and the sill: the face's points stop at their
#: highest value there) rather than above it (the end jamb and the head)
_FACE_BELOW = {"u0": True, "u1": False, "v0": True, "v1": False}


@dataclass(frozen=True)
class Measured:
    """A measured opening in wall coordinates: edges (m) and the faces it was measured on.

    ``unseen`` names the edges (``"u0"``, ``"u1"``, ``"v0"``, ``"v1"``) that neither a
    reveal nor a face showed: there the hole's own extent stands in, where the
    rays through it stopped, so the opening may be larger on that side.
    """

    u0: float
    u1: float
    v0: float
    v1: float
    faces: int
    unseen: tuple = ()
    #: ``(edge, u)`` of the jambs where a face stopped at least ``shadow_edge`` short of the cells rays crossed
    #: or nothing hid (``u``), a shadow between: a window's jamb, or an open door leaf's shadow
    shadowed: tuple = ()
    #: ``(edge, value)`` of the unseen edges: where the wall's faces resume beyond them (the most the opening
    #: can reach there), where known
    limits: tuple = ()
    #: ``(edge, left, right)`` of the jambs both faces measured (and no reveal): each face's ``(lo, hi)``, the
    #: stretch its points put the jamb in (from its last column to where the next would have fallen), the left
    #: face's (``n > 0``) first (the jamb is the average of their middles); the caller may know better which
    #: to take: as no face reaches into the opening, where the two stretches meet, except beside an open
    #: leaf's hinge, where the face the leaf stands in front of may take in the leaf's points or stop at its
    #: shadow
    sides: tuple = ()


def _edge(values, across, low, high, upper, settings):
    """Where points with ``values`` in [low, high] stop, row by row of ``across``: ``(lo, hi)``, the stretch
    the true edge lies in, or ``None``.

    Each row (``cell`` high, or wide) gives its last point before the hole (its
    highest value when ``upper``, else its lowest); the last points are a quantile
    of the rows' values that leaves out rows where furniture hid the face near the
    edge (their last points lie farther from the hole). From afar a face shows its
    points in columns: the edge lies between the last one and where the next would
    have fallen (:func:`column_gap`); a dense face's stretch is a point.
    """
    keep = (values >= low) & (values <= high)
    if keep.sum() < settings.min_edge_points:
        return None
    per_row = row_ends(values[keep], across[keep], settings.cell, upper)
    q = settings.edge_row_quantile
    return face_stretch(values[keep], float(np.quantile(per_row, q if upper else 1.0 - q)), upper,
                        settings=settings)


def face_stretch(values, last, upper, *, settings):
    """``(lo, hi)``, where an edge lies whose face's points ``values`` stop at ``last`` (the hole above
    ``last`` when ``upper``): from the last column to where the next would have fallen (:func:`column_gap`)."""
    gap = column_gap(values, last, upper, settings=settings)
    return (last, last + gap) if upper else (last - gap, last)


def column_gap(values, last, upper, *, settings):
    """The spacing of the columns of ``values`` (points on a face) at their last column, at ``last``: from it
    to the next one back into the face (the hole lies above ``last`` when ``upper``), or 0 where the points
    run on without a gap (a dense scan), or the next column lies farther than ``column_gap_max`` (a gap in the
    face, not its sampling). A column is at least ``min_edge_points`` points within ``column_spread``.

    >>> from scan2bim.openings.settings import OpeningSettings
    >>> columns = np.repeat([1.0, 0.95, 0.9, 0.85], 20)
    >>> round(column_gap(columns, 1.0, True, settings=OpeningSettings()), 3)
    0.05
    >>> round(column_gap(np.linspace(0.7, 1.0, 300), 1.0, True, settings=OpeningSettings()), 3)
    0.0
    """
    spread, least = settings.column_spread, settings.min_edge_points
    back = np.sort((last - values) if upper else (values - last))
    back = back[(back >= -spread) & (back <= settings.column_gap_max + spread)]
    if len(back) < 2 * least:
        return 0.0
    cuts = np.flatnonzero(np.diff(back) > spread) + 1
    columns = [c for c in np.split(back, cuts) if len(c) >= least]
    if len(columns) < 2:
        return 0.0
    gap = float(np.median(columns[1]) - np.median(columns[0]))
    return gap if 2.0 * spread <= gap <= settings.column_gap_max else 0.0


def meet(a, b, *, start):
    """Where two faces put a jamb, each as ``(lo, hi)``, the stretch its points put it in (:func:`_edge`): the
    middle of where the stretches meet, or, where they do not, the edge nearer the opening (no face reaches
    into it), ``start`` telling whether the opening lies above the edges (a start jamb's face stops at ``lo``,
    an end jamb's at ``hi``).

    >>> meet((1.00, 1.05), (1.02, 1.02), start=True), meet((1.00, 1.01), (1.03, 1.03), start=True)
    (1.02, 1.03)
    """
    lo, hi = max(a[0], b[0]), min(a[1], b[1])
    return (lo + hi) / 2.0 if lo <= hi else lo if start else hi


def plane_median(values, settings):
    """The median of one reveal's points (a plane across the wall's thickness), or ``None``.

    ``None`` when fewer than ``min_reveal_points`` were seen, or when they do not
    lie on one plane (their inter-quartile range exceeds ``reveal_spread``).
    """
    if len(values) < settings.min_reveal_points:
        return None
    q1, q2, q3 = np.quantile(values, [0.25, 0.5, 0.75])
    return float(q2) if q3 - q1 <= settings.reveal_spread else None


def measure_opening(near, frame, hole, rays=None, *, settings, rasters=None):
    """The clear rectangle of ``hole`` on ``frame``'s wall: a :class:`Measured`.

    Each edge is measured first on its reveal (a jamb, the sill's top, the
    lintel's soffit: points on one plane inside the wall's thickness), which
    furniture in front of the wall rarely hides; failing that, where the faces'
    points stop (half a column in from each face's last column, averaged over
    both faces where both were scanned; where they differ by ``shadow_edge``
    and two cells or more, the one nearer the opening: the other stopped at a
    shadow), in the rows and columns of the opening (measured twice: first in
    the hole's, which may reach below its sill or above its head; a sill or head
    the second measure's thin band shows no face for is looked for a third time,
    in the columns between the jambs over the hole's rows). An edge neither shows
    is ``unseen``: it is where the hole's cells that rays crossed or nothing hid
    end (with ``edges_from`` "rays", a sparse scan's, the edges are looked for,
    and kept, around the cells rays passed through instead of the whole hole).
    A jamb whose face stops at least ``shadow_edge`` short of those cells is
    ``shadowed`` (the caller decides: an open door's leaf may stand there).
    ``rays`` (the wall's :class:`~.trace_rays.WallRays`) passed through the
    opening, so its edges are at least as far out as the rays that crossed it.
    With the wall's ``rasters`` (:func:`~.find_holes.face_rasters`), a sill or
    head whose face stops at a shadow's edge well short of those cells
    (``shadow_edge``, with ``shadow_share`` of the cells between in the
    shadow) is ``unseen``: the shadow ended the face, not the opening.
    """
    s, c = settings.edge_search, settings.cell
    everything = near
    # a sparse scan's empty cells may just be unscanned: its hole runs on beyond the opening, so the edges are
    # looked for around the cells rays passed through
    around = hole.search() if settings.edges_from == "rays" else (hole.u0, hole.u1, hole.v0, hole.v1)
    hu0, hu1, hv0, hv1 = (float(x) for x in around)
    # every edge, reveal and jamb lies within edge_search of the hole along the wall: only those points count
    beside = np.flatnonzero((near.u >= hu0 - s) & (near.u <= hu1 + s))
    near = WallPoints(near.u[beside], near.n[beside], near.v[beside], near.rows[beside])
    left, right, inner = face_masks(near, frame, settings=settings)
    uc, vc = (hu0 + hu1) / 2.0, (hv0 + hv1) / 2.0
    # a recessed hole's inner points are its door leaf, not reveals
    through = hole.kind == THROUGH
    # an edge no reveal or face shows is where the hole's cells rays passed through or nothing hid end (the
    # opening reaches at least that far; a shadow may hide more of it); a hole reaching the floor stands on it
    visible = hole.visible if settings.edges_from != "rays" else None      # a sparse scan's: around
    coarse = dict(zip(("u0", "u1", "v0", "v1"), (float(x) for x in (around if visible is None else visible))))
    if hv0 <= settings.door_max_sill:
        coarse["v0"] = 0.0

    # each face's points and the reveals', taken once for both measures below
    on_faces = [(near.u[mask], near.v[mask]) for mask in (left, right)]
    in_wall = near.u[inner & through], near.v[inner & through]

    def measure(u0, u1, v0, v1):
        """Each edge's reveal and face measures (searched around the hole), in the rows and columns of the
        rectangle u0-u1 x v0-v1: the jambs beside it, the sill below and the lintel above it."""
        def band(u, v):
            return (v >= v0 + c) & (v <= v1 - c), (u >= u0 + c) & (u <= u1 - c)

        per_face = {"u0": [], "u1": [], "v0": [], "v1": []}     # left face, then right: each's stretch or None
        faces = 0
        for u, v in on_faces:
            rows, cols = band(u, v)
            found = {"u0": _edge(u[rows], v[rows], hu0 - s, uc, True, settings),
                     "u1": _edge(u[rows], v[rows], uc, hu1 + s, False, settings),
                     "v0": _edge(v[cols], u[cols], hv0 - s, vc, True, settings),
                     "v1": _edge(v[cols], u[cols], vc, hv1 + s, False, settings)}
            if found["u0"] is not None and found["u1"] is not None:
                faces += 1
            for key, value in found.items():
                per_face[key].append(value)
        spans = {key: [span for span in pair if span is not None] for key, pair in per_face.items()}
        # each face's last points: where a stretch meets the face
        edges = {key: [span[0] if _FACE_BELOW[key] else span[1] for span in seen] for key, seen in spans.items()}
        u, v = in_wall
        rows, cols = band(u, v)
        reveal = {"u0": plane_median(u[rows & (u >= hu0 - s) & (u <= uc)], settings),
                  "u1": plane_median(u[rows & (u >= uc) & (u <= hu1 + s)], settings),
                  "v0": plane_median(v[cols & (v >= hv0 - s) & (v <= vc)], settings),
                  "v1": plane_median(v[cols & (v >= vc) & (v <= hv1 + s)], settings)}
        # a reveal lies where the faces stop: faces seen on the hole's side of it (each face that shows the
        # edge) put it inside solid wall, so it is a face's points the thickness band took in, not a jamb
        for key, upper in _FACE_BELOW.items():
            if reveal[key] is not None and edges[key]:
                past = (min(edges[key]) - reveal[key]) if upper else (reveal[key] - max(edges[key]))
                if past > settings.reveal_spread:
                    reveal[key] = None
        got, unseen, sides = {}, [], {}
        for key, values in edges.items():
            if key in ("u0", "u1") and reveal[key] is None and len(values) > 1:
                sides[key] = tuple(per_face[key])
            middles = [sum(span) / 2.0 for span in spans[key]]
            if values and max(values) - min(values) >= max(settings.shadow_edge, 2.0 * c):
                # the faces disagree by more than noise and two cells (a sparse scan's face may stop a cell
                # short): one stopped at a shadow (an open leaf); no face reaches into the opening, so the edge
                # is the one nearer it
                pick = (np.argmax if _FACE_BELOW[key] else np.argmin)(values)
                middles = [middles[int(pick)]]
            got[key] = reveal[key] if reveal[key] is not None else float(np.mean(middles)) if middles else coarse[key]
            if reveal[key] is None and not values:
                unseen.append(key)
        return got, unseen, faces, [key for key in edges if reveal[key] is not None], sides

    got, unseen, faces, revealed, sides = measure(hu0, hu1, hv0, hv1)
    # what the rays through the opening cover, which its edges must (taken once: the measures below share it)
    covered = _ray_box(rays, around, settings) if rays is not None and through else None
    # the hole's coarse rows may reach below the sill or above the head (and its columns beyond the jambs):
    # a face there is the wall under the window, not beside it, so the edges are measured again in the rows
    # and columns of the opening just measured, which cover at least the rays through it (a face beside the
    # window in the hole's columns gives its sill and head no edge of theirs)
    if got["u1"] - got["u0"] > 2 * c and got["v1"] - got["v0"] > 2 * c:
        again = _cover(got, covered)
        got, unseen, faces, revealed, sides = measure(again["u0"], again["u1"], again["v0"], again["v1"])
    elif hole.seed is not None:
        # the hole's rows were mostly wall (it grew along a shadow's edge above or below the opening): its
        # jambs came out at the middle; measured in the rows and columns rays crossed instead
        got, unseen, faces, revealed, sides = measure(*(float(x) for x in hole.seed))
    # measured again in a thin band, the sill or head may have lost its face: a face seen from afar, in columns
    # too far apart for the band to hold one. Where the jambs stand apart, they are looked for again in the
    # columns between them, over the hole's rows
    lost = [key for key in ("v0", "v1") if key in unseen]
    if lost and got["u1"] - got["u0"] > 2 * c:
        again = _cover(got, covered)
        v_got, v_unseen, _, v_revealed, _ = measure(again["u0"], again["u1"], hv0, hv1)
        for key in (k for k in lost if k not in v_unseen):
            got[key] = v_got[key]
            unseen.remove(key)
            if key in v_revealed:
                revealed.append(key)
    # a jamb no face or reveal showed near the cells rays crossed may still show its reveal farther out, where
    # the station that saw it had no ray through the opening beside it: looked for up to where the faces resume
    bound = dict(zip(("u0", "u1", "v0", "v1"), hole.bound)) if visible is not None and hole.bound else {}
    for key in [k for k in ("u0", "u1") if k in unseen and k in bound and through]:
        at = _far_jamb(everything, frame, key, got, bound[key], rays, settings)
        if at is not None:
            log.debug("wall %s: the unseen %s jamb at %.3f shows its reveal at %.3f", frame.wall_id, key, got[key], at)
            got[key] = at
            unseen.remove(key)
            revealed.append(key)
    # a face stopping well short of the hole's cells that rays crossed or nothing hid, with a shadow between:
    # the jamb, or a shadow's edge (an open leaf's beside its hinge jamb) with the jamb hidden behind it
    shadowed = ()
    if visible is not None:
        shadowed = tuple((key, float(edge)) for key, edge, sign in (("u0", visible[0], 1.0), ("u1", visible[1], -1.0))
                         if key not in unseen and key not in revealed
                         and (edge - got[key]) * sign >= settings.shadow_edge)
    # a sill or head whose face stops at a shadow's edge, the shadow running on to the cells rays crossed or
    # nothing hid: furniture (a table under the window) ended the face, not the opening; the edge is unseen,
    # where those cells end (the face's edge is as far as it can reach)
    if visible is not None and rasters is not None:
        for key, edge, sign in (("v0", visible[2], 1.0), ("v1", visible[3], -1.0)):
            if key in unseen or key in revealed or (edge - got[key]) * sign < settings.shadow_edge:
                continue
            if _in_shadow(rasters, got["u0"], got["u1"], *sorted((got[key], float(edge))), settings):
                log.debug("wall %s: the %s's face stops at %.3f m, at a shadow's edge; unseen, at %.3f m",
                          frame.wall_id, key, got[key], edge)
                got[key] = float(edge)
                unseen.append(key)
    # each face's stretch, covering the rays (so does any edge taken within it)
    sides = tuple((key,) + tuple(tuple(_cover_edge(key, end, covered) for end in span) for span in pair)
                  for key, pair in sides.items() if key not in unseen and key not in revealed)
    got = _cover(got, covered)
    limits = tuple((key, float(bound[key])) for key in unseen if key in bound)
    return Measured(got["u0"], got["u1"], max(0.0, got["v0"]), min(frame.height, got["v1"]), faces,
                    tuple(unseen), shadowed, limits, sides)


def grow_to_minimum(measured, *, settings, span=(-math.inf, math.inf)):
    """``measured`` at least ``min_width`` wide and ``min_height`` high, its unseen edges put out that far.

    A hole is an opening when it is that large or, where edges went unseen, can reach that far
    (:func:`~.classify_holes.classify_hole`): the smallest opening it can be is the size to report, not the
    sliver the rays showed. The unseen edges move out evenly, each at most to where the wall's faces resume
    (its limit) and the jambs within ``span`` (the stretch of wall clear of junctions); seen edges stay.

    >>> from scan2bim.openings.settings import OpeningSettings
    >>> sliver = Measured(1.0, 1.64, 2.4, 2.46, 1, unseen=("v0",), limits=(("v0", 0.0),))
    >>> m = grow_to_minimum(sliver, settings=OpeningSettings())
    >>> round(m.v0, 2), round(m.v1, 2), (m.u0, m.u1)
    (2.06, 2.46, (1.0, 1.64))
    """
    m = measured
    reach = dict(m.limits)
    reach["u0"] = max(reach.get("u0", m.u0), span[0])
    reach["u1"] = min(reach.get("u1", m.u1), span[1])
    edges = {"u0": m.u0, "u1": m.u1, "v0": m.v0, "v1": m.v1}
    for low, high, least in (("u0", "u1", settings.min_width), ("v0", "v1", settings.min_height)):
        short = least - (edges[high] - edges[low])
        free = [k for k in (low, high) if k in m.unseen]
        while short > 1e-9 and free:
            room = {k: max(0.0, (reach.get(k, edges[k]) - edges[k]) * (1.0 if k == high else -1.0)) for k in free}
            step = min(short / len(free), min(room.values()))
            for k in free:
                edges[k] += step if k == high else -step
            short -= step * len(free)
            free = [k for k in free if room[k] - step > 1e-9]
    if edges == {"u0": m.u0, "u1": m.u1, "v0": m.v0, "v1": m.v1}:
        return m
    return replace(m, **edges)


def _in_shadow(rasters, u0, u1, v0, v1, settings):
    """Whether most (``shadow_share``) of the face cells of ``rasters`` in u0-u1 x v0-v1 (m; a cell in from
    the jambs) lie in a shadow without rays and show no face."""
    c = rasters.cell
    i0, i1 = int(math.floor(u0 / c)) + 1, int(math.ceil(u1 / c)) - 1
    j0, j1 = int(math.floor(v0 / c)), int(math.ceil(v1 / c))
    cells = rasters.unseen[max(0, i0):max(0, i1), max(0, j0):max(0, j1)]
    return cells.size > 0 and float(cells.mean()) >= settings.shadow_share


def _far_jamb(near, frame, key, got, reach, rays, settings):
    """The reveal of the unseen jamb ``key`` (``"u0"`` or ``"u1"``) of the opening ``got``, beyond where it was
    measured and at most to ``reach`` (where the wall's faces resume), or ``None``.

    A reveal is one plane across the wall's thickness (:func:`plane_median`) in the opening's rows, spanning at
    least ``far_reveal_depth`` of the thickness (a shelf side or a leaf's edge is thinner), with no ray through
    the wall within ``edge_search`` beyond it (beyond a jamb stands wall, not another opening). The nearest
    such plane to the opening is the jamb.
    """
    c, spread = settings.cell, settings.reveal_spread
    sign = -1.0 if key == "u0" else 1.0
    lo, hi = sorted((got[key] - sign * c, reach + sign * 2.0 * c))
    pick = (near.u >= lo) & (near.u <= hi) & (near.v >= got["v0"] + c) & (near.v <= got["v1"] - c)
    u, n = near.u[pick], near.n[pick]
    inner = inside_thickness(n, frame, settings=settings)
    u, n = u[inner], n[inner]
    if len(u) < settings.min_reveal_points:
        return None
    planes = np.floor((u - lo) / spread).astype(np.int64)
    for b in np.unique(planes)[::-1 if key == "u0" else 1]:
        mine = np.abs(planes - b) <= 1
        at = plane_median(u[mine], settings)
        if at is None:
            continue
        depth = np.quantile(n[mine], [0.1, 0.9])
        if depth[1] - depth[0] < settings.far_reveal_depth * 2.0 * frame.half:
            continue
        if rays is not None:
            beyond = (rays.u - at) * sign
            crossing = (beyond > c) & (beyond <= settings.edge_search) & (rays.v >= got["v0"]) & (rays.v <= got["v1"])
            if crossing.sum() >= settings.min_through_rays:
                return None
        return at
    return None


def _ray_box(rays, box, settings):
    """The rectangle ``(u0, u1, v0, v1)`` the rays that crossed the hole inside ``box`` (u0, u1, v0, v1) cover
    (they passed through it), but ``ray_quantile`` of them each way; ``None`` when fewer than
    ``min_through_rays`` did."""
    u, v = np.concatenate([rays.u, rays.entry_u]), np.concatenate([rays.v, rays.entry_v])
    inside = (u >= box[0]) & (u <= box[1]) & (v >= box[2]) & (v <= box[3])
    if inside.sum() < settings.min_through_rays:
        return None
    q = settings.ray_quantile
    u0, u1 = np.quantile(u[inside], [q, 1.0 - q])
    v0, v1 = np.quantile(v[inside], [q, 1.0 - q])
    return float(u0), float(u1), float(v0), float(v1)


def _cover(edges, covered):
    """The edges moved out, where needed, to cover the rectangle ``covered`` (:func:`_ray_box`; ``None``:
    as they are)."""
    return {key: _cover_edge(key, value, covered) for key, value in edges.items()}


def _cover_edge(key, value, covered):
    """Edge ``key`` at ``value``, moved out where needed to cover the rectangle ``covered`` (``None``: as it
    is)."""
    if covered is None:
        return value
    bound = covered[("u0", "u1", "v0", "v1").index(key)]
    return float(min(value, bound) if _FACE_BELOW[key] else max(value, bound))
