"""Closed doors on small synthetic walls: a recessed leaf in its frame, seen from either side, and what is not one."""
from dataclasses import replace

import numpy as np
import pytest

from scan2bim.levels.detect_levels import Storey
from scan2bim.openings.detect_openings import detect_openings
from scan2bim.openings.settings import OpeningSettings

from tests.preprocess.openings.synthetic_walls import STEP, face_grid, host_wall

STOREY = Storey("Level 0", 0.0, 2.5)
SENSORS = np.array([[2.5, 2.0, 1.5], [2.5, -2.0, 1.5]])
SETTINGS = OpeningSettings()
DOOR = (2.0, 2.9, 0.0, 2.1)


def _leaf(y, rng, box=DOOR, bottom=0.005):
    u0, u1, v0, v1 = box
    x, z = np.meshgrid(np.arange(u0 + 0.005, u1 - 0.005, STEP), np.arange(bottom, v1 - 0.01, STEP))
    return np.column_stack([x.ravel(), np.full(x.size, y) + rng.normal(0, 0.002, x.size), z.ravel()])


def _detect(parts, stations, wall=None):
    points = np.vstack(parts)
    station = np.concatenate([np.full(len(p), s, dtype=np.int32) for p, s in zip(parts, stations)])
    return detect_openings(points, [wall or host_wall()], STOREY, station=station, sensors=SENSORS,
                           settings=SETTINGS)


def test_a_leaf_seen_from_both_sides_of_a_thin_wall_is_one_closed_door_measured_within_3_cm():
    rng = np.random.default_rng(11)
    thin = replace(host_wall(), width=0.09)
    half = 0.045
    # the leaf (4 cm thick) sits 3 cm behind the left face: 3 cm and 2 cm behind the faces that see it
    left = face_grid(1, [DOOR], rng=rng)
    right = face_grid(-1, [DOOR], rng=rng)
    left[:, 1] += half - 0.1
    right[:, 1] -= half - 0.1
    windows, doors = _detect([left, _leaf(half - 0.03, rng), right, _leaf(half - 0.07, rng)], [0, 0, 1, 1],
                             thin)
    assert windows == ()
    (d,) = doors
    assert d.state == "closed" and d.sill == 0.0
    assert abs(d.width - 0.9) <= 0.03 and abs(d.height - 2.1) <= 0.03
    assert abs(d.position[0] - 2.45) <= 0.03


def test_a_leaf_flush_with_the_far_face_of_a_thick_wall_is_a_closed_door():
    rng = np.random.default_rng(12)
    # seen only from the left: the leaf is 16 cm behind that face, 4 cm before the other one
    windows, doors = _detect([face_grid(1, [DOOR], rng=rng), _leaf(-0.06, rng)], [0, 0])
    assert windows == ()
    (d,) = doors
    assert d.state == "closed" and abs(d.width - 0.9) <= 0.03


def test_a_closed_door_whose_foot_is_hidden_still_reaches_the_floor():
    rng = np.random.default_rng(13)
    # a low box in front hides the face and the leaf below 0.4 m
    windows, doors = _detect([face_grid(1, [DOOR], rng=rng, hidden=[(1.5, 3.4, 0.0, 0.4)]),
                              _leaf(0.07, rng, bottom=0.4)], [0, 0])
    assert windows == ()
    (d,) = doors
    assert d.state == "closed" and d.sill == 0.0 and abs(d.height - 2.1) <= 0.03


def test_a_recessed_panel_wider_than_a_door_or_without_a_head_is_not_a_door():
    rng = np.random.default_rng(14)
    wide = (1.0, 3.8, 0.0, 2.1)
    found = _detect([face_grid(1, [wide], rng=rng), _leaf(0.07, rng, box=wide)], [0, 0])
    assert tuple(found) == ((), ())
    # a recess from floor to ceiling has no head: a niche or a change of wall, not a door in its frame
    full = (2.0, 2.9, 0.0, 2.5)
    found = _detect([face_grid(1, [full], rng=rng), _leaf(0.07, rng, box=(2.0, 2.9, 0.0, 2.51))], [0, 0])
    assert tuple(found) == ((), ())


def test_points_of_the_other_face_seen_from_the_far_side_are_not_a_recess():
    rng = np.random.default_rng(15)
    thin = replace(host_wall(), width=0.06)
    # a plain thin wall scanned from both sides: each side sees only its own face
    left = face_grid(1, [], rng=rng)
    right = face_grid(-1, [], rng=rng)
    left[:, 1] -= 0.07
    right[:, 1] += 0.07
    assert tuple(_detect([left, right], [0, 1], thin)) == ((), ())


def test_a_closed_door_seen_from_both_sides_keeps_the_jamb_one_side_saw_where_the_other_saw_it_at_a_slant():
    from scan2bim.handoff.model import Wall
    from scan2bim.openings.find_closed_doors import find_closed_doors
    from scan2bim.openings.project_to_wall import WallPoints, wall_frame
    from scan2bim.openings.settings import OpeningSettings

    frame = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (4.0, 0.0), 0.12, 2.6), floor=0.0)
    u, v = [g.ravel() for g in np.meshgrid(np.arange(0.005, 4.0, 0.01), np.arange(0.005, 2.6, 0.01))]
    leaf = (u > 1.5) & (u < 2.4) & (v < 2.1)
    left = WallPoints(u, np.where(leaf, 0.03, 0.06), v, np.arange(u.size))
    # from the right, a wall meeting this one hides the face left of the door and the leaf's first 0.2 m
    hidden = (u > 1.0) & (u < 1.7)
    right = WallPoints(u[~hidden], np.where(leaf, -0.03, -0.06)[~hidden], v[~hidden], np.arange((~hidden).sum()))
    both = WallPoints(np.r_[left.u, right.u], np.r_[left.n, right.n], np.r_[left.v, right.v],
                      np.arange(left.u.size + right.u.size))
    side = np.r_[np.ones(left.u.size), -np.ones(right.u.size)]
    (door,) = find_closed_doors(both, side, frame, settings=OpeningSettings())
    assert abs(door.u0 - 1.5) <= 0.02 and abs(door.u1 - 2.4) <= 0.02


def test_a_closed_door_seen_between_sparse_scan_columns_is_measured_on_its_reveals_not_the_last_columns():
    rng = np.random.default_rng(17)
    # a far station's columns on the face fall 9 cm apart: the last ones beside the door stand 6 and 3 cm out
    # from its jambs. Its reveals, between the face and the leaf 6 cm behind it, are the jambs themselves
    u, v = [g.ravel() for g in np.meshgrid(np.arange(0.05, 5.0, 0.09), np.arange(STEP / 2, 2.5, STEP))]
    keep = ~((u > DOOR[0]) & (u < DOOR[1]) & (v < DOOR[3]))
    face = np.column_stack([u[keep], np.full(keep.sum(), 0.1) + rng.normal(0, 0.002, keep.sum()), v[keep]])
    depth, height = [g.ravel() for g in np.meshgrid(np.arange(0.012, 0.05, 0.008), np.arange(0.05, 2.05, 0.05))]
    reveals = [np.column_stack([np.full(depth.size, at), 0.1 - depth, height]) for at in DOOR[:2]]
    windows, doors = _detect([face, _leaf(0.04, rng), *reveals], [0, 0, 0, 0])
    assert windows == ()
    (d,) = doors
    assert d.state == "closed"
    assert abs(d.position[0] - d.width / 2.0 - DOOR[0]) <= 0.01 and abs(d.width - 0.9) <= 0.01


def test_of_the_two_sides_faces_the_one_stopping_nearer_the_leaf_gives_the_jamb():
    rng = np.random.default_rng(18)
    # seen from both sides of a 0.2 m wall, the leaf 6 cm behind the left face: the left face's scan columns
    # fall 9 cm apart (the last ones 6 and 3 cm out from the jambs), the right face is dense. No face reaches
    # into the opening, so the right face's edges are the jambs; their average with the left's was not
    u, v = [g.ravel() for g in np.meshgrid(np.arange(0.05, 5.0, 0.09), np.arange(STEP / 2, 2.5, STEP))]
    keep = ~((u > DOOR[0]) & (u < DOOR[1]) & (v < DOOR[3]))
    left = np.column_stack([u[keep], np.full(keep.sum(), 0.1) + rng.normal(0, 0.002, keep.sum()), v[keep]])
    windows, doors = _detect([left, _leaf(0.04, rng), face_grid(-1, [DOOR], rng=rng), _leaf(0.0, rng)],
                             [0, 0, 1, 1])
    assert windows == ()
    (d,) = doors
    start, end = d.position[0] - d.width / 2.0, d.position[0] + d.width / 2.0
    assert abs(start - DOOR[0]) <= 0.015 and abs(end - DOOR[1]) <= 0.015


def test_a_closed_door_whose_face_was_scanned_in_columns_4_cm_apart_has_its_jambs_half_a_column_in():
    # one side seen from afar: columns 4 cm apart at four offsets to the jambs, no reveal seen. The last
    # columns stand 0-4 cm out from the jambs (2 cm on average); half a column in, at most 2 cm and 1 cm on
    # average
    rng = np.random.default_rng(19)
    errors = []
    for phase in (0.005, 0.015, 0.025, 0.035):
        u, v = [g.ravel() for g in np.meshgrid(np.arange(phase, 5.0, 0.04), np.arange(STEP / 2, 2.5, STEP))]
        keep = ~((u > DOOR[0]) & (u < DOOR[1]) & (v < DOOR[3]))
        face = np.column_stack([u[keep] + rng.normal(0, 0.001, keep.sum()),
                                np.full(keep.sum(), 0.1) + rng.normal(0, 0.002, keep.sum()), v[keep]])
        _, (d,) = _detect([face, _leaf(0.04, rng)], [0, 0])
        errors += [d.position[0] - d.width / 2.0 - DOOR[0], d.position[0] + d.width / 2.0 - DOOR[1]]
    errors = np.abs(errors)
    assert errors.max() <= 0.021 and errors.mean() <= 0.012


def test_a_closed_door_whose_jamb_a_bookcase_hid_says_so_and_how_far_it_may_reach():
    # office 9: a tall bookcase hides the wall from 1.2 to 2.3 m along it, and the first 0.3 m of a 0.9 m leaf
    rng = np.random.default_rng(14)
    shadow = (1.2, 2.3, 0.0, 2.5)
    windows, doors = _detect([face_grid(1, [DOOR], rng=rng, hidden=[shadow]), _leaf(0.07, rng, (2.3, 2.9, 0.0, 2.1))],
                             [0, 0])
    (d,) = doors
    assert windows == () and d.state == "closed"
    assert d.unseen_edges == ("start",) and abs(d.width - 0.6) <= 0.03
    assert dict(d.unseen_reach)["start"] == pytest.approx(1.1, abs=0.05)   # back to where the face resumes


def test_a_closed_door_with_the_face_seen_beyond_both_jambs_has_no_unseen_edge():
    rng = np.random.default_rng(15)
    windows, doors = _detect([face_grid(1, [DOOR], rng=rng), _leaf(0.07, rng)], [0, 0])
    (d,) = doors
    assert d.unseen_edges == () and abs(d.width - 0.9) <= 0.03


def test_a_closed_door_scanned_from_afar_in_points_farther_apart_than_a_cell_is_still_found():
    # nonmanhattan 12: a far station saw the wall and the leaf in points 7 cm apart along it and 6 cm up it,
    # leaving over half the 4 cm cells over the leaf empty
    rng = np.random.default_rng(16)
    u, v = (g.ravel() for g in np.meshgrid(np.arange(0.035, 5.0, 0.07), np.arange(0.03, 2.5, 0.06)))
    leaf = (u > DOOR[0]) & (u < DOOR[1]) & (v < DOOR[3])
    y = np.where(leaf, 0.07, 0.1) + rng.normal(0.0, 0.002, u.size)
    windows, doors = _detect([np.column_stack([u, y, v])], [0])
    (d,) = doors
    assert windows == () and d.state == "closed"
    assert abs(d.width - 0.9) <= 0.07 and abs(d.position[0] - 2.45) <= 0.035     # within a column's spacing
