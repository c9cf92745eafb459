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


def _doorway_beside_a_niche(rng, niche_depth):
    """A doorway at 1.0-2.0 m with rays through it and, right beside it, a 1.2 m wide panel recessed
    ``niche_depth`` behind the face from 0.6 m up, a sofa's shadow under it."""
    u, v = np.meshgrid(np.arange(0.01, 5.0, 0.02), np.arange(0.01, 2.5, 0.02))
    u, v = u.ravel(), v.ravel()
    door, niche = _inside(u, v, (1.0, 2.0, -1.0, 2.1)), _inside(u, v, (2.0, 3.2, 0.6, 2.3))
    under = _inside(u, v, (2.0, 3.2, -1.0, 0.6))
    keep = ~door & ~under
    n = np.where(niche, 0.1 - niche_depth, 0.1)[keep]
    near = WallPoints(u[keep], n, v[keep], np.zeros(keep.sum(), int))
    tu, tv = rng.uniform(1.02, 1.98, 200), rng.uniform(0.05, 2.05, 200)
    return near, WallRays(tu, tv, u[under], v[under])


def test_a_doorway_does_not_grow_into_a_recessed_panel_beside_it():
    near, rays = _doorway_beside_a_niche(np.random.default_rng(4), 0.15)
    (hole,) = find_holes(near, rays, FRAME, settings=OpeningSettings())
    assert abs(hole.u0 - 1.0) <= 0.05 and hole.u1 <= 2.0 + OpeningSettings().seed_gap + 0.05


def test_without_the_niche_rule_the_doorway_runs_on_into_the_recessed_panel():
    near, rays = _doorway_beside_a_niche(np.random.default_rng(4), 0.15)
    (hole,) = find_holes(near, rays, FRAME, settings=OpeningSettings(min_niche=0.0))
    assert hole.u1 >= 3.0
