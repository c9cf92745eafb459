"""``scan2bim benchmark``: measure speed and memory of ``scan2bim run`` (figures, not a test).

1. The ``large`` simulator preset (about 15 million points) from file to
   hand-off: seconds per million input points (target < 1 on 2 cores).
2. The peak memory of that run per input point (target < 200 bytes).
3. What the openings add to that run (target <= 25 %): the openings stage's
   seconds against the rest of the run (its wall time without them: what the
   openings add to the run time), and, stricter, against the other stages'
   seconds alone (leaving out start-up, imports and writing). Where the file
   gives no sensor positions, locating them (``locate_sensors``) serves the
   walls stage too, so a run without openings would still do it; the figures
   counting it with the openings (it was theirs alone before the walls used
   it) are printed too. It runs beside the walls stage, so those overstate.

The large preset runs ``--repeat`` times (default 3), and (1) and (3) are
the medians: on a shared machine one run may be twice as slow as the next.
4. A 100 million point LAS file, made by tiling the large scan side by side and
   written in chunks: the run's peak memory (target <= 8 GB). Each copy's
   stations get their own ``point_source_id``, as in one scan of a bigger
   building where every station sees its own part: copies sharing stations
   would put each station's sensor in one copy and trace its rays through
   all the others.

Each run is a separate ``scan2bim run --profile`` process, so that its peak
memory (the child's maximum resident set) is its own.
"""
import statistics
import subprocess
import sys
import time
from pathlib import Path

HELP = "measure the speed and memory of `scan2bim run` on the large preset and a 100 M point LAS file"
#: The openings stage (3), and the stage that locates the sensors it traces from (shared with the walls)
OPENINGS_STAGE, SENSORS_STAGE = "detect_openings", "locate_sensors"

#: The tiled file's generating software: a file tiled otherwise (stations shared by the copies) is tiled anew.
TILED_BY = "scan2bim benchmark tiles 2"


def add_arguments(parser):
    parser.add_argument("--workdir", type=Path, default=Path("/tmp/scan2bim-benchmark"),
                        help="where the benchmark clouds and outputs go (default /tmp/scan2bim-benchmark)")
    parser.add_argument("--seed", type=int, default=1, help="seed of the simulated large preset")
    parser.add_argument("--points", type=float, default=100e6, help="points in the tiled LAS file (default 1e8)")
    parser.add_argument("--skip-tiled", action="store_true", help="only measure the large preset")
    parser.add_argument("--repeat", type=int, default=3, choices=range(1, 21), metavar="N",
                        help="runs of the large preset, whose medians are reported (default 3: a shared machine's "
                             "speed varies from run to run)")


def _scan2bim(*args):
    return [sys.executable, "-m", "scan2bim.cli.main", *[str(a) for a in args]]


def _timed_run(cloud, out, *extra):
    """Run ``scan2bim run`` in a child process; return (seconds, the child's own peak bytes, its output)."""
    import os
    import tempfile

    with tempfile.TemporaryFile(mode="w+") as stdout, tempfile.TemporaryFile(mode="w+") as stderr:
        start = time.perf_counter()
        child = subprocess.Popen(_scan2bim("run", cloud, "-o", out, "--profile", "--no-preview", *extra),
                                 stdout=stdout, stderr=stderr, text=True)
        _, status, usage = os.wait4(child.pid, 0)
        child.returncode = os.waitstatus_to_exitcode(status)
        seconds = time.perf_counter() - start
        stdout.seek(0)
        stderr.seek(0)
        text, err = stdout.read(), stderr.read()
    if child.returncode != 0:
        raise RuntimeError("scan2bim run failed on %s:\n%s" % (cloud, err[-2000:]))
    return seconds, usage.ru_maxrss * 1024, text


def stage_seconds(table):
    """Seconds per stage name, summed over levels, from the stage table ``scan2bim run --profile`` prints.

    >>> stage_seconds("stage  level  seconds  in  out\\nread  -  2.50  0  9\\ndetect_openings  Level 0  0.50  9  3\\n"
    ...               "detect_openings  Level 1  0.25  9  1\\ntotal 3.25 s")
    {'read': 2.5, 'detect_openings': 0.75}
    """
    out = {}
    for line in table.splitlines():
        parts = line.split()
        if len(parts) < 5 or parts[0] in ("stage", "total"):
            continue
        try:
            seconds = float(parts[-3])
        except ValueError:
            continue
        out[parts[0]] = out.get(parts[0], 0.0) + seconds
    return out


def openings_shares(runs):
    """What the openings add, in per cent, run by run (``runs``: ``(seconds, peak, openings, other stages)``):
    to the rest of the run's wall time, and to the other stages' seconds alone.

    >>> openings_shares([(20.0, 0, 4.0, 10.0)])
    ([25.0], [40.0])
    """
    kept = [r for r in runs if r[0] > r[2] and r[3] > 0]
    return [100.0 * r[2] / (r[0] - r[2]) for r in kept], [100.0 * r[2] / r[3] for r in kept]


def _points_in(path):
    import laspy
    with laspy.open(path) as f:
        return int(f.header.point_count)


def _tiled_by(path):
    import laspy
    with laspy.open(path) as f:
        return f.header.generating_software


def tile_las(source, target, *, points, chunk=2_000_000):
    """Write ``target``: copies of ``source`` side by side (x shifted) until ``points`` points, in chunks.

    Copy ``k`` has the point source ids (stations) of ``source`` plus ``k``
    times their count, so that no two copies share a station. The file is
    written beside ``target`` and renamed into place. Returns the points written.
    """
    import os

    import laspy
    import numpy as np

    with laspy.open(source) as f:
        header = f.header
        span = float(header.maxs[0] - header.mins[0]) + 5.0
        total = int(header.point_count)
        stations = 1 + max(int(np.max(pts.point_source_id)) for pts in f.chunk_iterator(chunk))
    copies = int(np.ceil(points / total))
    if copies * stations > 1 << 16:
        raise ValueError("%d copies of %s's %d stations do not fit the 16-bit point source id; ask for fewer "
                         "points" % (copies, source, stations))
    out_header = laspy.LasHeader(point_format=header.point_format, version=header.version)
    out_header.scales = header.scales
    out_header.offsets = header.offsets
    out_header.generating_software = TILED_BY
    partial = Path(target).with_name(Path(target).name + ".partial")
    written = 0
    with laspy.open(partial, mode="w", header=out_header) as writer:
        for k in range(copies):
            with laspy.open(source) as f:
                for pts in f.chunk_iterator(chunk):
                    left = int(points) - written
                    if left <= 0:
                        break
                    if len(pts) > left:
                        pts = pts[:left]
                    pts.x = np.asarray(pts.x) + k * span
                    pts.point_source_id = np.asarray(pts.point_source_id) + np.uint16(k * stations)
                    writer.write_points(pts)
                    written += len(pts)
    os.replace(partial, target)  # a run still reading the old file keeps it
    return written


def _simulated_here(folder, seed):
    """Whether ``folder`` holds the large preset of ``seed`` as this simulator makes it: its truth's manifest
    records the same command and simulator settings (a folder from before a simulator change is made again)."""
    import dataclasses
    import json

    from ..simulate.settings import SimulateSettings

    try:
        manifest = json.loads((folder / "truth" / "manifest.json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return False
    return ((folder / "cloud.laz").is_file()
            and manifest.get("tool", {}).get("command") == "scan2bim simulate --preset large --seed %d" % seed
            and manifest.get("settings", {}).get("simulate") == dataclasses.asdict(SimulateSettings()))


def run(args):
    work = args.workdir
    work.mkdir(parents=True, exist_ok=True)
    large = work / "large"
    cloud = large / "cloud.laz"
    if not _simulated_here(large, args.seed):
        print("simulating the large preset (seed %d) into %s ..." % (args.seed, large), flush=True)
        subprocess.run(_scan2bim("simulate", "--preset", "large", "--seed", args.seed, "-o", large), check=True)
    n = _points_in(cloud)
    runs = []
    for k in range(args.repeat):
        seconds, peak, out = _timed_run(cloud, work / "large_out")
        print(out.rstrip())
        stages = stage_seconds(out)
        openings, located = stages.get(OPENINGS_STAGE, 0.0), stages.get(SENSORS_STAGE, 0.0)
        runs.append((seconds, peak, openings, sum(stages.values()) - openings, located))
        if args.repeat > 1:
            print("run %d of %d: %.1f s, openings %.2f s against %.2f s for the other stages (locating the sensors "
                  "%.2f s of them)" % (k + 1, args.repeat, seconds, openings, runs[-1][3], located), flush=True)
    seconds, peak = statistics.median(r[0] for r in runs), max(r[1] for r in runs)
    of = " (median of %d runs)" % len(runs) if len(runs) > 1 else ""
    print("(1) large preset: %d points in %.1f s = %.2f s per million points%s (target < 1.0)"
          % (n, seconds, seconds / n * 1e6, of))
    print("(2) peak memory %.0f MB = %.0f bytes per input point (target < 200)" % (peak / 2**20, peak / n))
    of_run, of_stages = openings_shares([r[:4] for r in runs])
    if of_run:
        print("(3) openings add %.0f %% to the run time%s (the run's wall time without them); runs: %s "
              "(target <= 25 %%)" % (statistics.median(of_run), of, ", ".join("%.0f %%" % x for x in of_run)))
        print("    and %.0f %% to the other stages' time alone%s (start-up, imports and writing left out); runs: %s"
              % (statistics.median(of_stages), of, ", ".join("%.0f %%" % x for x in of_stages)))
        with_run, with_stages = openings_shares([(r[0], r[1], r[2] + r[4], r[3] - r[4]) for r in runs])
        if any(r[4] for r in runs) and with_run:
            print("    counting the sensors' location with them (the walls stage uses it too, and it runs beside "
                  "the walls stage): %.0f %% and %.0f %%" % (statistics.median(with_run),
                                                              statistics.median(with_stages)))
    if args.skip_tiled:
        return 0
    tiled = work / "tiled.las"
    if (not tiled.is_file() or _points_in(tiled) != int(args.points) or _tiled_by(tiled) != TILED_BY
            or tiled.stat().st_mtime < cloud.stat().st_mtime):     # tiled from an older large scan
        print("writing %d points to %s in chunks ..." % (int(args.points), tiled), flush=True)
        tile_las(cloud, tiled, points=args.points)
    m = _points_in(tiled)
    # the copies stand side by side at the same heights: give the large run's levels (local z is the same,
    # as both origins are the rounded centres of the same vertical extent)
    import json
    levels = json.loads((work / "large_out" / "manifest.json").read_text())["levels"]
    spec = ",".join("%.4f:%.4f" % (lv["elevation"], lv["height"]) for lv in levels)
    seconds, peak, out = _timed_run(tiled, work / "tiled_out", "--levels", spec)
    print(out.rstrip())
    print("(4) %d point LAS: %.1f s (%.2f s per million), peak memory %.2f GB (target <= 8 GB)"
          % (m, seconds, seconds / m * 1e6, peak / 2**30))
    return 0
