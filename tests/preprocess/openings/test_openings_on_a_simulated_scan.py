"""End to end: the openings of a simulated building found with its true walls, scored by evaluate."""
from dataclasses import replace

import numpy as np

from scan2bim.evaluate.evaluate_handoff import evaluate_handoffs
from scan2bim.levels.detect_levels import Storey
from scan2bim.openings.detect_openings import detect_openings
from scan2bim.openings.settings import OpeningSettings
from scan2bim.openings.station_storeys import station_storeys
from scan2bim.simulate.settings import SimulateSettings
from scan2bim.simulate.simulate_scan import simulate_scan


def test_the_small_preset_openings_are_found_in_the_true_walls_and_sized_within_3_cm():
    scan = simulate_scan("small", seed=1, settings=SimulateSettings(resolution_factor=1.5))
    truth = scan.truth
    origin = np.asarray(scan.origin)
    (level,) = truth.manifest.levels
    found = detect_openings(scan.points - origin, truth.walls,
                            Storey(level.name, level.elevation, level.elevation + level.height),
                            station=scan.station, sensors=scan.station_positions - origin,
                            settings=OpeningSettings())
    scores = evaluate_handoffs(truth, replace(truth, windows=found.windows, doors=found.doors))
    assert scores.windows.f1 >= 0.9
    assert scores.windows.width_mae <= 0.03 and scores.windows.height_mae <= 0.03
    assert scores.windows.sill_mae <= 0.03
    assert scores.windows.host_accuracy == 1.0
    closed = [d for d in found.doors if d.state == "closed"]
    assert scores.doors.precision == 1.0 and len(closed) >= 1


def test_walls_and_stations_handled_in_threads_give_the_same_openings_as_one_after_the_other():
    scan = simulate_scan("small", seed=2, settings=SimulateSettings(resolution_factor=1.5))
    origin = np.asarray(scan.origin)
    (level,) = scan.truth.manifest.levels
    storey = Storey(level.name, level.elevation, level.elevation + level.height)
    found = [detect_openings(scan.points - origin, scan.truth.walls, storey, station=scan.station,
                             sensors=scan.station_positions - origin, settings=OpeningSettings(threads=threads))
             for threads in (1, 3)]
    assert found[0].windows and found[0].doors
    assert found[0] == found[1]


def test_on_two_storeys_a_station_s_sensor_is_estimated_on_its_own_storey_only_so_no_false_opening_appears():
    # Without sensor positions (a LAS file), a ground-floor station's few points in the upper storey's heights
    # (outside, seen through the windows) once put its sensor metres outside the building, and its points
    # looked like rays through the upper walls: a false window, and a door lost among fake rays.
    scan = simulate_scan("twostorey", seed=1, settings=SimulateSettings(resolution_factor=1.5))
    truth = scan.truth
    points = scan.points - np.asarray(scan.origin)
    storeys = [Storey(lv.name, lv.elevation, lv.elevation + lv.height) for lv in truth.manifest.levels]
    home = station_storeys(points, storeys, station=scan.station, every=1)
    assert home.tolist() == scan.station_levels.tolist()
    windows, doors = [], []
    for k, storey in enumerate(storeys):
        found = detect_openings(points, truth.walls, storey, station=scan.station, settings=OpeningSettings(),
                                first_ids=(len(windows) + 1, len(doors) + 1), here=home == k)
        windows.extend(found.windows)
        doors.extend(found.doors)
    scores = evaluate_handoffs(truth, replace(truth, windows=tuple(windows), doors=tuple(doors)))
    assert scores.doors.precision == 1.0 and scores.doors.recall == 1.0
    assert scores.windows.precision == 1.0 and scores.windows.recall >= 0.9


def test_a_window_seen_only_as_a_sliver_under_its_head_is_reported_at_least_an_opening_s_size(tmp_path):
    # nonmanhattan seed 5: furniture hid all but the top 6 cm of a window from the one station that saw it; that
    # sliver, 0.06 m high, failed the hand-off's plausibility check and the whole run was refused
    from scan2bim.cli.main import main
    from scan2bim.handoff.read_handoff import read_handoff
    from scan2bim.handoff.validate_handoff import validate_path
    from scan2bim.io.write_cloud import write_cloud

    scan = simulate_scan("nonmanhattan", seed=5, settings=SimulateSettings())
    write_cloud(tmp_path / "cloud.laz", scan.points, station=scan.station)
    assert main(["-q", "run", str(tmp_path / "cloud.laz"), "-o", str(tmp_path / "out"), "--no-preview"]) == 0
    assert validate_path(tmp_path / "out") == []
    settings = OpeningSettings()
    handoff = read_handoff(tmp_path / "out")
    assert all(o.width >= settings.min_width - 1e-6 and o.height >= settings.min_height - 1e-6
               for o in handoff.windows + handoff.doors)
    assert any("sill" in o.unseen_edges for o in handoff.windows)
