"""Pair the two opposite faces of each wall and make its centre-line.

Two parallel faces a wall's thickness apart, side by side, with no free space
between them (no floor or ceiling was seen there, because the wall hides it),
are the two faces of one wall: its centre-line runs midway and its width is the
mean distance between them. A T junction interrupts one face of the through
wall but not the other, so pairs are joined into walls as connected groups. A
face with no partner whose back is outside the building is the inside face of an
exterior wall whose outside was not scanned: it gets the ``exterior_thickness``
and is marked as assumed. A closed door's leaf, a few centimetres behind the
wall's face, is not the face: where only the leaf was seen on one side, it
takes the plane of the longer coplanar face of that side.
"""
import logging
from dataclasses import dataclass, replace

import numpy as np
from scipy.cluster.hierarchy import DisjointSet

from .settings import WallSettings
from .wall_line import WallLine

log = logging.getLogger(__name__)


def _samples(t0, t1, step):
    n = max(int(np.ceil((t1 - t0) / step)), 1)
    return t0 + (np.arange(n) + 0.5) * (t1 - t0) / n


def _share(raster, face, offset, ts, *, outside):
    pts = face.point(ts, offset)
    return float(np.mean(raster.sample(pts, outside=outside))) if len(ts) else 0.0


def _outside_behind(interior, face, side, ts, s):
    """Share of the samples ``ts`` along ``face`` where the point ``exterior_thickness + free_probe`` behind it
    (on ``side``, +1 or -1 along its normal) lies outside the building: the face's back is the outside."""
    return 1.0 - _share(interior, face, face.offset + side * (s.exterior_thickness + s.free_probe), ts, outside=False)


def _strip_free_share(free, a, b, ts, *, whole_cells, margin=0.0):
    """Share of the samples ``ts`` along the strip between faces ``a`` and ``b`` that ``free`` marks free.

    With ``whole_cells``, a sample counts only when its raster cell lies wholly
    between the two faces, ``margin`` clear of each: a cell straddling a face
    also holds the free space seen beside the wall (and the face's own points
    right under the ceiling), so it shows nothing about the strip itself; a
    wall thinner than two cells, at an angle to the raster, would never pair.
    """
    if not len(ts):
        return 0.0
    centre = 0.5 * (a.offset + b.offset)
    pts = a.point(ts, centre)
    seen = free.sample(pts, outside=False).astype(bool)
    if whole_cells:
        cells = (np.floor((pts - [free.x0, free.y0]) / free.cell) + 0.5) * free.cell + [free.x0, free.y0]
        reach = 0.5 * free.cell * (abs(a.normal[0]) + abs(a.normal[1]))   # half a cell's extent across the strip
        d = cells @ a.normal
        seen &= (d - reach - margin >= a.offset) & (d + reach + margin <= b.offset)
    return float(np.mean(seen))


def _overlap(a, b):
    return min(a.t1, b.t1) - max(a.t0, b.t0)


def snap_door_leaves(faces, *, settings=WallSettings()):
    """``faces`` with each closed door's leaf moved onto the plane of its wall's face.

    A leaf is a face no longer than ``max_leaf_length`` that stops short of the
    ceiling and stands at most ``max_leaf_recess`` behind a longer full-height
    face on the same line, that is between that face's plane and a face a wall's
    thickness beyond, running beside it, with no face in between.

    >>> from scan2bim.walls.find_wall_planes import Face
    >>> face = Face(0, 0.0, 1.0, 0.0, 3.0, 1.0, 2.4, 0.1, 1.0, 150)
    >>> leaf = Face(0, 0.0, 1.06, 4.0, 4.9, 0.0, 2.0, 0.1, 1.0, 45)
    >>> back = Face(0, 0.0, 1.22, 0.0, 6.0, 1.0, 2.4, 0.1, 1.0, 300)
    >>> [round(f.offset, 2) for f in snap_door_leaves([face, leaf, back])]
    [1.0, 1.0, 1.22]
    >>> [round(f.offset, 2) for f in snap_door_leaves([leaf, back])]
    [1.06, 1.22]
    """
    s = settings
    out = list(faces)
    for k, leaf in enumerate(faces):
        if leaf.top_share >= s.min_top_coverage or leaf.length > s.max_leaf_length:
            continue
        planes = []
        for c in faces:
            gap = leaf.offset - c.offset
            if c.direction != leaf.direction or c.top_share < s.min_top_coverage or c.length <= leaf.length \
                    or not (s.face_band < abs(gap) <= s.max_leaf_recess):
                continue
            side = np.sign(gap)
            backs = [b for b in faces if b.direction == leaf.direction
                     and s.min_thickness <= side * (b.offset - c.offset) <= s.max_thickness
                     and side * (b.offset - leaf.offset) > 0 and _overlap(b, leaf) >= 0.5 * leaf.length]
            if not backs:
                continue
            back = min(backs, key=lambda b: side * (b.offset - leaf.offset))
            between = any(g.direction == leaf.direction and _overlap(g, leaf) > 0
                          and 0 < side * (g.offset - leaf.offset) < side * (back.offset - leaf.offset)
                          for g in faces)
            if not between:
                planes.append((abs(gap), -c.length, c.offset))
        if planes:
            out[k] = replace(leaf, offset=float(min(planes)[2]))
            log.debug("door leaf at %.3f, t %.2f..%.2f: on its wall's face at %.3f", leaf.offset, leaf.t0,
                      leaf.t1, out[k].offset)
    return out


def drop_repeated_faces(faces, *, settings=WallSettings()):
    """``faces`` without those that repeat a longer face: on its line (within ``face_band``) and beside it over
    ``furniture_overlap`` of their length. A short repeat of a wall's face has no partner of its own (the
    longer face lies between it and the wall's other face) and would stand as a wall of assumed width.

    >>> from scan2bim.walls.find_wall_planes import Face
    >>> face = Face(0, 0.0, 1.0, 0.0, 3.0, 1.0, 2.4, 0.1, 1.0, 150)
    >>> repeat = Face(0, 0.0, 1.001, -0.05, 1.0, 1.0, 2.4, 0.1, 0.55, 9)
    >>> [f.cells for f in drop_repeated_faces([face, repeat])]
    [150]
    """
    s = settings
    keep = []
    for f in faces:
        if any(g is not f and g.direction == f.direction and g.length > f.length
               and abs(g.offset - f.offset) <= s.face_band and _overlap(f, g) >= s.furniture_overlap * f.length
               for g in faces):
            log.debug("face at %.3f, t %.2f..%.2f repeats a longer face on its line", f.offset, f.t0, f.t1)
            continue
        keep.append(f)
    return keep


def candidate_pairs(faces, free, *, settings=WallSettings(), whole_cells=False):
    """Pairs ``(i, j, width)`` of faces that may be the two faces of one wall (``faces[i]`` below ``faces[j]``).

    Same direction, ``min_thickness`` to ``max_thickness`` apart, side by side
    over ``min_pair_overlap`` metres, no third face between them, and
    at most ``max_free_share`` of the strip between them free (pass the
    ceiling raster: through a door the floor shows between a wall's faces,
    the ceiling never does). With ``whole_cells``, only raster cells lying
    wholly between the faces count as free (for faces already known to be
    walls: a thin wall's strip is narrower than the raster resolves); without
    it, any free cell on the strip's centre-line counts (strict: a board
    standing a few centimetres off a wall is not a wall's other face).
    """
    s = settings
    out = []
    for i, a in enumerate(faces):
        for j, b in enumerate(faces):
            if b.direction != a.direction or not (s.min_thickness <= b.offset - a.offset <= s.max_thickness):
                continue
            lo, hi = max(a.t0, b.t0), min(a.t1, b.t1)
            if hi - lo < max(s.min_pair_overlap, s.coverage_step):
                continue
            between = any(c.direction == a.direction and a.offset < c.offset < b.offset
                          and min(c.t1, hi) - max(c.t0, lo) > 0.5 * (hi - lo) for c in faces)
            if between:
                continue
            ts = _samples(lo, hi, free.cell)
            if _strip_free_share(free, a, b, ts, whole_cells=whole_cells, margin=s.face_band) > s.max_free_share:
                continue
            out.append((i, j, b.offset - a.offset))
    return out


def pair_faces(faces, free, interior, *, columns=None, ceiling_seen=None, sensors=None, settings=WallSettings()):
    """Walls (:class:`WallLine`, centre-lines and widths) from the wall ``faces`` of a storey.

    Parameters
    ----------
    faces : sequence of Face
        Wall faces (furniture dropped).
    free : Raster
        Free space: where floor or ceiling points were seen inside.
    interior : Raster
        The building's inside (under the seen ceiling).
    ceiling_seen : Raster, optional
        Where the ceiling was seen: no wall's faces have it between them.
        ``free`` is used when it is not given.
    columns : Columns, optional
        All the storey's columns: behind the inside face of an exterior wall
        whose outside was not scanned, the window and door reveals show how
        deep the wall is.
    sensors : (s, 3) float64, optional
        The stations. When every one stood inside (under the seen ceiling),
        none saw an exterior wall's outer face: a shorter face in front of an
        inside face with the outside behind it is furniture, even one reaching
        the ceiling (a wardrobe), not the wall's other face.
    settings : WallSettings

    Returns
    -------
    list of WallLine
        One per group of paired faces (measured width) and one per unpaired
        face: an exterior wall (its back is outside) is as deep as its reveals
        show, or ``exterior_thickness`` (assumed) when too few were seen; an
        inside wall seen from one side gets ``interior_thickness`` (assumed).
        No faces give ``[]``.

    Examples
    --------
    >>> from scan2bim.walls.find_wall_planes import Face
    >>> from scan2bim.walls.plan_raster import Raster
    >>> a = Face(0, 0.0, 1.0, 0.0, 3.0, 1.0, 2.4, 0.1, 1.0, 150)
    >>> b = Face(0, 0.0, 1.12, 0.0, 3.0, 1.0, 2.4, 0.1, 1.0, 150)
    >>> free = Raster(-5.0, -5.0, 0.05, np.ones((200, 200), dtype=bool))
    >>> free.values[119:123, :] = False   # no floor under the wall (x = 0.95 .. 1.15)
    >>> inside = Raster(-5.0, -5.0, 0.1, np.ones((100, 100), dtype=bool))
    >>> [(round(w.offset, 3), round(w.width, 3), w.width_assumed) for w in pair_faces([a, b], free, inside)]
    [(1.06, 0.12, False)]
    >>> pair_faces([], free, inside)
    []
    """
    s = settings
    faces = snap_door_leaves(drop_repeated_faces(faces, settings=s), settings=s)
    pairs = candidate_pairs(faces, free if ceiling_seen is None else ceiling_seen, settings=s, whole_cells=True)
    # a station of unknown position (nan) may have stood outside
    inside_only = (sensors is not None and len(sensors) > 0 and bool(np.isfinite(sensors).all())
                   and bool(np.all(interior.sample(sensors[:, :2]))))
    furniture = {short for i, j, _ in pairs
                 for short in [_in_front_of_exterior(i, j, faces, interior, s, inside_only=inside_only)]
                 if short is not None}
    pairs = [p for p in pairs if p[0] not in furniture and p[1] not in furniture]
    best = {}
    for i, j, w in pairs:
        best[i] = min(best.get(i, np.inf), w)
        best[j] = min(best.get(j, np.inf), w)
    role = {}
    for i, j, w in sorted(pairs, key=lambda p: p[2]):
        role.setdefault(i, +1)
        role.setdefault(j, -1)
    sets = DisjointSet(range(len(faces)))
    two_sided = set()
    for i, j, w in pairs:
        if role.get(i) == +1 and role.get(j) == -1 and w <= best[i] + s.merge_width \
                and w <= best[j] + s.merge_width:
            sets.merge(i, j)
            if not _seen_from_one_side(faces[i], faces[j], sensors, s):
                two_sided.add(i)
    walls = []
    for group in sets.subsets():
        group = sorted(group)
        if any(_wardrobe(g, faces, interior, s, besides=group) for g in group):
            continue
        if len(group) > 1 and two_sided.isdisjoint(group):
            # no pair of it was seen from both sides: its longest face is the wall, the others are things seen
            # through an opening in it or standing in front of it
            longest = max(group, key=lambda g: faces[g].length)
            log.debug("faces at %s seen from one side only: the wall is the one at %.3f",
                      ", ".join("%.3f" % faces[g].offset for g in group), faces[longest].offset)
            group = [longest]
        if len(group) > 1:
            walls.append(_paired_wall([faces[g] for g in group if role.get(g) == +1],
                                      [faces[g] for g in group if role.get(g) == -1], interior, s))
        elif group[0] not in furniture:
            wall = _single_face_wall(faces[group[0]], free, interior, columns, s)
            if wall is not None:
                walls.append(wall)
    walls.sort(key=lambda w: (w.direction, w.offset, w.t0))
    log.debug("%d faces -> %d pairs -> %d walls", len(faces), len(pairs), len(walls))
    return walls


def _seen_from_one_side(a, b, sensors, s):
    """Whether every station stood on the same side of both faces ``a`` and ``b``, ``face_band`` clear of them.

    A straight ray from such a station meets the farther face from the near
    side, so that face faces the stations and is not the wall's other face,
    which would face away from them: it is a thing seen through an opening in
    the nearer face (a leaf or a pane in a doorway), or the wall behind
    furniture. Stations of unknown position (nan) may have stood anywhere.
    """
    if sensors is None or len(sensors) == 0 or not bool(np.isfinite(sensors).all()):
        return False
    xy = np.asarray(sensors, dtype=np.float64)[:, :2]
    lo, hi = sorted((a, b), key=lambda f: f.offset)
    d, t = xy @ lo.normal, xy @ lo.along       # each face's own line, where each station stands along it
    return bool(np.all(d < lo.offset_at(t) - s.face_band) or np.all(d > hi.offset_at(t) + s.face_band))


def _in_front_of_exterior(i, j, faces, interior, s, *, inside_only=False):
    """Which of the paired faces ``i`` (lower) and ``j`` stands as furniture on the room side of the other,
    whose back is outside (``None`` when neither does).

    An exterior wall's inside face is seen from the room floor to ceiling
    (above its openings too); a face that stops short in front of it is
    furniture against the wall, not the wall's other face. When every station
    stood inside (``inside_only``), none saw the wall's outer face, so a
    shorter face in front of it is furniture even where it reaches the ceiling.
    """
    for full, short, away in ((i, j, -1.0), (j, i, +1.0)):
        full, short_face = faces[full], faces[short]
        if full.top_share < s.min_top_coverage:
            continue
        if short_face.top_share >= s.min_top_coverage and not (inside_only and short_face.length < full.length):
            continue
        ts = _samples(max(full.t0, short_face.t0), min(full.t1, short_face.t1), s.coverage_step)
        if _outside_behind(interior, full, away, ts, s) > 0.5:
            return short
    return None


def _offset_at(faces, ts):
    """Length-weighted face offset at each ``t`` (nan where no face runs)."""
    num = np.zeros(len(ts))
    cnt = np.zeros(len(ts))
    for f in faces:
        on = (ts >= f.t0) & (ts <= f.t1)
        num[on] += f.offset
        cnt[on] += 1
    with np.errstate(invalid="ignore"):
        return np.where(cnt > 0, num / np.maximum(cnt, 1), np.nan)


def _paired_wall(lower, upper, interior, s):
    allf = lower + upper
    t0, t1 = min(f.t0 for f in allf), max(f.t1 for f in allf)
    ts = _samples(t0, t1, s.coverage_step)
    dl, du = _offset_at(lower, ts), _offset_at(upper, ts)
    both = ~np.isnan(dl) & ~np.isnan(du)
    width = float(np.mean(du[both] - dl[both]))
    centre = float(np.mean(0.5 * (du[both] + dl[both])))
    ref = allf[0]
    probe = s.free_probe
    out_lo = 1.0 - _share(interior, ref, centre - width / 2 - probe, ts, outside=False)
    out_hi = 1.0 - _share(interior, ref, centre + width / 2 + probe, ts, outside=False)
    exterior = max(out_lo, out_hi) > 0.5
    support = float(np.mean(~np.isnan(dl) | ~np.isnan(du)) * (t1 - t0))
    lengths = np.array([f.length for f in allf])
    slope = float(np.average([f.slope for f in allf], weights=lengths)) if lengths.sum() > 0 else 0.0
    return WallLine(ref.direction, ref.angle, centre, t0, t1, width, exterior=exterior, width_assumed=False,
                    top=max(f.top for f in allf), support=support, faces=len(allf), slope=slope,
                    slope_at=float(np.mean(ts[both])))


@dataclass(frozen=True)
class Reveals:
    """How deep behind a face the reveals reach (m), and on how many columns that was measured."""

    depth: float
    columns: int


def reveal_depth(face, body, columns, *, settings=WallSettings()):
    """How deep behind ``face`` (on the ``body`` side, +1 or -1 along its normal) the reveals reach: a
    :class:`Reveals`, or None.

    The columns seen behind a wall's inside face, within ``max_thickness``
    and the face's length, are the sides and sills of its openings, up to the
    first break of ``reveal_gap`` in depth; the deepest of them (all but the
    ``reveal_share`` deepest) that ``reveal_tail_columns`` others back up,
    within ``reveal_tail_depth`` in front of it, is the outside face.
    """
    s = settings
    if columns is None or len(columns) == 0:
        return None
    e = (columns.xy @ face.normal - face.offset) * body
    t = columns.xy @ face.along
    behind = (e > 2 * s.face_band) & (e <= s.max_thickness) & (t >= face.t0) & (t <= face.t1)
    if behind.sum() < s.min_reveal_columns:
        return None
    # A reveal runs without a break from the inside face to the outside one: columns beyond a gap in depth are
    # things seen through the opening, not the wall.
    depth = np.sort(e[behind])
    gaps = np.flatnonzero(np.diff(np.r_[2 * s.face_band, depth]) > s.reveal_gap)
    if len(gaps):
        depth = depth[:gaps[0]]
    if len(depth) < s.min_reveal_columns:
        return None
    # the outside face is where the reveals end, not a lone column deeper (range noise at a grazing view, a
    # stray point): the deepest column counts with reveal_tail_columns others just in front of it
    backed = np.arange(len(depth)) - np.searchsorted(depth, depth - s.reveal_tail_depth) >= s.reveal_tail_columns
    depth = depth[:int(np.flatnonzero(backed)[-1]) + 1] if backed.any() else depth[:0]
    if len(depth) < s.min_reveal_columns:
        return None
    return Reveals(float(np.quantile(depth, 1.0 - s.reveal_share)), int(len(depth)))


def one_sided_width(face, body, exterior, columns, *, settings=WallSettings()):
    """The width of a wall seen only on ``face`` (its body on the ``body`` side): ``(width, assumed, reveal
    columns)``. An exterior wall is as deep as its reveals (:func:`reveal_depth`, at least ``min_thickness``),
    else ``exterior_thickness``; an inside one ``interior_thickness``; both assumed."""
    s = settings
    if exterior:
        reveals = reveal_depth(face, body, columns, settings=s)
        if reveals is not None and reveals.depth >= s.min_thickness:
            return reveals.depth, False, reveals.columns
    return (s.exterior_thickness if exterior else s.interior_thickness), True, 0


def _wardrobe(i, faces, interior, s, besides=()):
    """Whether ``faces[i]`` is a face of tall furniture against an outer wall: a longer parallel face with the
    outside behind it runs within ``furniture_depth`` of it, along ``furniture_overlap`` of its length.

    An inside wall that close to the building's outer wall and parallel to it
    would leave a room too narrow to stand in: it is a cupboard or a bookcase
    reaching the ceiling (its front alone, or its front and its side panel
    paired). The faces ``besides`` (the face's own wall) are not compared.
    """
    a = faces[i]
    for k, b in enumerate(faces):
        gap = b.offset - a.offset
        if b is a or k in besides or b.direction != a.direction or b.length < a.length:
            continue
        if not (s.min_thickness <= abs(gap) <= s.furniture_depth) or _overlap(a, b) < s.furniture_overlap * a.length:
            continue
        ts = _samples(max(a.t0, b.t0), min(a.t1, b.t1), s.coverage_step)
        if _outside_behind(interior, b, np.sign(gap), ts, s) > 0.5:
            return True
    return False


def _single_face_wall(face, free, interior, columns, s):
    ts = _samples(face.t0, face.t1, s.coverage_step)
    probe = s.free_probe
    free_lo = _share(free, face, face.offset - probe, ts, outside=False)
    free_hi = _share(free, face, face.offset + probe, ts, outside=False)
    body = +1.0 if free_hi < free_lo else -1.0
    exterior = _outside_behind(interior, face, body, ts, s) > 0.5
    if not exterior and face.length < s.min_single_length:
        return None
    width, assumed, seen = one_sided_width(face, body, exterior, columns, settings=s)
    return WallLine(face.direction, face.angle, face.offset + body * width / 2, face.t0, face.t1, width,
                    exterior=exterior, width_assumed=assumed, top=face.top, support=face.length * face.coverage,
                    faces=1, body=int(body), reveals=seen, slope=face.slope, slope_at=face.slope_at)
