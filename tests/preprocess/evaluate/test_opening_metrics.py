"""Window and door precision, recall, size errors and host accuracy."""
import dataclasses

import pytest

from scan2bim.evaluate import evaluate_handoffs
from scan2bim.handoff import Level


def test_deleting_half_the_windows_halves_the_window_recall(truth, roundtrip):
    assert len(truth.windows) == 4
    kept = tuple(o for o in truth.windows if o.id in ("N1", "N4"))
    e = evaluate_handoffs(truth, roundtrip(dataclasses.replace(truth, windows=kept), "half_windows"))
    assert e.windows.recall == pytest.approx(0.5)
    assert e.windows.precision == 1.0
    assert e.windows.f1 == pytest.approx(2 / 3)
    assert e.doors.f1 == 1.0


def test_a_window_moved_beyond_the_match_distance_is_both_missed_and_false(truth, roundtrip):
    # N1 sits at x = 6 in W3 (0..8); 0.4 m along the wall is farther than 0.35 m.
    windows = tuple(dataclasses.replace(o, position=(6.4, 5.0)) if o.id == "N1" else o for o in truth.windows)
    e = evaluate_handoffs(truth, roundtrip(dataclasses.replace(truth, windows=windows), "moved_window"))
    assert e.windows.matched == 3
    assert e.windows.precision == e.windows.recall == pytest.approx(0.75)


def test_size_errors_are_averaged_over_the_matched_windows(truth, roundtrip):
    windows = tuple(dataclasses.replace(o, width=o.width - 0.1, height=o.height + 0.05, sill=o.sill - 0.02)
                    if o.id in ("N1", "N2") else o for o in truth.windows)
    e = evaluate_handoffs(truth, roundtrip(dataclasses.replace(truth, windows=windows), "resized"))
    assert e.windows.width_mae == pytest.approx(0.1 / 2)
    assert e.windows.height_mae == pytest.approx(0.05 / 2)
    assert e.windows.sill_mae == pytest.approx(0.02 / 2)


def test_the_bias_tells_openings_all_too_wide_from_errors_either_way_of_the_same_size(truth, roundtrip):
    wider = tuple(dataclasses.replace(o, width=o.width + 0.02) for o in truth.windows)
    either = tuple(dataclasses.replace(o, width=o.width + (0.02 if k % 2 else -0.02), height=o.height - 0.01)
                   for k, o in enumerate(truth.windows))
    all_wider = evaluate_handoffs(truth, roundtrip(dataclasses.replace(truth, windows=wider), "wider")).windows
    mixed = evaluate_handoffs(truth, roundtrip(dataclasses.replace(truth, windows=either), "either")).windows
    assert all_wider.width_mae == pytest.approx(0.02) and mixed.width_mae == pytest.approx(0.02)
    assert all_wider.width_bias == pytest.approx(0.02) and mixed.width_bias == pytest.approx(0.0, abs=1e-9)
    assert mixed.height_bias == pytest.approx(-0.01)


def test_an_opening_hosted_by_another_wall_than_the_best_match_of_its_true_host_is_a_host_error(truth, roundtrip):
    # Cut W1 (0..8 m) at x = 3: W1b (5 m) is W1's best match, so the entrance door at x = 2,
    # now in W1a, has the wrong host while window N4 at x = 6, in W1b, has the right one.
    w1 = truth.wall("W1")
    walls = tuple(w for w in truth.walls if w.id != "W1") + (
        dataclasses.replace(w1, id="W1a", end=(3.0, 0.0)), dataclasses.replace(w1, id="W1b", start=(3.0, 0.0)))

    def rehost(o):
        if o.host_wall_id != "W1":
            return o
        return dataclasses.replace(o, host_wall_id="W1a" if o.position[0] < 3.0 else "W1b")

    cut = dataclasses.replace(truth, walls=walls, doors=tuple(rehost(o) for o in truth.doors),
                              windows=tuple(rehost(o) for o in truth.windows))
    e = evaluate_handoffs(truth, roundtrip(cut, "cut"))
    assert e.doors.matched == 2 and e.doors.f1 == 1.0
    assert e.doors.host_accuracy == pytest.approx(0.5)
    assert e.windows.host_accuracy == 1.0


def test_openings_on_another_level_do_not_match(truth, roundtrip):
    upper = Level("Level 1", 3.0, 2.7)
    moved = dataclasses.replace(
        truth, manifest=dataclasses.replace(truth.manifest, levels=truth.manifest.levels + (upper,)),
        walls=tuple(dataclasses.replace(w, level="Level 1") for w in truth.walls),
        windows=tuple(dataclasses.replace(o, level="Level 1") for o in truth.windows),
        doors=tuple(dataclasses.replace(o, level="Level 1") for o in truth.doors))
    e = evaluate_handoffs(truth, roundtrip(moved, "upstairs"))
    assert e.windows.matched == e.doors.matched == 0
    assert e.walls.completeness == 0.0


def test_an_unseen_jamb_holds_its_reach_only_when_the_true_jamb_lies_within_it(truth, roundtrip):
    # N4 sits at x = 6 in W1 (0..8), 1.2 m wide. Found 0.2 m short at its end (W1 runs toward +x), the end
    # listed unseen: a reach of 0.3 m covers the true jamb, one of 0.1 m does not.
    def short_end(reach):
        return dataclasses.replace(truth.windows[3], position=(5.9, 0.0), width=1.0, unseen_edges=("end",),
                                   unseen_reach=(("end", reach),))
    for reach, held in ((0.3, 1), (0.1, 0)):
        windows = truth.windows[:3] + (short_end(reach),)
        e = evaluate_handoffs(truth, roundtrip(dataclasses.replace(truth, windows=windows), "reach_%g" % reach))
        assert (e.windows.reach_edges, e.windows.reach_held) == (1, held)
    assert (evaluate_handoffs(truth, truth).windows.reach_edges) == 0
