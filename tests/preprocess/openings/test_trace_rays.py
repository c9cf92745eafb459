"""Rays through wall planes and sensor positions estimated from the points."""
import numpy as np

from scan2bim.openings.settings import OpeningSettings
from scan2bim.openings.trace_rays import estimate_sensors


def _ceiling_rings(centre, rng):
    """Points on a ceiling at 2.6 m, densest right above ``centre`` (a scanner's rays converge there)."""
    r = np.repeat(np.geomspace(0.05, 3.0, 30), 60) + rng.normal(0.0, 0.002, 1800)
    a = np.tile(np.linspace(0, 2 * np.pi, 60, endpoint=False), 30)
    return np.column_stack([centre[0] + r * np.cos(a), centre[1] + r * np.sin(a), np.full(r.size, 2.6)])


def test_each_station_is_found_above_its_points_whether_the_stations_come_one_after_the_other_or_mixed():
    rng = np.random.default_rng(4)
    points = np.vstack([_ceiling_rings((1.0, 2.0), rng), _ceiling_rings((6.0, -1.0), rng)])
    station = np.repeat([0, 1], 1800)
    settings = OpeningSettings()
    in_order = estimate_sensors(points, station, floor=0.0, settings=settings)
    mixed = rng.permutation(len(points))
    shuffled = estimate_sensors(points[mixed], station[mixed], floor=0.0, settings=settings)
    assert np.allclose(in_order[:, :2], [[1.0, 2.0], [6.0, -1.0]], atol=0.1)
    assert np.allclose(shuffled, in_order, atol=1e-9)
    # only some rows (a storey's): the others are left out, the points are not copied
    rows = np.flatnonzero(station == 1)
    assert np.allclose(estimate_sensors(points, station, floor=0.0, settings=settings, rows=rows)[1], in_order[1])
