"""The cross-file checks that JSON Schema cannot express (shared with the extension)."""
import pytest

from scan2bim.handoff.cross_checks import cross_check
from tests.handoff_variants import feature, sample_documents


def messages(docs):
    return [(p["file"], p["id"], p["message"]) for p in cross_check(docs)]


def test_the_sample_passes_every_cross_check():
    assert cross_check(sample_documents()) == []


def test_a_wall_whose_ends_coincide_is_zero_length():
    docs = sample_documents()
    feature(docs, "walls.geojson", "W5")["geometry"]["coordinates"] = [[4.0, 0.0], [4.0, 0.0]]
    assert ("walls.geojson", "W5", "the wall is 0 m long: its two ends coincide") in messages(docs)


def test_two_walls_along_the_same_line_overlap():
    docs = sample_documents()
    extra = feature(docs, "walls.geojson", "W5")
    docs["walls.geojson"]["features"].append(
        {"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[6.0, 0.0], [10.0, 0.0]]},
         "properties": dict(extra["properties"], id="W6")})
    assert ("walls.geojson", "W6", "the wall overlaps wall 'W1' for 2 m along the same line") in messages(docs)


def test_walls_that_only_meet_end_to_end_do_not_overlap():
    docs = sample_documents()
    w1 = feature(docs, "walls.geojson", "W1")
    w1["geometry"]["coordinates"] = [[0.0, 0.0], [4.0, 0.0]]
    docs["walls.geojson"]["features"].append(
        {"type": "Feature", "geometry": {"type": "LineString", "coordinates": [[4.0, 0.0], [8.0, 0.0]]},
         "properties": dict(w1["properties"], id="W1b")})
    feature(docs, "doors.geojson", "D2")["properties"]["width"] = 0.8
    assert messages(docs) == []


def test_an_unknown_level_names_the_levels_there_are():
    docs = sample_documents()
    feature(docs, "walls.geojson", "W2")["properties"]["level"] = "Level 1"
    assert ("walls.geojson", "W2", "level 'Level 1' is not in manifest.json (levels: Level 0)") in messages(docs)


def test_an_opening_on_another_level_than_its_wall_is_rejected():
    docs = sample_documents()
    docs["manifest.json"]["levels"].append({"name": "Level 1", "elevation": 3.0, "height": 2.7})
    feature(docs, "windows.geojson", "N3")["properties"]["level"] = "Level 1"
    assert messages(docs) == [("windows.geojson", "N3",
                               "the window is on level 'Level 1' but its host wall 'W2' is on level 'Level 0'")]


def test_a_window_taller_than_its_wall_is_rejected():
    docs = sample_documents()
    feature(docs, "windows.geojson", "N1")["properties"]["height"] = 2.0
    assert messages(docs) == [("windows.geojson", "N1", "the window reaches from 0.9 to 2.9 m above the level, "
                                                        "outside its host wall 'W3' (0 to 2.7 m)")]


def test_a_window_past_the_end_of_its_wall_is_rejected():
    docs = sample_documents()
    feature(docs, "windows.geojson", "N3")["geometry"]["coordinates"] = [8.0, 4.8]
    assert messages(docs) == [("windows.geojson", "N3", "the window runs past the end of its host wall 'W2' "
                                                        "(from 4.3 to 5.3 m along a 5 m wall)")]


def test_two_openings_in_the_same_place_overlap():
    docs = sample_documents()
    feature(docs, "windows.geojson", "N2")["geometry"]["coordinates"] = [5.5, 5.0]
    assert messages(docs) == [("windows.geojson", "N2", "the opening overlaps opening 'N1' in wall 'W3'")]


def test_a_reach_given_for_an_edge_that_was_seen_is_rejected_with_the_edge_named():
    docs = sample_documents()
    props = feature(docs, "windows.geojson", "N1")["properties"]
    props["unseen_edges"], props["unseen_reach"] = ["end"], {"end": 0.3}
    assert messages(docs) == []
    props["unseen_reach"]["start"] = 0.2          # hand-edited: the start was seen
    (problem,) = cross_check(docs)
    assert (problem["id"], problem["path"]) == ("N1", "/features/0/properties/unseen_reach/start")
    assert "'start'" in problem["fix"] and "unseen_edges" in problem["fix"]


def test_coordinates_that_were_not_made_local_are_rejected():
    docs = sample_documents()
    feature(docs, "walls.geojson", "W1")["geometry"]["coordinates"] = [[512340.0, 5403120.0], [512348.0, 5403120.0]]
    assert any(fid == "W1" and "more than 10000 m from the origin" in m for _, fid, m in messages(docs))


@pytest.mark.parametrize("key, value, words", [("width", 300, "wall width 300 m is implausible: it looks like millimetres"),
                                               ("height", 2700, "wall height 2700 m is implausible: it looks like millimetres"),
                                               ("width", 5.0, "wall width 5 m is outside the plausible range 0.02 to 2 m")])
def test_implausible_wall_sizes_are_rejected(key, value, words):
    docs = sample_documents()
    feature(docs, "walls.geojson", "W4")["properties"][key] = value
    assert any(fid == "W4" and m.startswith(words) for _, fid, m in messages(docs))


def test_a_level_listed_twice_is_rejected():
    docs = sample_documents()
    docs["manifest.json"]["levels"].append(dict(docs["manifest.json"]["levels"][0]))
    assert messages(docs) == [("manifest.json", "Level 0", "level 'Level 0' is listed twice")]


def test_a_feature_id_that_differs_from_its_properties_id_is_rejected():
    docs = sample_documents()
    feature(docs, "walls.geojson", "W1")["id"] = "wall-1"
    assert messages(docs) == [("walls.geojson", "W1", "the Feature id 'wall-1' differs from properties.id 'W1'")]


def test_a_path_stays_right_past_a_feature_that_is_not_an_object():
    docs = sample_documents()
    feature(docs, "walls.geojson", "W2")["properties"]["width"] = 300
    docs["walls.geojson"]["features"].insert(0, "not a feature")
    (problem,) = cross_check(docs)
    assert problem["path"] == "/features/2/properties/width"


def test_missing_files_are_skipped():
    assert cross_check({"manifest.json": None, "walls.geojson": None}) == []


@pytest.mark.parametrize("rows, bad", [
    ([[0.6, -0.8, 0.0], [0.8, 0.6, 0.0], [0.0, 0.0, 1.0]], False),
    ([[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]], True),      # a mirror: the storeys upside down
    ([[0.999, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], True),     # rounded to 3 decimals: a stretch
])
def test_a_levelling_rotation_must_be_a_rotation(rows, bad):
    docs = sample_documents()
    docs["manifest.json"]["rotation"] = rows
    found = [m for f, i, m in messages(docs) if f == "manifest.json" and m.startswith("rotation")]
    assert bool(found) == bad
