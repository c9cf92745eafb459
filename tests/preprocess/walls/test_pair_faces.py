"""pair_faces: widths measured between faces, exterior walls from reveals or assumed."""
import numpy as np
import pytest

from scan2bim.walls.clean_storey import clean_storey
from scan2bim.walls.drop_furniture import drop_furniture
from scan2bim.walls.find_wall_planes import find_wall_planes
from scan2bim.walls.pair_faces import pair_faces
from scan2bim.walls.settings import WallSettings


def _lines(points, settings=WallSettings()):
    clean = clean_storey(points, 0.0, 2.7, settings=settings)
    faces = find_wall_planes(clean.columns, ceiling=2.7, settings=settings).faces
    kept = drop_furniture(faces, floor=0.0, floor_seen=clean.floor_seen, free=clean.ceiling_seen, settings=settings)
    return pair_faces(kept, clean.free, clean.interior, columns=clean.columns, ceiling_seen=clean.ceiling_seen,
                      settings=settings)


def test_the_partition_is_measured_between_its_two_faces(storey_points):
    partition = [w for w in _lines(storey_points) if not w.exterior]
    assert len(partition) == 1
    assert partition[0].width == pytest.approx(0.12, abs=0.005) and not partition[0].width_assumed
    assert partition[0].offset == pytest.approx(4.0, abs=0.005)


def test_an_exterior_wall_seen_from_inside_gets_the_assumed_thickness_outside_its_face(storey_points):
    east = [w for w in _lines(storey_points) if w.exterior and abs(np.cos(w.angle)) > 0.9 and w.offset * np.cos(w.angle) > 6]
    assert east and all(w.width_assumed and w.width == 0.30 for w in east)
    assert abs(east[0].offset) == pytest.approx(8.15, abs=0.005)     # the centre-line lies outside the inner face


def test_the_window_reveals_give_the_exterior_wall_its_depth(storey_points):
    south = [w for w in _lines(storey_points) if w.exterior and abs(np.sin(w.angle)) > 0.9 and w.offset * np.sin(w.angle) < 1]
    assert len(south) == 1 and not south[0].width_assumed
    assert south[0].width == pytest.approx(0.30, abs=0.015)


def test_the_exterior_thickness_setting_is_used_when_nothing_shows_the_depth():
    from scan2bim.walls.find_wall_planes import Face
    from scan2bim.walls.plan_raster import Raster
    inside = Raster(0.0, 0.0, 0.1, np.zeros((100, 100), dtype=bool))
    inside.values[:50, :] = True                     # the building lies at x < 5
    free = Raster(0.0, 0.0, 0.05, np.zeros((200, 200), dtype=bool))
    free.values[:99, :] = True
    face = Face(0, 0.0, 5.0, 1.0, 4.0, 1.0, 2.6, 0.05, 1.0, 150)
    (wall,) = pair_faces([face], free, inside, settings=WallSettings(exterior_thickness=0.45))
    assert wall.exterior and wall.width_assumed and wall.width == 0.45 and wall.offset == pytest.approx(5.225)


def test_no_faces_give_no_walls():
    from scan2bim.walls.plan_raster import Raster
    r = Raster(0.0, 0.0, 0.1, np.zeros((2, 2), dtype=bool))
    assert pair_faces([], r, r) == []


@pytest.mark.parametrize("angle", [0.0, 52.0])
def test_a_thin_partition_at_an_angle_to_the_raster_is_measured_between_its_faces(angle):
    from .conftest import make_storey, turn
    points = make_storey(angle=angle, partition=0.085, cabinet=False, window=False)
    partition = [w for w in _lines(points) if not w.exterior]
    assert len(partition) == 1 and not partition[0].width_assumed
    assert partition[0].width == pytest.approx(0.085, abs=0.005)
    centre = turn([[4.0, 2.5]], angle)[0]
    assert abs(centre @ partition[0].normal - partition[0].offset) < 0.01


def test_a_cabinet_front_against_an_exterior_wall_is_not_its_other_face():
    from scan2bim.walls.find_wall_planes import Face
    from scan2bim.walls.plan_raster import Raster
    inside = Raster(0.0, 0.0, 0.1, np.zeros((100, 100), dtype=bool))
    inside.values[:50, :] = True                     # the building lies at x < 5
    ceiling = Raster(0.0, 0.0, 0.05, np.zeros((200, 200), dtype=bool))   # the ceiling above the cabinet unseen
    wall = Face(0, 0.0, 5.0, 1.0, 4.0, 1.0, 2.6, 0.05, 1.0, 150)
    cabinet = Face(0, 0.0, 4.55, 1.5, 3.0, 0.0, 1.7, 0.05, 1.0, 75)      # stops 0.9 m under the ceiling
    free = Raster(0.0, 0.0, 0.05, np.zeros((200, 200), dtype=bool))
    free.values[:98, :] = True                       # the floor is seen in the room up to the wall ...
    free.values[91:98, 30:60] = False                # ... but not under the cabinet
    walls = pair_faces([cabinet, wall], free, inside, ceiling_seen=ceiling)
    assert len(walls) == 1
    assert walls[0].exterior and walls[0].width_assumed and walls[0].offset == pytest.approx(5.15)


def test_the_far_face_of_an_inside_wall_seen_through_a_door_still_pairs():
    from scan2bim.walls.find_wall_planes import Face
    from scan2bim.walls.plan_raster import Raster
    inside = Raster(0.0, 0.0, 0.1, np.ones((100, 100), dtype=bool))
    ceiling = Raster(0.0, 0.0, 0.05, np.zeros((200, 200), dtype=bool))
    near = Face(0, 0.0, 4.0, 1.0, 4.0, 1.0, 2.6, 0.05, 1.0, 150)
    far = Face(0, 0.0, 4.12, 1.5, 3.0, 0.0, 2.1, 0.05, 1.0, 75)
    (wall,) = pair_faces([near, far], ceiling, inside, ceiling_seen=ceiling)
    assert not wall.width_assumed and wall.width == pytest.approx(0.12)


def _leaf_case():
    from scan2bim.walls.find_wall_planes import Face
    from scan2bim.walls.plan_raster import Raster
    inside = Raster(0.0, 0.0, 0.1, np.ones((150, 150), dtype=bool))
    ceiling = Raster(0.0, 0.0, 0.05, np.zeros((300, 300), dtype=bool))
    room_a = Face(0, 0.0, 4.0, 0.0, 3.0, 1.0, 2.6, 0.05, 1.0, 150)        # one room's face, x = 4.0
    leaf = Face(0, 0.0, 4.07, 4.0, 4.9, 0.0, 2.1, 0.05, 1.0, 45)          # a closed door 7 cm into the wall
    back = Face(0, 0.0, 4.22, 0.0, 8.0, 1.0, 2.6, 0.05, 1.0, 400)         # the other side, x = 4.22
    return [room_a, leaf, back], ceiling, inside


def test_a_closed_door_leaf_recessed_behind_the_face_does_not_thin_the_wall():
    faces, ceiling, inside = _leaf_case()
    walls = pair_faces(faces, ceiling, inside, ceiling_seen=ceiling)
    assert walls and all(w.width == pytest.approx(0.22) for w in walls)


def test_a_short_face_with_no_coplanar_face_beside_it_is_still_a_face():
    faces, ceiling, inside = _leaf_case()
    (wall,) = pair_faces(faces[1:], ceiling, inside, ceiling_seen=ceiling)
    assert wall.width == pytest.approx(0.15)


@pytest.mark.parametrize("front, is_wall", [(4.65, False), (4.3, False), (3.0, True)])
def test_a_bookcase_to_the_ceiling_before_an_outer_wall_is_no_wall_but_a_partition_further_in_is(front, is_wall):
    from scan2bim.walls.find_wall_planes import Face
    from scan2bim.walls.plan_raster import Raster
    inside = Raster(0.0, 0.0, 0.1, np.zeros((100, 100), dtype=bool))
    inside.values[:50, :] = True                     # the building lies at x < 5
    free = Raster(0.0, 0.0, 0.05, np.zeros((200, 200), dtype=bool))
    free.values[:98, :] = True                       # the ceiling is seen above the bookcase, up to the wall
    wall = Face(0, 0.0, 5.0, 0.0, 5.0, 1.0, 2.6, 0.05, 1.0, 250)
    tall = Face(0, 0.0, front, 1.0, 2.5, 1.0, 2.6, 0.05, 1.0, 75)      # reaches the ceiling, seen from one side
    walls = pair_faces([tall, wall], free, inside, ceiling_seen=free)
    assert [w.exterior for w in walls] == ([False, True] if is_wall else [True])


def test_things_seen_through_an_opening_beyond_the_reveals_do_not_deepen_the_wall():
    from scan2bim.walls.clean_storey import Columns
    from scan2bim.walls.find_wall_planes import Face
    from scan2bim.walls.pair_faces import reveal_depth
    rng = np.random.default_rng(6)
    face = Face(0, 0.0, 5.0, 0.0, 4.0, 1.0, 2.6, 0.05, 1.0, 200)
    jambs = np.c_[rng.uniform(5.04, 5.30, 60), np.repeat([1.0, 2.2], 30)]            # 0.30 m deep reveals
    clutter = np.c_[rng.uniform(5.45, 5.55, 30), rng.uniform(1.0, 2.2, 30)]          # a chair outside, 0.5 m out
    xy = np.r_[jambs, clutter]
    n = len(xy)
    cols = Columns(xy, np.full(n, 5), np.zeros(n), np.full(n, 2.0), np.full(n, 9), np.zeros(n, dtype=bool))
    assert reveal_depth(face, +1.0, cols).depth == pytest.approx(0.30, abs=0.02)


def test_a_lone_column_a_few_centimetres_deeper_than_the_reveals_does_not_deepen_the_wall():
    from scan2bim.walls.clean_storey import Columns
    from scan2bim.walls.find_wall_planes import Face
    from scan2bim.walls.pair_faces import reveal_depth
    rng = np.random.default_rng(7)
    face = Face(0, 0.0, 5.0, 0.0, 4.0, 1.0, 2.6, 0.05, 1.0, 200)
    jambs = np.c_[rng.uniform(5.04, 5.30, 60), np.repeat([1.0, 2.2], 30)]            # 0.30 m deep reveals
    # one column 7 cm deeper (range noise at a grazing view), within reveal_gap of the reveals: it made the
    # wall 0.37 m thick
    xy = np.r_[jambs, [[5.37, 1.6]]]
    n = len(xy)
    cols = Columns(xy, np.full(n, 5), np.zeros(n), np.full(n, 2.0), np.full(n, 9), np.zeros(n, dtype=bool))
    assert reveal_depth(face, +1.0, cols).depth == pytest.approx(0.30, abs=0.01)


@pytest.mark.parametrize("front, is_wall", [(4.2, False), (2.4, True)])
def test_a_paired_cupboard_before_an_outer_wall_is_no_wall_but_a_partition_further_in_is(front, is_wall):
    from scan2bim.walls.find_wall_planes import Face
    from scan2bim.walls.plan_raster import Raster
    inside = Raster(0.0, 0.0, 0.1, np.zeros((100, 100), dtype=bool))
    inside.values[:50, :] = True                     # the building lies at x < 5
    ceiling = Raster(0.0, 0.0, 0.05, np.zeros((200, 200), dtype=bool))   # nothing seen free between faces
    free = Raster(0.0, 0.0, 0.05, np.zeros((200, 200), dtype=bool))
    free.values[:99, :] = True                       # the floor is seen in the room up to the wall ...
    free.values[int(front / 0.05):int((front + 0.45) / 0.05) + 1, :] = False     # ... but not under the pair
    wall = Face(0, 0.0, 5.0, 0.0, 5.0, 1.0, 2.6, 0.05, 1.0, 250)
    near = Face(0, 0.0, front, 1.0, 3.2, 1.0, 2.6, 0.05, 1.0, 110)          # two faces 0.45 m apart
    far = Face(0, 0.0, front + 0.45, 1.5, 2.6, 1.0, 2.6, 0.05, 1.0, 55)
    walls = pair_faces([near, far, wall], free, inside, ceiling_seen=ceiling)
    assert [w.exterior for w in walls].count(True) == 1
    assert sum(not w.exterior for w in walls) == (1 if is_wall else 0)


def _wardrobe_case():
    """A wardrobe reaching the ceiling 0.32 m in front of an outer wall's inside face, nothing seen between."""
    from scan2bim.walls.find_wall_planes import Face
    from scan2bim.walls.plan_raster import Raster
    inside = Raster(0.0, 0.0, 0.1, np.zeros((100, 100), dtype=bool))
    inside.values[:50, :] = True                     # the building lies at x < 5
    ceiling = Raster(0.0, 0.0, 0.05, np.zeros((200, 200), dtype=bool))
    free = Raster(0.0, 0.0, 0.05, np.zeros((200, 200), dtype=bool))
    free.values[:99, :] = True                       # the floor is seen in the room up to the wall ...
    free.values[93:99, 40:50] = False                # ... but not under the wardrobe
    wall = Face(0, 0.0, 5.0, 0.0, 4.5, 0.7, 2.6, 1.0, 0.6, 120)      # far from the station: seen in part
    wardrobe = Face(0, 0.0, 4.68, 2.0, 2.5, 0.9, 2.6, 0.0, 0.9, 12)
    return [wardrobe, wall], free, ceiling, inside


def test_with_every_station_inside_a_wardrobe_before_an_outer_wall_is_not_its_other_face():
    faces, free, ceiling, inside = _wardrobe_case()
    (wall,) = pair_faces(faces, free, inside, ceiling_seen=ceiling, sensors=np.array([[2.0, 2.0, 1.5]]))
    assert wall.exterior and wall.width_assumed and wall.offset == pytest.approx(5.15)


@pytest.mark.parametrize("other", [[8.0, 2.0, 1.5], [np.nan, np.nan, np.nan]])
def test_with_a_station_outside_or_unknown_the_face_in_front_may_be_the_walls_inside_face(other):
    faces, free, ceiling, inside = _wardrobe_case()
    stations = np.array([[2.0, 2.0, 1.5], other])        # one scanned the facade, or may have
    (wall,) = pair_faces(faces, free, inside, ceiling_seen=ceiling, sensors=stations)
    assert not wall.width_assumed and wall.width == pytest.approx(0.32)


def _pane_case():
    """An outer wall's inside face at x = 4 and, 9 cm behind it, a 1 m face standing in one of its openings."""
    from scan2bim.walls.find_wall_planes import Face
    from scan2bim.walls.plan_raster import Raster
    inside = Raster(0.0, 0.0, 0.1, np.zeros((100, 100), dtype=bool))
    inside.values[:42, :] = True                     # the building lies at x < 4.2
    ceiling = Raster(0.0, 0.0, 0.05, np.zeros((200, 200), dtype=bool))
    free = Raster(0.0, 0.0, 0.05, np.zeros((200, 200), dtype=bool))
    free.values[:79, :] = True                       # the floor is seen in the room up to the wall
    wall = Face(0, 0.0, 4.0, 0.0, 8.0, 1.0, 2.6, 0.8, 0.9, 400)
    pane = Face(0, 0.0, 4.09, 3.0, 4.0, 0.0, 2.6, 1.0, 0.3, 6)
    return [wall, pane], free, ceiling, inside


def test_a_face_behind_a_walls_inside_face_seen_only_from_the_room_is_not_the_walls_other_face():
    faces, free, ceiling, inside = _pane_case()
    # one station, in the room: it cannot see the outer face of the wall, which faces away from it
    (wall,) = pair_faces(faces, free, inside, ceiling_seen=ceiling, sensors=np.array([[2.0, 4.0, 1.5]]))
    assert wall.exterior and wall.width_assumed and wall.width == 0.30
    assert (wall.t0, wall.t1) == (0.0, 8.0) and wall.offset == pytest.approx(4.15)


def test_with_a_station_on_each_side_the_face_behind_is_the_walls_other_face():
    faces, free, ceiling, inside = _pane_case()
    stations = np.array([[2.0, 4.0, 1.5], [6.0, 4.0, 1.5]])
    (wall,) = pair_faces(faces, free, inside, ceiling_seen=ceiling, sensors=stations)
    assert not wall.width_assumed and wall.width == pytest.approx(0.09)


def test_a_short_repeat_of_a_walls_face_on_its_line_is_no_second_wall():
    # a partition's two faces 8 cm apart, and a 1 m piece found again on the line of one of them: the face it
    # repeats lies between it and the other face, so it has no partner and stood as a wall 0.12 m thick
    from scan2bim.walls.find_wall_planes import Face
    from scan2bim.walls.plan_raster import Raster
    inside = Raster(0.0, 0.0, 0.1, np.ones((100, 100), dtype=bool))
    ceiling = Raster(0.0, 0.0, 0.05, np.zeros((200, 200), dtype=bool))
    one = Face(0, 0.0, 4.0, 1.0, 4.0, 1.0, 2.6, 1.0, 1.0, 150)
    other = Face(0, 0.0, 4.08, 1.2, 3.8, 1.0, 2.6, 1.0, 1.0, 130)
    repeat = Face(0, 0.0, 4.081, 1.15, 2.2, 1.0, 2.6, 1.0, 0.55, 9)
    (wall,) = pair_faces([one, other, repeat], ceiling, inside, ceiling_seen=ceiling)
    assert not wall.width_assumed and wall.width == pytest.approx(0.08)
