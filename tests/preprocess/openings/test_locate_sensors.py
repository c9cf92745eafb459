"""Where each station's sensor stood on a storey: known poses kept, unknown ones estimated for its own stations."""
import numpy as np

from scan2bim.openings.locate_sensors import locate_stations, storey_rows
from scan2bim.openings.settings import OpeningSettings

SETTINGS = OpeningSettings()


def _room(rng, sensor, count=20000):
    """A station's points on a 6 x 5 x 2.5 m room's floor, ceiling and walls around ``sensor``."""
    pts = rng.uniform([0.0, 0.0, 0.0], [6.0, 5.0, 2.5], size=(count, 3))
    side = rng.integers(0, 6, count)
    pts[side == 0, 2], pts[side == 1, 2] = 0.0, 2.5
    pts[side == 2, 0], pts[side == 3, 0] = 0.0, 6.0
    pts[side == 4, 1], pts[side == 5, 1] = 0.0, 5.0
    # a scanner's points crowd on the ceiling right above it
    above = sensor + np.column_stack([rng.normal(0, 0.3, count // 4), rng.normal(0, 0.3, count // 4),
                                      np.full(count // 4, 2.5 - sensor[2])])
    return np.vstack([pts, above])


def test_known_sensors_are_kept_and_a_station_of_another_storey_is_not_estimated():
    rng = np.random.default_rng(4)
    here_sensor = np.array([2.0, 3.0, 1.4])
    points = np.vstack([_room(rng, here_sensor), _room(rng, np.array([4.0, 1.5, 1.6]))])
    station = np.repeat([0, 1], len(points) // 2).astype(np.int32)
    sensors = np.array([here_sensor, [np.nan] * 3])
    located = locate_stations(points, -0.1, 2.6, station=station, sensors=sensors, floor=0.0, settings=SETTINGS,
                              here=np.array([True, False]))
    assert np.array_equal(located.sensors[0], here_sensor)
    assert np.isnan(located.sensors[1]).all() and len(located.estimated) == 0


def test_an_unknown_sensor_on_the_storey_is_estimated_above_its_densest_ceiling_points():
    rng = np.random.default_rng(5)
    sensor = np.array([4.0, 1.5, 1.6])
    points = _room(rng, sensor)
    located = locate_stations(points, -0.1, 2.6, station=np.zeros(len(points), dtype=np.int32), sensors=None,
                              floor=0.0, settings=SETTINGS)
    assert located.estimated.tolist() == [0]
    assert np.hypot(*(located.sensors[0, :2] - sensor[:2])) < 0.1


def test_storey_rows_leave_out_the_slabs_and_whatever_lies_outside_the_storey():
    z = np.array([-1.0, 0.0, 0.02, 1.0, 2.0, 2.49, 2.5, 3.5])
    points = np.column_stack([np.zeros_like(z), np.zeros_like(z), z])
    assert storey_rows(points, -0.05, 2.55, slabs=(0.0, 2.5), band=0.05).tolist() == [3, 4]
    assert storey_rows(points, -5.0, 5.0) is None       # every row: no index needed
