"""Small synthetic scans of one wall for the openings tests: a wall face grid, rays through holes."""
import numpy as np

from scan2bim.handoff.model import Wall

STEP = 0.015
HALF = 0.1
HEIGHT = 2.5


def host_wall(exterior=False):
    """A 5 m wall along x at y = 0, 0.2 m thick, 2.5 m high."""
    return Wall("W1", "Level 0", (0.0, 0.0), (5.0, 0.0), 2 * HALF, HEIGHT, exterior=exterior)


def face_grid(side, holes, *, rng, hidden=()):
    """Points on one face (``side`` +1: y = +HALF) except inside ``holes`` and ``hidden`` boxes (u0, u1, v0, v1)."""
    u, v = np.meshgrid(np.arange(STEP / 2, 5.0, STEP), np.arange(STEP / 2, HEIGHT, STEP))
    u, v = u.ravel(), v.ravel()
    keep = np.ones(u.size, bool)
    for u0, u1, v0, v1 in tuple(holes) + tuple(hidden):
        keep &= ~((u > u0) & (u < u1) & (v > v0) & (v < v1))
    u, v = u[keep], v[keep]
    y = side * HALF + rng.normal(0.0, 0.002, u.size)
    return np.column_stack([u, y, v])


def rays_through(hole, sensor, *, rng, count=400, beyond=3.0):
    """Points ``beyond`` metres past the far face, on rays from ``sensor`` through ``hole``."""
    u0, u1, v0, v1 = hole
    cross = np.column_stack([rng.uniform(u0 + 0.02, u1 - 0.02, count), np.zeros(count),
                             rng.uniform(v0 + 0.02, v1 - 0.02, count)])
    d = cross - sensor
    t = (-np.sign(sensor[1]) * (HALF + beyond) - sensor[1]) / d[:, 1]
    return sensor + d * t[:, None]


def box_points(x0, x1, y0, y1, z0, z1, *, step=STEP):
    """Points on the face y = y1 of a box (the front of a cabinet seen from +y)."""
    x, z = np.meshgrid(np.arange(x0, x1, step), np.arange(z0, z1, step))
    return np.column_stack([x.ravel(), np.full(x.size, y1), z.ravel()])


def cast_rays(sensor, rects, *, step_deg, azimuths, elevations, reach=30.0):
    """The points a scanner at ``sensor`` sees among axis-aligned rectangles, one ray every ``step_deg``.

    ``rects`` are ``(axis, value, (lo, hi), (lo, hi))``: the plane ``coord[axis] == value`` bounded on the other
    two axes (in increasing axis order); ``azimuths`` and ``elevations`` are (low, high) in degrees. Each ray
    returns its nearest hit within ``reach``; rays that hit nothing return nothing (glass, the sky).
    """
    az, el = np.meshgrid(np.radians(np.arange(*azimuths, step_deg)), np.radians(np.arange(*elevations, step_deg)))
    d = np.column_stack([(np.cos(el) * np.cos(az)).ravel(), (np.cos(el) * np.sin(az)).ravel(), np.sin(el).ravel()])
    best = np.full(len(d), reach)
    for axis, value, first, second in rects:
        others = [k for k in range(3) if k != axis]
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (value - sensor[axis]) / d[:, axis]
            hit = sensor + d * t[:, None]
        inside = (t > 0) & (t < best)
        for k, (lo, hi) in zip(others, (first, second)):
            inside &= (hit[:, k] >= lo) & (hit[:, k] <= hi)
        best[inside] = t[inside]
    seen = best < reach
    return sensor + d[seen] * best[seen, None]
