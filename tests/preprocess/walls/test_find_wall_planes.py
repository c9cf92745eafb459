"""find_wall_planes: dominant directions and faces, angled buildings keep their angle."""
import numpy as np
import pytest

from scan2bim.walls.clean_storey import clean_storey
from scan2bim.walls.find_wall_planes import dominant_directions, find_wall_planes

from tests.preprocess.walls.simulated_nonmanhattan import nonmanhattan_scores


def _angles_deg(wf):
    return sorted(round(float(np.degrees(d)) % 90.0, 1) for d in wf.directions)


def test_the_faces_of_a_two_room_storey_are_found(storey_points):
    clean = clean_storey(storey_points, 0.0, 2.7)
    wf = find_wall_planes(clean.columns, ceiling=2.7)
    offsets_x = sorted(round(f.offset, 2) for f in wf.faces if abs(np.cos(f.angle)) > 0.9)
    assert offsets_x[:1] == [0.0] and 3.94 in offsets_x and 4.06 in offsets_x and 8.0 in offsets_x


def test_a_turned_building_keeps_its_angle(turned_storey_points):
    clean = clean_storey(turned_storey_points, 0.0, 2.7)
    wf = find_wall_planes(clean.columns, ceiling=2.7)
    assert _angles_deg(wf) == pytest.approx([30.0, 30.0], abs=0.1)


def test_an_angled_direction_is_kept_apart_from_a_near_one():
    a = np.radians(np.r_[np.full(300, 20.0), np.full(300, 110.0), np.full(100, 116.0)])
    found = sorted(round(float(np.degrees(d)), 1) for d in dominant_directions(a, min_mass=30))
    assert found == [20.0, 110.0, 116.0]


def test_no_columns_give_no_faces():
    from scan2bim.walls.clean_storey import voxel_columns
    assert find_wall_planes(voxel_columns(np.zeros((0, 3)), voxel_size=0.02, z_bin=0.1), ceiling=2.7).faces == ()


def _wall_with_a_door_near_its_end(lintel):
    """Face x = 0, y 0..5, with a 0.8 m door at y 4.0..4.8 and 0.3 m of wall past it."""
    rng = np.random.default_rng(3)
    y, z = np.meshgrid(np.arange(0.005, 5.1, 0.01), np.arange(0.05, 2.7, 0.02))
    y, z = y.ravel(), z.ravel()
    door = (y > 4.0) & (y < 4.8)
    keep = ~door | ((z > 2.1) if lintel else np.zeros_like(door))
    pts = np.c_[rng.normal(0, 0.002, keep.sum()), y[keep], z[keep]]
    return pts[pts[:, 1] < 5.1]


@pytest.mark.parametrize("lintel, end", [(True, 5.1), (False, 4.0)])
def test_a_wall_runs_on_past_a_door_near_its_end_only_when_the_lintel_bridges_it(lintel, end):
    from scan2bim.walls.clean_storey import voxel_columns
    cols = voxel_columns(_wall_with_a_door_near_its_end(lintel), voxel_size=0.02, z_bin=0.1, reach_z=2.65)
    (face,) = find_wall_planes(cols, ceiling=2.7).faces
    ys = sorted(face.point(np.array([face.t0, face.t1]))[:, 1])
    assert ys == pytest.approx([0.0, end], abs=0.03)


def _face_points(start, end, rng, step=0.01, height=2.7):
    """Points of a vertical face from ``start`` to ``end`` (plan), floor to ``height``."""
    start, end = np.asarray(start, float), np.asarray(end, float)
    length = float(np.hypot(*(end - start)))
    t, z = np.meshgrid(np.arange(0.0, length, step), np.arange(0.05, height, 0.02))
    xy = start + np.outer(t.ravel() / length, end - start)
    return np.c_[xy + rng.normal(0, 0.002, xy.shape), z.ravel()]


def test_a_wall_a_degree_off_two_long_walls_is_found_along_its_whole_length():
    # two long walls along x; between them a 6.4 m wall 0.85 degrees off them: one direction for all three
    # (within direction_separation), so a band at one offset kept only 4 m of it, and its end lost its junction
    from scan2bim.walls.clean_storey import voxel_columns
    rng = np.random.default_rng(7)
    turn = np.radians(0.85)
    inner_end = (6.4 * np.cos(turn), 2.0 + 6.4 * np.sin(turn))
    pts = np.vstack([_face_points((0.0, 0.0), (12.0, 0.0), rng), _face_points((0.0, 5.0), (12.0, 5.0), rng),
                     _face_points((0.0, 2.0), inner_end, rng)])
    cols = voxel_columns(pts, voxel_size=0.02, z_bin=0.1, reach_z=2.65)
    wf = find_wall_planes(cols, ceiling=2.7)
    assert len(wf.directions) == 1
    (inner,) = [f for f in wf.faces if 1.5 < abs(f.offset) < 3.5]
    assert inner.length == pytest.approx(6.4, abs=0.05)


def test_two_walls_in_one_line_a_few_centimetres_apart_each_keep_their_face():
    # office 9: two partitions in one line, 3 cm off each other's; the heavier face's peak hid the other's
    # (peaks closer than min_thickness are one), and the partition beyond lost its face
    from scan2bim.walls.clean_storey import voxel_columns
    rng = np.random.default_rng(8)
    pts = np.vstack([_face_points((0.0, 0.0), (5.0, 0.0), rng),
                     _face_points((7.0, 0.03), (11.0, 0.03), rng, step=0.02)])
    wf = find_wall_planes(voxel_columns(pts, voxel_size=0.02, z_bin=0.1, reach_z=2.65), ceiling=2.7)
    spans = sorted((round(min(f.point(np.array([f.t0, f.t1]))[:, 0]), 1), round(abs(f.offset), 2)) for f in wf.faces)
    assert spans == [(0.0, 0.0), (7.0, 0.03)]


def _wall_ending_in_a_doorway(junction):
    """Face y = 0 from x 0 to 2.5, then a door to 3.4 under a lintel (2.1 m up to the ceiling) and a stub to
    3.7, all seen beyond 2.5 at a grazing angle: scan columns 0.12 m apart, too far apart for their normals;
    with ``junction``, a wall's face x = 3.7 across the end."""
    rng = np.random.default_rng(5)
    x, z = np.meshgrid(np.r_[np.arange(0.005, 2.5, 0.01), np.arange(2.56, 3.7, 0.12)], np.arange(0.05, 2.7, 0.02))
    x, z = x.ravel(), z.ravel()
    keep = (x < 2.5) | (z > 2.1) | (x > 3.4)
    parts = [np.c_[x[keep], rng.normal(0, 0.002, keep.sum()), z[keep]]]
    if junction:
        y, zz = np.meshgrid(np.arange(0.05, 4.0, 0.01), np.arange(0.05, 2.7, 0.02))
        parts.append(np.c_[np.full(y.size, 3.7) + rng.normal(0, 0.002, y.size), y.ravel(), zz.ravel()])
    return np.vstack(parts)


@pytest.mark.parametrize("junction, end", [(True, (3.35, 3.7)), (False, (2.45, 2.6))])
def test_a_wall_ending_in_a_doorway_runs_on_under_the_lintel_only_to_a_junction(junction, end):
    from scan2bim.walls.clean_storey import voxel_columns
    cols = voxel_columns(_wall_ending_in_a_doorway(junction), voxel_size=0.02, z_bin=0.1, reach_z=2.65)
    (face,) = [f for f in find_wall_planes(cols, ceiling=2.7).faces if abs(f.along[0]) > 0.9]
    xs = sorted(face.point(np.array([face.t0, face.t1]))[:, 0])
    # with a junction, it runs on to within max_face_gap (0.3 m) of it, where the wall stage snaps it on
    assert xs[0] == pytest.approx(0.0, abs=0.05) and end[0] <= xs[1] <= end[1]


def test_a_wall_whose_direction_is_only_a_shoulder_of_a_longer_one_s_comes_out_whole():
    # nonmanhattan seed 2: an interior wall 3.5 degrees off two long exterior walls made no peak of its own among
    # the plan normals, only a shoulder on theirs; along their direction it came out as a staircase of short
    # pieces, its door was lost and two rooms ran into one. The pieces' own lines show its angle.
    truth, handoff, scores = nonmanhattan_scores(2)
    assert len(handoff.walls) == len(truth.walls)
    assert scores.walls.completeness >= 0.995 and scores.doors.f1 == 1.0 and scores.rooms.mean_iou >= 0.99


def test_a_wall_half_a_degree_off_its_direction_runs_on_over_its_doorway_along_its_own_line():
    # nonmanhattan seed 6: a wall 0.47 degrees off the direction it shares with another ends beyond a doorway as
    # scan lines seen at a grazing angle; 6 m along, they stood 2.5-3 cm off the direction's line, outside the
    # band the lintel was looked for in, so the wall stopped 0.97 m short of its junction and two rooms ran
    # into one. The face's own line (its slope) finds them.
    truth, handoff, scores = nonmanhattan_scores(6)
    assert len(handoff.rooms) == len(truth.rooms)
    assert scores.walls.completeness >= 0.99 and scores.rooms.mean_iou >= 0.99


def test_a_wall_whose_noisy_normals_spread_over_three_directions_comes_out_as_one_wall():
    # nonmanhattan seed 5: a 6.5 m interior wall 8.4 degrees off the voxel grid had its cells' plan normals spread
    # over its own direction and two near ones (one made by that spread); the cells nearer those made short
    # pieces beside the wall, paired into three thin slivers. The cells on its own fitted line are its.
    truth, handoff, scores = nonmanhattan_scores(5)
    assert scores.walls.fragmentation == 1.0
    assert min(w.width for w in handoff.walls) >= 0.08
