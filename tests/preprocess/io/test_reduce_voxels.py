"""The voxel reduction: per-station centroids, in station-then-cell order, whatever the chunking or key width."""
import numpy as np
import pytest

from scan2bim.errors import InputFileError
from scan2bim.io.reduce_voxels import VoxelSums


def _brute_force(xyz, station, voxel):
    """Centroids by (station, cell) and their stations, ordered by station, then cell x, y, z."""
    cells = np.floor(xyz / voxel).astype(np.int64)
    groups, inverse = np.unique(np.column_stack([station, cells]), axis=0, return_inverse=True)
    inverse = inverse.ravel()
    counts = np.bincount(inverse)
    centroids = np.stack([np.bincount(inverse, weights=xyz[:, a]) / counts for a in range(3)], axis=1)
    return centroids, groups[:, 0]


def _reduced(xyz, station, voxel, chunk, budget, bounds=None):
    sums = VoxelSums(voxel, budget, bounds=bounds)
    for start in range(0, len(xyz), chunk):
        sums.add(xyz[start:start + chunk], station[start:start + chunk])
    return sums.result()


@pytest.mark.parametrize("voxel, span", [(0.25, 10.0), (0.05, 10.0), (1e-4, 40.0)])
@pytest.mark.parametrize("known_bounds", [False, True])
def test_chunked_reduction_equals_the_brute_force_centroids(voxel, span, known_bounds):
    # 1e-4 m over 40 m needs more than 53 key bits: the integer packing is used then
    rng = np.random.default_rng(7)
    xyz = np.round(rng.uniform(-span / 2, span / 2, (30_000, 3)), 1) + rng.normal(0, voxel / 10, (30_000, 3))
    station = np.repeat(np.arange(5), 6_000)
    station[::97] = 3  # stations interleaved within chunks too
    bounds = np.stack([xyz.min(axis=0), xyz.max(axis=0)]) if known_bounds else None
    points, stations = _reduced(xyz, station, voxel, chunk=4_096, budget=5_000, bounds=bounds)
    expected, expected_stations = _brute_force(xyz, station, voxel)
    assert np.array_equal(stations, expected_stations)
    assert np.allclose(points, expected, rtol=0, atol=1e-9)


def test_the_reduction_does_not_depend_on_the_chunk_size():
    rng = np.random.default_rng(8)
    xyz = rng.uniform(0, 8, (20_000, 3))
    station = (xyz[:, 0] > 4).astype(np.int64)
    small = _reduced(xyz, station, 0.3, chunk=1_000, budget=500)
    whole = _reduced(xyz, station, 0.3, chunk=20_000, budget=500)
    assert np.array_equal(small[1], whole[1])
    assert np.allclose(small[0], whole[0], rtol=0, atol=1e-12)


def test_a_cloud_growing_beyond_its_first_chunk_is_packed_anew():
    rng = np.random.default_rng(9)
    near = rng.uniform(0, 1, (2_000, 3))
    far = rng.uniform(0, 1, (2_000, 3)) + [300.0, -200.0, 50.0]
    xyz, station = np.concatenate([near, far]), np.array([0] * 2_000 + [40] * 2_000)
    points, stations = _reduced(xyz, station, 0.1, chunk=2_000, budget=10_000)
    expected, expected_stations = _brute_force(xyz, station, 0.1)
    assert np.array_equal(stations, expected_stations)
    assert np.allclose(points, expected, rtol=0, atol=1e-12)


def test_voxel_zero_keeps_every_point_grouped_by_station_in_file_order():
    xyz = np.arange(18, dtype=np.float64).reshape(6, 3)
    sums = VoxelSums(0.0, 10)
    sums.add(xyz[:4], np.array([1, 0, 1, 0]))
    sums.add(xyz[4:], 0)
    points, stations = sums.result()
    assert stations.tolist() == [0, 0, 0, 0, 1, 1]
    assert points[:, 0].tolist() == [3.0, 9.0, 12.0, 15.0, 0.0, 6.0]


def test_a_cloud_spanning_too_many_voxels_is_refused_with_the_fix():
    sums = VoxelSums(0.001, 10)
    with pytest.raises(InputFileError, match="larger \\[read\\] voxel"):
        sums.add(np.array([[0.0, 0.0, 0.0], [5000.0, 0.0, 0.0]]), 0)


@pytest.mark.parametrize("last, kind", [(4, np.uint8), (255, np.uint8), (256, np.uint16), (70_000, np.uint32)])
def test_the_stations_come_in_the_smallest_unsigned_type_that_holds_them(last, kind):
    # a 100 M point scan keeps tens of millions of points: 1 byte a station instead of 4 is 200 MB
    xyz = np.array([[0.1, 0.1, 0.1], [0.2, 0.2, 0.2], [5.0, 5.0, 5.0]])
    points, stations = _reduced(xyz, np.array([0, last, last]), 1.0, chunk=2, budget=10)
    assert stations.dtype == kind
    assert stations.tolist() == [0, last, last]
    assert points.tolist() == [[0.1, 0.1, 0.1], [0.2, 0.2, 0.2], [5.0, 5.0, 5.0]]


def test_a_reduction_given_no_points_gives_an_empty_cloud():
    points, stations = VoxelSums(0.01, 10).result()
    assert points.shape == (0, 3) and len(stations) == 0
