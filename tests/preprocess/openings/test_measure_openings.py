"""Measuring an opening: around its hole on a dense scan, around its rays on a sparse one."""
import numpy as np

from scan2bim.handoff.model import Wall
from scan2bim.openings.find_holes import THROUGH, Hole
from scan2bim.openings.measure_openings import measure_opening
from scan2bim.openings.project_to_wall import WallPoints, wall_frame
from scan2bim.openings.settings import OpeningSettings
from scan2bim.openings.trace_rays import WallRays

FRAME = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (5.0, 0.0), 0.2, 2.5), floor=0.0)


def _window_beside_a_cupboard(rng):
    """A window at 1.0-1.8 m, 1.0-2.0 m high, the rays through it, and no face beside it from 1.8 m to 3.0 m
    (a cupboard hid it): the hole ran on to 3.0 m."""
    u, v = np.meshgrid(np.arange(0.02, 5.0, 0.04), np.arange(0.02, 2.5, 0.04))
    u, v = u.ravel(), v.ravel()
    keep = ~(((u > 1.0) & (u < 1.8) & (v > 1.0) & (v < 2.0)) | ((u > 1.8) & (u < 3.0) & (v < 2.2)))
    near = WallPoints(u[keep], np.full(keep.sum(), 0.1), v[keep], np.zeros(keep.sum(), int))
    ru, rv = rng.uniform(1.02, 1.78, 80), rng.uniform(1.02, 1.98, 80)
    hole = Hole(THROUGH, 1.0, 3.0, 1.0, 2.0, 80, 0.4, seed=(1.0, 1.8, 1.0, 2.0))
    return near, hole, WallRays(ru, rv, np.zeros(0), np.zeros(0))


def test_a_sparse_scans_opening_ends_where_its_rays_end_when_no_face_is_seen_beside_it():
    near, hole, rays = _window_beside_a_cupboard(np.random.default_rng(5))
    m = measure_opening(near, FRAME, hole, rays, settings=OpeningSettings(edges_from="rays"))
    assert abs(m.u0 - 1.0) <= 0.05 and abs(m.u1 - 1.8) <= 0.05


def test_a_dense_scans_opening_keeps_the_holes_edge_there():
    near, hole, rays = _window_beside_a_cupboard(np.random.default_rng(5))
    m = measure_opening(near, FRAME, hole, rays, settings=OpeningSettings())
    assert abs(m.u0 - 1.0) <= 0.05 and m.u1 >= 2.9
