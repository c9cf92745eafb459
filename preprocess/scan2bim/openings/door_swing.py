"""Where an open door's leaf stands: at which edge it is hinged and to which side it opens.

An open leaf stands roughly square to its wall beside one edge of the
opening, in one of the two rooms; a doorway wider than a leaf can be
(``door_max_width``) has none. The points in front of each face beside each
edge are counted; the box holding the most (at least ``min_leaf_points``) is
where the leaf was seen. ``hinge`` is ``start`` when it is the opening's edge
nearer the host wall's start, ``side`` is ``left`` when the leaf is on the left
of the host's start->end direction.

>>> import numpy as np
>>> from scan2bim.handoff.model import Wall
>>> from scan2bim.openings.project_to_wall import WallPoints, wall_frame
>>> from scan2bim.openings.settings import OpeningSettings
>>> frame = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (4.0, 0.0), 0.1, 2.5), floor=0.0)
>>> n, v = np.meshgrid(np.linspace(0.06, 0.9, 40), np.linspace(0.0, 2.0, 40))
>>> leaf = WallPoints(np.full(n.size, 2.0), -n.ravel(), v.ravel(), np.zeros(n.size, int))
>>> door_swing(leaf, frame, 1.1, 2.0, settings=OpeningSettings())
Swing(hinge='end', side='right')
>>> door_swing(leaf, frame, 0.5, 1.4, settings=OpeningSettings()) is None
True
>>> door_swing(leaf, frame, -0.5, 2.0, settings=OpeningSettings()) is None      # 2.5 m: no single leaf
True

:func:`leaf_foot` says where along the wall a leaf seen along its length
stands on the face: its hinge jamb, where the leaf's shadow may have hidden
the face beside it.

>>> round(leaf_foot(leaf, frame, Swing("end", "right"), (1.9, 2.1), 1.1, settings=OpeningSettings()), 3)
2.0
"""
import numpy as np

from ..handoff.model import Swing
from .project_to_wall import WallPoints


def door_swing(near, frame, u0, u1, *, settings):
    """The :class:`~scan2bim.handoff.model.Swing` of the door from ``u0`` to ``u1``, or ``None`` if no leaf was seen
    (or the doorway is wider than a leaf can be, ``door_max_width``: what stands beside it is something else)."""
    width = u1 - u0
    if width > settings.door_max_width:
        return None
    # only points beside the edges count (a wider band first, the exact boxes below)
    beside = np.flatnonzero((near.u >= u0 - 2.0 * settings.leaf_box) & (near.u <= u1 + 2.0 * settings.leaf_box))
    near = WallPoints(near.u[beside], near.n[beside], near.v[beside], near.rows[beside])
    height = (near.v >= settings.leaf_low) & (near.v <= settings.leaf_high)
    best, best_count = None, 0
    for side, sign in (("left", 1.0), ("right", -1.0)):
        depth = sign * near.n - frame.half
        out = height & (depth >= settings.leaf_gap) & (depth <= settings.leaf_reach * width)
        for hinge, edge in (("start", u0), ("end", u1)):
            count = int((out & (np.abs(near.u - edge) <= settings.leaf_box)).sum())
            if count > best_count:
                best, best_count = Swing(hinge, side), count
    return best if best_count >= settings.min_leaf_points else None


def leaf_foot(near, frame, swing, around, width, *, settings):
    """Where (m along the wall) the open leaf of ``swing`` meets the wall's face, or ``None``.

    The leaf's points in front of the face, beside the hinge (within ``around`` widened by ``leaf_box``), are
    taken in slices ``cell`` deep; a slice whose points lie within ``cell`` of each other along the wall is the
    leaf's (a table's or a cabinet's front, parallel to the wall, spreads along it). The line through the
    slices' middles, at the face, is the foot. ``None`` where the slices span less than ``leaf_span`` out from
    the face (a leaf's edge alone shows no line), or do not lie on one line."""
    sign = 1.0 if swing.side == "left" else -1.0
    depth = sign * near.n - frame.half
    lo, hi = around
    sel = ((near.u >= lo - settings.leaf_box) & (near.u <= hi + settings.leaf_box)
           & (near.v >= settings.leaf_low) & (near.v <= settings.leaf_high)
           & (depth >= settings.face_outside) & (depth <= settings.leaf_reach * width))
    if np.count_nonzero(sel) < settings.min_leaf_points:
        return None
    u, depth, c = near.u[sel], depth[sel], settings.cell
    k = np.floor(depth / c).astype(np.int64)
    order = np.lexsort((u, k))                  # by slice, then along the wall
    k, u = k[order], u[order]
    starts = np.flatnonzero(np.r_[True, k[1:] != k[:-1]])
    counts = np.diff(np.r_[starts, len(k)])
    # each slice's middle 80 % of its points along the wall (a few stray points do not widen it)
    first, last = starts + counts // 10, starts + counts - 1 - counts // 10
    thin = (counts >= settings.min_edge_points) & (u[last] - u[first] <= c)
    if np.count_nonzero(thin) < 2:
        return None
    middles, at = (u[first] + u[last])[thin] / 2.0, (k[starts][thin] + 0.5) * c
    if np.ptp(at) < settings.leaf_span:
        return None
    slope, foot = np.polyfit(at, middles, 1)
    if np.max(np.abs(middles - foot - slope * at)) > c:
        return None
    return float(foot)
