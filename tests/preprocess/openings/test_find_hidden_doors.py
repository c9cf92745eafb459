"""Open doors whose own leaf hides the doorway from the only station, on a small synthetic wall."""
import numpy as np

from scan2bim.levels.detect_levels import Storey
from scan2bim.openings.detect_openings import detect_openings
from scan2bim.openings.settings import OpeningSettings

from tests.preprocess.openings.synthetic_walls import HALF, STEP, box_points, face_grid, host_wall, rays_through

STOREY = Storey("Level 0", 0.0, 2.5)
SETTINGS = OpeningSettings()
DOOR = (2.0, 2.9, 0.0, 2.1)
# the station stands on the hinge's wall side: the leaf (hinged at u = 2.0, square to the wall) hides the doorway
SENSOR = np.array([1.0, 2.0, 1.5])


def _leaf(hinge, face_u, *, rng, width=0.88, top=2.09):
    """Points of the leaf's face at ``face_u``, from the wall face out to ``width`` in front, floor to ``top``."""
    n, v = np.meshgrid(np.arange(HALF + 0.01, HALF + width, STEP), np.arange(0.005, top, STEP))
    return np.column_stack([np.full(n.size, face_u) + rng.normal(0, 0.002, n.size), n.ravel(), v.ravel()])


def _detect(parts):
    points = np.vstack(parts)
    return detect_openings(points, [host_wall()], STOREY, station=np.zeros(len(points), dtype=np.int32),
                           sensors=SENSOR[None, :], settings=SETTINGS)


def test_a_doorway_hidden_by_its_open_leaf_is_an_open_door_with_its_swing():
    rng = np.random.default_rng(21)
    # seen from the wall's side, the leaf's face stands one leaf thickness short of the jamb
    face = face_grid(1, [DOOR], rng=rng)
    windows, doors = _detect([face, _leaf(2.0, 2.0 - SETTINGS.leaf_thickness, rng=rng)])
    assert windows == ()
    (d,) = doors
    assert d.state == "open" and d.sill == 0.0
    assert d.swing.hinge == "start" and d.swing.side == "left"
    assert abs(d.width - 0.9) <= 0.03 and abs(d.height - 2.1) <= 0.03


def test_a_bookcase_side_beside_a_shadow_is_not_a_door():
    rng = np.random.default_rng(22)
    # a tall bookcase against the wall: its side panel looks like a leaf, its shelves stand in front of the hole
    face = face_grid(1, [DOOR], rng=rng)
    shelves = np.vstack([box_points(2.0, 2.9, HALF + 0.05, HALF + 0.35, z, z + 0.02) for z in (0.4, 0.8, 1.2, 1.6)])
    front = box_points(2.0, 2.9, HALF + 0.3, HALF + 0.35, 0.0, 2.09)
    assert tuple(_detect([face, _leaf(2.0, 1.98, rng=rng, width=0.35), shelves, front])) == ((), ())


def test_a_plain_board_leaning_nowhere_near_the_wall_is_not_a_leaf():
    rng = np.random.default_rng(23)
    face = face_grid(1, [DOOR], rng=rng)
    board = _leaf(2.0, 1.96, rng=rng)
    board[:, 1] += 0.4                          # it does not touch the wall: no hinge
    assert tuple(_detect([face, board])) == ((), ())


def test_a_window_whose_sill_is_low_but_which_reaches_a_doors_height_is_not_reported():
    rng = np.random.default_rng(24)
    hole = (2.0, 2.9, 0.17, 2.1)                # a doorway whose foot is hidden, seen as a window
    sensor = np.array([2.5, 2.0, 1.5])
    points = np.vstack([face_grid(1, [hole], rng=rng), rays_through(hole, sensor, rng=rng)])
    found = detect_openings(points, [host_wall()], STOREY, station=np.zeros(len(points), dtype=np.int32),
                            sensors=sensor[None, :], settings=SETTINGS)
    assert found.windows == ()


def test_a_door_whose_far_jamb_is_unseen_is_as_wide_as_its_leaf_from_the_jamb_the_leaf_is_hinged_on():
    rng = np.random.default_rng(25)
    # seen from the wall's side, past the leaf: a cupboard hides the face beyond the far jamb
    face = face_grid(1, [DOOR], rng=rng, hidden=[(2.9, 3.6, 0.0, 2.5)])
    _windows, (d,) = _detect([face, _leaf(2.0, 2.0 - SETTINGS.leaf_thickness, rng=rng, width=0.9)])
    assert "end" in d.unseen_edges
    assert abs(d.width - 0.9) <= 0.02


def test_a_face_resuming_well_above_the_leaf_is_its_shadow_so_the_head_is_the_leaf_s_top_and_unseen():
    rng = np.random.default_rng(26)
    # over the leaf's top (2.09 m) the station saw the wall above the door only from 2.16 m up
    face = face_grid(1, [DOOR], rng=rng, hidden=[(2.0, 2.9, 2.1, 2.16)])
    _windows, (d,) = _detect([face, _leaf(2.0, 2.0 - SETTINGS.leaf_thickness, rng=rng)])
    assert "head" in d.unseen_edges
    assert abs(d.height - 2.09) <= 0.02
