"""Points near a wall in the wall's own coordinates.

A wall's frame puts ``u`` along its centre-line (0 at its start, its length at
its end), ``n`` across it (positive to the left of start->end, 0 on the
centre-line, the faces at ±width/2) and ``v`` up from the level's floor.
:class:`PlanIndex` sorts a storey's rows by plan cell once, so that each
wall gathers only the points near it.

>>> import numpy as np
>>> from scan2bim.handoff.model import Wall
>>> frame = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (4.0, 0.0), 0.2, 2.6), floor=0.0)
>>> pts = np.array([[1.0, 0.1, 1.0], [2.0, -0.1, 0.5], [9.0, 0.0, 1.0]])
>>> near = project_to_wall(pts, frame, index=PlanIndex(pts, cell=1.0), reach=0.3)
>>> near.u.tolist(), near.n.tolist(), near.v.tolist()
([1.0, 2.0], [0.1, -0.1], [1.0, 0.5])
>>> len(project_to_wall(np.zeros((0, 3)), frame, index=PlanIndex(np.zeros((0, 3)), cell=1.0), reach=0.3).u)
0
"""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class WallFrame:
    """A wall's frame: id, start, unit direction and left normal (plan), length, half width, height, floor."""

    wall_id: str
    start: np.ndarray
    direction: np.ndarray
    normal: np.ndarray
    length: float
    half: float
    height: float
    floor: float
    exterior: bool
    #: how far (m per m along it) the scanned faces turn off the centre-line, about its middle: a point's offset
    #: from them is ``n - tilt (u - length / 2)`` (set by :func:`~.fit_faces.fit_faces`)
    tilt: float = 0.0

    def plan_point(self, u):
        """The plan point ``u`` metres along the centre-line, as a tuple."""
        p = self.start + self.direction * u
        return (float(p[0]), float(p[1]))


@dataclass(frozen=True)
class WallPoints:
    """Points near a wall in its frame: ``u``, ``n``, ``v`` and their rows in the storey's points."""

    u: np.ndarray
    n: np.ndarray
    v: np.ndarray
    rows: np.ndarray


def wall_frame(wall, *, floor):
    """The :class:`WallFrame` of ``wall`` (a handoff Wall) on a level whose floor is at ``floor``."""
    start = np.asarray(wall.start, dtype=np.float64)
    delta = np.asarray(wall.end, dtype=np.float64) - start
    length = float(np.hypot(*delta))
    direction = delta / length if length > 0 else np.array([1.0, 0.0])
    return WallFrame(wall.id, start, direction, np.array([-direction[1], direction[0]]), length,
                     float(wall.width) / 2.0, float(wall.height), float(floor) + float(wall.base_offset),
                     bool(wall.exterior))


class PlanIndex:
    """Rows of ``points`` sorted by plan cell (``cell`` metres), to gather the points near a rectangle fast.

    ``rows`` (optional, increasing) indexes only those rows, without copying the points.
    """

    def __init__(self, points, *, cell, rows=None):
        self.points = points
        self.cell = float(cell)
        if len(points) == 0 or (rows is not None and len(rows) == 0):
            self.lo = np.zeros(2)
            self.shape = (0, 0)
            self.order = np.zeros(0, dtype=np.int64)
            self.starts = np.zeros(1, dtype=np.int64)
            return
        cells, lo = [], []
        for k in (0, 1):                      # one column at a time: a 65 M point storey keeps few temporaries
            x = points[:, k] if rows is None else points[rows, k]
            lo.append(x.min())
            cells.append(self._cells(x, lo[-1]))
            del x
        self.lo = np.array(lo)
        i, j = cells
        del cells
        self.shape = (int(i.max()) + 1, int(j.max()) + 1)
        count = self.shape[0] * self.shape[1]
        key = i.astype(np.int64) if count > 2 ** 31 - 1 else i
        key *= self.shape[1]
        key += j
        del i, j
        key = key.astype(np.min_scalar_type(count - 1))
        # a stable sort of small keys is a radix sort (their order within a cell is kept)
        order = np.argsort(key, kind="stable")
        # where each cell's run begins among the sorted keys (the cells' counts' running sum, without bincount's
        # conversion of every key to 8 bytes)
        self.starts = np.searchsorted(key[order], np.arange(count + 1, dtype=key.dtype))
        del key
        kind = np.int32 if len(points) < 2 ** 31 else np.int64   # 4 bytes a row, not 8
        self.order = (order if rows is None else np.asarray(rows)[order]).astype(kind)
        del order

    def _cells(self, x, lo):
        """The cell numbers of coordinates ``x`` (at least ``lo``): floor((x - lo) / cell), one pass each."""
        x = x - lo
        x /= self.cell
        return x.astype(np.int32 if x.max() < 2 ** 31 - 1 else np.int64)    # x >= 0: truncation is the floor

    def rows_near_segment(self, a, b, reach):
        """Rows of the points in the cells within ``reach`` (plus half a cell's diagonal) of the segment a-b."""
        rows, _, _ = self.near_segment(a, b, reach)
        return rows

    def near_segment(self, a, b, reach):
        """The rows, plan points and heights of the cells within ``reach`` (plus half a cell's diagonal) of a-b."""
        empty = np.zeros(0, dtype=np.int64), np.zeros((0, 2)), np.zeros(0)
        if self.shape[0] == 0:
            return empty
        lo = np.minimum(a, b) - reach
        hi = np.maximum(a, b) + reach
        i0, j0 = np.maximum(np.floor((lo - self.lo) / self.cell).astype(np.int64), 0)
        i1, j1 = np.minimum(np.floor((hi - self.lo) / self.cell).astype(np.int64), np.array(self.shape) - 1)
        if i0 > i1 or j0 > j1:
            return empty
        ii, jj = np.meshgrid(np.arange(i0, i1 + 1), np.arange(j0, j1 + 1), indexing="ij")
        centres = self.lo + (np.column_stack([ii.ravel(), jj.ravel()]) + 0.5) * self.cell
        d = b - a
        t = np.clip((centres - a) @ d / max(float(d @ d), 1e-12), 0.0, 1.0)
        dist = np.hypot(*(centres - a - t[:, None] * d).T)
        key = (ii.ravel() * self.shape[1] + jj.ravel())[dist <= reach + self.cell * 0.7072]
        if not len(key):
            return empty
        # runs of consecutive cells are one slice of the sorted rows
        cut = np.flatnonzero(np.diff(key) != 1) + 1
        spans = list(zip(self.starts[key[np.r_[0, cut]]], self.starts[key[np.r_[cut, len(key)] - 1] + 1]))
        rows = np.concatenate([self.order[i:j] for i, j in spans])
        # whole rows taken at once are faster than each column's fancy index (and no sorted copy of the
        # storey's points is kept: the walls' cells overlap little)
        taken = np.take(self.points, rows, axis=0)
        return rows, taken[:, :2], taken[:, 2]

    def rows_in_box(self, x0, y0, x1, y1):
        """Rows of the points in the cells that overlap the plan box (a superset of the box's points)."""
        if self.shape[0] == 0:
            return np.zeros(0, dtype=np.int64)
        i0, j0 = np.floor((np.array([x0, y0]) - self.lo) / self.cell).astype(np.int64)
        i1, j1 = np.floor((np.array([x1, y1]) - self.lo) / self.cell).astype(np.int64)
        i0, i1 = max(i0, 0), min(i1, self.shape[0] - 1)
        j0, j1 = max(j0, 0), min(j1, self.shape[1] - 1)
        if i0 > i1 or j0 > j1:
            return np.zeros(0, dtype=np.int64)
        parts = [self.order[self.starts[i * self.shape[1] + j0]:self.starts[i * self.shape[1] + j1 + 1]]
                 for i in range(i0, i1 + 1)]
        return np.concatenate(parts)


def project_to_wall(points, frame, *, index, reach):
    """The points within ``reach`` metres of ``frame``'s centre-line, along its length and height.

    Returns a :class:`WallPoints`; empty arrays when no point is near.
    """
    u, n, v, rows, keep = project_cells(points, frame, index=index, reach=reach)
    return WallPoints(u[keep], n[keep], v[keep], rows[keep])


def project_cells(points, frame, *, index, reach):
    """The points of the index cells near ``frame``'s centre-line in its frame: ``u, n, v, rows`` and ``keep``,
    the positions of those :func:`project_to_wall` returns (to be taken together with further choices)."""
    if index.points is points:
        rows, xy, z = index.near_segment(frame.start, frame.start + frame.direction * frame.length, reach)
    else:
        rows = index.rows_near_segment(frame.start, frame.start + frame.direction * frame.length, reach)
        xy, z = points[rows, :2], points[rows, 2]
    # (xy - start) @ axis as xy @ axis - start @ axis: no temporary copy of the points
    u = xy @ frame.direction
    u -= float(frame.start @ frame.direction)
    n = xy @ frame.normal
    n -= float(frame.start @ frame.normal)
    v = z - frame.floor
    keep = np.flatnonzero((u >= 0.0) & (u <= frame.length) & (np.abs(n) <= reach) & (v >= 0.0)
                          & (v <= frame.height))
    return u, n, v, rows, keep
