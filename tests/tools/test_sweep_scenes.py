"""tools/sweep_scenes.py: many scenes simulated, run and scored at once, and two sweeps compared."""
import importlib.util
import json

import pytest

from tests.conftest import REPO

_SPEC = importlib.util.spec_from_file_location("sweep_scenes", REPO / "tools" / "sweep_scenes.py")
sweep = importlib.util.module_from_spec(_SPEC)
_SPEC.loader.exec_module(sweep)


def test_scenes_are_read_from_presets_with_seeds_and_seed_ranges():
    assert sweep.parse_scenes("office:1-3, apartment:5,office:2") == [
        ("office", 1), ("office", 2), ("office", 3), ("apartment", 5)]


def test_the_readme_scenes_are_the_forty_nine_it_reports():
    assert len(sweep.parse_scenes(sweep.README_SCENES)) == 49


@pytest.mark.parametrize("text", ["office", "office:", "office:a", "office:3-1", ":1"])
def test_a_malformed_scene_is_refused_with_the_form_it_takes(text):
    with pytest.raises(ValueError, match="office:1-3"):
        sweep.parse_scenes(text)


def test_a_sweep_scores_its_scene_and_a_second_sweep_of_the_same_code_matches_it(tmp_path, capsys):
    assert sweep.main(["--scenes", "small:2", "--workdir", str(tmp_path), "--tag", "a", "--jobs", "1"]) == 0
    first = json.loads((tmp_path / "a" / "summary.json").read_text())
    row, = first["scenes"]
    assert row["scene"] == "small_2"
    # the bundled sample is this scene: every door and window is found
    assert row["doors"]["f1"] == 1.0 and row["windows"]["f1"] == 1.0
    assert first["totals"]["scenes"] == 1 and first["totals"]["window_f1_1"] == 1
    capsys.readouterr()
    assert sweep.main(["--scenes", "small:2", "--workdir", str(tmp_path), "--tag", "b", "--compare", "a",
                       "--jobs", "1"]) == 0
    out = capsys.readouterr().out
    assert "hand-offs differing from a: 0 of 1 scenes" in out
    # a hand-off that a change of the code moved is named, file by file
    moved = tmp_path / "b" / "small_2" / "windows.geojson"
    moved.write_text(moved.read_text().replace('"width": ', '"width": 1', 1))       # 0.9 m becomes 10.9 m
    assert sweep.differing_files(tmp_path, "b", "a", "small_2") == ["windows.geojson"]


def test_a_scene_that_cannot_be_simulated_is_reported_and_fails_the_sweep(tmp_path, capsys):
    assert sweep.main(["--scenes", "nosuchpreset:1", "--workdir", str(tmp_path), "--jobs", "1"]) == 1
    out = capsys.readouterr().out
    assert "nosuchpreset_1" in out and "invalid choice: 'nosuchpreset'" in out
    assert json.loads((tmp_path / "current" / "summary.json").read_text())["totals"]["failed"] == 1


def test_comparing_with_a_sweep_that_never_ran_names_it_before_anything_runs(tmp_path, capsys):
    with pytest.raises(SystemExit):
        sweep.main(["--scenes", "small:2", "--workdir", str(tmp_path), "--compare", "never"])
    assert "no sweep tagged 'never'" in capsys.readouterr().err
    assert not (tmp_path / "scenes").exists()


def test_a_settings_file_goes_to_every_run_and_a_bad_one_is_refused_before_anything_runs(tmp_path, capsys):
    bad = tmp_path / "bad.toml"
    bad.write_text("[openings]\nno_such_key = 1\n")
    with pytest.raises(SystemExit):
        sweep.main(["--scenes", "small:2", "--workdir", str(tmp_path / "w"), "--config", str(bad)])
    assert "no_such_key" in capsys.readouterr().err
    assert not (tmp_path / "w").exists()
    strict = tmp_path / "strict.toml"
    strict.write_text("[openings]\nmin_through_rays = 100000\n")      # no hole has that many rays through it
    assert sweep.main(["--scenes", "small:2", "--workdir", str(tmp_path / "w"), "--config", str(strict),
                       "--jobs", "1"]) == 0
    row, = json.loads((tmp_path / "w" / "current" / "summary.json").read_text())["scenes"]
    assert row["windows"]["f1"] == 0.0


def test_scenes_simulated_with_other_settings_are_kept_apart_from_the_default_ones(tmp_path):
    framed = tmp_path / "framed.toml"
    framed.write_text("[simulate]\nwindow_frame_width = 0.06\n")
    assert sweep.main(["--scenes", "small:2", "--workdir", str(tmp_path), "--tag", "framed", "--jobs", "1",
                       "--simulate-config", str(framed)]) == 0
    manifest = json.loads((tmp_path / "scenes-framed" / "small_2" / "truth" / "manifest.json").read_text())
    assert manifest["settings"]["simulate"]["window_frame_width"] == 0.06
    assert not (tmp_path / "scenes").exists()
