"""scan2bim preview OUTDIR."""
from scan2bim.cli.main import main


def test_preview_draws_the_sample_handoff(sample_handoff, tmp_path, capsys):
    assert main(["preview", str(sample_handoff), "-o", str(tmp_path)]) == 0
    assert (tmp_path / "level_0.png").stat().st_size > 20000
    assert "level_0.png" in capsys.readouterr().out


def test_preview_of_a_folder_that_is_no_handoff_fails_without_a_traceback(tmp_path, capsys):
    assert main(["preview", str(tmp_path / "nothing")]) == 1
    err = capsys.readouterr().err
    assert err.startswith("error:") and "Traceback" not in err


def test_preview_hatches_the_stretches_of_wall_run_stored_as_not_seen(sample_handoff, tmp_path):
    import shutil

    from scan2bim.handoff.read_handoff import read_handoff
    from scan2bim.preview.draw_preview import hidden_file, save_hidden
    folder = tmp_path / "handoff"
    shutil.copytree(sample_handoff, folder)
    wall = read_handoff(folder).walls[0]
    assert main(["preview", str(folder), "-o", str(tmp_path / "before")]) == 0
    (folder / "preview").mkdir(exist_ok=True)
    save_hidden([(wall.id, 0.5, 1.5, 0.0, 2.0)], hidden_file(folder / "preview", 0))
    assert main(["preview", str(folder), "-o", str(tmp_path / "after")]) == 0
    assert (tmp_path / "before" / "level_0.png").read_bytes() != (tmp_path / "after" / "level_0.png").read_bytes()
