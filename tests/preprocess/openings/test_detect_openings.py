"""The openings stage on small synthetic walls: openings have rays through them, shadows do not."""
from dataclasses import replace

import numpy as np
import pytest

from scan2bim.handoff.model import Wall
from scan2bim.levels.detect_levels import Storey
from scan2bim.openings.detect_openings import detect_openings
from scan2bim.openings.settings import OpeningSettings

from tests.preprocess.openings.synthetic_walls import (HALF, HEIGHT, STEP, box_points, cast_rays, face_grid, host_wall,
                                                    rays_through)

STOREY = Storey("Level 0", 0.0, 2.5)
SENSOR = np.array([2.5, 2.0, 1.5])
SETTINGS = OpeningSettings()


def _scan(parts):
    points = np.vstack(parts)
    return points, np.zeros(len(points), dtype=np.int32), SENSOR[None, :]


def _open_window(seed):
    """``detect_openings``' subject and storey for a window with rays through it, its wall seen all round."""
    rng = np.random.default_rng(seed)
    hole = (1.2, 2.4, 0.9, 2.1)
    points, station, sensors = _scan([face_grid(1, [hole], rng=rng), rays_through(hole, SENSOR, rng=rng)])
    return points, [host_wall(exterior=True)], STOREY, station, sensors


def test_a_hole_with_rays_through_it_is_a_window_measured_within_3_cm():
    points, walls, storey, station, sensors = _open_window(1)
    windows, doors = detect_openings(points, walls, storey, station=station, sensors=sensors, settings=SETTINGS)
    assert doors == ()
    (w,) = windows
    assert w.host_wall_id == "W1"
    assert abs(w.width - 1.2) <= 0.03 and abs(w.height - 1.2) <= 0.03 and abs(w.sill - 0.9) <= 0.03
    assert w.position[0] == pytest.approx(1.8, abs=0.03)
    assert w.position[1] == pytest.approx(0.0, abs=1e-9)   # on the host's centre-line


def test_the_same_hole_behind_a_cabinet_without_rays_through_is_a_shadow():
    rng = np.random.default_rng(2)
    hole = (1.2, 2.4, 0.0, 1.2)
    cabinet = box_points(1.2, 2.4, 0.3, 0.8, 0.0, 1.2)
    points, station, sensors = _scan([face_grid(1, [hole], rng=rng), cabinet])
    windows, doors = detect_openings(points, [host_wall()], STOREY, station=station, sensors=sensors,
                                     settings=SETTINGS)
    assert windows == () and doors == ()


def test_a_hole_reaching_the_floor_is_a_door_and_one_reaching_it_in_an_exterior_wall_too():
    rng = np.random.default_rng(3)
    for exterior in (False, True):
        hole = (2.0, 2.9, 0.0, 2.1)
        points, station, sensors = _scan([face_grid(1, [hole], rng=rng), face_grid(-1, [hole], rng=rng),
                                          rays_through(hole, SENSOR, rng=rng)])
        windows, doors = detect_openings(points, [host_wall(exterior=exterior)], STOREY, station=station,
                                         sensors=sensors, settings=SETTINGS)
        assert windows == ()
        (d,) = doors
        assert d.sill == 0.0 and d.state == "open"
        assert abs(d.width - 0.9) <= 0.03 and abs(d.height - 2.1) <= 0.03


def test_a_low_hole_at_the_floor_is_neither_a_door_nor_a_window():
    rng = np.random.default_rng(4)
    hole = (2.0, 2.9, 0.0, 1.2)
    points, station, sensors = _scan([face_grid(1, [hole], rng=rng), rays_through(hole, SENSOR, rng=rng)])
    assert tuple(detect_openings(points, [host_wall()], STOREY, station=station, sensors=sensors,
                                 settings=SETTINGS)) == ((), ())


def test_a_closed_door_recessed_in_its_frame_is_found_as_a_closed_door():
    rng = np.random.default_rng(5)
    hole = (2.0, 2.9, 0.0, 2.1)
    x, z = np.meshgrid(np.arange(2.005, 2.895, 0.015), np.arange(0.005, 2.09, 0.015))
    leaf = np.column_stack([x.ravel(), np.full(x.size, HALF - 0.03) + rng.normal(0, 0.002, x.size), z.ravel()])
    points, station, sensors = _scan([face_grid(1, [hole], rng=rng), leaf])
    windows, doors = detect_openings(points, [host_wall()], STOREY, station=station, sensors=sensors,
                                     settings=SETTINGS)
    assert windows == ()
    (d,) = doors
    assert d.state == "closed" and abs(d.width - 0.9) <= 0.03 and abs(d.height - 2.1) <= 0.03


def test_a_closed_door_that_is_not_a_recessed_plane_gives_nothing_rather_than_a_window():
    rng = np.random.default_rng(6)
    hole = (2.0, 2.9, 0.0, 2.1)
    clutter = np.column_stack([rng.uniform(2.0, 2.9, 3000), rng.uniform(-HALF + 0.03, HALF - 0.03, 3000),
                               rng.uniform(0.0, 2.1, 3000)])
    points, station, sensors = _scan([face_grid(1, [hole], rng=rng), clutter])
    assert tuple(detect_openings(points, [host_wall()], STOREY, station=station, sensors=sensors,
                                 settings=SETTINGS)) == ((), ())


def test_an_opening_across_the_gap_between_two_collinear_walls_asks_for_a_merge():
    from dataclasses import replace
    rng = np.random.default_rng(7)
    hole = (2.0, 2.9, 0.0, 2.1)
    points, station, sensors = _scan([face_grid(1, [hole], rng=rng), rays_through(hole, SENSOR, rng=rng)])
    pieces = [replace(host_wall(), id="W1", end=(2.0, 0.0)), replace(host_wall(), id="W2", start=(2.9, 0.0))]
    found = detect_openings(points, pieces, STOREY, station=station, sensors=sensors, settings=SETTINGS)
    assert found.merge == (("W1", "W2"),)
    assert found.doors == ()


def test_two_collinear_walls_ending_at_the_walls_across_the_gap_between_them_ask_for_no_merge():
    # office 6: two partitions either side of a corridor, in one line, each ending at a corridor wall; the
    # rays through the corridor pass between their ends, yet they are two walls
    from dataclasses import replace
    rng = np.random.default_rng(7)
    gap = (2.0, 2.9, 0.0, 2.5)
    points, station, sensors = _scan([face_grid(1, [gap], rng=rng), rays_through(gap, SENSOR, rng=rng)])
    pieces = [replace(host_wall(), id="W1", end=(2.0, 0.0)), replace(host_wall(), id="W2", start=(2.9, 0.0))]
    corridor = [replace(host_wall(), id=name, start=(x, -3.0), end=(x, 3.0), width=0.12)
                for name, x in (("W3", 2.06), ("W4", 2.84))]
    found = detect_openings(points, pieces + corridor, STOREY, station=station, sensors=sensors, settings=SETTINGS)
    assert found.merge == ()


def test_without_sensor_positions_they_are_estimated_and_the_window_is_still_found():
    rng = np.random.default_rng(8)
    hole = (1.2, 2.4, 0.9, 2.1)
    ang = np.linspace(0, 2 * np.pi, 90, endpoint=False)
    r = np.repeat(np.geomspace(0.02, 1.5, 40), 90)
    ceiling = np.column_stack([SENSOR[0] + r * np.cos(np.tile(ang, 40)), SENSOR[1] + r * np.sin(np.tile(ang, 40)),
                               np.full(r.size, 2.45)])
    points = np.vstack([face_grid(1, [hole], rng=rng), rays_through(hole, SENSOR, rng=rng), ceiling])
    windows, _ = detect_openings(points, [host_wall(exterior=True)], STOREY, settings=SETTINGS)
    assert len(windows) == 1 and abs(windows[0].width - 1.2) <= 0.03


def _window_beside_a_wardrobe(seed):
    rng = np.random.default_rng(seed)
    hole = (1.2, 2.4, 0.9, 2.1)
    # a wardrobe in front of the wall right of the window hides the face behind it: its shadow, cast from the
    # sensor onto the face, touches the window
    x0, x1, front, top = 2.42, 3.4, 0.5, 2.0
    wardrobe = box_points(x0, x1, 0.4, front, 0.0, top)
    scale = (SENSOR[1] - HALF) / (SENSOR[1] - front)      # the wardrobe's front seen from the sensor, on the face
    shadow = (SENSOR[0] + (x0 - SENSOR[0]) * scale, SENSOR[0] + (x1 - SENSOR[0]) * scale, 0.0,
              SENSOR[2] + (top - SENSOR[2]) * scale)
    points, station, sensors = _scan([face_grid(1, [hole], rng=rng, hidden=[shadow]), wardrobe,
                                      rays_through(hole, SENSOR, rng=rng)])
    return detect_openings(points, [host_wall(exterior=True)], STOREY, station=station, sensors=sensors,
                           settings=SETTINGS)


def test_a_shadow_beside_a_window_does_not_widen_it():
    windows, doors = _window_beside_a_wardrobe(9)
    assert doors == ()
    (w,) = windows
    assert abs(w.width - 1.2) <= 0.03 and abs(w.position[0] - 1.8) <= 0.03


def test_a_window_jamb_no_station_saw_is_reported_unseen_with_a_lower_confidence():
    (hidden,), _ = _window_beside_a_wardrobe(9)
    assert hidden.unseen_edges == ("end",)          # the wall's direction runs from the window to the wardrobe
    assert hidden.confidence == pytest.approx(0.75)  # three of its four edges seen
    points, walls, storey, station, sensors = _open_window(1)
    (seen,), _ = detect_openings(points, walls, storey, station=station, sensors=sensors, settings=SETTINGS)
    assert seen.unseen_edges == () and seen.confidence == 1.0


def test_an_unseen_jamb_says_how_far_the_window_may_reach_before_the_wall_s_face_resumes():
    (hidden,), _ = _window_beside_a_wardrobe(9)
    # the wardrobe's shadow on the face ends where its far side, seen from the sensor, meets the wall
    scale = (SENSOR[1] - HALF) / (SENSOR[1] - 0.5)
    shadow_end = SENSOR[0] + (3.4 - SENSOR[0]) * scale
    end = hidden.position[0] + hidden.width / 2
    ((edge, reach),) = hidden.unseen_reach
    assert edge == "end" and abs(end + reach - shadow_end) <= 0.1
    assert end <= 2.4 + 0.03 <= end + reach             # the true jamb (2.4 m) lies within the span given
    points, walls, storey, station, sensors = _open_window(1)
    (seen,), _ = detect_openings(points, walls, storey, station=station, sensors=sensors, settings=SETTINGS)
    assert seen.unseen_reach == ()


def test_a_jamb_hidden_next_to_another_opening_may_reach_no_farther_than_that_opening():
    rng = np.random.default_rng(9)
    window, door = (1.2, 2.4, 0.9, 2.1), (3.3, 4.2, 0.0, 2.1)
    # a wardrobe hides the wall between a window and a doorway, and the doorway's start: past the wardrobe's
    # shadow the wall's face resumes only beyond the doorway (going right) or the window (going left)
    x0, x1, front, top = 2.42, 3.4, 0.5, 2.2
    scale = (SENSOR[1] - HALF) / (SENSOR[1] - front)
    shadow = (SENSOR[0] + (x0 - SENSOR[0]) * scale, SENSOR[0] + (x1 - SENSOR[0]) * scale, 0.0,
              SENSOR[2] + (top - SENSOR[2]) * scale)
    points, station, sensors = _scan([face_grid(1, [window, door], rng=rng, hidden=[shadow]),
                                      box_points(x0, x1, 0.4, front, 0.0, top), rays_through(window, SENSOR, rng=rng),
                                      rays_through((shadow[1],) + door[1:], SENSOR, rng=rng)])
    (w,), (d,) = detect_openings(points, [host_wall(exterior=True)], STOREY, station=station, sensors=sensors,
                                 settings=SETTINGS)
    w_end, d_start = w.position[0] + w.width / 2.0, d.position[0] - d.width / 2.0
    assert w.unseen_edges == ("end",) and d.unseen_edges == ("start",)
    # each may reach the other's edge, not through it to the face beyond
    assert dict(w.unseen_reach)["end"] == pytest.approx(d_start - w_end, abs=0.005)
    assert dict(d.unseen_reach)["start"] == pytest.approx(d_start - w_end, abs=0.005)
    assert w_end <= 2.4 + 0.03 and d_start - dict(d.unseen_reach)["start"] <= 3.3


def test_a_jamb_hidden_next_to_a_junction_may_reach_no_farther_than_the_face_of_the_wall_meeting_the_host():
    rng = np.random.default_rng(9)
    hole = (1.2, 2.4, 0.9, 2.1)
    # the wardrobe's shadow on the host runs to 3.64 m; a wall 0.2 m thick meets the host at 3.4 m, its face at 3.3
    x0, x1, front, top = 2.42, 3.4, 0.5, 2.0
    scale = (SENSOR[1] - HALF) / (SENSOR[1] - front)
    shadow = (SENSOR[0] + (x0 - SENSOR[0]) * scale, SENSOR[0] + (x1 - SENSOR[0]) * scale, 0.0,
              SENSOR[2] + (top - SENSOR[2]) * scale)
    points, station, sensors = _scan([face_grid(1, [hole], rng=rng, hidden=[shadow]),
                                      box_points(x0, x1, 0.4, front, 0.0, top), rays_through(hole, SENSOR, rng=rng)])
    across = Wall("W2", "Level 0", (3.4, 0.0), (3.4, -3.0), 0.2, HEIGHT)     # no ray through the window meets it
    (w,), _ = detect_openings(points, [host_wall(exterior=True), across], STOREY, station=station,
                              sensors=sensors, settings=SETTINGS)
    end = w.position[0] + w.width / 2.0
    assert w.unseen_edges == ("end",)
    assert end + dict(w.unseen_reach)["end"] == pytest.approx(3.3, abs=0.005)


def test_a_window_in_a_thick_wall_seen_only_on_its_reveals_and_sill_is_found():
    from dataclasses import replace
    rng = np.random.default_rng(10)
    half = 0.25
    wall = replace(host_wall(exterior=True), width=2 * half)
    hole = (1.2, 2.4, 0.9, 2.1)
    face = face_grid(1, [hole], rng=rng)
    face[:, 1] += half - HALF
    # no ray right through (seen steeply, the far side is dark): only the sill top and the jambs inside the wall
    y, x = np.meshgrid(np.arange(-half, half - 0.12, 0.01), np.arange(1.21, 2.39, 0.01))
    sill = np.column_stack([x.ravel(), y.ravel(), np.full(x.size, 0.9)])
    y, z = np.meshgrid(np.arange(-half, half - 0.12, 0.01), np.arange(0.91, 2.09, 0.01))
    jambs = np.vstack([np.column_stack([np.full(y.size, u), y.ravel(), z.ravel()]) for u in (1.2, 2.4)])
    points, station, sensors = _scan([face, sill, jambs])
    windows, doors = detect_openings(points, [wall], STOREY, station=station, sensors=sensors, settings=SETTINGS)
    assert doors == ()
    (w,) = windows
    assert abs(w.width - 1.2) <= 0.03 and abs(w.sill - 0.9) <= 0.03


def test_a_duplicate_wall_piece_a_few_degrees_off_over_the_window_does_not_block_it():
    rng = np.random.default_rng(1)
    hole = (1.2, 2.4, 0.9, 2.1)
    points, station, sensors = _scan([face_grid(1, [hole], rng=rng), rays_through(hole, SENSOR, rng=rng)])
    duplicate = Wall("W2", "Level 0", (1.0, -0.04), (2.6, 0.04), 0.16, 2.5, exterior=True)   # ~3 degrees off
    windows, _ = detect_openings(points, [host_wall(exterior=True), duplicate], STOREY, station=station,
                                 sensors=sensors, settings=SETTINGS)
    (w,) = [w for w in windows if w.host_wall_id == "W1"]
    assert abs(w.width - 1.2) <= 0.03 and w.position[0] == pytest.approx(1.8, abs=0.03)


@pytest.mark.parametrize("width, offset", [(0.4, 0.0), (0.2, 0.06), (0.1, 0.0)])
def test_a_window_is_measured_on_the_faces_the_points_show_when_the_wall_width_or_line_is_off(width, offset):
    rng = np.random.default_rng(1)
    hole = (1.2, 2.4, 0.9, 2.1)
    points, station, sensors = _scan([face_grid(1, [hole], rng=rng), face_grid(-1, [hole], rng=rng),
                                      rays_through(hole, SENSOR, rng=rng)])
    wall = Wall("W1", "Level 0", (0.0, offset), (5.0, offset), width, 2.5)
    windows, doors = detect_openings(points, [wall], STOREY, station=station, sensors=sensors, settings=SETTINGS)
    (w,) = windows
    assert doors == ()
    assert abs(w.width - 1.2) <= 0.03 and abs(w.height - 1.2) <= 0.03 and abs(w.sill - 0.9) <= 0.03
    assert w.position[1] == pytest.approx(offset, abs=1e-9)   # on the wall's own centre-line


def test_a_doorway_seen_from_far_past_door_leaves_standing_in_a_corridor_is_still_a_door():
    # the doorway at a corridor's end, seen only from 12 m away (points 10 cm apart) past two door leaves
    # standing open 4 and 5 m in front of it: most of the wall around it is hidden, few rays pass through
    sensor = np.array([2.5, 12.0, 1.5])
    doorway = (2.0, 3.1, 2.1)
    rects = [(1, HALF, (0.0, doorway[0]), (0.0, HEIGHT)), (1, HALF, (doorway[1], 5.0), (0.0, HEIGHT)),
             (1, HALF, doorway[:2], (doorway[2], HEIGHT)),
             (2, 0.0, (-20.0, 25.0), (-40.0, -HALF)),          # the ground outside
             (2, 0.0, (0.0, 5.0), (HALF, 13.0)), (2, HEIGHT, (0.0, 5.0), (HALF, 13.0)),   # floor, ceiling
             (1, 4.0, (0.9, 2.35), (0.0, 2.1)), (1, 5.0, (2.72, 4.0), (0.0, 2.1))]        # the two leaves
    points = cast_rays(sensor, rects, step_deg=0.5, azimuths=(-150, -30), elevations=(-60, 60))
    windows, doors = detect_openings(points, [host_wall(exterior=True)], STOREY,
                                     station=np.zeros(len(points), dtype=np.int32), sensors=sensor[None],
                                     settings=SETTINGS)
    assert windows == ()
    (d,) = doors
    assert abs(d.position[0] - 2.55) <= 0.35          # where the doorway is (evaluate's matching radius)
    assert d.height >= 1.8 and d.width <= 1.1 + 0.03   # a door's height; no wider than the doorway


def test_leaving_the_floor_and_ceiling_out_of_the_walls_points_gives_the_same_openings():
    # the doorway at a corridor's end with its floor and ceiling scanned up to the wall: the slabs' points are
    # left out of what is gathered near the wall (the speed-up), and the door found is the same
    sensor = np.array([2.5, 6.0, 1.5])
    doorway = (2.0, 3.1, 2.1)
    rects = [(1, HALF, (0.0, doorway[0]), (0.0, HEIGHT)), (1, HALF, (doorway[1], 5.0), (0.0, HEIGHT)),
             (1, HALF, doorway[:2], (doorway[2], HEIGHT)),
             (2, 0.0, (-20.0, 25.0), (-40.0, -HALF)),
             (2, 0.0, (0.0, 5.0), (HALF, 7.0)), (2, HEIGHT, (0.0, 5.0), (HALF, 7.0))]
    points = cast_rays(sensor, rects, step_deg=0.4, azimuths=(-150, -30), elevations=(-70, 70))
    found = [detect_openings(points, [host_wall(exterior=True)], STOREY, station=np.zeros(len(points), dtype=np.int32),
                             sensors=sensor[None], settings=replace(SETTINGS, slab_band=band))
             for band in (0.0, SETTINGS.slab_band)]
    (kept,), (left_out,) = (doors for _, doors in found)
    assert SETTINGS.slab_band > 0.0
    assert abs(kept.position[0] - 2.55) <= 0.05 and abs(kept.height - 2.1) <= 0.05   # points 4 cm apart
    assert left_out.width == pytest.approx(kept.width, abs=0.005)
    assert left_out.height == pytest.approx(kept.height, abs=0.005)
    assert left_out.position == pytest.approx(kept.position, abs=0.005)


def test_an_open_leaf_standing_where_the_seen_cells_begin_is_the_hinge_jamb_the_face_stopped_short_of():
    from scan2bim.openings.detect_openings import _leaf_jamb
    from scan2bim.openings.door_swing import door_swing
    from scan2bim.openings.measure_openings import Measured
    from scan2bim.openings.project_to_wall import WallPoints, wall_frame

    frame = wall_frame(host_wall(), floor=0.0)
    rng = np.random.default_rng(11)
    # the leaf, open square to the wall at the hinge jamb (2.0 m along it), on the left side
    depth, v = np.meshgrid(np.arange(0.1, 0.85, 0.01), np.arange(0.0, 2.05, 0.01))
    leaf = WallPoints(np.full(depth.size, 2.0) + rng.normal(0.0, 0.002, depth.size), HALF + 0.02 + depth.ravel(),
                      v.ravel(), np.arange(depth.size))
    # the face stopped 0.25 m short of the hinge (the leaf's shadow), the seen cells begin at the jamb
    short = Measured(1.75, 2.9, 0.0, 2.1, 1, shadowed=(("u0", 2.0),))
    assert door_swing(leaf, frame, short.u0, short.u1, settings=SETTINGS) is None    # no leaf beside 1.75 m
    door, swing = _leaf_jamb(leaf, frame, short, None, SETTINGS)
    assert (door.u0, door.u1) == (2.0, 2.9) and door.unseen == ()
    assert swing is not None and (swing.hinge, swing.side) == ("start", "left")
    # no leaf there: the face's edge stands, nothing is claimed
    nothing = WallPoints(np.zeros(0), np.zeros(0), np.zeros(0), np.zeros(0, dtype=np.int64))
    assert _leaf_jamb(nothing, frame, short, None, SETTINGS) == (short, None)


def _door_beside_its_leaf(sensor, hinge=2.9):
    """The openings a station at ``sensor`` finds in an exterior wall seen from inside, with a doorway from
    2.0 m to ``hinge`` whose leaf stands open square to the wall at its hinge, on the station's side."""
    doorway = (2.0, hinge, 2.1)
    rects = [(1, HALF, (0.0, doorway[0]), (0.0, HEIGHT)), (1, HALF, (doorway[1], 5.0), (0.0, HEIGHT)),
             (1, HALF, doorway[:2], (doorway[2], HEIGHT)),
             (0, hinge, (HALF + 0.02, HALF + 0.87), (0.0, 2.05)),                 # the leaf
             (2, 0.0, (-20.0, 25.0), (-40.0, -HALF)),                            # the ground outside
             (2, 0.0, (0.0, 5.0), (HALF, 7.0)), (2, HEIGHT, (0.0, 5.0), (HALF, 7.0))]
    points = cast_rays(sensor, rects, step_deg=0.25, azimuths=(-175, -5), elevations=(-75, 75))
    return detect_openings(points, [host_wall(exterior=True)], STOREY, station=np.zeros(len(points), dtype=np.int32),
                           sensors=sensor[None], settings=SETTINGS)


def test_a_face_resuming_a_little_past_the_leaf_it_hid_behind_puts_the_hinge_jamb_at_the_leaf():
    # nonmanhattan 12's entrance door: the station stands on the opening's side of the leaf, which hides the
    # face for 0.11 m beyond the hinge (near enough for the leaf to be found beside the face's edge); the
    # door came out 0.11 m too wide
    _, (door,) = _door_beside_its_leaf(np.array([2.64, 3.0, 1.5]))
    assert door.swing is not None and door.swing.hinge == "end"
    assert abs(door.width - 0.9) <= 0.03 and abs(door.position[0] - 2.45) <= 0.02


def test_a_station_beyond_the_leaf_sees_the_face_up_to_the_hinge_jamb_and_keeps_it():
    # beyond the leaf, the station sees the face to the jamb and no ray through the doorway beside the leaf
    _, (door,) = _door_beside_its_leaf(np.array([3.2, 3.0, 1.5]))
    assert door.swing is not None and door.swing.hinge == "end"
    assert abs(door.width - 0.9) <= 0.03 and abs(door.position[0] - 2.45) <= 0.02


def test_a_doorway_whose_foot_no_ray_reached_stands_on_the_floor_unless_wall_shows_under_it():
    from scan2bim.openings.detect_openings import _on_the_floor
    from scan2bim.openings.measure_openings import Measured
    from scan2bim.openings.project_to_wall import wall_frame

    frame = wall_frame(host_wall(), floor=0.0)
    u, v = [g.ravel() for g in np.meshgrid(np.arange(0.005, 5.0, 0.015), np.arange(0.005, HEIGHT, 0.015))]
    beside = (u < 2.0) | (u > 2.9) | (v > 2.1)                   # the face around a doorway 2.0-2.9 m
    found = Measured(2.0, 2.9, 0.16, 2.1, 2, float("nan"), float("nan"))   # its foot (0.16 m) not reached
    assert _on_the_floor((u[beside], v[beside]), found, frame, SETTINGS).v0 == 0.0
    under = beside | (v < 0.16)                                  # the wall's face under it: a low opening
    assert _on_the_floor((u[under], v[under]), found, frame, SETTINGS) == found
    window = Measured(2.0, 2.9, 0.9, 2.1, 2, float("nan"), float("nan"))    # a window's sill stays
    assert _on_the_floor((u[beside], v[beside]), window, frame, SETTINGS) == window


def test_the_warning_for_a_jamb_no_station_saw_says_how_far_the_window_can_reach(caplog):
    import logging
    import re
    with caplog.at_level(logging.WARNING, logger="scan2bim.openings.detect_openings"):
        (hidden,), _ = _window_beside_a_wardrobe(9)
    (message,) = [r.getMessage() for r in caplog.records if "no station saw" in r.getMessage()]
    reach = float(re.search(r"its end up to ([0-9.]+) m along", message).group(1))
    # the face resumes where the wardrobe's shadow ends; the true jamb (2.4 m) lies between the two
    scale = (SENSOR[1] - HALF) / (SENSOR[1] - 0.5)
    assert reach == pytest.approx(SENSOR[0] + (3.4 - SENSOR[0]) * scale, abs=0.05)
    assert hidden.position[0] + hidden.width / 2.0 <= 2.4 + 0.03 < reach


def test_a_window_split_by_a_shadow_takes_the_sill_and_head_its_seen_part_showed():
    # a door leaf's shadow split a window: measured from one side across the shadow to the far reveal, its
    # sill and head went unseen (the shadow's rows); the part beyond the shadow saw them
    from scan2bim.openings.detect_openings import _apart, _Found
    from scan2bim.openings.project_to_wall import wall_frame
    frame = wall_frame(host_wall(exterior=True), floor=0.0)
    whole = _Found(frame, "window", None, 2.13, 2.92, 0.68, 2.28, 40, None, unseen=("v0", "v1"),
                   limits=(("v0", 0.5), ("v1", 2.4)))
    part = _Found(frame, "window", None, 2.56, 2.925, 0.662, 1.880, 600, None, unseen=("u0",),
                  limits=(("u0", 2.12),))
    (one,) = _apart([part, whole])
    assert (one.u0, one.u1, one.v0, one.v1) == (2.13, 2.92, 0.662, 1.880)
    assert one.unseen == () and one.limits == ()


def test_run_warns_of_the_wall_behind_a_wardrobe_where_a_window_or_door_may_hide(caplog):
    import logging
    rng = np.random.default_rng(11)
    # a wardrobe 1 m wide and 2 m tall, 0.4 m in front of the face: its shadow is wider and taller on the face
    x0, x1, front, top = 3.0, 4.0, 0.5, 2.0
    scale = (SENSOR[1] - HALF) / (SENSOR[1] - front)
    shadow = (SENSOR[0] + (x0 - SENSOR[0]) * scale, SENSOR[0] + (x1 - SENSOR[0]) * scale, 0.0,
              SENSOR[2] + (top - SENSOR[2]) * scale)
    points, station, sensors = _scan([face_grid(1, [], rng=rng, hidden=[shadow]),
                                      box_points(x0, x1, 0.4, front, 0.0, top)])
    with caplog.at_level(logging.WARNING, logger="scan2bim.openings.detect_openings"):
        found = detect_openings(points, [host_wall(exterior=True)], STOREY, station=station, sensors=sensors,
                                settings=SETTINGS)
    assert found.windows == () and found.doors == ()
    (patch,) = found.hidden
    assert patch[0] == "W1"
    assert abs(patch[1] - shadow[0]) <= 0.1 and abs(patch[2] - shadow[1]) <= 0.1 and patch[4] >= top
    (message,) = [r.getMessage() for r in caplog.records if "no station saw" in r.getMessage()]
    assert "W1 at %.2f-" % patch[1] in message and "check on site" in message


def test_a_closed_door_in_a_wall_whose_faces_turn_off_its_centre_line_is_found_and_sized():
    # the wall is drawn along its direction, its scanned faces turn 0.8 degrees off it: 2.7 cm across at the door
    # near the wall's end, most of its 3 cm recess (nonmanhattan seed 6's closed door was lost, then 10.6 cm narrow)
    rng = np.random.default_rng(12)
    hole = (4.0, 4.9, 0.0, 2.1)
    x, z = np.meshgrid(np.arange(4.005, 4.895, 0.015), np.arange(0.005, 2.09, 0.015))
    leaf = np.column_stack([x.ravel(), np.full(x.size, HALF - 0.03) + rng.normal(0, 0.002, x.size), z.ravel()])
    points, station, sensors = _scan([face_grid(1, [hole], rng=rng), face_grid(-1, [hole], rng=rng), leaf])
    turn = np.radians(0.8)
    c, s = np.cos(turn), np.sin(turn)
    xy = points[:, :2] - [2.5, 0.0]
    points = np.column_stack([2.5 + c * xy[:, 0] - s * xy[:, 1], s * xy[:, 0] + c * xy[:, 1], points[:, 2]])
    windows, doors = detect_openings(points, [host_wall()], STOREY, station=station, sensors=sensors,
                                     settings=SETTINGS)
    assert windows == ()
    (d,) = doors
    assert d.state == "closed" and abs(d.width - 0.9) <= 0.03 and abs(d.height - 2.1) <= 0.03


def test_a_window_seen_on_both_faces_takes_each_jamb_from_the_face_that_stops_nearer_it():
    rng = np.random.default_rng(21)
    hole = (1.2, 2.4, 0.9, 2.1)
    # one face scanned in columns 9 cm apart, its last ones 7 and 8 cm out from the jambs; the other dense.
    # No face reaches into the window, so the dense face's edges are its jambs; the faces' average was not
    u, v = [g.ravel() for g in np.meshgrid(np.arange(0.05, 5.0, 0.09), np.arange(STEP / 2, HEIGHT, STEP))]
    keep = ~((u > hole[0]) & (u < hole[1]) & (v > hole[2]) & (v < hole[3]))
    sparse = np.column_stack([u[keep], np.full(keep.sum(), HALF) + rng.normal(0, 0.002, keep.sum()), v[keep]])
    points, station, sensors = _scan([sparse, face_grid(-1, [hole], rng=rng), rays_through(hole, SENSOR, rng=rng)])
    (w,), _ = detect_openings(points, [host_wall()], STOREY, station=station, sensors=sensors, settings=SETTINGS)
    assert abs(w.position[0] - w.width / 2.0 - 1.2) <= 0.01 and abs(w.position[0] + w.width / 2.0 - 2.4) <= 0.01


def test_an_open_door_s_hinge_jamb_is_taken_from_the_face_its_leaf_does_not_stand_in_front_of():
    # a doorway at 2.0-2.9 m, its leaf open square to the wall on the left side, hinged at the start jamb: 4 cm
    # thick, it stands inside the opening there and hides the hinge's lining; one station in each room. On
    # the leaf's side the face near the hinge lies in the leaf's shadow and the leaf's edge in the face band,
    # 4 cm inside the jamb: the faces' average put the jamb 2 cm in. The other face stops at the jamb.
    door, leaf_at = (2.0, 2.9, 2.1), 2.04
    faces = [(1, side * HALF, span, (0.0, HEIGHT)) for side in (1, -1) for span in ((0.0, door[0]), (door[1], 5.0))]
    faces += [(1, side * HALF, door[:2], (door[2], HEIGHT)) for side in (1, -1)]
    rects = faces + [(0, door[1], (-HALF, HALF), (0.0, door[2])), (2, door[2], door[:2], (-HALF, HALF)),
                     (0, leaf_at, (HALF, HALF + 0.85), (0.0, 2.05)),                       # the leaf
                     (2, 0.0, (-1.0, 6.0), (-4.0, 4.0)), (2, HEIGHT, (-1.0, 6.0), (-4.0, 4.0)),   # floor, ceiling
                     (1, 4.0, (-1.0, 6.0), (0.0, HEIGHT)), (1, -4.0, (-1.0, 6.0), (0.0, HEIGHT))]  # the rooms' far walls
    sensors = np.array([[3.5, 2.0, 1.5], [1.4, -2.0, 1.5]])
    scans = [cast_rays(s, rects, step_deg=0.3, azimuths=(-180, 180), elevations=(-70, 70)) for s in sensors]
    points = np.vstack(scans)
    station = np.repeat(np.arange(2, dtype=np.int32), [len(s) for s in scans])
    windows, doors = detect_openings(points, [host_wall()], STOREY, station=station, sensors=sensors,
                                     settings=SETTINGS)
    (d,) = doors
    assert d.swing is not None and (d.swing.hinge, d.swing.side) == ("start", "left")
    assert abs(d.position[0] - d.width / 2.0 - door[0]) <= 0.01
    assert abs(d.position[0] + d.width / 2.0 - door[1]) <= 0.01
