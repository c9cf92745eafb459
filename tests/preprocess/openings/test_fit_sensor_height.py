"""fit_sensor_height: a scanner's height from how its points spread over the ceiling."""
import numpy as np
import pytest

from scan2bim.openings.fit_sensor_height import fit_sensor_height
from scan2bim.openings.settings import OpeningSettings
from scan2bim.openings.trace_rays import estimate_sensors, fit_heights, sort_stations, with_heights

SETTINGS = OpeningSettings()
ROOM = ((-3.0, -2.5, 0.0), (3.5, 2.5, 2.7))     # a room's corners: floor at 0, ceiling at 2.7 m


def scan(sensor, *, obstacles=(), room=ROOM, step=0.5, seed=0):
    """The points a terrestrial scanner at ``sensor`` sees in ``room``: an even grid of azimuths and elevations
    (from -60 degrees up, at a random phase), each ray stopped by the first box of ``obstacles`` or the room."""
    rng = np.random.default_rng(seed)
    phase = rng.uniform(0.0, step)
    az, el = np.meshgrid(np.radians(np.arange(phase, 360.0, step)), np.radians(np.arange(-60.0 + phase, 90.0, step)))
    d = np.column_stack([np.cos(el.ravel()) * np.cos(az.ravel()), np.cos(el.ravel()) * np.sin(az.ravel()),
                         np.sin(el.ravel())])
    s = np.asarray(sensor, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        lo, hi = (np.asarray(c, dtype=float) for c in room)
        t = np.min(np.where(d > 0, (hi - s) / d, (lo - s) / d), axis=1)
        for lo, hi in obstacles:
            a, b = (np.asarray(lo, dtype=float) - s) / d, (np.asarray(hi, dtype=float) - s) / d
            near, far = np.max(np.minimum(a, b), axis=1), np.min(np.maximum(a, b), axis=1)
            hit = (near <= far) & (near > 0)
            t = np.where(hit & (near < t), near, t)
    return s + d * t[:, None]


@pytest.mark.parametrize("height", [1.1, 1.5, 1.8])
def test_the_sensor_s_height_is_found_from_its_ceiling_points(height):
    points = scan((0.4, 0.2, height), seed=int(height * 10))
    fitted = fit_sensor_height(points, (0.4, 0.2), floor=0.0, ceiling=2.7, settings=SETTINGS)
    assert abs(fitted - height) <= 0.02


def test_a_wardrobe_beside_the_sensor_that_hides_part_of_the_ceiling_ring_does_not_pull_the_height_down():
    # 2.4 m high, 1 m from the sensor: past it the low rays meet its side, not the ceiling
    wardrobe = ((1.4, -1.0, 0.0), (2.0, 1.0, 2.4))
    points = scan((0.4, 0.2, 1.3), obstacles=[wardrobe], seed=3)
    fitted = fit_sensor_height(points, (0.4, 0.2), floor=0.0, ceiling=2.7, settings=SETTINGS)
    assert abs(fitted - 1.3) <= 0.02


def test_points_not_stepped_evenly_in_elevation_fit_no_height():
    # a handheld scanner's ceiling: as dense everywhere, not denser over the sensor
    rng = np.random.default_rng(4)
    ceiling = np.column_stack([rng.uniform(-3.0, 3.5, 40000), rng.uniform(-2.5, 2.5, 40000), np.full(40000, 2.7)])
    assert fit_sensor_height(ceiling, (0.4, 0.2), floor=0.0, ceiling=2.7, settings=SETTINGS) is None


def test_a_sensor_in_a_room_too_small_for_a_clear_ring_of_ceiling_fits_no_height():
    points = scan((0.0, 0.0, 1.4), room=((-1.2, -1.0, 0.0), (1.2, 1.0, 2.7)), seed=5)   # a box room, 2.4 by 2 m
    assert fit_sensor_height(points, (0.0, 0.0), floor=0.0, ceiling=2.7, settings=SETTINGS) is None


def test_estimated_sensors_stand_at_the_assumed_height_until_their_heights_are_fitted_station_by_station():
    low, high = scan((0.4, 0.2, 1.2), seed=6), scan((-1.0, 1.5, 1.7), seed=8)
    points, station = np.vstack([low, high]), np.repeat([0, 1], [len(low), len(high)])
    placed = estimate_sensors(points, station, floor=0.0, settings=SETTINGS)
    assert np.allclose(placed[:, :2], [(0.4, 0.2), (-1.0, 1.5)], atol=0.01)
    assert placed[:, 2].tolist() == [SETTINGS.sensor_height] * 2
    stations = sort_stations(points, station=station, sensors=placed, settings=SETTINGS)
    fitted = fit_heights(stations, placed, floor=0.0, ceiling=2.7, settings=SETTINGS)
    assert np.allclose(fitted[:, 2], [1.2, 1.7], atol=0.02) and np.array_equal(fitted[:, :2], placed[:, :2])
    only_second = fit_heights(stations, placed, floor=0.0, ceiling=2.7, settings=SETTINGS, which=[1])
    assert only_second[0, 2] == SETTINGS.sensor_height and abs(only_second[1, 2] - 1.7) <= 0.02


def test_in_a_voxel_reduced_cloud_the_height_is_found_when_each_voxel_counts_its_points():
    from scan2bim.io.reduce_voxels import VoxelSums
    raw = scan((0.4, 0.2, 1.35), step=0.25, seed=7)
    sums = VoxelSums(0.01, budget=1 << 24)
    sums.add(raw, 0)
    points, _station, counts = sums.result(with_counts=True)
    fitted = fit_sensor_height(points, (0.4, 0.2), floor=0.0, ceiling=2.7, settings=SETTINGS, weights=counts)
    assert abs(fitted - 1.35) <= 0.02


def test_stations_moved_to_their_fitted_heights_keep_their_points_and_order_with_offsets_from_the_new_height():
    points = scan((0.4, 0.2, 1.2), seed=9)
    placed = estimate_sensors(points, None, floor=0.0, settings=SETTINGS)
    stations = sort_stations(points, station=None, sensors=placed, settings=SETTINGS)
    moved = with_heights(stations, fit_heights(stations, placed, floor=0.0, ceiling=2.7, settings=SETTINGS))
    (sensor,), (rel,), (ids,) = moved.sensors, moved.rel, moved.ids
    assert abs(sensor[2] - 1.2) <= 0.02 and np.array_equal(ids, stations.ids[0])
    assert np.allclose(rel, points[ids] - sensor)


def test_settings_whose_ring_is_inside_out_are_refused_when_they_load(tmp_path):
    from scan2bim.errors import ConfigError
    from scan2bim.settings import load_settings
    path = tmp_path / "ring.toml"
    path.write_text("[openings]\nsensor_fit_inner = 1.0\nsensor_fit_outer = 0.5\n", encoding="utf-8")
    with pytest.raises(ConfigError, match="sensor_fit_inner .* must be less than openings.sensor_fit_outer"):
        load_settings(path).get("openings")
