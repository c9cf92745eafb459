"""The height of a scanner's sensor, from the points it saw on the ceiling.

A terrestrial laser scanner steps its beam evenly in elevation. A ray at
elevation ``e`` meets a ceiling ``H`` above the sensor at the horizontal distance
``r = H / tan(e)``, so the elevations ``atan(H / r)`` of the ceiling points
spread evenly between those of the two radii of a ring around the sensor, for
the right ``H`` only: too low a guess crowds them toward the ring's outside,
too high toward its inside. The fit is the ``H`` whose elevations lie most
evenly: sorted, they run most nearly straight against their rank.

Only the azimuth sectors where the ceiling was seen across the whole ring
count: a wall or a wardrobe that stops the low rays short leaves its sector's
ring without its outer points, which would read as a lower ceiling. A scan that
does not step evenly in elevation (a handheld or mobile scanner) fits badly;
then nothing is returned and the caller keeps the assumed height.

>>> import numpy as np
>>> from scan2bim.openings.settings import OpeningSettings
>>> az, el = np.meshgrid(np.radians(np.arange(0, 360, 2.0)), np.radians(np.arange(10, 90, 0.5)))
>>> r = 1.2 / np.tan(el.ravel())            # a ceiling 1.2 m above a sensor at (0, 0, 1.4)
>>> ceiling = np.column_stack([r * np.cos(az.ravel()), r * np.sin(az.ravel()), np.full(r.size, 2.6)])
>>> abs(fit_sensor_height(ceiling, (0.0, 0.0), floor=0.0, ceiling=2.6, settings=OpeningSettings()) - 1.4) < 0.02
True
"""
import logging

import numpy as np

log = logging.getLogger(__name__)


def _misfit(r, heights):
    """For each candidate ceiling height above the sensor in ``heights``, how far the elevations of the
    ceiling points at radii ``r`` (sorted, increasing, each standing for an equal share of them) are from
    evenly spread: the root mean square of their departure from a straight line through them against their
    rank, over their range.

    Only the line's straightness counts, not where it starts and ends, so the beam's rows of elevation need
    not line up with the ring's edges.
    """
    dq = (np.arange(len(r)) + 0.5) / len(r) - 0.5                  # each point's share from the middle
    e = np.arctan(np.divide.outer(np.asarray(heights, dtype=np.float64), r))   # one row per candidate height
    rest = e - e.mean(axis=1)[:, None]
    rest -= np.outer((rest @ dq) / (dq @ dq), dq)
    return np.sqrt((rest * rest).mean(axis=1)) / np.maximum(e[:, 0] - e[:, -1], 1e-12)


def _clear_sectors(sector, radius, z, on_ceiling, ceiling, guess, settings):
    """Which azimuth sectors saw the ceiling across the whole ring: one reaches ``sensor_fit_margin`` past its
    outside, and nothing stands above the sensor (at the height ``guess``) near enough to stop a ray bound for
    the ceiling that far (a wall's top, within ``sensor_fit_band`` of the ceiling, would pass for it)."""
    s = settings
    n = s.sensor_fit_sectors
    far = s.sensor_fit_outer + s.sensor_fit_margin
    seen_far = np.bincount(sector[on_ceiling & (radius > far)], minlength=n) > 0
    # a point at height z and radius r hides the ceiling beyond r * (ceiling - guess) / (z - guess) from the sensor
    stops = ~on_ceiling & (z < ceiling) & (radius < far) & ((z - guess) * far > radius * (ceiling - guess))
    blocked = np.bincount(sector[stops], minlength=n) > 0
    clear = seen_far & ~blocked
    # and so did both neighbours: a wall's corner cutting a sector's ring short is not inside the sector
    return clear & np.roll(clear, 1) & np.roll(clear, -1)


def _best_height(r, low, high, step, near=None):
    """The ceiling height above the sensor, from ``low`` to ``high`` to within ``step``, whose elevations spread
    most evenly (:func:`_misfit`), searched coarse to fine (only finely around ``near``, when given); and its
    misfit."""
    best, span = (0.5 * (low + high), 0.5 * (high - low)) if near is None else (near, 50.0 * step)
    for scale in ((50.0, 5.0, 1.0) if near is None else (5.0, 1.0)):
        heights = np.arange(max(best - span, low), min(best + span, high) + 0.5 * scale * step, scale * step)
        misfit = _misfit(r, heights)
        best, span = float(heights[np.argmin(misfit)]), scale * step
    return best, float(np.min(misfit))


def fit_sensor_height(points, plan, *, floor, ceiling, settings, weights=None):
    """The height (m above ``floor``) of the sensor at ``plan`` (x, y) that saw ``points`` (its own, ``(n, 3)``),
    from those on the ``ceiling``; ``None`` when too few were seen across a clear ring or they do not fit.

    ``weights`` (optional) is how many points each stands for (a reduced cloud's voxels).
    """
    s = settings
    points = np.asarray(points, dtype=np.float64)
    far = s.sensor_fit_outer + s.sensor_fit_margin
    x, y, z = points[:, 0] - plan[0], points[:, 1] - plan[1], points[:, 2]
    # only the ceiling shows how far a sector was seen; only what stands near the sensor may hide it
    on_ceiling = np.abs(z - ceiling) <= s.sensor_fit_band
    keep = on_ceiling | ((np.abs(x) < far) & (np.abs(y) < far))
    x, y, z, on_ceiling = x[keep], y[keep], z[keep], on_ceiling[keep]
    weight = np.ones(len(z)) if weights is None else np.asarray(weights, dtype=np.float64)[keep]
    radius = np.hypot(x, y)
    sector = (np.floor((np.arctan2(y, x) + np.pi) * (s.sensor_fit_sectors / (2 * np.pi))).astype(np.int64)
              % s.sensor_fit_sectors)
    in_ring = on_ceiling & (radius >= s.sensor_fit_inner) & (radius <= s.sensor_fit_outer)
    guess, height, clear = floor + s.sensor_height, None, None
    for _ in range(2):          # the clear sectors found with the assumed height, then with the fitted one
        now = _clear_sectors(sector, radius, z, on_ceiling, ceiling, guess, s)
        if clear is not None and np.array_equal(now, clear):
            break
        clear = now
        ring = np.flatnonzero(in_ring & clear[sector])
        if len(ring) < s.sensor_fit_points:
            log.debug("sensor at (%.2f, %.2f): %d ceiling points in clear sectors: height not fitted", plan[0],
                      plan[1], len(ring))
            return height
        ring = ring[np.argsort(radius[ring])]
        # their radii at evenly spaced shares of them (weighted) stand for them all
        share = np.cumsum(weight[ring])
        at = np.searchsorted(share, (np.arange(s.sensor_fit_quantiles) + 0.5) / s.sensor_fit_quantiles * share[-1])
        r = radius[ring][np.minimum(at, len(ring) - 1)]
        # the sensor between the floor and the ceiling
        above, misfit = _best_height(r, s.sensor_fit_step, ceiling - floor - s.sensor_fit_step,
                                     s.sensor_fit_step, near=None if height is None else ceiling - guess)
        if misfit > s.sensor_fit_misfit:
            log.debug("sensor at (%.2f, %.2f): its ceiling points spread unevenly in elevation (misfit %.4f): "
                      "height not fitted", plan[0], plan[1], misfit)
            return height
        guess = ceiling - above
        height = guess - floor
    log.debug("sensor at (%.2f, %.2f): %.3f m above the floor (misfit %.4f)", plan[0], plan[1], height, misfit)
    return height
