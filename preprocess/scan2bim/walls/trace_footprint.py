"""Trace the plan area a scanner saw under the ceiling: the rays from each sensor to its ceiling points.

A single station far from a wall sees the ceiling there as sparse rings of
points, too far apart to close into a footprint on a plan raster. The rays
tell more: the line of sight from the sensor to a ceiling point crosses free
space, so every plan cell between the sensor and the farthest ceiling point of
an unbroken run along that bearing is inside the building. A run breaks where
the next ceiling point is farther than the expected ring spacing (a wall, or a
window to the outside), so the ceiling seen across a street does not join.
"""
import numpy as np

from .settings import WallSettings


def _reach(r, max_gap):
    """Farthest radius of the unbroken run of sorted radii ``r`` starting near the sensor (0 when none)."""
    if len(r) == 0 or r[0] > max_gap(0.0):
        return 0.0
    breaks = np.flatnonzero(np.diff(r) > max_gap(r[:-1]))
    return float(r[breaks[0]] if len(breaks) else r[-1])


def _fill_blank(reach, most):
    """``reach`` (per bearing, NaN where no ray) with blanks of at most ``most`` bins given their shorter neighbour."""
    reach = np.asarray(reach, dtype=float)
    known = np.flatnonzero(np.isfinite(reach))
    if not len(known) or most <= 0:
        return reach
    n = len(reach)
    idx = np.arange(n)
    after = known[np.searchsorted(known, idx) % len(known)]
    before = known[(np.searchsorted(known, idx, side="right") - 1) % len(known)]
    gap = (after - before) % n - 1
    fill = np.isnan(reach) & (gap <= most)
    reach[fill] = np.minimum(reach[before[fill]], reach[after[fill]])
    return reach


def trace_footprint(ceiling_xy, sensors, grid, *, settings=WallSettings()):
    """The cells of ``grid`` swept by the rays from ``sensors`` to the ceiling points ``ceiling_xy``.

    Parameters
    ----------
    ceiling_xy : (n, 2) float64
        Plan positions of the points seen on the storey's ceiling.
    sensors : (s, 3) float64 or None
        Sensor positions (local); rows of NaN (unknown stations) are skipped.
    grid : Raster
        The plan grid to fill (its values are not used).
    settings : WallSettings
        ``ray_bearing_step`` (degrees), ``footprint_closing`` (the smallest gap
        that breaks a run) and ``ray_gap_share`` (the gap allowed grows with
        the distance, as the rings of a scan spread).

    Returns
    -------
    bool array of ``grid.shape`` (indexed ``[i, j]`` for x, y like every Raster)
        All ``False`` when no sensor is known.

    Examples
    --------
    >>> from scan2bim.walls.plan_raster import grid_over
    >>> r = np.r_[np.arange(0.2, 6.0, 0.3), 9.0]             # rings spreading out, and a speck far outside
    >>> a = np.radians(np.arange(0.5, 360, 2.0))
    >>> xy = np.c_[(np.cos(a)[:, None] * r).ravel(), (np.sin(a)[:, None] * r).ravel()]
    >>> grid = grid_over(np.array([-10.0, -10.0]), np.array([10.0, 10.0]), 0.1)
    >>> seen = trace_footprint(xy, np.zeros((1, 3)), grid)
    >>> area = seen.sum() * 0.01
    >>> bool(3.14 * 5.5 ** 2 < area < 3.15 * 6.0 ** 2)
    True
    >>> bool(trace_footprint(xy, None, grid).any())
    False
    """
    s = settings
    out = np.zeros(grid.shape, dtype=bool)
    if sensors is None or len(ceiling_xy) == 0:
        return out
    sensors = np.asarray(sensors, dtype=np.float64).reshape(-1, 3)
    sensors = sensors[np.isfinite(sensors).all(axis=1)]
    if not len(sensors):
        return out
    from shapely import Polygon, contains_xy, unary_union

    nx, ny = grid.shape
    cx = grid.x0 + (np.arange(nx) + 0.5) * grid.cell
    cy = grid.y0 + (np.arange(ny) + 0.5) * grid.cell
    step = np.radians(s.ray_bearing_step)
    nbins = int(round(2 * np.pi / step))

    def max_gap(r):
        return s.footprint_closing + s.ray_gap_share * np.asarray(r)

    wedges = []
    for sensor in sensors:
        rel = ceiling_xy - sensor[:2]
        r = np.hypot(rel[:, 0], rel[:, 1])
        b = np.minimum((np.mod(np.arctan2(rel[:, 1], rel[:, 0]), 2 * np.pi) / step).astype(np.int64), nbins - 1)
        order = np.lexsort((r, b))
        b, r = b[order], r[order]
        starts = np.searchsorted(b, np.arange(nbins + 1))
        reaches = _fill_blank([_reach(r[starts[k]:starts[k + 1]], max_gap) if starts[k + 1] > starts[k] else np.nan
                               for k in range(nbins)], int(round(s.ray_max_blank / s.ray_bearing_step)))
        for k, reach in enumerate(reaches):
            if not reach > 0:
                continue
            a0, a1 = k * step, (k + 1) * step
            wedges.append(Polygon([tuple(sensor[:2]), (sensor[0] + reach * np.cos(a0), sensor[1] + reach * np.sin(a0)),
                                   (sensor[0] + reach * np.cos(a1), sensor[1] + reach * np.sin(a1))]))
    if not wedges:
        return out
    area = unary_union(wedges)
    xx, yy = np.meshgrid(cx, cy, indexing="ij")
    return contains_xy(area, xx, yy)
