"""Pieces of one wall: collinear walls with rays through the gap between their ends.

An opening the wall stage split a wall at leaves two collinear pieces with a
gap between them that rays pass through. Such a pair is logged and returned
for the wall stage to join; the openings stage makes no opening there. Two
walls in one line either side of a corridor, each ending at the corridor's
wall, are no pieces of one wall: a wall stands across the gap between them.
"""
import logging
import math

import numpy as np
from shapely.geometry import LineString

log = logging.getLogger(__name__)


def _crossed(a, b, walls, ids):
    """Whether a wall of ``walls`` other than ``ids`` stands across the plan segment ``a``-``b``: its body
    holds a stretch of it (a wall touching it at a point does not)."""
    gap = LineString([a, b])
    return any(gap.intersection(LineString([w.start, w.end]).buffer(w.width / 2.0, cap_style="flat")).length > 1e-6
               for w in walls if w.id not in ids)


def find_fragments(frames, walls, crossings, *, settings):
    """Pairs of collinear walls with rays through the gap between their ends and no wall across it (two walls
    either side of a corridor, each ending at its wall, are no pieces of one wall): sorted tuples of their ids.

    ``frames`` are the walls' frames and ``crossings`` the rays at each (:func:`~.trace_rays.trace_rays`, traced
    ``max_fragment_gap`` beyond the walls' ends); ``walls`` are the storey's walls.
    """
    pairs = []
    for i, f in enumerate(frames):
        for j, g in enumerate(frames):
            if j == i or abs(float(f.direction @ g.direction)) < math.cos(math.radians(settings.collinear_angle)):
                continue
            offsets = [(np.asarray(g.plan_point(t)) - f.start) @ f.normal for t in (0.0, g.length)]
            if max(abs(o) for o in offsets) > settings.collinear_offset:
                continue
            us = sorted((np.asarray(g.plan_point(t)) - f.start) @ f.direction for t in (0.0, g.length))
            gap = us[0] - f.length
            if not 0.0 < gap <= settings.max_fragment_gap:
                continue
            u = crossings[i].u
            through = int(((u > f.length) & (u < us[0])).sum())
            if through >= settings.min_through_rays and not _crossed(f.plan_point(f.length), f.plan_point(us[0]),
                                                                     walls, (f.wall_id, g.wall_id)):
                log.warning("walls %s and %s are pieces of one wall: %d rays pass through the %.2f m gap "
                            "between them (an opening the wall stage split the wall at); merge them",
                            f.wall_id, g.wall_id, through, gap)
                pairs.append(tuple(sorted((f.wall_id, g.wall_id))))
    return tuple(sorted(set(pairs)))
