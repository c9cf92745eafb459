"""run_pipeline: from a file to a hand-off, with each stage's record."""
import importlib.util

import numpy as np
import pytest

from scan2bim.errors import InsufficientPointsError
from scan2bim.levels.detect_levels import parse_levels
from scan2bim.pipeline.run_pipeline import run_pipeline
from scan2bim.settings import load_settings

from tests.conftest import REPO

_spec = importlib.util.spec_from_file_location("walls_scene", REPO / "tests/preprocess/walls/conftest.py")
scene = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(scene)


@pytest.fixture(scope="module")
def storey_file(tmp_path_factory):
    path = tmp_path_factory.mktemp("scene") / "storey.xyz"
    np.savetxt(path, scene.make_storey(angle=15.0, seed=3)[::2], fmt="%.4f")
    return path


def test_a_synthetic_storey_becomes_a_handoff_with_its_walls_and_stage_records(storey_file):
    result = run_pipeline([storey_file], settings=load_settings(), levels=parse_levels("0.0:2.7"), progress=False)
    walls = result.handoff.walls
    assert len(walls) == 5 and sum(w.exterior for w in walls) == 4
    assert [lv.name for lv in result.handoff.manifest.levels] == ["Level 0"]
    names = [r.name for r in result.stages]
    for stage in ("read", "clean_storey", "find_wall_planes", "drop_furniture", "pair_faces", "regularise_walls",
                  "measure_walls"):
        assert stage in names
    assert result.storeys[0].density.values.sum() > 0
    assert result.handoff.manifest.settings["walls"]["exterior_thickness"] == 0.30


def test_a_cloud_with_one_wall_is_refused(tmp_path):
    rng = np.random.default_rng(4)
    n = 40000
    floor = np.column_stack([rng.uniform(0, 6, n), rng.uniform(0, 5, n), rng.normal(0, 0.002, n)])
    ceiling = floor + [0.0, 0.0, 2.7]
    wall = np.column_stack([np.full(n, 3.0) + rng.normal(0, 0.002, n), rng.uniform(0, 5, n), rng.uniform(0, 2.7, n)])
    path = tmp_path / "one_wall.xyz"
    np.savetxt(path, np.concatenate([floor, ceiling, wall]), fmt="%.4f")
    with pytest.raises(InsufficientPointsError, match="found 1 wall"):
        run_pipeline([path], settings=load_settings(), levels=parse_levels("0.0:2.7"), progress=False)


def test_the_sample_scan_tilted_by_a_degree_and_a_half_gives_the_same_walls_once_levelled(tmp_path):
    """A tripod not levelled: the whole scan leans 1.5°; the run levels it and the walls still match the truth."""
    import laspy
    from scipy.spatial.transform import Rotation

    from scan2bim.evaluate.evaluate_handoff import evaluate_handoffs
    from scan2bim.handoff import read_handoff
    from tests.conftest import SAMPLES

    las = laspy.read(SAMPLES / "scan" / "cloud.laz")
    xyz = np.c_[las.x, las.y, las.z]
    truth = read_handoff(SAMPLES / "scan" / "truth")
    level = run_pipeline([SAMPLES / "scan" / "cloud.laz"], settings=load_settings(), progress=False).handoff
    # The scan leans about the run's local origin: levelling turns it back about that point, so the floor keeps
    # its elevation there (about another point it would rise or fall by the tilt times the distance).
    pivot = np.asarray(level.manifest.origin)
    turn = Rotation.from_rotvec(np.radians(1.5) * np.array([0.6, 0.8, 0.0]))
    tilted = turn.apply(xyz - pivot) + pivot
    path = tmp_path / "tilted.xyz"
    np.savetxt(path, tilted[::3], fmt="%.4f")
    result = run_pipeline([path], settings=load_settings(), progress=False)
    assert result.handoff.manifest.origin == level.manifest.origin and level.manifest.rotation is None
    rotation = np.asarray(result.handoff.manifest.rotation)
    assert abs(np.degrees(np.arccos(rotation[2, 2])) - 1.5) < 0.1
    scores = evaluate_handoffs(truth, result.handoff)
    assert scores.walls.completeness > 0.97 and scores.walls.correctness > 0.97
    assert scores.levels.floor_max_error < 0.03


def test_a_two_storey_cloud_without_stations_has_its_openings_found_on_both_storeys(tmp_path):
    # no station per point (a text file): the cloud counts as one station, on every storey, not only on the
    # storey that holds most of its points
    from scan2bim.io.write_cloud import write_cloud
    from scan2bim.simulate.settings import SimulateSettings
    from scan2bim.simulate.simulate_scan import simulate_scan

    scan = simulate_scan("twostorey", seed=1, settings=SimulateSettings(resolution_factor=1.5))
    path = tmp_path / "cloud.xyz"
    write_cloud(path, scan.points)
    handoff = run_pipeline([path], settings=load_settings(None), progress=False).handoff
    levels = {o.level for o in handoff.windows}
    assert levels == {lv.name for lv in handoff.manifest.levels} and len(levels) == 2


def test_an_exterior_wall_with_framed_windows_is_not_measured_to_the_frames_when_the_file_gives_no_sensors(
        tmp_path):
    # a LAS file records each point's station but not where it stood: the walls stage is told where the
    # openings stage finds the sensors, so the frames' fronts, seen from the same side as the inside face, are
    # not taken for the walls' outside faces (they were: 0.10-0.15 m against 0.28-0.37 m)
    from dataclasses import replace

    from scan2bim.io.write_cloud import write_cloud
    from scan2bim.simulate.settings import SimulateSettings
    from scan2bim.simulate.simulate_scan import simulate_scan

    depth = 0.07
    settings = replace(SimulateSettings(), window_frame_width=0.06, window_frame_depth=depth)
    scan = simulate_scan("small", seed=1, settings=settings)
    cloud = write_cloud(tmp_path / "framed.las", scan.points, station=scan.station)
    handoff = run_pipeline([cloud], settings=load_settings(), progress=False).handoff
    shift = np.asarray(scan.origin[:2]) - np.asarray(handoff.manifest.origin[:2])   # truth to result coordinates

    def off_line(point, wall):
        a, b = np.asarray(wall.start), np.asarray(wall.end)
        d = (b - a) / np.linalg.norm(b - a)
        return abs(float(d[0] * (point[1] - a[1]) - d[1] * (point[0] - a[0])))

    for true in (w for w in scan.truth.walls if w.exterior):
        mid = (np.asarray(true.start) + np.asarray(true.end)) / 2.0 + shift
        found = [w for w in handoff.walls if w.exterior and off_line(mid, w) < true.width]
        assert found, true.id
        frame_front = (true.width - depth) / 2.0
        assert all(w.width >= frame_front + 0.04 for w in found), (true.id, true.width, [w.width for w in found])
