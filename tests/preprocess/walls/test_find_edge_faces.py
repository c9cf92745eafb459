"""find_edge_faces: a far wall seen as scattered scan lines becomes a face where the ceiling ends."""
import numpy as np

from scan2bim.walls.clean_storey import Columns
from scan2bim.walls.find_edge_faces import find_edge_faces
from scan2bim.walls.find_wall_planes import Face
from scan2bim.walls.plan_raster import Raster
from scan2bim.walls.settings import WallSettings

ALWAYS = WallSettings(edge_faces="always")

NEAR_WALL = Face(0, 0.0, 0.05, 0.0, 4.0, 1.0, 2.0, 0.0, 1.0, 200)      # x = 0.05, found from its points


def _columns(xy):
    n = len(xy)
    return Columns(np.asarray(xy, float), np.full(n, 4), np.zeros(n), np.full(n, 2.0), np.full(n, 9),
                   np.zeros(n, dtype=bool))


def _far_wall(x, rng, furniture=True):
    """Scan lines 15 cm apart scattered by +-4 cm at x, and a row of cabinets 0.3 m in front."""
    y = np.arange(0.05, 4.0, 0.15)
    wall = np.c_[x + rng.uniform(-0.04, 0.04, len(y)), y]
    if not furniture:
        return wall
    cabinets = np.c_[np.full(40, x - 0.3) + rng.normal(0, 0.01, 40), rng.uniform(0.2, 3.8, 40)]
    return np.r_[wall, cabinets]


def test_the_far_wall_behind_its_cabinets_is_a_face_at_the_end_of_the_seen_ceiling():
    room = Raster(0.0, 0.0, 0.1, np.ones((80, 40), dtype=bool))          # 8 x 4 m seen under the ceiling
    found = find_edge_faces((NEAR_WALL,), (0.0,), room, _columns(_far_wall(7.95, np.random.default_rng(0))),
                            settings=ALWAYS)
    (face,) = found[1:]
    assert abs(face.offset - 7.95) < 0.06 and face.length > 3.5 and face.top_share == 1.0


def test_an_edge_with_the_next_room_beyond_it_is_no_face():
    values = np.zeros((120, 40), dtype=bool)
    values[:80] = True                   # the room, 8 m
    values[90:] = True                   # the next room 1 m beyond, seen through an opening
    room = Raster(0.0, 0.0, 0.1, values)
    found = find_edge_faces((NEAR_WALL,), (0.0,), room, _columns(_far_wall(7.95, np.random.default_rng(1))),
                            settings=ALWAYS)
    assert found == (NEAR_WALL,)


def test_a_direction_with_no_long_face_and_a_wall_already_found_add_nothing():
    room = Raster(0.0, 0.0, 0.1, np.ones((80, 40), dtype=bool))
    cols = _columns(_far_wall(7.95, np.random.default_rng(2)))
    short = Face(0, 0.0, 0.05, 0.0, 1.0, 1.0, 2.0, 0.0, 1.0, 50)
    assert find_edge_faces((short,), (0.0,), room, cols, settings=ALWAYS) == (short,)
    far_found = Face(0, 0.0, 7.95, 0.0, 4.0, 1.0, 2.0, 0.0, 1.0, 200)
    assert find_edge_faces((NEAR_WALL, far_found), (0.0,), room, cols, settings=ALWAYS) == (NEAR_WALL, far_found)
    assert find_edge_faces((NEAR_WALL,), (0.0,), room, cols) == (NEAR_WALL,)        # a dense scan: "sparse" only


def test_only_the_rooms_a_sensor_stood_in_are_searched():
    values = np.zeros((200, 40), dtype=bool)
    values[:80] = True                                     # the scanned room
    values[110:190] = True                                 # a room seen only through an opening, 3 m away
    room = Raster(0.0, 0.0, 0.1, values)
    rng = np.random.default_rng(3)
    cols = _columns(np.r_[_far_wall(7.95, rng, furniture=False), _far_wall(18.95, rng, furniture=False)])
    found = find_edge_faces((NEAR_WALL,), (0.0,), room, cols, sensors=np.array([[2.0, 2.0, 0.0]]), settings=ALWAYS)
    assert [round(f.offset) for f in found[1:]] == [8]


def test_a_far_wall_beyond_the_end_of_the_thinly_seen_ceiling_is_found_behind_its_cabinets():
    room = Raster(0.0, 0.0, 0.1, np.ones((74, 40), dtype=bool))          # the ceiling seen only up to x = 7.4
    found = find_edge_faces((NEAR_WALL,), (0.0,), room, _columns(_far_wall(8.05, np.random.default_rng(4))),
                            settings=ALWAYS)
    (face,) = found[1:]
    assert abs(face.offset - 8.05) < 0.06 and face.length > 3.5
