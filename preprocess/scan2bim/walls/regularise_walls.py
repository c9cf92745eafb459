"""Regularise the walls of a storey: merge collinear pieces and close the junctions.

The directions are already the building's dominant directions (found from the
data, so angled walls keep their angle). Here collinear pieces of one wall
(split by a crossing wall, a shadow or a gap) are merged into one maximal run,
duplicates are dropped, and every wall end near another wall's centre-line is
moved onto the intersection of the two centre-lines: L junctions (both ends
move), T junctions (the butting wall's end moves onto the through wall's
centre-line) and X junctions (crossing walls stay whole). An end that stops at
a doorway, the short piece beyond it unseen, reaches the wall beyond where the
columns under the ceiling show its lintel running on. Walls are never split
where another wall meets them.
"""
import logging
from dataclasses import replace

import numpy as np

from .find_wall_planes import Lintels, lintel_bridges
from .settings import WallSettings
from .wall_line import WallLine

log = logging.getLogger(__name__)


def _exterior(a, b):
    """Whether the merge of ``a`` and ``b`` is exterior: as the pieces backing most of its length are.

    A room left unscanned behind a closed door looks like outside from the
    piece in front of it; the rest of the wall shows it is an inside wall.
    """
    if a.exterior == b.exterior:
        return a.exterior
    ext, inner = (a, b) if a.exterior else (b, a)
    return ext.support >= inner.support


def _merge_two(a, b, s):
    wa, wb = max(a.support, 1e-6), max(b.support, 1e-6)
    measured = [w for w in (a, b) if not w.width_assumed]
    if (len(measured) > 1 and all(w.body for w in measured)
            and max(w.width for w in measured) - min(w.width for w in measured) > s.merge_width):
        # seen from one side, each piece is as deep as its reveals were seen: where they disagree by more than
        # merge_width, the piece measured on more reveal columns holds (a shadow or a sparse scan cuts a
        # piece's reveals short; a few things seen through an opening deepen them)
        measured = [max(measured, key=lambda w: w.reveals)]
    if measured:
        width = sum(w.width * max(w.support, 1e-6) for w in measured) / sum(max(w.support, 1e-6) for w in measured)
    else:
        width = max(a.width, b.width)
    body = a.body or b.body

    def centre(w):
        # a piece seen from one side keeps its seen face; its centre moves with the merged width
        return w.seen_face + w.body * width / 2 if w.body else w.offset

    single = not measured and a.body and b.body
    return replace(a, offset=(centre(a) * wa + centre(b) * wb) / (wa + wb), t0=min(a.t0, b.t0),
                   t1=max(a.t1, b.t1), width=width, exterior=_exterior(a, b), width_assumed=not measured,
                   top=max(a.top, b.top), support=a.support + b.support, faces=a.faces + b.faces,
                   body=body if single else 0, reveals=sum(w.reveals for w in measured),
                   slope=(a.slope * wa + b.slope * wb) / (wa + wb),
                   slope_at=(a.slope_at * wa + b.slope_at * wb) / (wa + wb))


def _offset_gap(a, b):
    """How far apart the centre-lines of two parallel pieces are, through a face seen from one side, where
    they meet: each carried along its faces' own line (a direction a fraction of a degree off the wall's,
    shared with a wall at a slightly different angle, puts the pieces' offsets at their middles apart)."""
    t = (min(a.t1, b.t1) + max(a.t0, b.t0)) / 2.0
    if a.body or b.body:
        single, other = (a, b) if a.body else (b, a)
        if other.body:
            return abs(a.offset_at(t, a.seen_face) - b.offset_at(t, b.seen_face))
        return abs(single.offset_at(t, single.seen_face) - other.offset_at(t, other.offset - single.body * other.width / 2))
    return abs(a.offset_at(t) - b.offset_at(t))


def _inside_gap(a, b, interior, s):
    """Whether the room side of the gap between two collinear exterior pieces lies inside the building."""
    if interior is None:
        return False
    lo, hi = min(a.t1, b.t1), max(a.t0, b.t0)
    ts = np.linspace(lo, hi, max(int((hi - lo) / s.coverage_step), 2))
    single = a if a.body else b
    side = -single.body if single.body else 0
    if side == 0:
        return False
    pts = (single.seen_face + side * s.free_probe) * single.normal + np.multiply.outer(ts, single.along)
    return float(np.mean(interior.sample(pts, outside=False))) > 0.5


def _same_run(a, b, s, interior=None):
    if a.direction != b.direction or _offset_gap(a, b) > s.merge_offset:
        return False
    if not (a.width_assumed or b.width_assumed or a.body or b.body) and abs(a.width - b.width) > s.merge_width:
        return False
    gap = max(a.t0, b.t0) - min(a.t1, b.t1)
    if gap <= s.merge_gap:
        return True
    if a.exterior and b.exterior:
        return gap <= s.exterior_extension or (gap <= s.exterior_merge_gap and _inside_gap(a, b, interior, s))
    return False


def merge_collinear(walls, *, interior=None, settings=WallSettings()):
    """Merge collinear pieces of the same wall (same direction, offset and width, small gap).

    Exterior pieces are merged across longer gaps (``exterior_merge_gap``)
    where the room side of the gap lies inside the building (``interior``).
    The merged width is the pieces' measured widths averaged over their
    support; pieces of a wall seen from one side are as deep as their reveals
    were seen, so where two differ by more than ``merge_width`` (a shadow or a
    sparse scan cut one's reveals short, or a few things seen through an
    opening deepened them), the one measured on more reveal columns holds.

    >>> a = WallLine(0, 0.0, 0.0, 0.0, 2.0, 0.1, support=2.0)
    >>> b = WallLine(0, 0.0, 0.01, 2.3, 5.0, 0.11, support=2.7)
    >>> [(round(w.t0, 2), round(w.t1, 2)) for w in merge_collinear([a, b])]
    [(0.0, 5.0)]
    >>> merge_collinear([])
    []
    """
    walls = sorted(walls, key=lambda w: (w.direction, w.t0))
    changed = True
    while changed:
        changed = False
        out = []
        for w in walls:
            for k, o in enumerate(out):
                if _same_run(o, w, settings, interior):
                    out[k] = _merge_two(o, w, settings)
                    changed = True
                    break
            else:
                out.append(w)
        walls = sorted(out, key=lambda w: (w.direction, w.t0))
    return walls


def _inside_body(w, k):
    """Whether ``w`` runs inside the body of ``k`` (directions within a few degrees) along most of its length."""
    ends = np.stack([w.start, w.end])
    e = ends @ k.normal - k.offset
    t = ends @ k.along
    overlap = min(k.t1, t.max()) - max(k.t0, t.min())
    return overlap > 0.5 * w.length and bool(np.all(np.abs(e) < 0.5 * (k.width + w.width)))


def drop_duplicates(walls, *, settings=WallSettings()):
    """Drop a wall whose body overlaps a parallel, better-supported wall along most of its length.

    Walls of two directions less than ``direction_tolerance`` apart count as
    parallel here: a corner bends the normals of a face's last cells, which
    may then form a short piece of a neighbouring direction inside the wall.

    >>> long = WallLine(0, 0.0, 0.0, 0.0, 6.0, 0.4, support=6.0)
    >>> piece = WallLine(1, np.radians(4.0), 0.3, 5.0, 6.0, 0.36, support=0.5)   # inside long's body
    >>> [w.direction for w in drop_duplicates([long, piece])]
    [0]
    """
    keep = []
    rank = sorted(walls, key=lambda w: (w.width_assumed, -w.support))
    near = np.radians(settings.direction_tolerance)
    for w in rank:
        dup = False
        for k in keep:
            if k.direction != w.direction:
                if abs((w.angle - k.angle + np.pi / 2) % np.pi - np.pi / 2) < near and _inside_body(w, k):
                    dup = True
                    break
                continue
            overlap = min(k.t1, w.t1) - max(k.t0, w.t0)
            if overlap > 0.5 * w.length and abs(k.offset - w.offset) < 0.5 * (k.width + w.width):
                dup = True
                break
        if not dup:
            keep.append(w)
    return sorted(keep, key=lambda w: (w.direction, w.offset, w.t0))


def _over_a_doorway(w, t_from, t_to, lintels, s):
    """Whether the columns reaching the ceiling (``lintels``, a :class:`~.find_wall_planes.Lintels`) on wall
    ``w``'s line, within its half width and ``face_band``, cover ``min_top_coverage`` of the stretch from
    ``t_from`` to ``t_to``: the wall runs on there above a doorway (its lintel), though no face of it was found
    beside the door."""
    if lintels is None:
        return False
    lo, hi = sorted((t_from, t_to))
    reach = max(abs(lo - w.slope_at), abs(hi - w.slope_at))
    on_line = lintels.on(w.angle, w.offset, w.width / 2 + s.face_band, w.slope, w.slope_at, reach)
    return lintel_bridges(lo, hi, on_line, settings=s)


def _end_moves(walls, s, lintels=None):
    """For each wall end, the new ``t`` on the nearest other centre-line within reach (or None): within
    ``junction_snap`` beyond the other wall's face, or, where ``lintels`` show the wall running on above a
    doorway to it, ``max_door_gap`` farther."""
    moves = {}
    cos_min = np.cos(np.radians(s.min_junction_angle))
    for ia, a in enumerate(walls):
        na, ua = a.normal, a.along
        for end, t_end in ((0, a.t0), (1, a.t1)):
            best = None
            for ib, b in enumerate(walls):
                if ib == ia:
                    continue
                nb, ub = b.normal, b.along
                denom = float(ua @ nb)
                if abs(float(ua @ ub)) > cos_min or abs(denom) < 1e-9:
                    continue
                s_x = (b.offset - a.offset * float(na @ nb)) / denom
                x = a.offset * na + s_x * ua
                tb = float(x @ ub)
                reach_b = s.junction_snap + 0.5 * a.width
                if not (b.t0 - reach_b <= tb <= b.t1 + reach_b):
                    continue
                move = s_x - t_end
                reach = s.junction_snap + 0.5 * b.width
                if abs(move) > reach:
                    outward = move > 0 if end == 1 else move < 0
                    if not (outward and abs(move) <= reach + s.max_door_gap
                            and _over_a_doorway(a, t_end, s_x, lintels, s)):
                        continue
                new_len = (a.t1 - s_x) if end == 0 else (s_x - a.t0)
                if new_len < s.min_wall_length:
                    continue
                if best is None or abs(move) < abs(best - t_end):
                    best = s_x
            moves[(ia, end)] = best
    return moves


def snap_junctions(walls, *, settings=WallSettings(), lintels=None):
    """Move every wall end near another wall's centre-line onto the intersection of the two (farther where
    ``lintels``, the columns reaching the ceiling as a :class:`~.find_wall_planes.Lintels`, show the wall
    running on over a doorway).

    >>> a = WallLine(0, 0.0, 0.0, 0.2, 3.8, 0.2)            # x = 0, y from 0.2 to 3.8
    >>> b = WallLine(1, np.pi / 2, 4.0, -3.9, -0.1, 0.2)     # y = 4, x from 0.1 to 3.9
    >>> [tuple(np.round(w.end, 3).tolist()) for w in snap_junctions([a, b])]
    [(0.0, 4.0), (0.0, 4.0)]
    >>> snap_junctions([])
    []
    """
    moves = _end_moves(list(walls), settings, lintels)
    out = []
    for i, w in enumerate(walls):
        t0 = moves[(i, 0)] if moves[(i, 0)] is not None else w.t0
        t1 = moves[(i, 1)] if moves[(i, 1)] is not None else w.t1
        out.append(w.with_ends(t0, t1))
    return out


def _joined(p, walls, skip, tol):
    for k, w in enumerate(walls):
        if k == skip or not w.exterior:
            continue
        rel = np.asarray(p) - w.offset * w.normal
        t = float(rel @ w.along)
        if abs(float(rel @ w.normal)) <= tol and w.t0 - tol <= t <= w.t1 + tol:
            return True
    return False


def _inside_run(w, t_from, t_to, interior, s):
    """Whether the room side of wall ``w`` between ``t_from`` and ``t_to`` lies inside the building."""
    if interior is None or not w.body:
        return False
    lo, hi = sorted((t_from, t_to))
    ts = np.linspace(lo, hi, max(int((hi - lo) / s.coverage_step), 2))
    pts = (w.seen_face - w.body * s.free_probe) * w.normal + np.multiply.outer(ts, w.along)
    return float(np.mean(interior.sample(pts, outside=False))) > 0.5


def close_outline(walls, *, interior=None, settings=WallSettings()):
    """Extend the free ends of exterior walls to meet each other where a corner was not seen.

    Two free ends (touching no other exterior wall) of non-parallel exterior walls are
    both extended to the intersection of their centre-lines when neither has to
    grow more than ``exterior_extension`` (or ``exterior_merge_gap`` where the
    room side of the extension lies inside the building); the closest pairs first.
    An end may also lie past the corner, up to ``junction_snap`` beyond the
    other wall's face (its face ran on to the unseen wall's), and is moved back.

    >>> a = WallLine(0, 0.0, 0.0, 0.0, 2.0, 0.3, exterior=True)            # x = 0, y 0..2
    >>> b = WallLine(1, np.pi / 2, 4.0, -5.0, -1.5, 0.3, exterior=True)    # y = 4, x 1.5..5
    >>> [tuple(np.round(w.end, 3).tolist()) for w in close_outline([a, b])]
    [(0.0, 4.0), (0.0, 4.0)]
    """
    s = settings
    walls = list(walls)
    tol = 1e-6 + 0.01
    cos_min = np.cos(np.radians(s.min_junction_angle))
    free = [(i, e) for i, w in enumerate(walls) if w.exterior for e in (0, 1)
            if not _joined(w.start if e == 0 else w.end, walls, i, tol)]
    options = []
    for x, (ia, ea) in enumerate(free):
        for ib, eb in free[x + 1:]:
            a, b = walls[ia], walls[ib]
            if ia == ib or abs(float(a.along @ b.along)) > cos_min:
                continue
            denom = float(a.along @ b.normal)
            sa = (b.offset - a.offset * float(a.normal @ b.normal)) / denom
            sb = float((a.offset * a.normal + sa * a.along) @ b.along)
            grow_a = (a.t0 - sa) if ea == 0 else (sa - a.t1)
            grow_b = (b.t0 - sb) if eb == 0 else (sb - b.t1)
            def fits(w, e, grow, t, other):
                # an end may also lie past the corner, as far as a junction snaps (its face ran on to the other
                # wall's face, which no pair or snap then ended at the centre-line)
                if grow < -(tol + s.junction_snap + 0.5 * other.width) or grow > s.exterior_merge_gap:
                    return False
                return grow <= s.exterior_extension or _inside_run(w, w.t0 if e == 0 else w.t1, t, interior, s)

            if fits(a, ea, grow_a, sa, b) and fits(b, eb, grow_b, sb, a):
                options.append((max(grow_a, grow_b), ia, ea, sa, ib, eb, sb))
    used = set()
    for _, ia, ea, sa, ib, eb, sb in sorted(options):
        if (ia, ea) in used or (ib, eb) in used:
            continue
        used.update({(ia, ea), (ib, eb)})
        for i, e, t in ((ia, ea, sa), (ib, eb, sb)):
            w = walls[i]
            walls[i] = w.with_ends(t, w.t1) if e == 0 else w.with_ends(w.t0, t)
    return walls


def regularise_walls(walls, *, interior=None, columns=None, settings=WallSettings()):
    """Merge collinear pieces, drop duplicates, snap the junctions, close the outline and drop stubs.

    ``interior`` (the building's inside raster) lets collinear exterior pieces
    merge across long unseen gaps; ``columns`` (the storey's wall-slice
    :class:`~.clean_storey.Columns`) let a wall end that stops at a doorway
    reach the wall beyond it where its lintel runs on. Returns a list of
    :class:`WallLine`; ``[]`` for no walls.

    >>> regularise_walls([])
    []
    """
    s = settings
    walls = merge_collinear(walls, interior=interior, settings=s)
    walls = drop_duplicates(walls, settings=s)
    walls = snap_junctions(walls, settings=s, lintels=None if columns is None else Lintels(columns))
    walls = close_outline(walls, interior=interior, settings=s)
    walls = merge_collinear(walls, settings=replace(s, merge_gap=0.0))
    walls = [w for w in walls if w.length >= s.min_wall_length]
    log.debug("%d walls after regularising", len(walls))
    return walls
