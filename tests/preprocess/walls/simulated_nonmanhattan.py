"""The simulated ``nonmanhattan`` scans the wall tests look at, each simulated and run end to end once."""
import functools
import tempfile
from pathlib import Path


@functools.lru_cache(maxsize=None)
def nonmanhattan_scores(seed):
    """The ``nonmanhattan`` scan of ``seed`` (full resolution) run end to end: its truth, hand-off and scores."""
    from scan2bim.evaluate.evaluate_handoff import evaluate_handoffs
    from scan2bim.io.write_cloud import write_cloud
    from scan2bim.pipeline.run_pipeline import run_pipeline
    from scan2bim.settings import load_settings
    from scan2bim.simulate.settings import SimulateSettings
    from scan2bim.simulate.simulate_scan import simulate_scan

    scan = simulate_scan("nonmanhattan", seed=seed, settings=SimulateSettings())
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "cloud.laz"
        write_cloud(path, scan.points, station=scan.station)
        handoff = run_pipeline([path], settings=load_settings(None), progress=False).handoff
    return scan.truth, handoff, evaluate_handoffs(scan.truth, handoff)
