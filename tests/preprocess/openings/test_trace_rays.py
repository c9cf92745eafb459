"""Rays through wall planes and sensor positions estimated from the points."""
import numpy as np
import pytest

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


def test_rays_traced_with_the_stations_sorted_beforehand_are_the_same_as_without():
    from scan2bim.handoff.model import Wall
    from scan2bim.openings.project_to_wall import wall_frame
    from scan2bim.openings.trace_rays import sort_stations, trace_rays

    rng = np.random.default_rng(7)
    frames = [wall_frame(Wall("W1", "Level 0", (0.0, 1.0), (4.0, 1.0), 0.2, 2.6), floor=0.0),
              wall_frame(Wall("W2", "Level 0", (4.0, 1.0), (4.0, 5.0), 0.2, 2.6), floor=0.0)]
    points = rng.uniform([-2.0, -2.0, 0.0], [7.0, 6.0, 2.6], (5000, 3))
    station = rng.integers(0, 3, len(points))
    sensors = np.array([[2.0, -1.0, 1.5], [2.0, 3.0, 1.5], [np.nan, np.nan, np.nan]])
    settings = OpeningSettings(ray_points=2000)
    stations = sort_stations(points, station=station, sensors=sensors, settings=settings)
    assert len(stations.ids) == 2                        # the station without a sensor is left out
    first = trace_rays(points, frames, station=station, sensors=sensors, settings=settings)
    again = trace_rays(points, frames, station=station, sensors=sensors, settings=settings, stations=stations)
    assert sum(len(r.u) + len(r.shadow_u) for r in first) > 0
    for a, b in zip(first, again):
        for name in ("u", "v", "shadow_u", "shadow_v", "entry_u", "entry_v"):
            assert np.array_equal(getattr(a, name), getattr(b, name))


def _scanned_room(sensor, step_deg=0.2):
    """A scanner's hits on a 5 x 4 m room's ceiling (2.6 m) and walls from ``sensor``, one ray per ``step_deg``."""
    az, el = np.meshgrid(np.radians(np.arange(0.0, 360.0, step_deg)), np.radians(np.arange(5.0, 90.0, step_deg)))
    d = np.column_stack([(np.cos(el) * np.cos(az)).ravel(), (np.cos(el) * np.sin(az)).ravel(), np.sin(el).ravel()])
    with np.errstate(divide="ignore"):
        reach = np.stack([(2.6 - sensor[2]) / d[:, 2],
                          np.where(d[:, 0] > 0, (5.0 - sensor[0]) / d[:, 0], -sensor[0] / d[:, 0]),
                          np.where(d[:, 1] > 0, (4.0 - sensor[1]) / d[:, 1], -sensor[1] / d[:, 1])])
    return sensor + d * np.min(np.where(reach > 0, reach, np.inf), axis=0)[:, None]


def test_a_sensor_near_a_wall_is_found_in_a_voxel_reduced_cloud_when_each_voxel_counts_its_points():
    # reduced to one centroid per 1 cm voxel, the ceiling right above the sensor, where its rays converge, is
    # one point per voxel over a metre round: the densest cell is anywhere there, unless each voxel counts
    from scan2bim.io.reduce_voxels import VoxelSums
    sensor = np.array([0.8, 1.6, 1.45])
    sums = VoxelSums(0.01, budget=1 << 24)
    sums.add(_scanned_room(sensor), 0)
    points, _station, counts = sums.result(with_counts=True)
    assert counts.sum() == len(_scanned_room(sensor))
    found = estimate_sensors(points, None, floor=0.0, settings=OpeningSettings(), weights=counts)[0]
    assert np.hypot(*(found[:2] - sensor[:2])) <= 0.02


@pytest.mark.parametrize("sensor", [(1.43, 1.27, 1.4), (2.46, 0.81, 1.2), (1.4, 2.0, 1.6)])
def test_a_sensor_off_the_centre_of_its_densest_cell_is_found_to_within_millimetres(sensor):
    # the first median of the points round the densest 10 cm cell leans toward that cell's centre
    points = _scanned_room(np.array(sensor), step_deg=0.5)
    found = estimate_sensors(points, None, floor=0.0, settings=OpeningSettings())[0]
    assert np.hypot(*(found[:2] - sensor[:2])) <= 0.002


@pytest.mark.parametrize("cells", [4_000_000, 2_000])     # the raster's usual fine cells, and coarse ones
def test_points_are_told_on_or_off_the_walls_exactly_as_the_walls_footprints_say_even_at_their_edges(cells,
                                                                                                   monkeypatch):
    # the raster that decides most points at once must agree with the footprints' union everywhere, for walls
    # square to the longest one and for a wall at a slant, and for points right at the footprints' edges
    import shapely

    from scan2bim.handoff.model import Wall
    from scan2bim.openings.project_to_wall import wall_frame
    from scan2bim.openings import trace_rays
    from scan2bim.openings.trace_rays import _off_walls, _wall_zone

    # walls spread wide get a coarser raster (more points tested exactly): the answer must be the same
    monkeypatch.setattr(trace_rays, "ZONE_CELLS", cells)
    rng = np.random.default_rng(11)
    walls = [Wall("W1", "Level 0", (0.0, 0.0), (8.0, 3.0), 0.2, 2.6), Wall("W2", "Level 0", (8.0, 3.0), (7.0, 6.0), 0.3, 2.6),
             Wall("W3", "Level 0", (1.0, 4.0), (5.5, 0.7), 0.12, 2.6)]
    frames = [wall_frame(w, floor=0.0) for w in walls]
    margin = 0.08
    anywhere = rng.uniform([-1.0, -1.0, 0.0], [9.0, 7.0, 2.6], (20000, 3))
    # points on the footprints' long edges, a hair inside and outside
    f = frames[0]
    t = rng.uniform(0.0, f.length, 2000)
    side = rng.choice([-1.0, 1.0], 2000) * (f.half + margin + rng.choice([-1e-7, 0.0, 1e-7], 2000))
    edges = f.start + t[:, None] * f.direction + side[:, None] * f.normal
    points = np.vstack([anywhere, np.column_stack([edges, np.ones(2000)])])
    off = _off_walls(points, frames, margin)
    expected = ~shapely.contains_xy(_wall_zone(frames, margin), points[:, 0], points[:, 1])
    assert np.array_equal(off, expected)
    assert 0 < (~off).sum() < len(points)
