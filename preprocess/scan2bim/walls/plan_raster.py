"""Plan rasters: boolean or count grids over the x-y plane of a storey.

The wall stages keep what they know about free space (floor and ceiling points)
and the building's footprint as small 2D grids, so that a whole wall's strip can
be looked up with one vectorised call.
"""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Raster:
    """A grid over the plane: cell ``(i, j)`` covers ``x0 + i*cell`` .. ``x0 + (i+1)*cell``, same for y."""

    x0: float
    y0: float
    cell: float
    values: np.ndarray

    @property
    def shape(self):
        return self.values.shape

    def index(self, xy):
        """Cell indices ``(i, j)`` of the points ``xy`` and whether they fall inside the grid."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        i = np.floor((xy[:, 0] - self.x0) / self.cell).astype(np.int64)
        j = np.floor((xy[:, 1] - self.y0) / self.cell).astype(np.int64)
        inside = (i >= 0) & (j >= 0) & (i < self.values.shape[0]) & (j < self.values.shape[1])
        return i, j, inside

    def sample(self, xy, *, outside=0):
        """The values at the points ``xy``; ``outside`` where a point is off the grid.

        >>> r = Raster(0.0, 0.0, 1.0, np.array([[1, 2], [3, 4]]))
        >>> r.sample([[0.5, 1.5], [1.5, 0.2], [5.0, 5.0]]).tolist()
        [2, 3, 0]
        """
        i, j, inside = self.index(xy)
        out = np.full(len(i), outside, dtype=self.values.dtype)
        out[inside] = self.values[i[inside], j[inside]]
        return out

    def extent(self):
        """``(xmin, xmax, ymin, ymax)`` of the grid, for drawing."""
        nx, ny = self.values.shape
        return (self.x0, self.x0 + nx * self.cell, self.y0, self.y0 + ny * self.cell)


def grid_for(xy, cell, *, pad=0):
    """An empty grid (zeros) covering the points ``xy`` with ``pad`` spare cells all round.

    >>> grid_for(np.array([[0.0, 0.0], [1.0, 0.5]]), 0.5).shape
    (3, 2)
    >>> grid_for(np.zeros((0, 2)), 0.5).shape
    (1, 1)
    """
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    if len(xy) == 0:
        return Raster(0.0, 0.0, float(cell), np.zeros((1, 1), dtype=np.int32))
    lo = xy.min(axis=0) - pad * cell
    hi = xy.max(axis=0) + pad * cell
    n = np.floor((hi - lo) / cell).astype(np.int64) + 1
    return Raster(float(lo[0]), float(lo[1]), float(cell), np.zeros((int(n[0]), int(n[1])), dtype=np.int32))


def grid_over(lo, hi, cell, *, pad=0):
    """An empty grid (zeros) over the box ``lo``..``hi`` (x, y) with ``pad`` spare cells all round.

    >>> grid_over((0.0, 0.0), (1.0, 0.5), 0.5).shape
    (3, 2)
    """
    lo = np.asarray(lo, dtype=float) - pad * cell
    hi = np.asarray(hi, dtype=float) + pad * cell
    n = np.floor((hi - lo) / cell).astype(np.int64) + 1
    return Raster(float(lo[0]), float(lo[1]), float(cell), np.zeros((int(n[0]), int(n[1])), dtype=np.int32))


def count_points(xy, like, *, weights=None):
    """A grid like ``like`` holding how many of the points ``xy`` fall in each cell.

    >>> g = grid_for(np.array([[0.0, 0.0], [1.0, 1.0]]), 1.0)
    >>> count_points(np.array([[0.1, 0.1], [0.2, 0.3], [1.5, 1.5]]), g).values.tolist()
    [[2, 0], [0, 1]]
    """
    i, j, inside = like.index(xy)
    nx, ny = like.values.shape
    flat = np.bincount(i[inside] * ny + j[inside], weights=None if weights is None else np.asarray(weights)[inside],
                       minlength=nx * ny)
    return Raster(like.x0, like.y0, like.cell, flat.reshape(nx, ny).astype(np.int32))


def labels_under(labels, grid, sensors):
    """The labels (of ``ndimage.label`` on ``grid``) of the regions holding a known sensor; ``None`` if none is known.

    ``sensors`` is ``(s, 3)`` local positions, rows of NaN for unknown stations.

    >>> g = grid_over((0.0, 0.0), (2.0, 1.0), 0.5)
    >>> labels = np.array([[1, 1, 0], [1, 1, 0], [0, 0, 0], [2, 2, 0], [2, 2, 0]])
    >>> labels_under(labels, g, np.array([[2.1, 0.2, 1.5], [np.nan] * 3])).tolist()
    [2]
    >>> labels_under(labels, g, None) is None
    True
    """
    if sensors is None:
        return None
    sensors = np.asarray(sensors, dtype=np.float64).reshape(-1, 3)
    sensors = sensors[np.isfinite(sensors).all(axis=1)]
    if not len(sensors):
        return None
    i, j, on = grid.index(sensors[:, :2])
    held = np.unique(labels[i[on], j[on]])
    return held[held > 0]
