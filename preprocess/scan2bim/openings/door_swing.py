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
