"""trace_regions: the paper's route, walls as the building less its rooms, centre-lines from the wall strips."""
import numpy as np
import pytest
import shapely

from scan2bim.walls.find_wall_planes import Face
from scan2bim.walls.plan_raster import Raster
from scan2bim.walls.regularise_walls import regularise_walls
from scan2bim.walls.settings import WallSettings
from scan2bim.walls.trace_regions import trace_regions


def _turn(xy, degrees):
    a = np.radians(degrees)
    rot = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    return np.asarray(xy, dtype=float) @ rot.T


def _face(direction, p, q, top=2.6):
    """The full-height face running from plan point ``p`` to ``q``."""
    p, q = np.asarray(p, dtype=float), np.asarray(q, dtype=float)
    along = (q - p) / np.linalg.norm(q - p)
    angle = float(np.mod(np.arctan2(-along[0], along[1]), np.pi))
    n = np.array([np.cos(angle), np.sin(angle)])
    u = np.array([-np.sin(angle), np.cos(angle)])
    t0, t1 = sorted((float(p @ u), float(q @ u)))
    return Face(direction, angle, float(p @ n), t0, t1, 1.0, top, 0.1, 1.0, int(50 * (t1 - t0)))


def _raster(polygons, cell, lo=-3.0, hi=14.0):
    n = int(round((hi - lo) / cell))
    centres = lo + (np.arange(n) + 0.5) * cell
    gx, gy = np.meshgrid(centres, centres, indexing="ij")
    inside = np.zeros(gx.shape, dtype=bool)
    for poly in polygons:
        inside |= shapely.contains_xy(poly, gx, gy)
    return Raster(lo, lo, cell, inside)


def _two_rooms(degrees=0.0, partition=((3.94, 0.0), (3.94, 5.0), (4.06, 0.0), (4.06, 5.0))):
    """An 8 x 5 m building seen from inside, split in two rooms by a partition, turned by ``degrees``."""
    t = lambda xy: _turn(xy, degrees)
    corners = t([(0, 0), (8, 0), (8, 5), (0, 5)])
    a1, a2, b1, b2 = t(partition)
    faces = [_face(0, corners[0], corners[3]), _face(0, corners[1], corners[2]),
             _face(1, corners[0], corners[1]), _face(1, corners[3], corners[2])]
    d, e = a2 - a1, corners[3] - corners[0]
    angled = abs(d[0] * e[1] - d[1] * e[0]) > 1e-6
    faces += [_face(2 if angled else 0, a1, a2), _face(2 if angled else 0, b1, b2)]
    rooms = [shapely.Polygon([corners[0], a1, a2, corners[3]]), shapely.Polygon([b1, corners[1], corners[2], b2])]
    free = _raster(rooms, 0.05)
    interior = _raster([shapely.Polygon(corners)], 0.1)
    return faces, free, interior


@pytest.mark.parametrize("degrees", [0.0, 33.0])
def test_the_wall_between_two_rooms_is_traced_at_its_centre_with_its_thickness(degrees):
    faces, free, interior = _two_rooms(degrees)
    inner = [w for w in trace_regions(faces, free, interior, ceiling_seen=free) if not w.exterior]
    assert len(inner) == 1
    wall = inner[0]
    assert wall.width == pytest.approx(0.12, abs=0.002) and not wall.width_assumed
    centre = _turn([(4.0, 2.5)], degrees)[0]
    assert float(np.linalg.norm(0.5 * (wall.start + wall.end) - centre)) < 0.05
    assert wall.length == pytest.approx(5.0, abs=0.1)


def test_the_exterior_walls_seen_from_inside_close_into_a_ring_outside_the_rooms():
    faces, free, interior = _two_rooms()
    s = WallSettings()
    lines = trace_regions(faces, free, interior, ceiling_seen=free, settings=s)
    outer = [w for w in regularise_walls(lines, interior=interior, settings=s) if w.exterior]
    assert len(outer) == 4
    assert all(w.width_assumed and w.width == s.exterior_thickness for w in outer)
    ring = shapely.polygonize([shapely.LineString([w.start, w.end]) for w in outer])
    assert len(ring.geoms) == 1                       # closed: the centre-lines meet at the corners
    half = s.exterior_thickness / 2                   # they run half the thickness outside the inner faces
    assert ring.geoms[0].area == pytest.approx((8 + 2 * half) * (5 + 2 * half), rel=1e-3)


def test_an_angled_wall_stays_angled():
    # the partition runs from (3, 0) to (5, 5): at about 22 degrees to the end walls
    faces, free, interior = _two_rooms(partition=((2.935, 0.0), (4.935, 5.0), (3.065, 0.0), (5.065, 5.0)))
    inner = [w for w in trace_regions(faces, free, interior, ceiling_seen=free) if not w.exterior]
    assert len(inner) == 1
    d = inner[0].end - inner[0].start
    assert np.degrees(np.arctan2(abs(d[0]), abs(d[1]))) == pytest.approx(np.degrees(np.arctan2(2, 5)), abs=0.2)
    expected = 0.13 * 5 / np.hypot(2, 5)              # the faces are 0.13 m apart along x
    assert inner[0].width == pytest.approx(expected, abs=0.003)


@pytest.mark.parametrize("ceiling_between", [False, True])
def test_two_faces_with_the_ceiling_seen_between_them_are_not_one_wall(ceiling_between):
    # two boards 0.3 m apart under an open ceiling (a shelf) are not the faces of a wall
    faces, free, interior = _two_rooms(partition=((3.85, 0.0), (3.85, 5.0), (4.15, 0.0), (4.15, 5.0)))
    ceiling = _raster([shapely.box(-1, -1, 9, 6)], 0.05) if ceiling_between else free
    measured = [w for w in trace_regions(faces, free, interior, ceiling_seen=ceiling)
                if not w.exterior and not w.width_assumed]
    assert len(measured) == (0 if ceiling_between else 1)


def test_no_faces_give_no_walls():
    r = Raster(0.0, 0.0, 0.1, np.zeros((2, 2), dtype=bool))
    assert trace_regions([], r, r) == []
