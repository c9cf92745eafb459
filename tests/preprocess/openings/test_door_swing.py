"""door_swing: where an open leaf stands, and where its foot meets the wall's face."""
import numpy as np
import pytest

from scan2bim.handoff.model import Swing, Wall
from scan2bim.openings.door_swing import leaf_foot
from scan2bim.openings.project_to_wall import WallPoints, wall_frame
from scan2bim.openings.settings import OpeningSettings

FRAME = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (5.0, 0.0), 0.2, 2.5), floor=0.0)
SWING = Swing("end", "right")
SETTINGS = OpeningSettings()


def _leaf(hinge, depths, turn=0.0, seed=5):
    """Points on an open leaf hinged at ``hinge`` m along the wall, seen at ``depths`` (m in front of the right
    face), turning ``turn`` m along the wall per m out from it."""
    rng = np.random.default_rng(seed)
    depth, v = np.meshgrid(np.asarray(depths, float), np.arange(0.25, 1.75, 0.02))
    depth = depth.ravel() + rng.normal(0.0, 0.002, depth.size)
    u = hinge + turn * depth + rng.normal(0.0, 0.002, depth.size)
    return u, -(0.1 + depth), v.ravel()


def _points(*parts):
    u, n, v = (np.concatenate(x) for x in zip(*parts))
    return WallPoints(u, n, v, np.arange(u.size))


def test_a_leaf_seen_only_at_its_two_ends_still_shows_where_its_foot_stands():
    # nonmanhattan 12's entrance door: the leaf stands 7 degrees past square, seen near the wall and at its
    # free end only
    near = _points(_leaf(3.0, np.r_[np.arange(0.04, 0.09, 0.01), np.arange(0.7, 0.86, 0.01)], turn=0.12))
    assert leaf_foot(near, FRAME, SWING, (2.88, 3.12), 1.0, settings=SETTINGS) == pytest.approx(3.0, abs=0.005)


def test_a_cabinet_front_across_the_leaf_does_not_pull_its_foot_along_the_wall():
    # apartment 6: a cabinet's front 0.5 m out from the face, parallel to it, crosses the leaf's box
    rng = np.random.default_rng(6)
    u, v = np.meshgrid(np.arange(2.3, 3.3, 0.01), np.arange(0.25, 0.9, 0.02))
    cabinet = (u.ravel(), np.full(u.size, -0.6) + rng.normal(0.0, 0.002, u.size), v.ravel())
    near = _points(_leaf(3.0, np.arange(0.55, 0.8, 0.01)), cabinet)
    assert leaf_foot(near, FRAME, SWING, (2.88, 3.12), 1.0, settings=SETTINGS) == pytest.approx(3.0, abs=0.005)


def test_a_leaf_seen_only_at_its_edge_near_the_face_gives_no_foot():
    near = _points(_leaf(3.0, np.arange(0.04, 0.12, 0.01)))
    assert leaf_foot(near, FRAME, SWING, (2.88, 3.12), 1.0, settings=SETTINGS) is None
