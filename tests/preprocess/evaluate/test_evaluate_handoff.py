"""The whole evaluation: self-comparison, origins, empty results and JSON output."""
import dataclasses
import json
import math

import pytest

from scan2bim.errors import ConfigError
from scan2bim.evaluate import EvaluateSettings, evaluate_handoffs, format_evaluation
from scan2bim.handoff import Handoff


def _move_origin(handoff, delta):
    """The same scan geometry written with the origin moved by ``delta`` (x, y, z)."""
    dx, dy, dz = delta
    ox, oy, oz = handoff.manifest.origin

    def move(p):
        return (p[0] - dx, p[1] - dy)

    manifest = dataclasses.replace(
        handoff.manifest, origin=(ox + dx, oy + dy, oz + dz),
        levels=tuple(dataclasses.replace(lv, elevation=lv.elevation - dz) for lv in handoff.manifest.levels))
    return dataclasses.replace(
        handoff, manifest=manifest,
        walls=tuple(dataclasses.replace(w, start=move(w.start), end=move(w.end)) for w in handoff.walls),
        windows=tuple(dataclasses.replace(o, position=move(o.position)) for o in handoff.windows),
        doors=tuple(dataclasses.replace(o, position=move(o.position)) for o in handoff.doors),
        rooms=None if handoff.rooms is None else tuple(
            dataclasses.replace(r, outline=tuple(move(p) for p in r.outline)) for r in handoff.rooms))


def assert_perfect(e):
    assert e.walls.completeness == pytest.approx(1.0)
    assert e.walls.correctness == pytest.approx(1.0)
    assert e.walls.offset == pytest.approx(0.0, abs=1e-9)
    for value in (e.walls.thickness_mae_interior, e.walls.thickness_mae_exterior, e.walls.height_mae):
        assert value == pytest.approx(0.0, abs=1e-9)
    assert e.walls.fragmentation == 1.0
    assert [s.f1 for s in e.endpoints.radii] == [1.0, 1.0, 1.0]
    for openings in (e.windows, e.doors):
        assert openings.f1 == 1.0
        assert openings.host_accuracy == 1.0
        assert openings.width_mae == openings.height_mae == openings.sill_mae == pytest.approx(0.0, abs=1e-9)
    assert e.levels.matched_levels == 1
    assert e.levels.floor_mae == pytest.approx(0.0, abs=1e-9)
    assert e.levels.ceiling_mae == pytest.approx(0.0, abs=1e-9)
    assert e.rooms.mean_iou == pytest.approx(1.0)
    assert e.rooms.overall_iou == pytest.approx(1.0)
    assert e.rooms.volume_mae == pytest.approx(0.0, abs=1e-9)


def test_a_truth_evaluated_against_itself_scores_perfectly(truth_with_rooms):
    assert_perfect(evaluate_handoffs(truth_with_rooms, truth_with_rooms))


def test_a_result_written_with_another_origin_still_scores_perfectly(truth_with_rooms, roundtrip):
    moved = roundtrip(_move_origin(truth_with_rooms, (12.5, -7.25, 1.5)), "moved")
    assert moved.walls[0].start != truth_with_rooms.walls[0].start
    assert moved.manifest.levels[0].elevation == pytest.approx(-1.5)
    assert_perfect(evaluate_handoffs(truth_with_rooms, moved))


def test_the_origin_is_not_ignored_when_only_it_changes(truth, roundtrip):
    # Same local numbers, other origin: the building moved 2 m east and 1 m up in the scan.
    manifest = dataclasses.replace(truth.manifest, origin=tuple(
        v + d for v, d in zip(truth.manifest.origin, (2.0, 0.0, 1.0))))
    e = evaluate_handoffs(truth, roundtrip(dataclasses.replace(truth, manifest=manifest), "other_origin"))
    assert e.walls.completeness < 0.6
    assert e.levels.matched_levels == 0


def test_an_empty_result_scores_zero_and_leaves_the_errors_undefined(truth):
    empty = Handoff(truth.manifest)
    e = evaluate_handoffs(truth, empty)
    assert e.walls.completeness == e.walls.correctness == 0.0
    assert [s.precision for s in e.endpoints.radii] == [0.0, 0.0, 0.0]
    assert e.windows.precision == e.windows.recall == e.doors.f1 == 0.0
    assert math.isnan(e.walls.offset) and math.isnan(e.windows.width_mae)
    assert e.rooms is None


def test_the_figures_serialise_as_strict_json_with_null_for_undefined_errors(truth):
    d = evaluate_handoffs(truth, Handoff(truth.manifest)).to_dict()
    text = json.dumps(d, allow_nan=False)
    back = json.loads(text)
    assert back["walls"]["offset"] is None
    assert back["windows"]["precision"] == 0.0
    assert back["endpoints"]["radii"][1]["radius"] == 0.1
    assert back["settings"]["opening_distance"] == 0.35


def test_a_wider_opening_distance_from_the_settings_matches_farther_openings(truth, roundtrip):
    moved = tuple(dataclasses.replace(o, position=(o.position[0] + 0.4, o.position[1])) for o in truth.doors
                  if o.host_wall_id == "W1")
    result = roundtrip(dataclasses.replace(truth, doors=moved + tuple(
        o for o in truth.doors if o.host_wall_id != "W1")), "moved_door")
    assert evaluate_handoffs(truth, result).doors.matched == 1
    wide = evaluate_handoffs(truth, result, settings=EvaluateSettings(opening_distance=0.5))
    assert wide.doors.matched == 2


def test_a_negative_threshold_is_refused_by_name():
    with pytest.raises(ConfigError, match="angle_tolerance"):
        EvaluateSettings(angle_tolerance=-5.0)


def test_the_table_names_every_family_of_figures(truth_with_rooms):
    table = format_evaluation(evaluate_handoffs(truth_with_rooms, truth_with_rooms))
    for words in ("completeness", "correctness", "thickness MAE", "fragmentation", "5 cm", "20 cm",
                  "doors", "windows", "bias", "floor MAE", "ceiling MAE", "IoU", "volume MAE"):
        assert words in table


def test_a_bias_that_rounds_to_zero_reads_plus_zero_not_minus_zero(truth_with_rooms):
    narrower = tuple(dataclasses.replace(o, width=o.width - 1e-5) for o in truth_with_rooms.windows)
    table = format_evaluation(evaluate_handoffs(truth_with_rooms,
                                                dataclasses.replace(truth_with_rooms, windows=narrower)))
    line = next(row for row in table.splitlines() if row.strip().startswith("windows: bias"))
    assert "width +0.000 m" in line and "-0.000" not in table
