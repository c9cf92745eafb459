"""End to end: the openings of a simulated building found with its true walls, scored by evaluate."""
from dataclasses import replace

import numpy as np

from scan2bim.evaluate.evaluate_handoff import evaluate_handoffs
from scan2bim.levels.detect_levels import Storey
from scan2bim.openings.detect_openings import detect_openings
from scan2bim.openings.settings import OpeningSettings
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
