"""Open doors hidden by their own leaf: a thin vertical plane hinged at a jamb, and the doorway behind it.

A station that sees an open door's leaf from the hinge's wall side sees
neither the doorway behind the leaf nor rays through it: the leaf's shadow
covers it. What shows the door is the leaf itself: in front of a face, a thin
vertical plane roughly square to the wall (within ``leaf_angle``), at least
``door_min_height`` high and ``door_min_width`` to ``door_max_width`` long in
plan, whose near end touches the face (within ``leaf_gap`` of it), with nothing
above it. Beside its near end (the hinge) on one side the face goes on; on
the other side a door-sized stretch of the face is missing: that is the
doorway, unless something stands in front of it (furniture hides the wall
there, and a bookcase's side looks like a leaf). Its far jamb is where the face resumes (or, unseen, the leaf's
length); its head is where the face resumes just above it (or the leaf's top, when the face resumes only
``leaf_head_gap`` or more above the leaf: the edge of the leaf's shadow).

The points in front of a face are grouped in plan (connected ``leaf_eps``
cells holding at least ``leaf_cell_points`` each); each group is a candidate, judged by its principal direction and spread. The swing is
known at once: hinged at the leaf's end, opening to the face's side.

>>> import numpy as np
>>> from scan2bim.handoff.model import Wall
>>> from scan2bim.openings.project_to_wall import WallPoints, wall_frame
>>> from scan2bim.openings.settings import OpeningSettings
>>> frame = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (5.0, 0.0), 0.2, 2.6), floor=0.0)
>>> u, v = [g.ravel() for g in np.meshgrid(np.arange(0.005, 5.0, 0.02), np.arange(0.005, 2.6, 0.02))]
>>> face = ~((u > 2.0) & (u < 2.9) & (v < 2.1))
>>> n, lv = [g.ravel() for g in np.meshgrid(np.arange(0.12, 0.95, 0.02), np.arange(0.005, 2.09, 0.02))]
>>> near = WallPoints(np.r_[u[face], np.full(n.size, 2.0)], np.r_[np.full(face.sum(), 0.1), n],
...                   np.r_[v[face], lv], np.zeros(face.sum() + n.size, int))
>>> [(round(d.u0, 2), round(d.u1, 2), round(d.v1, 2), d.swing) for d in find_hidden_doors(near, frame,
...                                                                   settings=OpeningSettings())]
[(2.0, 2.9, 2.1, Swing(hinge='start', side='left'))]
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from ..handoff.model import Swing
from .find_holes import face_points


@dataclass(frozen=True)
class HiddenDoor:
    """An open door found from its leaf: the clear opening (m, wall coordinates) and the leaf's swing."""

    u0: float
    u1: float
    v1: float
    swing: Swing
    unseen: tuple = ()      #: edges no face showed ("u0", "u1", "v1"): the far jamb or the head taken from the leaf


def _missing(face_u, face_v, u0, u1, top, settings):
    """Share of ``cell`` columns in [u0, u1] whose face points below ``top`` are missing (leaf_low to top)."""
    cols = np.arange(u0, u1, settings.cell)
    if len(cols) == 0:
        return 0.0
    keep = (face_u >= u0) & (face_u < u1) & (face_v >= settings.leaf_low) & (face_v <= top)
    seen = np.unique(np.floor((face_u[keep] - u0) / settings.cell).astype(np.int64))
    return 1.0 - len(seen) / len(cols)


def _leaves(near, frame, depth, settings, ahead=None, tall=None):
    """Leaf candidates ``(hinge_u, length, top, rows of near, slope du/ddepth)`` in front of a face; ``depth`` is
    how far each of ``near``'s points stands in front of it, ``ahead`` whether it stands at least ``leaf_gap``
    in front and ``tall`` whether it is at a leaf's heights (computed here if not given)."""
    if ahead is None:
        ahead = depth >= settings.leaf_gap
    if tall is None:
        tall = (near.v >= settings.leaf_low) & (near.v <= settings.leaf_high)
    out = ahead & (depth <= settings.door_max_width + settings.leaf_gap)
    rows = np.flatnonzero(out & tall)
    if len(rows) < settings.min_leaf_points:
        return []
    along, ahead_of = near.u[rows], depth[rows]
    # group the points in plan: connected cells of leaf_eps holding at least leaf_cell_points each (column by
    # column; the offsets from the least are not negative: truncation is the floor, the largest the last cell)
    ij, size = [], []
    for x in (along, ahead_of):
        low = x.min()
        ij.append(((x - low) / settings.leaf_eps).astype(np.int64))
        size.append(int((x.max() - low) / settings.leaf_eps) + 1)
    counts = np.bincount(ij[0] * size[1] + ij[1], minlength=size[0] * size[1]).reshape(size)
    grid, _ = ndimage.label(counts >= settings.leaf_cell_points, structure=np.ones((3, 3), bool))
    labels = grid[ij[0], ij[1]]
    columns = None                  # the leaves' columns are looked for among the points in front only
    found = []
    # the groups' points, group by group in their own order: one sort, not a mask per group
    sizes = np.bincount(labels)
    # labels in their smallest type: a stable sort of small integers is a radix sort
    by_label = np.argsort(labels.astype(np.min_scalar_type(len(sizes))), kind="stable")
    starts = np.r_[0, np.cumsum(sizes)]
    groups = np.flatnonzero(sizes[1:] >= settings.min_leaf_points) + 1
    if not len(groups):
        return found
    # each group's nearest and farthest depth, and the sums of its plan points (along from the least, so that
    # the sums keep their digits) for its centre and covariance: one pass over the points, not one per group
    depth_sorted = ahead_of[by_label]
    nearest = np.minimum.reduceat(depth_sorted, starts[groups])
    farthest = np.maximum.reduceat(depth_sorted, starts[groups])
    least = along.min()
    x, y = along - least, ahead_of
    sums = [np.bincount(labels, weights=w, minlength=len(sizes))[groups] for w in (x, y, x * x, x * y, y * y)]
    count = sizes[groups].astype(np.float64)
    for g, k in enumerate(groups):
        if nearest[g] > 2.0 * settings.leaf_gap:
            continue                                             # not hinged at the face
        sx, sy, sxx, sxy, syy = (t[g] for t in sums)
        n = count[g]
        centre = np.array([sx / n, sy / n])
        # the covariance as np.cov takes it (n - 1 in the denominator)
        cov = np.array([[sxx - sx * sx / n, sxy - sx * sy / n], [sxy - sx * sy / n, syy - sy * sy / n]]) / (n - 1.0)
        w, vec = np.linalg.eigh(cov)
        axis = vec[:, 1] if vec[1, 1] >= 0 else -vec[:, 1]       # pointing away from the wall
        if math.degrees(math.acos(min(1.0, abs(axis[1])))) > settings.leaf_angle:
            continue
        if math.sqrt(max(w[0], 0.0)) > settings.leaf_spread:
            continue
        hinge = float(centre[0] + least - axis[0] * centre[1] / axis[1])
        length = float(farthest[g] / axis[1])
        # the leaf stands from the floor to below the head, with nothing above it: its top is looked for among
        # the points in front above leaf_high
        if columns is None:         # taken once, when a leaf first gets this far
            picked = np.flatnonzero(out & (near.v >= settings.leaf_high))
            columns = near.u[picked], depth[picked], near.v[picked]
        ahead_u, ahead_depth, ahead_v = columns
        column = np.abs(ahead_u - hinge) <= settings.leaf_box + abs(axis[0]) * length
        ends = (ahead_depth[column] >= nearest[g]) & (ahead_depth[column] <= farthest[g])
        v = np.sort(ahead_v[column][ends])
        if len(v) == 0:
            continue
        # the leaf's top: where its points stop going up (the ceiling above is not the leaf)
        gaps = np.flatnonzero(np.diff(v) > settings.recess_bound)
        top = float(v[gaps[0]] if len(gaps) else v[-1])
        if top < settings.door_min_height or top > frame.height - settings.recess_bound:
            continue
        found.append((hinge, length, top, rows[by_label[starts[k]:starts[k + 1]]], float(axis[0] / axis[1])))
    return found


def find_hidden_doors(near, frame, *, sensor_u=None, settings, faces=None):
    """The open doors of one wall found from their leaves: a tuple of :class:`HiddenDoor`, along the wall.

    ``near`` are the points near the wall up to ``swing_reach`` in front of its
    faces (:func:`~.project_to_wall.project_to_wall`); ``sensor_u`` is, per point,
    where along the wall its station's sensor stood (NaN unknown). A leaf seen
    from the doorway's side shows its face on the jamb; seen from the wall's
    side, its other face, ``leaf_thickness`` short of the jamb. ``faces`` is
    :func:`~.find_holes.face_points` of ``near``, if already computed.
    """
    fu, fv = face_points(near, frame, settings=settings) if faces is None else faces
    doors = []
    tall = (near.v >= settings.leaf_low) & (near.v <= settings.leaf_high)
    for sign, side in ((1.0, "left"), (-1.0, "right")):
        depth = sign * near.n - frame.half
        before = depth >= settings.leaf_gap
        front_of = None             # taken when a leaf first gets that far
        for hinge, length, top, rows, slope in _leaves(near, frame, depth, settings, ahead=before, tall=tall):
            spans = [(hinge, hinge + length), (hinge - length, hinge)]
            missing = [_missing(fu, fv, a, b, top - settings.recess_bound, settings) for a, b in spans]
            k = int(np.argmax(missing))
            a, b = spans[k]
            if missing[k] < settings.min_recess_share or missing[1 - k] >= settings.min_recess_share:
                continue
            if a < 0.0 or b > frame.length:
                continue
            # furniture in front of the doorway (a bookcase's side looks like a leaf): not a door
            if front_of is None:    # what could stand in front of a doorway: the points ahead at a leaf's heights
                ahead = np.flatnonzero(before & tall)
                front_of = near.u[ahead], depth[ahead]
            ahead_u, ahead_depth = front_of
            front = ((ahead_depth <= length) & (ahead_u > a) & (ahead_u < b)
                     & (np.abs(ahead_u - hinge - slope * ahead_depth) > settings.leaf_box))
            if front.sum() >= settings.min_leaf_points:
                continue
            toward = 1.0 if k == 0 else -1.0
            seen_from = np.array([]) if sensor_u is None else sensor_u[rows]
            seen_from = seen_from[np.isfinite(seen_from)]
            if len(seen_from) and np.mean((seen_from - hinge) * toward > 0) < 0.5:
                hinge += toward * settings.leaf_thickness
                # the leaf spans the doorway from the jamb: its far end moves with the hinge
                a, b = (hinge, hinge + length) if k == 0 else (hinge - length, hinge)
            # the far jamb: where the face resumes beside the doorway
            reach = settings.edge_search
            body = (fv >= settings.leaf_low) & (fv <= top - settings.recess_bound)
            if k == 0:
                beyond = fu[body & (fu >= b - reach) & (fu <= b + reach) & (fu > a + settings.door_min_width)]
                far = float(np.quantile(beyond, settings.edge_quantile)) if len(beyond) else b
            else:
                beyond = fu[body & (fu >= a - reach) & (fu <= a + reach) & (fu < b - settings.door_min_width)]
                far = float(np.quantile(beyond, 1.0 - settings.edge_quantile)) if len(beyond) else a
            unseen = () if len(beyond) else (("u1",) if k == 0 else ("u0",))
            u0, u1 = (hinge, far) if k == 0 else (far, hinge)
            if not settings.door_min_width <= u1 - u0 <= settings.door_max_width:
                continue
            above = fv[(fu >= u0 + settings.cell) & (fu <= u1 - settings.cell) & (fv >= top)
                       & (fv <= top + settings.recess_bound)]
            head = float(np.quantile(above, settings.edge_quantile)) if len(above) else top
            if head - top >= settings.leaf_head_gap:
                # the face resumes well above the leaf: where the leaf's shadow ended, seen over it; the head is
                # hidden between, and the leaf's top is the most that is known
                head, above = top, above[:0]
            unseen += () if len(above) else ("v1",)
            doors.append(HiddenDoor(u0, u1, head, Swing("start" if k == 0 else "end", side), unseen))
    return tuple(sorted(doors, key=lambda d: d.u0))
