"""Simulate, run and score many scenes at once, and compare the results of two versions of the code.

The README's figures over many simulated scans come from this script. Each
scene is a preset and a seed (``office:1``); ``--scenes`` takes a
comma-separated list, where a seed may be a range (``apartment:4-9``). For
each scene it simulates the scan once into the work folder (kept for later
sweeps), runs ``scan2bim run`` on it into ``WORKDIR/TAG/``, and scores the
result with ``scan2bim evaluate``. It prints one row per scene and the totals,
and writes them to ``WORKDIR/TAG/summary.json``::

    .venv/bin/python tools/sweep_scenes.py --tag before            # the 49 scenes of the README
    # ... change the code ...
    .venv/bin/python tools/sweep_scenes.py --tag after --compare before
    .venv/bin/python tools/sweep_scenes.py --tag wider --compare before --config wider.toml
    .venv/bin/python tools/sweep_scenes.py --tag framed --simulate-config framed.toml   # other scenes

``--compare`` names the scenes whose hand-off (file by file) or warnings
differ from the other tag's, and shows both rows where the figures differ. Run it alone on
the machine (each scene runs in its own process, ``--jobs`` at a time), and
not beside a benchmark.
"""
import argparse
import json
import statistics
import subprocess
import sys
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

from scan2bim.atomic import write_text_atomic

#: The scenes the README's totals are measured on.
README_SCENES = "office:1-9,apartment:1-9,cluttered:1-9,twostorey:1-8,nonmanhattan:1-14"
#: The hand-off files compared between two sweeps, byte for byte.
HANDOFF_FILES = ("walls.geojson", "windows.geojson", "doors.geojson", "rooms.geojson")
#: The endpoint radius (m) whose F1 is reported, as in the README's tables.
RADIUS = 0.1


def parse_scenes(text):
    """``[(preset, seed), ...]`` from ``"office:1-3,apartment:5"``, in the order given, without repeats.

    >>> parse_scenes("office:1-3,apartment:5,office:2")
    [('office', 1), ('office', 2), ('office', 3), ('apartment', 5)]
    """
    out = []
    for part in (p.strip() for p in text.split(",") if p.strip()):
        preset, sep, seeds = part.partition(":")
        if not sep or not preset or not seeds:
            raise ValueError("scene %r is not PRESET:SEED or PRESET:FIRST-LAST (such as office:1-3)" % part)
        first, _, last = seeds.partition("-")
        try:
            lo, hi = int(first), int(last or first)
        except ValueError:
            raise ValueError("scene %r: the seeds must be whole numbers (such as office:1-3)" % part) from None
        if hi < lo:
            raise ValueError("scene %r: the last seed is below the first (such as office:1-3)" % part)
        out.extend((preset, seed) for seed in range(lo, hi + 1) if (preset, seed) not in out)
    return out


def _scan2bim(*args, quiet=True):
    """Run the scan2bim command line in a process of its own; its exit code and output."""
    run = subprocess.run([sys.executable, "-m", "scan2bim.cli.main"] + (["-q"] if quiet else []) + list(args),
                         capture_output=True, text=True)
    return run.returncode, run.stdout + run.stderr


def scenes_folder(workdir, simulate_config=None):
    """Where the simulated scenes are kept: one folder per simulator settings file (``scenes`` for none)."""
    return workdir / ("scenes" if not simulate_config else "scenes-" + Path(simulate_config).stem)


def sweep_one(preset, seed, workdir, tag, config=None, simulate_config=None):
    """Simulate (once, with the settings file ``simulate_config``, if given), run (with ``config``, if given)
    and evaluate one scene; its figures as a dict (``error`` where a step failed)."""
    name = "%s_%d" % (preset, seed)
    scene = scenes_folder(workdir, simulate_config) / name
    result = workdir / tag / name
    if not (scene / "cloud.laz").is_file():
        extra = ["--config", str(simulate_config)] if simulate_config else []
        code, text = _scan2bim("simulate", "--preset", preset, "--seed", str(seed), "-o", str(scene), *extra)
        if code:
            return {"scene": name, "error": "simulate failed: " + text.strip()}
    extra = ["--config", str(config)] if config else []
    code, text = _scan2bim("run", str(scene / "cloud.laz"), "-o", str(result), "--no-preview", *extra, quiet=False)
    (workdir / tag / (name + ".log")).write_text(text)
    if code:
        return {"scene": name, "error": "run failed: " + text.strip()}
    scores = workdir / tag / (name + ".json")
    code, text = _scan2bim("evaluate", "--truth", str(scene / "truth"), "--result", str(result), "--json", str(scores))
    if code:
        return {"scene": name, "error": "evaluate failed: " + text.strip()}
    return dict(scene=name, **figures(json.loads(scores.read_text())))


def figures(scores):
    """The figures of one scene the sweep reports, from ``scan2bim evaluate --json``."""
    endpoint = [r["f1"] for r in scores["endpoints"]["radii"] if abs(r["radius"] - RADIUS) < 1e-9]
    rooms = scores.get("rooms") or {}
    out = {"completeness": scores["walls"]["completeness"], "endpoint_f1": endpoint[0] if endpoint else None,
           "rooms_found": rooms.get("matched"), "rooms": rooms.get("truth_rooms")}
    for kind in ("doors", "windows"):
        k = scores[kind]
        out[kind] = {key: k.get(key) for key in ("f1", "width_mae", "height_mae", "sill_mae", "width_mae_seen",
                                                  "reach_edges", "reach_held")}
    return out


def totals(rows):
    """The totals over the scenes that ran: the README's table, as a dict."""
    good = [r for r in rows if "error" not in r]
    if not good:
        return {"scenes": 0, "failed": len(rows)}

    def count(get):
        return sum(1 for r in good if get(r) is not None and get(r) >= 1.0 - 1e-9)

    def values(kind, key):
        return [r[kind][key] for r in good if r[kind][key] is not None]

    return {
        "scenes": len(good), "failed": len(rows) - len(good),
        "completeness_min": min(r["completeness"] for r in good),
        "all_rooms_found": sum(1 for r in good if r["rooms"] is not None and r["rooms_found"] == r["rooms"]),
        "endpoint_f1_1": count(lambda r: r["endpoint_f1"]),
        "door_f1_1": count(lambda r: r["doors"]["f1"]), "window_f1_1": count(lambda r: r["windows"]["f1"]),
        "door_f1_min": min(values("doors", "f1"), default=None),
        "window_f1_min": min(values("windows", "f1"), default=None),
        "window_width_mae_median": statistics.median(values("windows", "width_mae") or [float("nan")]),
        "door_width_mae_median": statistics.median(values("doors", "width_mae") or [float("nan")]),
        "window_width_mae_seen_max": max(values("windows", "width_mae_seen"), default=None),
        "door_width_mae_seen_max": max(values("doors", "width_mae_seen"), default=None),
        "reach_edges": sum(r[k]["reach_edges"] or 0 for r in good for k in ("doors", "windows")),
        "reach_held": sum(r[k]["reach_held"] or 0 for r in good for k in ("doors", "windows")),
    }


def _cm(x):
    return "-" if x is None else "%.1f" % (100.0 * x)


def _f1(x):
    return "-" if x is None else "%.3f" % x


def figures_text(r):
    """One scene's figures on one line, without its name."""
    if "error" in r:
        return r["error"].splitlines()[-1] if r["error"] else "failed"
    d, w = r["doors"], r["windows"]
    return ("walls %.3f  ends %s  rooms %s/%s  doors F1 %s w %s h %s  windows F1 %s w %s h %s sill %s"
            % (r["completeness"], _f1(r["endpoint_f1"]), r["rooms_found"], r["rooms"], _f1(d["f1"]),
               _cm(d["width_mae"]), _cm(d["height_mae"]), _f1(w["f1"]), _cm(w["width_mae"]), _cm(w["height_mae"]),
               _cm(w["sill_mae"])))


def row_text(r):
    """One scene's name and figures on one line."""
    return "%-16s %s" % (r["scene"], figures_text(r))


def totals_text(t):
    """The totals as the lines of a small table."""
    if not t["scenes"]:
        return ["no scene ran (%d failed)" % t["failed"]]
    n = t["scenes"]
    return [
        "%d scenes (%d failed)" % (n, t["failed"]),
        "walls completeness         %.3f or more" % t["completeness_min"],
        "every room found           on %d" % t["all_rooms_found"],
        "endpoint F1 @%d cm = 1.000  on %d" % (round(100 * RADIUS), t["endpoint_f1_1"]),
        "door F1 = 1.000            on %d (lowest %s)" % (t["door_f1_1"], _f1(t["door_f1_min"])),
        "window F1 = 1.000          on %d (lowest %s)" % (t["window_f1_1"], _f1(t["window_f1_min"])),
        "width MAE, median          windows %s cm, doors %s cm" % (_cm(t["window_width_mae_median"]),
                                                                   _cm(t["door_width_mae_median"])),
        "width MAE over seen edges  windows %s cm, doors %s cm at worst" % (_cm(t["window_width_mae_seen_max"]),
                                                                           _cm(t["door_width_mae_seen_max"])),
        "unseen edges with a reach  %d, the true edge within it for %d" % (t["reach_edges"], t["reach_held"]),
    ]


def warnings_of(workdir, tag, name):
    """The warnings ``scan2bim run`` gave on scene ``name`` in sweep ``tag`` (its log's WARNING lines)."""
    log = workdir / tag / (name + ".log")
    return [line for line in log.read_text().splitlines() if line.startswith("WARNING")] if log.is_file() else []


def differing_files(workdir, tag, other, name):
    """The hand-off files of scene ``name`` that differ between ``tag`` and ``other`` (missing counts)."""
    a, b = workdir / tag / name, workdir / other / name
    return [f for f in HANDOFF_FILES
            if (a / f).is_file() != (b / f).is_file() or ((a / f).is_file() and (a / f).read_bytes() != (b / f).read_bytes())]


def main(argv=None):
    parser = argparse.ArgumentParser(prog="sweep_scenes.py", description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenes", default=README_SCENES, help="PRESET:SEED or PRESET:FIRST-LAST, comma-separated "
                        "(default: the README's %s)" % README_SCENES)
    parser.add_argument("--workdir", default="/tmp/scan2bim-sweep", help="where scenes and results go")
    parser.add_argument("--tag", default="current", help="name of this sweep's results (default current)")
    parser.add_argument("--compare", metavar="TAG", help="compare with the results of an earlier sweep")
    parser.add_argument("--jobs", type=int, default=2, help="scenes at a time (default 2)")
    parser.add_argument("--config", metavar="FILE", help="settings file for scan2bim run (to compare settings)")
    parser.add_argument("--simulate-config", metavar="FILE", help="settings file for scan2bim simulate (its "
                        "[simulate] section: other scenes, such as framed windows, kept apart from the default ones)")
    args = parser.parse_args(argv)
    try:
        scenes = parse_scenes(args.scenes)
    except ValueError as exc:
        parser.error(str(exc))
    if args.jobs < 1:
        parser.error("--jobs must be 1 or more")
    for given in (args.config, args.simulate_config):
        if given:
            code, text = _scan2bim("config", "--check", given)
            if code:
                parser.error(text.strip().replace("error: ", "", 1))
    workdir = Path(args.workdir)
    earlier = {}
    if args.compare:
        summary = workdir / args.compare / "summary.json"
        if not summary.is_file():
            parser.error("no sweep tagged %r in %s (its summary.json is missing)" % (args.compare, workdir))
        earlier = {r["scene"]: r for r in json.loads(summary.read_text())["scenes"]}
    (workdir / args.tag).mkdir(parents=True, exist_ok=True)
    scenes_folder(workdir, args.simulate_config).mkdir(parents=True, exist_ok=True)
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        rows = list(pool.map(lambda s: sweep_one(s[0], s[1], workdir, args.tag, args.config, args.simulate_config),
                             scenes))
    changed = 0
    for r in rows:
        print(row_text(r))
        if args.compare:
            before = earlier.get(r["scene"])
            files = differing_files(workdir, args.tag, args.compare, r["scene"])
            if warnings_of(workdir, args.tag, r["scene"]) != warnings_of(workdir, args.compare, r["scene"]):
                files.append("the warnings")
            if files:
                changed += 1
                print("    hand-off differs from %s: %s" % (args.compare, ", ".join(files)))
            if before is not None and figures_text(before) != figures_text(r):
                print("    %s: %s" % (args.compare, figures_text(before)))
    t = totals(rows)
    print()
    print("\n".join(totals_text(t)))
    if args.compare:
        print("hand-offs differing from %s: %d of %d scenes" % (args.compare, changed, len(rows)))
    write_text_atomic(workdir / args.tag / "summary.json", json.dumps({"scenes": rows, "totals": t}, indent=1))
    return 1 if t["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
