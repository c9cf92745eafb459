"""The benchmark's tiled LAS file: copies side by side, each with its own stations."""
import laspy
import numpy as np

from scan2bim.cli.benchmark_command import TILED_BY, tile_las
from scan2bim.io.read_cloud import read_clouds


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
