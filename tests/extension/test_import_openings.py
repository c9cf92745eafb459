"""Import Windows / Import Doors: hosted in the walls found through their tags."""
import pytest

from tests.extension.revit_import_helpers import (FT, IMPORT, by_name, by_tag, folder, modified_sample, run, settings,
                                                  yes)


@pytest.fixture(scope="module")
def walls_then_openings():
    walls = run("ImportWalls", IMPORT)
    windows = run("ImportWindows", IMPORT, doc=walls.doc)
    doors = run("ImportDoors", IMPORT, doc=windows.doc)
    return walls, windows, doors


def test_windows_imported_later_find_their_host_walls_through_the_tag(walls_then_openings):
    walls, windows, _doors = walls_then_openings
    wall_ids = dict((k, v["id"]) for k, v in by_tag(walls.state, "walls").items())
    placed = by_tag(windows.state, "windows")
    assert sorted(placed) == ["N1", "N2", "N3"]
    assert [placed[n]["host"]["id"] for n in ("N1", "N2", "N3")] == [wall_ids["W3"], wall_ids["W3"], wall_ids["W2"]]


def test_each_window_size_gets_one_type_with_its_width_and_height(walls_then_openings):
    placed = by_tag(walls_then_openings[1].state, "windows")
    assert placed["N1"]["type"] == placed["N2"]["type"] == "Scan2BIM 1200 x 1400"
    assert placed["N3"]["type"] == "Scan2BIM 1000 x 1200"
    assert placed["N1"]["width"]["ft"] == pytest.approx(1.2 * FT, abs=1e-4)
    assert placed["N1"]["height"]["ft"] == pytest.approx(1.4 * FT, abs=1e-4)
    assert placed["N1"]["size_from"] == "type" and placed["N1"]["family"] == "Fixed"


def test_a_window_sits_at_its_sill_height_on_the_host_centre_line(walls_then_openings):
    n1 = by_tag(walls_then_openings[1].state, "windows")["N1"]
    assert n1["sill"]["ft"] == pytest.approx(2.9528, abs=1e-4)
    assert n1["point"]["ft"] == pytest.approx([6.0 * FT, 5.0 * FT, 0.9 * FT], abs=1e-4)
    assert n1["level"] == "Level 1"


def test_doors_get_their_size_types_and_a_zero_sill(walls_then_openings):
    placed = by_tag(walls_then_openings[2].state, "doors")
    assert placed["D1"]["type"] == "Scan2BIM 900 x 2100" and placed["D2"]["type"] == "Scan2BIM 1000 x 2100"
    assert placed["D1"]["width"]["ft"] == pytest.approx(2.9528, abs=1e-4)
    assert placed["D1"]["height"]["ft"] == pytest.approx(6.8898, abs=1e-4)
    assert placed["D1"]["sill"]["ft"] == 0.0 and placed["D1"]["family"] == "Single-Flush"
    assert placed["D1"]["host"]["tag"]["id"] == "W5"
    assert len(walls_then_openings[2].state["windows"]) == 3      # windows untouched


def test_each_button_is_its_own_undo_step(walls_then_openings):
    assert walls_then_openings[2].doc.undo_names == [
        "Scan2BIM: import walls", "Scan2BIM: import windows", "Scan2BIM: import doors"]


def test_windows_without_their_walls_are_skipped_never_placed_unhosted():
    outcome = run("ImportWindows", IMPORT)
    assert outcome.state["windows"] == []
    skipped = [row for row in outcome.result.output.tables[0]["rows"] if row[0] == "skipped"]
    assert sorted(row[2] for row in skipped) == ["N1", "N2", "N3"]
    assert "host wall W3 is not in the model" in skipped[0][4] + skipped[1][4]
    assert "3 to skip (host wall not in the model)" in outcome.alerts[0]


def test_a_family_with_instance_width_and_height_is_sized_per_instance():
    config = settings(window_type="Window-Instance-Size: Standard")
    walls = run("ImportWalls", IMPORT)
    outcome = run("ImportWindows", IMPORT, doc=walls.doc, config=config)
    placed = by_tag(outcome.state, "windows")
    assert set(p["type"] for p in placed.values()) == {"Standard"}
    assert placed["N3"]["size_from"] == "instance"
    assert placed["N3"]["width"]["ft"] == pytest.approx(1.0 * FT, abs=1e-4)
    assert placed["N1"]["height"]["ft"] == pytest.approx(1.4 * FT, abs=1e-4)


def test_a_window_type_that_is_not_loaded_stops_with_an_alert_before_any_change():
    walls = run("ImportWalls", IMPORT)
    from tests.revit_mock.harness import ok
    outcome = run("ImportWindows", IMPORT[:1] + [ok()], doc=walls.doc, config=settings(window_type="Nope: Nope"))
    assert outcome.state["windows"] == []
    assert outcome.doc.undo_names == ["Scan2BIM: import walls"]
    assert "'Nope: Nope' is not loaded" in outcome.alerts[0]


def test_a_window_with_an_edge_the_scan_did_not_see_says_so_in_the_report(tmp_path):
    def hide_an_edge(docs):
        props = docs["windows.geojson"]["features"][0]["properties"]
        props["unseen_edges"], props["confidence"] = ["end"], 0.75

    sample = modified_sample(tmp_path / "handoff", hide_an_edge)
    walls = run("ImportWalls", [folder(sample), yes()])
    outcome = run("ImportWindows", [folder(sample), yes()], doc=walls.doc)
    rows = dict((row[2], row[4]) for row in outcome.result.output.tables[0]["rows"] if row[0] == "created")
    first = sorted(rows)[0]
    assert "the scan did not see its end edge: check the size on site" in rows[first]
    assert all("did not see" not in detail for name, detail in rows.items() if name != first)


def test_how_far_a_door_s_hidden_jamb_may_reach_is_in_its_report_too(tmp_path):
    def hide_a_jamb(docs):
        props = docs["doors.geojson"]["features"][0]["properties"]
        props["unseen_edges"], props["unseen_reach"], props["confidence"] = ["end"], {"end": 0.76}, 0.667

    sample = modified_sample(tmp_path / "handoff", hide_a_jamb)
    walls = run("ImportWalls", [folder(sample), yes()])
    outcome = run("ImportDoors", [folder(sample), yes()], doc=walls.doc)
    rows = dict((row[2], row[4]) for row in outcome.result.output.tables[0]["rows"] if row[0] == "created")
    first = sorted(rows)[0]
    assert "the scan did not see its end edge (it may reach 0.76 m farther at its end): check the size on site" \
        in rows[first]
    assert all("did not see" not in detail for name, detail in rows.items() if name != first)


def test_how_far_an_unseen_edge_may_reach_is_in_the_report(tmp_path):
    def hide_an_edge(docs):
        props = docs["windows.geojson"]["features"][0]["properties"]
        props["unseen_edges"], props["unseen_reach"], props["confidence"] = ["end", "sill"], {"end": 0.35}, 0.5

    sample = modified_sample(tmp_path / "handoff", hide_an_edge)
    walls = run("ImportWalls", [folder(sample), yes()])
    outcome = run("ImportWindows", [folder(sample), yes()], doc=walls.doc)
    rows = dict((row[2], row[4]) for row in outcome.result.output.tables[0]["rows"] if row[0] == "created")
    assert "the scan did not see its end and sill edge (it may reach 0.35 m farther at its end): check the size " \
        "on site" in rows[sorted(rows)[0]]
