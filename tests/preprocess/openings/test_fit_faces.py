"""fit_faces: the frame moves, resizes and turns onto the faces its points show."""
import numpy as np
import pytest

from scan2bim.handoff.model import Wall
from scan2bim.openings.fit_faces import fit_faces
from scan2bim.openings.project_to_wall import WallPoints, wall_frame
from scan2bim.openings.settings import OpeningSettings

FRAME = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (6.0, 0.0), 0.2, 2.5), floor=0.0)


def _faces(left_turn, right_turn, seed=3):
    """Both faces of a 6 m wall, 0.2 m thick, each turning ``*_turn`` (m per m) about the wall's middle."""
    rng = np.random.default_rng(seed)
    u = rng.uniform(0.0, 6.0, 40000)
    side = np.where(np.arange(u.size) % 2 == 0, 1.0, -1.0)
    turn = np.where(side > 0, left_turn, right_turn)
    n = side * 0.1 + turn * (u - 3.0) + rng.normal(0.0, 0.002, u.size)
    return WallPoints(u, n, rng.uniform(0.0, 2.5, u.size), np.arange(u.size))


def test_faces_turning_alike_a_fraction_of_a_degree_off_the_centre_line_turn_the_frame():
    turn = np.tan(np.radians(0.5))
    fitted = fit_faces(_faces(turn, turn), FRAME, settings=OpeningSettings())
    assert fitted.tilt == pytest.approx(turn, abs=0.0005) and fitted.half == pytest.approx(0.1, abs=0.002)


def test_faces_along_the_centre_line_or_turning_apart_leave_it_straight():
    assert fit_faces(_faces(0.0, 0.0), FRAME, settings=OpeningSettings()).tilt == 0.0
    turn = np.tan(np.radians(0.5))
    assert fit_faces(_faces(turn, -turn), FRAME, settings=OpeningSettings()).tilt == 0.0
