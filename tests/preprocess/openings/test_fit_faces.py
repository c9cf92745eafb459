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


def test_faces_turning_as_far_as_walls_sharing_a_direction_may_lie_off_it_turn_the_frame():
    # nonmanhattan 7: a partition drawn along a direction 1.8 degrees off its faces (direction_separation);
    # left straight, its closed door's leaf lay outside the recess band at one end and was missed
    turn = np.tan(np.radians(1.8))
    fitted = fit_faces(_faces(turn, turn), FRAME, settings=OpeningSettings())
    assert fitted.tilt == pytest.approx(turn, abs=0.0005) and fitted.half == pytest.approx(0.1, abs=0.002)


def test_faces_along_the_centre_line_or_turning_apart_leave_it_straight():
    assert fit_faces(_faces(0.0, 0.0), FRAME, settings=OpeningSettings()).tilt == 0.0
    turn = np.tan(np.radians(0.5))
    assert fit_faces(_faces(turn, -turn), FRAME, settings=OpeningSettings()).tilt == 0.0


def _one_face(length, turn, seed=4):
    """The inside face only (an exterior wall scanned from inside) of a wall ``length`` m long, 0.3 m thick,
    drawn ``turn`` (m per m) off its face about its middle."""
    rng = np.random.default_rng(seed)
    u = rng.uniform(0.0, length, 30000)
    n = 0.15 + turn * (u - length / 2.0) + rng.normal(0.0, 0.002, u.size)
    frame = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (length, 0.0), 0.3, 2.5), floor=0.0)
    return WallPoints(u, n, rng.uniform(0.0, 2.5, u.size), np.arange(u.size)), frame


def test_a_lone_face_that_would_leave_its_band_at_the_walls_ends_turns_the_frame():
    # an 8 m exterior wall drawn along a direction shared with a wall 1.7 degrees off: its face runs 0.54
    # degrees off it, 3.8 cm out of line at its ends, past the band a face's points are taken from
    turn = np.tan(np.radians(0.54))
    near, frame = _one_face(8.0, turn)
    fitted = fit_faces(near, frame, settings=OpeningSettings())
    assert fitted.tilt == pytest.approx(turn, abs=0.0005) and fitted.half == pytest.approx(0.15, abs=0.003)


def test_a_lone_face_too_far_off_for_any_flat_band_to_hold_half_of_it_still_turns_the_frame():
    # nonmanhattan 13: an 8.6 m exterior wall whose face runs 0.66 degrees off it, 5 cm out of line at its
    # ends; no band 4 cm wide across the wall holds half its length, yet its line is plain
    turn = np.tan(np.radians(0.66))
    near, frame = _one_face(8.6, turn)
    fitted = fit_faces(near, frame, settings=OpeningSettings())
    assert fitted.tilt == pytest.approx(turn, abs=0.0005) and fitted.half == pytest.approx(0.15, abs=0.003)


def test_a_lone_face_staying_within_its_band_leaves_the_frame_straight():
    near, frame = _one_face(2.0, np.tan(np.radians(0.54)))       # 0.9 cm out at its ends
    assert fit_faces(near, frame, settings=OpeningSettings()).tilt == 0.0
