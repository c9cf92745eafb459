"""level_cloud: a tilted scan is turned level, a level one is left bit for bit."""
import numpy as np

from scan2bim.levels.detect_levels import detect_levels
from scan2bim.levels.level_cloud import level_cloud, measure_tilt
from scan2bim.levels.settings import LevelSettings


def _room(rng, n=20000):
    """A 6 x 5 m room, 2.7 m high: floor, ceiling and two walls, float64."""
    floor = np.c_[rng.uniform(0, 6, n), rng.uniform(0, 5, n), rng.normal(0, 0.003, n)]
    ceiling = np.c_[rng.uniform(0, 6, n), rng.uniform(0, 5, n), rng.normal(2.7, 0.003, n)]
    wall = np.c_[rng.normal(0, 0.003, n), rng.uniform(0, 5, n), rng.uniform(0, 2.7, n)]
    return np.concatenate([floor, ceiling, wall])


def _tilted(points, degrees, axis=(1.0, 1.0, 0.0)):
    from scipy.spatial.transform import Rotation
    axis = np.asarray(axis) / np.linalg.norm(axis)
    return Rotation.from_rotvec(axis * np.radians(degrees)).apply(points)


def test_a_scan_tilted_by_one_and_a_half_degrees_gets_a_level_floor():
    points = _tilted(_room(np.random.default_rng(0)), 1.5)
    floor = points[:20000]
    assert np.ptp(floor[:, 2]) > 0.15                      # the raw floor rises 15+ cm across the room
    levelling = measure_tilt(points)
    assert levelling.applied and abs(levelling.tilt - 1.5) < 0.05
    level_cloud(points, levelling)
    assert np.percentile(points[:20000, 2], 99) - np.percentile(points[:20000, 2], 1) < 0.02
    (storey,) = detect_levels(points)
    assert abs(storey.ceiling - storey.floor - 2.7) < 0.01


def test_a_level_scan_is_left_exactly_as_it_was():
    points = _room(np.random.default_rng(1))
    before = points.copy()
    levelling = measure_tilt(points)
    assert not levelling.applied
    assert level_cloud(points, levelling) is points and np.array_equal(points, before)


def test_a_cloud_leaning_more_than_max_level_tilt_is_not_levelled():
    points = _tilted(_room(np.random.default_rng(2)), 9.0)
    assert not measure_tilt(points, settings=LevelSettings(max_level_tilt=8.0)).applied
    assert not measure_tilt(points, settings=LevelSettings(level_scan=False)).applied
