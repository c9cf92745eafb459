"""scan2bim run: the sample scan, the real room scans, and refusals that leave no output."""
import contextlib
import io
import json

import pytest

from scan2bim.cli.main import main
from scan2bim.evaluate.evaluate_handoff import evaluate_handoffs
from scan2bim.handoff.read_handoff import read_handoff
from scan2bim.handoff.validate_handoff import validate_path

from tests.conftest import REAL_DATA, SAMPLES

SCAN = SAMPLES / "scan"


@pytest.fixture(scope="module")
def sample_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "handoff"
    printed = io.StringIO()
    with contextlib.redirect_stdout(printed):
        code = main(["-q", "run", str(SCAN / "cloud.laz"), "-o", str(out), "--profile"])
    return code, out, printed.getvalue()


def test_the_sample_scan_gives_a_valid_handoff_and_a_preview(sample_run):
    code, out, _ = sample_run
    assert code == 0 and validate_path(out) == []
    assert (out / "preview" / "level_0.png").is_file() and (out / "preview" / "density_0.npz").is_file()
    assert (out / "preview" / "hidden_0.json").is_file()
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["settings"]["walls"]["exterior_thickness"] == 0.3 and manifest["sources"][0]["points"] > 10**6


def test_the_sample_scan_walls_match_the_truth(sample_run):
    _, out, _ = sample_run
    e = evaluate_handoffs(read_handoff(SCAN / "truth"), read_handoff(out))
    assert e.walls.completeness >= 0.95 and e.walls.correctness >= 0.95
    assert e.walls.offset <= 0.02 and e.walls.thickness_mae_interior <= 0.015
    assert e.endpoints.radii[1].f1 >= 0.85


def test_profile_prints_each_stage_and_the_peak_memory(sample_run):
    text = sample_run[2]
    for stage in ("read", "detect_levels", "clean_storey", "pair_faces", "regularise_walls"):
        assert stage in text
    assert "peak memory" in text and "bytes per point" in text


def _real_room(scan, folder):
    assert main(["-q", "run", str(REAL_DATA / "pcl_room" / scan), "-o", str(folder)]) == 0
    return read_handoff(folder)


@pytest.fixture(scope="module")
def real_rooms(tmp_path_factory):
    """Both PCL scans of the same furnished room, run end to end (one station each, 5 cm spacing, tilted)."""
    base = tmp_path_factory.mktemp("pcl_room")
    return {scan: _real_room(scan, base / scan) for scan in ("room_scan1.pcd", "room_scan2.pcd")}


@pytest.mark.parametrize("scan", ["room_scan1.pcd", "room_scan2.pcd"])
def test_a_real_room_scan_gives_its_floor_ceiling_and_a_closed_ring_of_walls(real_rooms, scan):
    from shapely import Point, Polygon
    handoff = real_rooms[scan]
    (level,) = handoff.manifest.levels
    assert -1.4 < level.elevation < -1.15 and 2.6 < level.height < 3.2
    assert handoff.manifest.rotation is not None              # the scan leans 1-2 degrees: it was levelled
    (room,) = handoff.rooms                                    # the exterior walls close around one room
    assert 40.0 < room.area < 55.0
    exterior = [w for w in handoff.walls if w.exterior]
    assert len(exterior) == 4 and len(handoff.walls) == 4     # and no bookcase or cupboard taken for a wall
    grown = Polygon(room.outline).buffer(0.8)                  # nothing from the points seen through openings
    assert all(grown.contains(Point(p)) for w in handoff.walls for p in (w.start, w.end))


def test_the_two_scans_of_the_room_agree_on_its_size(real_rooms):
    (a,), (b,) = real_rooms["room_scan1.pcd"].rooms, real_rooms["room_scan2.pcd"].rooms
    assert abs(a.area - b.area) / b.area < 0.03
    lengths = [sorted(round(w.length, 1) for w in h.walls if w.exterior) for h in real_rooms.values()]
    assert all(abs(x - y) < 0.4 for x, y in zip(*lengths))


@pytest.mark.parametrize("scan", ["room_scan1.pcd", "room_scan2.pcd"])
def test_a_real_rooms_walls_stand_at_their_faces_not_on_the_furniture_in_front(real_rooms, scan):
    # the east wall, far from the scanner, once stood on a cupboard and a sideboard 0.3 m in front of it: above
    # the furniture its points lay behind the room. Near the ceiling, away from the openings, the points by the
    # room's edge lie on it, not beyond it.
    import numpy as np
    from shapely import contains, distance, points
    from shapely.geometry import Polygon
    from scan2bim.io.read_cloud import read_clouds
    from scan2bim.settings import load_settings
    handoff = real_rooms[scan]
    (level,) = handoff.manifest.levels
    cloud = read_clouds([REAL_DATA / "pcl_room" / scan], settings=load_settings(None).get("read"), progress=False)
    local = cloud.points @ np.asarray(handoff.manifest.rotation).T
    top = local[(local[:, 2] > level.elevation + 2.45) & (local[:, 2] < level.elevation + 2.75), :2]
    for o in handoff.windows + handoff.doors:
        top = top[np.hypot(*(top - np.asarray(o.position)).T) > o.width / 2 + 0.3]
    (room,) = handoff.rooms
    outline = Polygon(room.outline)
    where = points(top)
    off = distance(outline.exterior, where)
    by_edge = off < 0.6
    behind = by_edge & ~contains(outline, where) & (off > 0.15)
    assert by_edge.sum() > 300 and behind.sum() < 0.01 * by_edge.sum()


def test_a_scan_with_no_walls_is_refused_and_leaves_no_folder(tmp_path, capsys):
    out = tmp_path / "pump"
    code = main(["run", str(REAL_DATA / "e57" / "pye57_pumpAVisualReferenceImage.e57"), "-o", str(out)])
    err = capsys.readouterr().err
    assert code == 1 and err.startswith("error:") and "Traceback" not in err
    assert not out.exists() and not list(tmp_path.iterdir())


@pytest.mark.parametrize("name, content", [("cloud.abc", b"1 2 3\n"), ("missing.laz", None), ("empty.xyz", b"")])
def test_bad_inputs_exit_non_zero_with_one_message(tmp_path, capsys, name, content):
    path = tmp_path / name
    if content is not None:
        path.write_bytes(content)
    out = tmp_path / "out"
    assert main(["run", str(path), "-o", str(out)]) == 1
    err = capsys.readouterr().err
    assert err.startswith("error:") and "Traceback" not in err and not out.exists()
