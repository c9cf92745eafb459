"""trace_footprint: the rays of one station close a far, sparsely seen ceiling, but not across a wall."""
import numpy as np

from scan2bim.walls.clean_storey import clean_storey
from scan2bim.walls.plan_raster import grid_over
from scan2bim.walls.trace_footprint import trace_footprint


def _ceiling_rings(sensor, x0, x1, y0, y1, height, step_degrees):
    """Where a scanner at ``sensor`` hits a ceiling ``height`` above it inside the box, every ``step_degrees``."""
    az = np.radians(np.arange(0.25, 360, step_degrees))
    el = np.radians(np.arange(step_degrees, 89, step_degrees))
    r = height / np.tan(el)
    x = sensor[0] + np.outer(r, np.cos(az)).ravel()
    y = sensor[1] + np.outer(r, np.sin(az)).ravel()
    inside = (x > x0) & (x < x1) & (y > y0) & (y < y1)
    return np.c_[x[inside], y[inside]]


def test_a_far_end_of_a_long_room_seen_as_sparse_rings_is_inside():
    room = _ceiling_rings((0.0, 0.0), -2.5, 8.0, -1.5, 3.0, 1.6, 0.5)
    grid = grid_over((-3.0, -2.0), (9.0, 4.0), 0.1)
    seen = trace_footprint(room, np.array([[0.0, 0.0, 0.0]]), grid)
    cx = grid.x0 + (np.arange(grid.shape[0]) + 0.5) * grid.cell
    cy = grid.y0 + (np.arange(grid.shape[1]) + 0.5) * grid.cell
    inner = ((cx[:, None] > -2.3) & (cx[:, None] < 7.7)) & ((cy[None, :] > -1.3) & (cy[None, :] < 2.8))
    assert seen[inner].mean() > 0.97                  # the far end, 7.7 m away, is closed too
    outside = (cx[:, None] > 8.2) | (cy[None, :] < -1.7) | (cy[None, :] > 3.2) | (cx[:, None] < -2.7)
    assert not seen[outside].any()


def test_a_ceiling_seen_beyond_a_wall_and_its_lintel_shadow_is_not_joined():
    room = _ceiling_rings((0.0, 0.0), -3.0, 3.0, -3.0, 3.0, 1.6, 0.5)
    beyond = _ceiling_rings((0.0, 0.0), 5.5, 9.0, -1.0, 1.0, 1.6, 0.5)     # seen through a door, 2.5 m of shadow
    grid = grid_over((-4.0, -4.0), (10.0, 4.0), 0.1)
    seen = trace_footprint(np.r_[room, beyond], np.array([[0.0, 0.0, 0.0]]), grid)
    cx = grid.x0 + (np.arange(grid.shape[0]) + 0.5) * grid.cell
    assert seen[cx > 5.0].sum() == 0 and seen[(cx > -2.5) & (cx < 2.5)].mean() > 0.7


def test_without_sensors_the_footprint_is_the_ceiling_points_alone():
    grid = grid_over((0.0, 0.0), (5.0, 5.0), 0.1)
    assert not trace_footprint(np.array([[1.0, 1.0]]), None, grid).any()
    assert not trace_footprint(np.array([[1.0, 1.0]]), np.full((2, 3), np.nan), grid).any()


def test_clean_storey_keeps_the_far_wall_of_a_sparse_room_when_the_sensor_is_known():
    rng = np.random.default_rng(4)
    ceiling = _ceiling_rings((0.0, 0.0), -2.5, 8.0, -1.5, 3.0, 1.6, 1.0)     # rings 0.7 m apart at 8 m
    ceiling = np.c_[ceiling, np.full(len(ceiling), 1.6)]
    floor = np.c_[rng.uniform(-2.5, 1.0, 4000), rng.uniform(-1.5, 3.0, 4000), np.full(4000, -1.3)]
    far_wall = np.c_[np.full(3000, 8.0), rng.uniform(-1.5, 3.0, 3000), rng.uniform(-1.2, 1.5, 3000)]
    points = np.r_[ceiling, floor, far_wall]
    without = clean_storey(points, -1.3, 1.6)
    with_rays = clean_storey(points, -1.3, 1.6, sensors=np.zeros((1, 3)))
    assert not (without.columns.xy[:, 0] > 7.5).any()      # the sparse far ceiling alone does not reach it
    assert (with_rays.columns.xy[:, 0] > 7.5).sum() > 20


def test_a_room_seen_only_through_an_opening_is_left_out_when_the_sensor_is_known():
    from dataclasses import replace

    from scan2bim.walls.settings import WallSettings
    rng = np.random.default_rng(5)

    def room(x0, x1):
        ceiling = np.c_[rng.uniform(x0, x1, 6000), rng.uniform(0, 4, 6000), np.full(6000, 2.7)]
        walls = np.c_[np.r_[np.full(1500, x0), np.full(1500, x1)], rng.uniform(0, 4, 3000), rng.uniform(0.1, 2.6, 3000)]
        return np.r_[ceiling, walls]
    points = np.r_[room(0.0, 5.0), room(6.5, 11.0)]
    sensor = np.array([[2.5, 2.0, 1.5]])
    kept = clean_storey(points, 0.0, 2.7, sensors=sensor)
    assert kept.columns.xy[:, 0].max() < 5.5
    both = clean_storey(points, 0.0, 2.7, sensors=sensor, settings=replace(WallSettings(), footprint_stations=False))
    assert both.columns.xy[:, 0].max() > 10.5
    assert clean_storey(points, 0.0, 2.7).columns.xy[:, 0].max() > 10.5      # no sensor known: every room
