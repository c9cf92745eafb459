"""Clean one storey: crop it, cut the outside, drop outliers and reduce to voxel columns.

The wall stages work on a plan view of a wall-height slice of the storey. A
vertical surface fills many voxels stacked in one plan cell, so the slice is
reduced to *columns*: one per occupied plan cell, with the number of occupied
voxels above it, its lowest and highest voxel and whether it reaches the top of
the slice. The floor and ceiling points are kept as two plan rasters: where
the ceiling was seen is the building's inside (the footprint), and where the
floor or ceiling was seen is free space, which no wall occupies.
"""
import logging
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

from .plan_raster import Raster, count_points, grid_for, grid_over, labels_under
from .settings import WallSettings
from .trace_footprint import trace_footprint

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Columns:
    """The wall slice of a storey as voxel columns (one row per occupied plan cell)."""

    xy: np.ndarray        #: (C, 2) point-weighted centroid of each column
    bins: np.ndarray      #: (C,) occupied voxels in the column
    bottom: np.ndarray    #: (C,) z of the lowest voxel centroid
    top: np.ndarray       #: (C,) z of the highest voxel centroid
    weight: np.ndarray    #: (C,) points in the column
    reach: np.ndarray     #: (C,) bool: the column has points right under the ceiling

    def __len__(self):
        return len(self.bins)

    def take(self, keep):
        """The columns selected by the mask or index array ``keep``."""
        return Columns(self.xy[keep], self.bins[keep], self.bottom[keep], self.top[keep], self.weight[keep],
                       self.reach[keep])


@dataclass(frozen=True)
class CleanStorey:
    """What the wall stages need of one storey."""

    floor: float
    ceiling: float
    columns: Columns
    inside: Raster        #: bool: under the ceiling (the building), grown by the footprint margin
    interior: Raster      #: bool: under the ceiling, not grown
    free: Raster          #: bool: floor or ceiling points seen inside (a room, no wall)
    floor_seen: Raster    #: bool: floor points seen inside
    ceiling_seen: Raster  #: bool: ceiling points seen inside (never within a full-height wall, even at a door)
    density: Raster       #: int: points of the wall slice per cell, for the preview
    points_in: int
    points_slice: int


def _disk(radius_cells):
    r = max(int(round(radius_cells)), 0)
    yy, xx = np.mgrid[-r:r + 1, -r:r + 1]
    return xx * xx + yy * yy <= r * r + 1e-9


def _footprint(ceiling_xy, grid, settings, sensors=None):
    """The storey's inside: cells under seen ceiling (or swept by rays to it), gaps closed and holes filled."""
    if len(ceiling_xy) == 0:
        return np.ones(grid.shape, dtype=bool), np.ones(grid.shape, dtype=bool)
    seen = (count_points(ceiling_xy, grid).values > 0) | trace_footprint(ceiling_xy, sensors, grid, settings=settings)
    close = settings.footprint_closing / grid.cell / 2.0
    pad = int(np.ceil(close)) + 2
    padded = np.pad(seen, pad)
    if close > 0:
        padded = ndimage.binary_closing(padded, structure=_disk(close))
    filled = ndimage.binary_fill_holes(padded)[pad:-pad, pad:-pad]
    labels, count = ndimage.label(filled)
    if count > 1:   # specks of "ceiling" seen outside (through windows) are not the building
        areas = np.bincount(labels.ravel())[1:] * grid.cell ** 2
        big = np.flatnonzero(areas >= settings.min_ceiling_area) + 1
        stood = labels_under(labels, grid, sensors) if settings.footprint_stations else None
        if stood is not None and len(stood):
            held = np.intersect1d(big, stood)
            if len(held) < len(big):
                log.info("footprint: %d part(s) of the seen ceiling with no sensor under them left out (rooms "
                         "seen only through an opening; [walls] footprint_stations = false keeps them)",
                         len(big) - len(held))
            big = held
        filled = np.isin(labels, big) if len(big) else labels == (np.argmax(areas) + 1)
    grown = filled
    if settings.footprint_margin > 0:
        grown = ndimage.binary_dilation(filled, structure=_disk(settings.footprint_margin / grid.cell))
    return filled, grown


def voxel_columns(points, *, voxel_size, z_bin, reach_z=np.inf):
    """Reduce points to voxel columns (plan cell ``voxel_size``, voxel height ``z_bin``).

    Returns the :class:`Columns`; a column *reaches* when it holds a point at
    ``reach_z`` or above. An empty input gives empty columns.

    >>> pts = np.array([[0.001, 0.001, z] for z in (0.05, 0.15, 0.25)] + [[1.0, 1.0, 0.05]])
    >>> c = voxel_columns(pts, voxel_size=0.02, z_bin=0.1)
    >>> c.bins.tolist(), len(c)
    ([3, 1], 2)
    >>> len(voxel_columns(np.zeros((0, 3)), voxel_size=0.02, z_bin=0.1))
    0
    """
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    if len(points) == 0:
        z = np.zeros(0)
        return Columns(np.zeros((0, 2)), np.zeros(0, dtype=np.int64), z, z, np.zeros(0, dtype=np.int64),
                       np.zeros(0, dtype=bool))
    def cells(values, size):
        c = np.floor(values / size).astype(np.int64)
        c -= c.min()
        return c

    key = cells(points[:, 0], voxel_size)          # built in place: big clouds keep few temporaries
    iy = cells(points[:, 1], voxel_size)
    ny = int(iy.max()) + 1
    key *= ny
    key += iy
    del iy
    k = cells(points[:, 2], z_bin)
    nz = int(k.max()) + 1
    key *= nz
    key += k
    del k
    vkey, vinv, vcount = np.unique(key, return_inverse=True, return_counts=True)
    del key
    sums = np.stack([np.bincount(vinv, weights=points[:, d], minlength=len(vkey)) for d in range(3)], axis=1)
    vcent = sums / vcount[:, None]
    ckey = vkey // nz
    starts = np.flatnonzero(np.r_[True, ckey[1:] != ckey[:-1]])
    bins = np.diff(np.r_[starts, len(vkey)])
    weight = np.add.reduceat(vcount, starts)
    xy = np.add.reduceat(sums[:, :2], starts, axis=0) / weight[:, None]
    bottom = np.minimum.reduceat(vcent[:, 2], starts)
    top = np.maximum.reduceat(vcent[:, 2], starts)
    high = np.bincount(vinv, weights=(points[:, 2] >= reach_z), minlength=len(vkey))
    reach = np.add.reduceat(high, starts) > 0
    return Columns(xy, bins.astype(np.int64), bottom, top, weight.astype(np.int64), reach)


def clean_storey(points, floor, ceiling, *, sensors=None, settings=WallSettings()):
    """Crop ``points`` to the storey between ``floor`` and ``ceiling`` and reduce it for the wall stages.

    Parameters
    ----------
    points : (N, 3) float64
        The whole cloud in local coordinates, z up.
    floor, ceiling : float
        The storey's floor and ceiling elevations (local z).
    sensors : (s, 3) float64, optional
        Sensor positions (local): the rays to the ceiling points add to the
        footprint (:func:`~scan2bim.walls.trace_footprint.trace_footprint`).
    settings : WallSettings
        ``surface_band``, ``slice_bottom``, ``slice_top``, the footprint
        settings, ``voxel_size``, ``z_bin`` and the outlier thresholds.

    Returns
    -------
    CleanStorey
        The wall slice as voxel columns inside the footprint, and the inside,
        free-space and density rasters. Points outside the footprint (seen
        through windows and doors) and isolated columns are dropped. A storey
        with no points gives empty columns.

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> wall = np.c_[rng.uniform(0, 4, 4000), np.zeros(4000), rng.uniform(0, 2.5, 4000)]
    >>> ceil = np.c_[rng.uniform(0, 4, 4000), rng.uniform(0, 3, 4000), np.full(4000, 2.5)]
    >>> far = np.c_[rng.uniform(20, 30, 500), rng.uniform(0, 3, 500), rng.uniform(0, 2.5, 500)]
    >>> s = clean_storey(np.r_[wall, ceil, far], 0.0, 2.5)
    >>> bool(np.all(s.columns.xy[:, 0] < 5)), s.points_in
    (True, 8500)
    """
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    band = settings.surface_band
    z = np.ascontiguousarray(points[:, 2])
    near_ceiling = np.abs(z - ceiling) <= band
    near_floor = np.abs(z - floor) <= band
    in_slice = (z > floor + settings.slice_bottom) & (z < ceiling - settings.slice_top)
    points_in = int(np.count_nonzero((z >= floor - band) & (z <= ceiling + band)))
    del z
    ceiling_xy = np.ascontiguousarray(points[near_ceiling, :2])
    floor_xy = np.ascontiguousarray(points[near_floor, :2])
    rows = np.flatnonzero(in_slice)
    del in_slice, near_ceiling, near_floor
    slice_xy = points[rows, :2]
    parts = [a for a in (ceiling_xy, floor_xy, slice_xy) if len(a)]
    if parts:
        lo = np.min([[a[:, 0].min(), a[:, 1].min()] for a in parts], axis=0)
        hi = np.max([[a[:, 0].max(), a[:, 1].max()] for a in parts], axis=0)
    else:
        lo = hi = np.zeros(2)
    del parts                           # it holds slice_xy and the uncut floor and ceiling points
    grid = grid_over(lo, hi, settings.footprint_cell, pad=int(np.ceil(
        (settings.footprint_margin + settings.footprint_closing) / settings.footprint_cell)) + 2)
    interior, inside = _footprint(ceiling_xy, grid, settings, sensors)
    inside_r = Raster(grid.x0, grid.y0, grid.cell, inside)
    interior_r = Raster(grid.x0, grid.y0, grid.cell, interior)
    rows = rows[inside_r.sample(slice_xy, outside=False)]
    del slice_xy
    wall_pts = points[rows]
    del rows
    fine = grid_over(lo, hi, settings.free_cell, pad=2)
    ceiling_xy = ceiling_xy[interior_r.sample(ceiling_xy, outside=False)]
    floor_xy = floor_xy[interior_r.sample(floor_xy, outside=False)]
    ceiling_seen = Raster(fine.x0, fine.y0, fine.cell, count_points(ceiling_xy, fine).values > 0)
    floor_seen = Raster(fine.x0, fine.y0, fine.cell, count_points(floor_xy, fine).values > 0)
    free = Raster(fine.x0, fine.y0, fine.cell, ceiling_seen.values | floor_seen.values)
    columns = voxel_columns(wall_pts, voxel_size=settings.voxel_size, z_bin=settings.z_bin,
                            reach_z=ceiling - settings.slice_top - settings.top_band)
    columns = _drop_isolated(columns, settings)
    density = count_points(columns.xy, fine, weights=columns.weight)
    log.debug("storey %.2f..%.2f: %d points, %d in the wall slice, %d columns", floor, ceiling, points_in,
              len(wall_pts), len(columns))
    return CleanStorey(float(floor), float(ceiling), columns, inside_r, interior_r, free, floor_seen, ceiling_seen,
                       density, points_in, int(len(wall_pts)))


def _drop_isolated(columns, settings):
    """Drop columns with fewer than ``min_column_neighbours`` others within ``isolation_radius``, and thin voxels."""
    if len(columns) == 0 or settings.min_column_neighbours == 0:
        return columns
    grid = grid_for(columns.xy, settings.voxel_size, pad=1)
    occupied = (count_points(columns.xy, grid).values > 0).astype(np.float32)
    size = 2 * max(int(round(settings.isolation_radius / settings.voxel_size)), 1) + 1
    around = ndimage.uniform_filter(occupied, size=size, mode="constant") * size * size - occupied
    near = Raster(grid.x0, grid.y0, grid.cell, around).sample(columns.xy)
    keep = (near >= settings.min_column_neighbours - 1e-3) & (columns.weight >= settings.min_voxel_points)
    return columns.take(keep)
