"""``scan2bim validate``: exit codes, the one-line summary, problems with their fix, no traceback."""
import subprocess

import pytest

from scan2bim.cli.main import main
from tests.conftest import REPO, SAMPLE_HANDOFF
from tests.handoff_variants import BROKEN, sample_documents, write_folder


def run_validate(capsys, path):
    code = main(["validate", str(path)])
    out, err = capsys.readouterr()
    return code, out, err


def test_the_sample_validates_with_a_one_line_summary(capsys):
    code, out, err = run_validate(capsys, SAMPLE_HANDOFF)
    assert code == 0
    assert out.splitlines() == ["%s: valid hand-off (schema 1.0): 1 level, 5 walls, 3 windows, 2 doors" % SAMPLE_HANDOFF]
    assert err == ""


def test_one_file_of_the_sample_validates_on_its_own_against_this_version_s_schemas(capsys):
    code, out, _ = run_validate(capsys, SAMPLE_HANDOFF / "walls.geojson")
    assert code == 0 and out.strip().endswith("valid hand-off (schema 1.1): 5 walls")


def test_a_hand_off_written_now_is_version_1_1_and_gives_its_unseen_edges_reach(capsys, tmp_path):
    from scan2bim.handoff import write_handoff
    from tests.preprocess.handoff.test_write_handoff import two_storey_handoff
    out_dir = write_handoff(two_storey_handoff(), tmp_path / "out")
    code, out, _ = run_validate(capsys, out_dir)
    assert code == 0 and "valid hand-off (schema 1.1)" in out
    assert '"unseen_reach": {' in (out_dir / "windows.geojson").read_text(encoding="utf-8")


@pytest.mark.parametrize("broken", BROKEN, ids=[b.name for b in BROKEN])
def test_each_broken_variant_exits_1_naming_the_feature_and_the_fix(capsys, tmp_path, broken):
    folder = broken.write(tmp_path / "handoff")
    code, out, err = run_validate(capsys, folder)
    lines = out.splitlines()
    assert code == 1
    where = broken.file + (" [%s]" % broken.id if broken.id else "")
    assert any(line.startswith(where) and broken.message in line and "Fix: " + broken.fix in line
               for line in lines), out
    assert lines[-1] == "%s: %d problem%s" % (folder, len(lines) - 1, "" if len(lines) == 2 else "s")
    assert "Traceback" not in out + err


@pytest.mark.parametrize("content", ["", "{", "[1, 2]", "\x00\xff", '{"type": "FeatureCollection", "features": 5}'])
def test_garbage_in_a_file_is_a_problem_not_a_traceback(capsys, tmp_path, content):
    docs = sample_documents()
    folder = write_folder(tmp_path / "handoff", docs, {"walls.geojson": content})
    code, out, err = run_validate(capsys, folder)
    assert code == 1 and "walls.geojson" in out
    assert "Traceback" not in out + err and "internal error" not in err


def test_a_path_that_does_not_exist_exits_1(capsys, tmp_path):
    code, out, _ = run_validate(capsys, tmp_path / "missing")
    assert code == 1 and "does not exist" in out


def test_a_file_with_an_unknown_name_exits_1(capsys, tmp_path):
    (tmp_path / "plan.json").write_text("{}", encoding="utf-8")
    code, out, _ = run_validate(capsys, tmp_path / "plan.json")
    assert code == 1 and "cannot tell which hand-off file" in out


def test_the_installed_command_rejects_a_truncated_file_without_a_traceback(tmp_path):
    exe = REPO / ".venv" / "bin" / "scan2bim"
    assert exe.is_file(), "the scan2bim command is expected in .venv (run setup.sh)"
    run = subprocess.run([str(exe), "validate", str(BROKEN[-1].write(tmp_path / "truncated"))],
                         capture_output=True, text=True, timeout=120)
    assert run.returncode == 1
    assert "walls.geojson: the JSON ends early: the file is truncated" in run.stdout
    assert run.stdout.splitlines()[-1].endswith("truncated: 1 problem")
    assert "Traceback" not in run.stdout + run.stderr
