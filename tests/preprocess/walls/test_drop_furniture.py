"""drop_furniture: the cabinet is dropped, the walls stay."""
import numpy as np

from scan2bim.walls.clean_storey import clean_storey
from scan2bim.walls.drop_furniture import drop_furniture
from scan2bim.walls.find_wall_planes import Face, find_wall_planes

from tests.preprocess.walls.simulated_nonmanhattan import nonmanhattan_scores


def test_the_cabinet_in_front_of_the_north_wall_is_dropped(storey_points):
    clean = clean_storey(storey_points, 0.0, 2.7)
    faces = find_wall_planes(clean.columns, ceiling=2.7).faces
    cabinet = [f for f in faces if abs(np.sin(f.angle)) > 0.9 and abs(f.offset - 4.5) < 0.05]
    assert cabinet, "the cabinet front is a vertical face"
    kept = drop_furniture(faces, floor=0.0, floor_seen=clean.floor_seen, free=clean.ceiling_seen)
    assert not any(abs(np.sin(f.angle)) > 0.9 and abs(f.offset - 4.5) < 0.05 for f in kept)
    assert any(abs(np.sin(f.angle)) > 0.9 and abs(f.offset - 5.0) < 0.02 for f in kept)


def test_a_tall_face_standing_free_with_floor_on_both_sides_is_a_wall_that_stops_short():
    from scan2bim.walls.plan_raster import Raster
    floor_seen = Raster(-5.0, -5.0, 0.05, np.ones((200, 200), dtype=bool))
    partition = Face(0, 0.0, 2.0, 0.0, 3.0, 0.0, 1.5, 0.05, 1.0, 150)
    bookcase = Face(0, 0.0, 2.0, 0.0, 3.0, 0.0, 1.5, 0.05, 1.0, 150)
    floor_hidden = Raster(-5.0, -5.0, 0.05, np.ones((200, 200), dtype=bool))
    floor_hidden.values[142:146, :] = False          # x = 2.1 .. 2.3: nothing seen behind the bookcase
    assert drop_furniture([partition], floor=0.0, floor_seen=floor_seen) == (partition,)
    assert drop_furniture([bookcase], floor=0.0, floor_seen=floor_hidden) == ()


def test_no_faces_give_none():
    assert drop_furniture((), floor=0.0) == ()


def test_a_beam_under_the_ceiling_is_no_wall_but_a_wall_seen_above_a_wardrobe_is():
    beam = Face(0, 0.0, 1.0, 0.0, 3.0, 1.0, 2.65, 2.35, 1.0, 60)          # 30 cm deep, reaches the ceiling
    above_wardrobe = Face(0, 0.0, 4.0, 0.0, 3.0, 1.0, 2.65, 2.0, 1.0, 80)  # only its top 65 cm seen
    assert drop_furniture([beam, above_wardrobe], floor=0.0) == (above_wardrobe,)


def test_a_cabinet_in_front_of_a_wall_it_hid_below_its_top_is_not_that_wall_s_far_face():
    # nonmanhattan seed 5: a 1.4 m cabinet 0.53 m in front of a wall, where little ceiling was seen between them,
    # was taken as the far face of a 0.53 m wall; the wall's own columns there began at the cabinet's top
    truth, handoff, scores = nonmanhattan_scores(5)
    assert len(handoff.walls) == len(truth.walls)
    assert scores.walls.correctness >= 0.99
