"""Round trip: write a hand-off, read it back, validate it, compare."""
import json

import pytest

from scan2bim.errors import HandoffError, OutputError
from scan2bim.handoff import (DOOR, WINDOW, Handoff, Level, Manifest, Opening, Room, Source, Swing, Wall,
                              read_handoff, validate_path, write_handoff)
from tests.conftest import EXTENSION, SAMPLE_HANDOFF


def two_storey_handoff():
    """A hand-off using every optional field: two levels, rooms, swing, assumed widths, unseen edges and how far
    they may reach."""
    levels = (Level("Level 0", 0.0, 2.7), Level("Level 1", 3.0, 2.5))
    walls = (
        Wall("W1", "Level 0", (0.0, 0.0), (6.0, 0.0), 0.3, 2.7, exterior=True, confidence=0.91),
        Wall("W2", "Level 0", (6.0, 0.0), (6.0, 4.0), 0.3, 2.7, exterior=True, width_assumed=True),
        Wall("W3", "Level 1", (0.0, 0.0), (6.0, 0.0), 0.25, 2.5, base_offset=0.1, exterior=True),
    )
    windows = (Opening("N1", WINDOW, "W3", "Level 1", (3.0, 0.0), 1.2, 1.3, 0.9, confidence=0.5,
                       unseen_edges=("end", "sill"), unseen_reach=(("end", 0.35), ("sill", 0.9))),)
    doors = (Opening("D1", DOOR, "W1", "Level 0", (1.0, 0.0), 0.9, 2.1, 0.0, state="open",
                     swing=Swing("end", "right")),
             Opening("D2", DOOR, "W2", "Level 0", (6.0, 2.0), 1.0, 2.0, 0.0, state="unknown", confidence=0.667,
                     unseen_edges=("head",)))
    rooms = (Room("R1", "Level 0", "Hall", ((0.15, 0.15), (5.85, 0.15), (5.85, 3.85), (0.15, 3.85)),
                  2.7, 21.09, 56.943, confidence=0.8),)
    manifest = Manifest(levels=levels, origin=(512340.0, 5403120.0, 245.0),
                        sources=(Source("scan.e57", 123456789, "ab" * 32, 4200000),),
                        settings={"walls": {"min_length": 0.5}}, tool_version="0.1.0",
                        command="scan2bim run scan.e57", created="2026-12-14T12:00:00Z", crs="EPSG:25832",
                        rotation=((0.6, -0.8, 0.0), (0.8, 0.6, 0.0), (0.0, 0.0, 1.0)))
    return Handoff(manifest, walls, windows, doors, rooms)


def test_a_hand_off_written_and_read_back_is_unchanged(tmp_path):
    handoff = two_storey_handoff()
    out = write_handoff(handoff, tmp_path / "out")
    assert validate_path(out) == []
    assert read_handoff(out) == handoff


def test_the_sample_read_written_and_read_again_is_unchanged(tmp_path):
    handoff = read_handoff(SAMPLE_HANDOFF)
    out = write_handoff(handoff, tmp_path / "copy")
    assert read_handoff(out) == handoff
    for name in ("walls.geojson", "windows.geojson", "doors.geojson"):
        assert json.loads((out / name).read_text(encoding="utf-8")) == json.loads(
            (SAMPLE_HANDOFF / name).read_text(encoding="utf-8"))


def test_the_written_hand_off_passes_the_extension_validator(tmp_path):
    import sys
    sys.path.insert(0, str(EXTENSION / "lib"))
    from scan2bim_revit.validate import load_and_validate
    out = write_handoff(two_storey_handoff(), tmp_path / "out")
    docs, problems = load_and_validate(str(out))
    assert problems == [] and len(docs["rooms.geojson"]["features"]) == 1


def test_numbers_are_written_as_numbers_rounded_to_the_micrometre(tmp_path):
    handoff = two_storey_handoff()
    wall = handoff.walls[0]
    noisy = Handoff(handoff.manifest, (Wall(wall.id, wall.level, wall.start, (6.000000000001, 0.0), 0.30000000004,
                                            wall.height, exterior=True),) + handoff.walls[1:],
                    handoff.windows, handoff.doors, handoff.rooms)
    walls = json.loads((write_handoff(noisy, tmp_path / "out") / "walls.geojson").read_text(encoding="utf-8"))
    props = walls["features"][0]["properties"]
    assert props["width"] == 0.3 and isinstance(props["width"], float)
    assert walls["features"][0]["geometry"]["coordinates"][1] == [6.0, 0.0]


def test_an_invalid_hand_off_is_not_written(tmp_path):
    handoff = two_storey_handoff()
    bad = Handoff(handoff.manifest, handoff.walls, handoff.windows,
                  (Opening("D9", DOOR, "W9", "Level 0", (1.0, 0.0), 0.9, 2.1, 0.0),), handoff.rooms)
    with pytest.raises(HandoffError, match="host wall 'W9' does not exist") as caught:
        write_handoff(bad, tmp_path / "out")
    assert caught.value.problems and not (tmp_path / "out").exists()
    assert list(tmp_path.iterdir()) == []


def test_a_nan_is_refused_with_a_problem_not_a_json_error(tmp_path):
    handoff = two_storey_handoff()
    wall = handoff.walls[0]
    bad = Handoff(handoff.manifest, (Wall(wall.id, wall.level, wall.start, wall.end, float("nan"), 2.7),)
                  + handoff.walls[1:], handoff.windows, handoff.doors, handoff.rooms)
    with pytest.raises(HandoffError, match="'width' is NaN, which is not a finite number"):
        write_handoff(bad, tmp_path / "out")


def test_an_earlier_hand_off_is_replaced_but_an_unrelated_folder_is_kept(tmp_path):
    first = write_handoff(read_handoff(SAMPLE_HANDOFF), tmp_path / "out")
    write_handoff(two_storey_handoff(), first)
    assert read_handoff(first) == two_storey_handoff()
    unrelated = tmp_path / "photos"
    unrelated.mkdir()
    (unrelated / "me.jpg").write_bytes(b"\xff\xd8")
    with pytest.raises(OutputError, match="not an earlier Scan2BIM output"):
        write_handoff(two_storey_handoff(), unrelated)
    assert [p.name for p in unrelated.iterdir()] == ["me.jpg"]
