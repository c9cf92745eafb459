"""Holes in a wall's faces: a hole grows over cells hidden from some stations where another looked through."""
import numpy as np

from scan2bim.handoff.model import Wall
from scan2bim.openings.find_holes import find_holes
from scan2bim.openings.project_to_wall import WallPoints, wall_frame
from scan2bim.openings.settings import OpeningSettings
from scan2bim.openings.trace_rays import WallRays

FRAME = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (5.0, 0.0), 0.2, 2.5), floor=0.0)
HOLE = (1.2, 2.4, 0.9, 2.1)


def _inside(u, v, box):
    return (u > box[0]) & (u < box[1]) & (v > box[2]) & (v < box[3])


def _wall_with_a_window(rng):
    """The face points around HOLE; rays through its right third; a far station's shadow over its left half."""
    u, v = np.meshgrid(np.arange(0.01, 5.0, 0.02), np.arange(0.01, 2.5, 0.02))
    u, v = u.ravel(), v.ravel()
    face = ~_inside(u, v, HOLE)
    near = WallPoints(u[face], np.full(face.sum(), 0.1), v[face], np.zeros(face.sum(), int))
    through_u, through_v = rng.uniform(2.0, 2.38, 60), rng.uniform(0.92, 1.4, 60)
    shadow = _inside(u, v, (1.1, 1.9, 0.8, 2.2))
    # the near station's rays at the wall: everything it hit, but nothing where it looked out through the window
    looked = ~_inside(u, v, HOLE) | _inside(u, v, (2.0, 2.38, 0.92, 1.4))
    return near, through_u, through_v, u[shadow], v[shadow], (u[looked], v[looked])


def test_a_far_stations_shadow_stops_a_hole_where_no_station_looked_through():
    near, tu, tv, su, sv, _ = _wall_with_a_window(np.random.default_rng(3))
    (hole,) = find_holes(near, WallRays(tu, tv, su, sv), FRAME, settings=OpeningSettings())
    assert hole.u0 >= 1.8           # the shadowed left half is not part of it: nothing says it is open


def test_a_far_stations_shadow_does_not_stop_a_hole_where_a_near_station_looked_out_through_it():
    near, tu, tv, su, sv, view = _wall_with_a_window(np.random.default_rng(3))
    (hole,) = find_holes(near, WallRays(tu, tv, su, sv, views=(view,)), FRAME, settings=OpeningSettings())
    assert abs(hole.u0 - HOLE[0]) <= 0.05 and abs(hole.u1 - HOLE[1]) <= 0.05
    assert abs(hole.v0 - HOLE[2]) <= 0.05 and abs(hole.v1 - HOLE[3]) <= 0.05
