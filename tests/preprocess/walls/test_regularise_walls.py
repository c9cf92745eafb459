"""regularise_walls: merged runs, closed L/T junctions, angled walls stay angled."""
import numpy as np
import pytest

from scan2bim.walls.regularise_walls import close_outline, merge_collinear, regularise_walls
from scan2bim.walls.wall_line import WallLine


def _on_line(p, w, tol=1e-6):
    rel = np.asarray(p) - w.offset * w.normal
    return abs(float(rel @ w.normal)) < tol


def test_an_l_corner_and_a_t_junction_are_closed_without_gaps_or_overlaps():
    west = WallLine(0, 0.0, 0.0, 0.1, 4.9, 0.2, support=4.8)                    # x = 0
    north = WallLine(1, np.pi / 2, 5.0, -7.9, -0.1, 0.2, support=7.8)            # y = 5, x 0.1 .. 7.9
    stub = WallLine(0, 0.0, 3.0, 0.2, 4.8, 0.12, support=4.6)                    # x = 3, butts into north
    out = regularise_walls([west, north, stub])
    w, n, s = (min(out, key=lambda x: abs(x.offset - v)) for v in (0.0, 5.0, 3.0))
    assert tuple(np.round(w.end, 9)) == (0.0, 5.0) and tuple(np.round(n.end, 9)) == (0.0, 5.0)
    assert _on_line(s.end, n) and s.end[1] == pytest.approx(5.0)
    assert n.t0 == pytest.approx(-7.9)                  # the through wall is not split nor moved at the T


def test_an_angled_wall_keeps_its_angle_when_its_ends_snap():
    a = np.radians(120.0)
    base = WallLine(0, np.pi / 2, 0.0, -6.0, -0.1, 0.2)                          # y = 0, x 0.1 .. 6
    slanted = WallLine(1, a, 0.0, 0.15, 4.0, 0.2)                                # a line through the origin at 30°
    out = regularise_walls([base, slanted])
    s = min(out, key=lambda w: abs(w.angle - a))
    assert s.angle == pytest.approx(a) and np.allclose(s.start, 0.0, atol=1e-9)


def test_collinear_pieces_split_by_an_opening_are_merged_into_one_run():
    a = WallLine(0, 0.0, 2.0, 0.0, 2.0, 0.1, support=2.0)
    b = WallLine(0, 0.0, 2.005, 3.2, 6.0, 0.1, support=2.8)
    (m,) = merge_collinear([a, b])
    assert (m.t0, m.t1) == (0.0, 6.0) and m.offset == pytest.approx(2.003, abs=1e-3)


def test_walls_of_different_thickness_in_line_are_not_merged():
    a = WallLine(0, 0.0, 2.0, 0.0, 2.0, 0.1, support=2.0)
    b = WallLine(0, 0.0, 2.0, 2.3, 6.0, 0.25, support=3.7)
    assert len(merge_collinear([a, b])) == 2


def test_an_unseen_exterior_corner_is_closed():
    a = WallLine(0, 0.0, 0.0, 0.0, 3.0, 0.3, exterior=True)
    b = WallLine(1, np.pi / 2, 5.0, -6.0, -1.2, 0.3, exterior=True)
    out = close_outline([a, b])
    assert np.allclose(out[0].end, (0.0, 5.0)) and np.allclose(out[1].end, (0.0, 5.0))


def test_an_unseen_exterior_corner_is_closed_where_one_wall_runs_past_it_to_the_missing_walls_face():
    # the wall at x = 0 was seen only up to y = 2.5; the one at y = 5 runs on to x = -0.2, where its inside
    # face met the unseen wall's: both end at the corner of their centre-lines, the envelope closed
    a = WallLine(0, 0.0, 0.0, 0.0, 2.5, 0.4, exterior=True)
    b = WallLine(1, np.pi / 2, 5.0, -6.0, 0.2, 0.4, exterior=True)
    out = close_outline([a, b])
    assert np.allclose(out[0].end, (0.0, 5.0)) and np.allclose(out[1].end, (0.0, 5.0))


def test_no_walls_stay_no_walls():
    assert regularise_walls([]) == []


def test_a_corner_piece_a_few_degrees_off_inside_a_wall_is_dropped_but_an_angled_wall_is_kept():
    from scan2bim.walls.regularise_walls import drop_duplicates
    from scan2bim.walls.wall_line import WallLine
    wall = WallLine(0, 0.0, 0.0, 0.0, 6.0, 0.4, exterior=True, support=6.0)
    piece = WallLine(1, np.radians(4.0), 0.3, 5.0, 6.0, 0.36, exterior=True, support=0.5)   # in wall's body
    angled = WallLine(1, np.radians(4.0), 1.5, 0.0, 6.0, 0.12, support=6.0)   # another wall, 4 degrees off
    kept = drop_duplicates([wall, piece, angled])
    assert sorted((w.direction, round(w.offset, 2)) for w in kept) == [(0, 0.0), (1, 1.5)]


def test_an_inside_wall_stays_inside_when_a_short_piece_of_it_backs_onto_an_unscanned_room():
    a = WallLine(0, 0.0, 2.0, 0.0, 6.0, 0.2, support=6.0)
    b = WallLine(0, 0.0, 2.0, 6.3, 8.0, 0.2, exterior=True, support=1.7)
    (m,) = merge_collinear([a, b])
    assert not m.exterior and (m.t0, m.t1) == (0.0, 8.0)


def test_pieces_of_an_exterior_wall_seen_from_one_side_that_disagree_take_the_depth_seen_on_more_reveals():
    # one outer wall, its inside face at offset 0 and its body at +n, in two pieces: the first's reveals
    # measured 0.49 m deep on 300 columns, the second's only 0.14 m on 50 (a shadow cut them short). Averaged
    # over their lengths the wall came out 0.35 m thick
    a = WallLine(0, 0.0, 0.49 / 2, 0.0, 2.6, 0.49, exterior=True, support=2.6, faces=1, body=1, reveals=300)
    b = WallLine(0, 0.0, 0.14 / 2, 2.7, 4.6, 0.14, exterior=True, support=1.9, faces=1, body=1, reveals=50)
    (w,) = merge_collinear([a, b])
    assert w.width == pytest.approx(0.49) and w.offset == pytest.approx(0.49 / 2)     # the face stays at 0
    # a few columns of things seen through an opening, 0.6 m deep, do not deepen it either
    c = WallLine(0, 0.0, 0.6 / 2, 2.7, 4.6, 0.6, exterior=True, support=1.9, faces=1, body=1, reveals=27)
    (w,) = merge_collinear([a, c])
    assert w.width == pytest.approx(0.49)
    # pieces whose reveals agree within merge_width are averaged
    d = WallLine(0, 0.0, 0.47 / 2, 2.7, 4.6, 0.47, exterior=True, support=1.9, faces=1, body=1, reveals=200)
    (w,) = merge_collinear([a, d])
    assert 0.47 < w.width < 0.49


@pytest.mark.parametrize("slope, merged", [(0.01, True), (0.0, False)])
def test_pieces_of_a_wall_whose_faces_run_off_their_direction_merge_where_their_lines_meet(slope, merged):
    # two pieces of one exterior wall seen from inside, along a direction shared with a wall at a slightly
    # different angle: their faces run 0.57 degrees off it, so their offsets, taken at their middles 6 m
    # apart, differ by 6 cm; carried along their faces' line to the gap they meet (with no slope, 6 cm apart
    # they are two walls)
    a = WallLine(0, 0.0, 0.15, -4.0, 0.0, 0.3, exterior=True, support=4.0, faces=1, body=1, slope=slope,
                 slope_at=-2.0)
    b = WallLine(0, 0.0, 0.15 + 6.0 * 0.01, 1.0, 7.0, 0.3, exterior=True, support=6.0, faces=1, body=1,
                 slope=slope, slope_at=4.0)
    out = merge_collinear([a, b])
    assert (len(out) == 1) == merged
    if merged:
        assert (out[0].t0, out[0].t1) == (-4.0, 7.0) and out[0].offset_at(0.5) == pytest.approx(0.175)


@pytest.mark.parametrize("over_the_door, joined", [(True, True), (False, False)])
def test_a_wall_stopping_at_a_doorway_reaches_the_wall_beyond_where_its_lintel_runs_on(over_the_door, joined):
    # a partition along y = 0 seen up to x = -0.9: a door and a 0.3 m piece that an open leaf hid lie between
    # it and the wall at x = 0; the columns under the ceiling on its line (the lintel) show it runs on
    from scan2bim.walls.clean_storey import Columns
    from scan2bim.walls.find_wall_planes import Lintels
    from scan2bim.walls.regularise_walls import snap_junctions
    partition = WallLine(0, np.pi / 2, 0.0, 0.9, 6.0, 0.14, support=5.1)       # t = -x: x from -0.9 to -6
    cross = WallLine(1, 0.0, 0.0, -3.0, 3.0, 0.1, support=6.0)                 # x = 0, y from -3 to 3
    xy = np.c_[-np.arange(0.05, 0.9, 0.05), np.full(17, 0.06)] if over_the_door else np.zeros((0, 2))
    n = len(xy)
    lintel = Lintels(Columns(xy, np.full(n, 20), np.zeros(n), np.full(n, 2.6), np.full(n, 40), np.ones(n, bool)))
    out = snap_junctions([partition, cross], lintels=lintel)
    assert np.allclose(out[0].start, (0.0, 0.0)) == joined
