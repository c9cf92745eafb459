"""Closed doors: a door-sized plane recessed a few centimetres behind a wall face, reaching the floor.

A closed door lets no ray through, so :func:`~.find_holes.find_holes` cannot
tell it from the wall. What shows it is its leaf: seen from one side of the
wall, the face is replaced over a door-sized rectangle by a parallel plane
``min_recess`` to ``max_recess`` behind it (or, in a wall thicker than that,
anywhere inside the wall's thickness: a leaf flush with the far face), with the
wall's face (or the door's casing, standing proud of it) at its jambs and above
its head.

Each side of the wall is looked at with the points seen from that side only
(their station's sensor is on that side), so that a thin wall's other face or
the far side of the leaf is never mistaken for a recess. The side's points
are rasterised in (``u``, ``v``) cells by their depth behind the face; a cell
is *recessed* when most of its points lie in the recess band and *face* when
most lie on the face. A connected patch of recessed cells is a closed door
when

* it reaches the floor (or no wall face is seen under it: its foot is hidden), is at least ``door_min_height`` high and
  ``door_min_width`` to ``door_max_width`` wide, and recessed cells fill at
  least ``min_recess_share`` of its rectangle's cells that hold points (a
  face scanned from afar leaves cells between its points empty);
* its points lie on one plane (depth inter-quartile range at most
  ``min_recess_spread``);
* the cells just above its head and beyond its jambs that were seen are
  mostly face (``min_bound_share``); the head and at least one jamb were seen:
  the leaf sits in a frame, not in a niche reaching the wall's top.

Its jambs are their reveals where seen (the sides of the wall's opening
between the face and the leaf: points on one plane across the thickness,
shallower than the leaf, ``min_reveal_points`` of them); else, as its head,
where the face (or casing) resumes beside and above the leaf, within
``jamb_search`` of the leaf's last points (a jamb seen at a slant hides the
leaf's edge; a face scanned in columns puts a jamb half way between its last
one and where the next would have fallen), else where the leaf's points stop
(medians over rows or columns); when both sides saw it, a jamb where a side
saw the face resume is taken over a leaf's last points, two faces' edges give
where their stretches meet (no face reaches into the opening), two leaves'
edges the outermost, and the head is their average.

>>> import numpy as np
>>> from scan2bim.handoff.model import Wall
>>> from scan2bim.openings.project_to_wall import WallPoints, wall_frame
>>> from scan2bim.openings.settings import OpeningSettings
>>> frame = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (4.0, 0.0), 0.12, 2.6), floor=0.0)
>>> u, v = [g.ravel() for g in np.meshgrid(np.arange(0.005, 4.0, 0.01), np.arange(0.005, 2.6, 0.01))]
>>> leaf = (u > 1.5) & (u < 2.4) & (v < 2.1)
>>> near = WallPoints(u, np.where(leaf, 0.03, 0.06), v, np.arange(u.size))
>>> found = find_closed_doors(near, np.ones(u.size), frame, settings=OpeningSettings())
>>> [(round(h.u0, 2), round(h.u1, 2), round(h.v0, 2), round(h.v1, 2)) for h in found]
[(1.5, 2.4, 0.0, 2.1)]
>>> find_closed_doors(near, -np.ones(u.size), frame, settings=OpeningSettings())
()
"""
import math

import numpy as np
from scipy import ndimage

from .find_holes import RECESS, Hole, cell_counts
from .measure_openings import face_stretch, meet, plane_median
from .row_ends import row_ends


def _edge(values, across, cell, upper):
    """The median over rows (``cell`` wide bins of ``across``) of each row's last (``upper``) or first value."""
    return float(np.median(row_ends(values, across, cell, upper)))


def _band(settings):
    """How many cells wide the bands beyond a patch's jambs and above its head are (``recess_bound``)."""
    return max(1, int(math.ceil(settings.recess_bound / settings.cell)))


def _beyond_jamb(sl, k, band):
    """The cells ``band`` wide beyond jamb ``k`` (0 the start, 1 the end) of the patch ``sl``, over its rows."""
    i0, i1, rows = sl[0].start, sl[0].stop, slice(sl[1].start, sl[1].stop)
    return np.s_[max(i0 - band, 0):i0, rows] if k == 0 else np.s_[i1:i1 + band, rows]


def _bounded(face, recess, sl, settings):
    """Whether the cells above the patch's head, and beyond its jambs where seen, are mostly face.

    The head must have been seen, and at least one jamb: a recess reaching the
    wall's top is a niche or another wall, not a door in its frame.
    """
    band = _band(settings)
    i0, i1, j1 = sl[0].start, sl[0].stop, sl[1].stop
    seen = []
    for b in (np.s_[i0:i1, j1:j1 + band], _beyond_jamb(sl, 0, band), _beyond_jamb(sl, 1, band)):
        f, r = face[b], recess[b]
        observed = int(f.sum() + r.sum())
        if observed and f.sum() / observed < settings.min_bound_share:
            return False
        seen.append(observed > 0)
    return seen[0] and (seen[1] or seen[2])


def _one_side(u, v, depth, frame, settings):
    """Closed doors seen on one side (``depth`` behind its face): ``((u0, u1, v0, v1, share), (seen0, seen1),
    (stretch0, stretch1))`` each, ``seen`` telling whether that jamb is where the face resumes or its reveal
    (else the leaf's last points), ``stretch`` the ``(lo, hi)`` its points put it in (a face scanned in
    columns: from its last one to where the next would have fallen, :func:`.measure_openings.face_stretch`;
    the jamb is its middle)."""
    cell = settings.cell
    shape = (max(1, int(math.ceil(frame.length / cell))), max(1, int(math.ceil(frame.height / cell))))
    on_face = (depth >= -settings.face_outside) & (depth < settings.min_recess)
    deepest = max(settings.max_recess, 2.0 * frame.half - settings.min_recess)
    in_recess = (depth >= settings.min_recess) & (depth <= deepest)
    n_face = cell_counts(u[on_face], v[on_face], shape, cell)
    n_recess = cell_counts(u[in_recess], v[in_recess], shape, cell)
    recess = n_recess > n_face
    face = (n_face >= n_recess) & (n_face > 0)
    patch = ndimage.binary_closing(np.pad(recess, 2), structure=np.ones((3, 3), bool))[2:-2, 2:-2]
    labels, _ = ndimage.label(patch)
    out = []
    for k, sl in enumerate(ndimage.find_objects(labels), start=1):
        u0, u1, v0, v1 = sl[0].start * cell, sl[0].stop * cell, sl[1].start * cell, sl[1].stop * cell
        if v0 > settings.door_max_sill and face[sl[0], :sl[1].start].mean() < 1.0 - settings.min_bound_share:
            v0 = 0.0    # its foot hidden (furniture, the floor's clutter) and no wall face under it
        if v0 > settings.door_max_sill or v1 - v0 < settings.door_min_height - cell:
            continue
        if not settings.door_min_width - cell <= u1 - u0 <= settings.door_max_width + cell:
            continue
        # of the cells that hold points: a face scanned from afar, its points farther apart than a cell,
        # leaves cells between them empty
        seen = (n_face[sl] + n_recess[sl]) > 0
        share = float((recess[sl] & (labels[sl] == k))[seen].mean()) if seen.any() else 0.0
        if share < settings.min_recess_share or not _bounded(face, recess, sl, settings):
            continue
        mine = in_recess & (u >= u0 - cell) & (u <= u1 + cell) & (v <= v1 + cell)
        q1, q3 = np.quantile(depth[mine], [0.25, 0.75])
        if q3 - q1 > settings.min_recess_spread:
            continue
        lu, lv = u[mine], v[mine]
        body = (lv >= sl[1].start * cell + cell) & (lv <= v1 - cell)
        cols = (lu >= u0 + cell) & (lu <= u1 - cell)
        if not body.any() or not cols.any():
            continue
        edges = [_edge(lu[body], lv[body], cell, False), _edge(lu[body], lv[body], cell, True),
                 _edge(lv[cols], lu[cols], cell, True)]
        # a jamb's reveal (the side of the wall's opening, between the face and the leaf: shallower than the
        # leaf) is the jamb itself; a sparse scan's last face column before it may stand a column's spacing out
        leaf = float(np.median(depth[mine]))
        shallow = mine & (depth < leaf - settings.min_recess) & (v >= sl[1].start * cell + cell) & (v <= v1 - cell)
        revealed = [plane_median(u[shallow & (np.abs(u - edges[k]) <= cell)], settings) for k in (0, 1)]
        # else where the face (or casing) stops is the clear opening: the leaf's edge may hide behind the jamb
        fu, fv = u[on_face], v[on_face]
        rows = (fv >= sl[1].start * cell + cell) & (fv <= edges[2] - cell)
        jambs = []                  # whether each jamb is where the face resumes (else the leaf's last points)
        stretches = [(edges[0], edges[0]), (edges[1], edges[1])]
        for k, (values, across, keep, upper) in enumerate((
                (fu, fv, rows & (fu >= edges[0] - settings.jamb_search) & (fu <= edges[0]), True),
                (fu, fv, rows & (fu <= edges[1] + settings.jamb_search) & (fu >= edges[1]), False),
                (fv, fu, (fu >= edges[0] + cell) & (fu <= edges[1] - cell) & (fv >= edges[2])
                 & (fv <= edges[2] + settings.jamb_search), False))):
            seen = True
            if k < 2 and revealed[k] is not None:
                edges[k] = revealed[k]
                stretches[k] = (edges[k], edges[k])
            elif keep.sum() >= settings.min_edge_points:
                edges[k] = _edge(values[keep], across[keep], cell, upper)
                if k < 2:
                    stretches[k] = face_stretch(values[keep], edges[k], upper, settings=settings)
                    edges[k] = sum(stretches[k]) / 2.0
            else:
                seen = False
            jambs.append(seen)
        hidden = tuple(None if jambs[k] else _hidden_jamb(face, recess, sl, k, frame, settings) for k in (0, 1))
        out.append(((edges[0], edges[1], 0.0, edges[2], share), tuple(jambs[:2]), tuple(stretches), hidden))
    return out


def _hidden_jamb(face, recess, sl, k, frame, settings):
    """Where the face resumes beyond jamb ``k`` (0 the start, 1 the end) of the patch ``sl``, when nothing was
    seen in the band ``recess_bound`` wide beyond it (a shadow: a bookcase in front of the wall hid the jamb
    and the leaf's edge; the door may reach that far); ``None`` where something was seen there."""
    i0, i1, rows = sl[0].start, sl[0].stop, slice(sl[1].start, sl[1].stop)
    beyond = _beyond_jamb(sl, k, _band(settings))
    if face[beyond].any() or recess[beyond].any():
        return None
    columns = np.flatnonzero(face[:, rows].any(axis=1))
    if k == 0:
        before = columns[columns < i0]
        return float(before[-1] + 1) * settings.cell if before.size else 0.0
    after = columns[columns >= i1]
    return float(after[0]) * settings.cell if after.size else frame.length


def _merge_sides(a, b):
    """One closed door from what the two sides saw of it, ``(rectangle, (jamb seen at u0, at u1), (stretch at
    u0, at u1))`` each (:func:`_one_side`).

    A jamb where a side saw the face resume beats the leaf's last points (a jamb seen at a slant hides
    the leaf's edge). Of two faces' edges, where their stretches meet (:func:`.measure_openings.meet`): no
    face reaches into the opening, and a face's last points stand out from the jamb by up to its scan's
    spacing. Of two leaves' edges the outermost is taken (the hidden part of a leaf is never seen, the rest
    always is). The head and share are averaged.
    """
    (ra, ja, sa, ha), (rb, jb, sb, hb) = a, b
    jambs, stretches, hidden = [], [], []
    for k, outer in ((0, min), (1, max)):
        if ja[k] != jb[k]:
            jambs.append(ra[k] if ja[k] else rb[k])
            stretches.append(sa[k] if ja[k] else sb[k])
        elif ja[k]:
            jambs.append(meet(sa[k], sb[k], start=k == 0))
            stretches.append((jambs[-1], jambs[-1]))
        else:
            jambs.append(outer(ra[k], rb[k]))
            stretches.append((jambs[-1], jambs[-1]))
        # hidden from both sides: it reaches no farther than the nearer face beyond it
        both = None not in (ha[k], hb[k])
        hidden.append((max if k == 0 else min)(ha[k], hb[k]) if both else None)
    rect = (jambs[0], jambs[1], 0.0, (ra[3] + rb[3]) / 2.0, (ra[4] + rb[4]) / 2.0)
    return rect, (ja[0] or jb[0], ja[1] or jb[1]), tuple(stretches), tuple(hidden)


def find_closed_doors(near, side, frame, *, settings):
    """The closed doors of one wall: a tuple of :class:`~.find_holes.Hole` of kind ``recess``, measured.

    Parameters
    ----------
    near : WallPoints
        The points near the wall (:func:`~.project_to_wall.project_to_wall`).
    side : (len(near.u),) float
        The side of the wall each point was seen from: +1 left, -1 right, 0 unknown
        (its station's sensor position relative to the wall).
    frame : WallFrame

    The holes' rectangles are the doors' clear openings (no further measuring
    needed). A jamb hidden from every side that saw the door (nothing seen in the band beyond it) is named in
    the hole's ``unseen``, and its ``bound`` holds where the face resumes beyond it. A wall without points
    gives none.
    """
    found = []
    for sign in (1.0, -1.0):
        mine = side == sign
        if not mine.any():
            continue
        depth = frame.half - sign * near.n[mine]
        found += _one_side(near.u[mine], near.v[mine], depth, frame, settings)
    merged = []
    for f in sorted(found, key=lambda f: f[0][0]):
        if merged and f[0][0] < merged[-1][0][1] and f[0][1] > merged[-1][0][0]:
            merged[-1] = _merge_sides(merged[-1], f)
        else:
            merged.append(f)
    return tuple(Hole(RECESS, u0, u1, v0, v1, 0, share,
                      unseen=tuple(key for key, limit in zip(("u0", "u1"), hidden) if limit is not None),
                      bound=(u0 if hidden[0] is None else hidden[0], u1 if hidden[1] is None else hidden[1], v0, v1))
                 for (u0, u1, v0, v1, share), _, _, hidden in merged)
