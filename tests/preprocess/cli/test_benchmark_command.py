"""The benchmark's tiled LAS file: copies side by side, each with its own stations; the stage times it reads."""
import io
from types import SimpleNamespace

import laspy
import numpy as np
import pytest

from scan2bim.cli.benchmark_command import TILED_BY, stage_seconds, tile_las
from scan2bim.cli.run_command import print_profile
from scan2bim.io.read_cloud import read_clouds
from scan2bim.pipeline.run_pipeline import StageRecord


def _scan(path, n=3_000):
    rng = np.random.default_rng(3)
    header = laspy.LasHeader(point_format=0, version="1.2")
    header.scales, header.offsets = [0.001] * 3, [0.0] * 3
    las = laspy.LasData(header)
    las.x, las.y, las.z = rng.uniform(0, 4, n), rng.uniform(0, 3, n), rng.uniform(0, 2.5, n)
    las.point_source_id = np.repeat(np.arange(3, dtype=np.uint16), n // 3)   # three stations
    las.write(str(path))
    return las


def test_each_tiled_copy_has_its_own_stations_beside_the_others(tmp_path):
    source = _scan(tmp_path / "scan.las")
    target = tmp_path / "tiled.las"
    assert tile_las(tmp_path / "scan.las", target, points=7_500, chunk=1_000) == 7_500
    tiled = laspy.read(str(target))
    assert tiled.header.generating_software == TILED_BY
    assert len(tiled.points) == 7_500 and not (tmp_path / "tiled.las.partial").exists()
    copy = np.asarray(tiled.x) // (float(np.ptp(source.x)) + 5.0)    # 0, 1, 2: two whole copies and half a third
    assert np.bincount(copy.astype(int)).tolist() == [3_000, 3_000, 1_500]
    ids = np.asarray(tiled.point_source_id)
    for k in range(3):
        assert set(ids[copy == k].tolist()) <= {3 * k, 3 * k + 1, 3 * k + 2}
    # read back, the copies are eight stations (the half copy holds two), not three seen in three places
    assert len(np.unique(read_clouds(target, progress=False).station)) == 8


def test_the_stage_times_are_read_back_from_the_table_a_run_prints_summed_over_levels():
    records = (StageRecord("read", None, 3.25, 0, 100), StageRecord("detect_openings", "Level 0", 0.5, 100, 4),
               StageRecord("clean_storey", "Level 1", 1.0, 100, 50),
               StageRecord("detect_openings", "Level 1", 0.75, 100, 2))
    result = SimpleNamespace(stages=records, handoff=SimpleNamespace(manifest=SimpleNamespace(sources=())))
    table = io.StringIO()
    print_profile(result, 5.5, file=table)
    seconds = stage_seconds(table.getvalue())
    assert seconds == pytest.approx({"read": 3.25, "detect_openings": 1.25, "clean_storey": 1.0})


def test_a_large_scan_simulated_before_a_simulator_change_is_simulated_again(tmp_path):
    import dataclasses
    import json

    from scan2bim.cli.benchmark_command import _simulated_here
    from scan2bim.simulate.settings import SimulateSettings

    folder = tmp_path / "large"
    (folder / "truth").mkdir(parents=True)
    (folder / "cloud.laz").write_bytes(b"")
    settings = dataclasses.asdict(SimulateSettings())
    manifest = {"tool": {"command": "scan2bim simulate --preset large --seed 1"}, "settings": {"simulate": settings}}
    (folder / "truth" / "manifest.json").write_text(json.dumps(manifest))
    assert _simulated_here(folder, 1) and not _simulated_here(folder, 2)
    older = dict(settings)
    older.pop("station_spacing")            # a setting the simulator did not have then
    manifest["settings"]["simulate"] = older
    (folder / "truth" / "manifest.json").write_text(json.dumps(manifest))
    assert not _simulated_here(folder, 1)


def test_the_openings_share_is_taken_of_the_run_without_them_and_more_strictly_of_the_other_stages_alone():
    from scan2bim.cli.benchmark_command import openings_shares

    # a 20 s run whose openings took 4 s and its other stages 12 s (4 s went to start-up, imports and writing)
    of_run, of_stages = openings_shares([(20.0, 0, 4.0, 12.0), (10.0, 0, 2.0, 6.0)])
    assert of_run == pytest.approx([25.0, 25.0])
    assert of_stages == pytest.approx([100.0 / 3.0, 100.0 / 3.0])
    assert openings_shares([(5.0, 0, 5.0, 0.0)]) == ([], [])      # a run that timed nothing else says nothing
