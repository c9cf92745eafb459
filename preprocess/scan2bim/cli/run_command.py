"""``scan2bim run CLOUD... -o OUTDIR``: point clouds in, a validated hand-off (and its preview) out."""
import logging
import resource
import shlex
import sys
import time
from pathlib import Path

HELP = "turn point-cloud files of one building into a validated hand-off folder and a preview (and IFC with --ifc)"
DESCRIPTION = (
    "Read the scans (several files are one building), find the levels, find the walls of each storey and "
    "write the hand-off folder OUTDIR (manifest.json, walls.geojson, windows.geojson, doors.geojson, "
    "rooms.geojson) with plan previews in OUTDIR/preview/, and with --ifc an IFC4 file. The folder is "
    "written atomically: a run that fails leaves no partial output.")

log = logging.getLogger(__name__)


def add_arguments(parser):
    parser.add_argument("clouds", nargs="+", type=Path, metavar="CLOUD",
                        help="point-cloud files (E57, LAS/LAZ, PLY, PCD, XYZ/PTS/TXT) of one building")
    parser.add_argument("-o", "--output", type=Path, required=True, metavar="OUTDIR", help="the hand-off folder")
    parser.add_argument("--config", type=Path, metavar="FILE",
                        help="a TOML settings file (see `scan2bim config --defaults`)")
    parser.add_argument("--levels", metavar="FLOOR:HEIGHT,...",
                        help="give the storeys instead of finding them, e.g. 0.0:2.7,3.0:2.8 (local z, metres)")
    parser.add_argument("--units", metavar="UNIT", help="unit of the file coordinates: m, mm, cm, ft, in")
    parser.add_argument("--up", metavar="AXIS", help="file axis that points up: z, -z, x, -x, y, -y")
    parser.add_argument("--profile", action="store_true", help="print each stage's time and the peak memory")
    parser.add_argument("--no-preview", action="store_true", help="do not draw the preview PNGs")
    parser.add_argument("--ifc", type=Path, metavar="FILE",
                        help="also write the hand-off as an IFC4 file (the same model Revit gets)")


def _overrides(args):
    out = {}
    if args.units is not None:
        out["read.units"] = args.units
    if args.up is not None:
        out["read.up"] = args.up
    return out


def _peak_mb():
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def print_profile(result, total, file=None):
    """Print each stage's time, point counts and the peak memory (to standard output by default)."""
    file = sys.stdout if file is None else file
    print("%-18s %-9s %9s %12s %12s" % ("stage", "level", "seconds", "in", "out"), file=file)
    for rec in result.stages:
        print("%-18s %-9s %9.2f %12d %12d" % (rec.name, rec.level or "-", rec.seconds, rec.count_in,
                                              rec.count_out), file=file)
    peak = _peak_mb()
    sources = sum(s.points for s in result.handoff.manifest.sources) or 1
    print("total %.2f s for %d points read (%.2f s per million); peak memory %.0f MB (%.0f bytes per point)"
          % (total, sources, total / sources * 1e6, peak, peak * 1048576 / sources), file=file)


def run(args):
    from ..atomic import atomic_output_dir
    from ..handoff.write_handoff import write_handoff_files
    from ..levels.detect_levels import parse_levels
    from ..pipeline.run_pipeline import run_pipeline
    from ..settings import load_settings

    settings = load_settings(args.config, overrides=_overrides(args))
    levels = parse_levels(args.levels) if args.levels else None
    progress = sys.stderr.isatty() and not getattr(args, "quiet", False)
    command = "scan2bim " + " ".join(shlex.quote(a) for a in sys.argv[1:]) if len(sys.argv) > 1 else None
    start = time.perf_counter()
    result = run_pipeline(args.clouds, settings=settings, levels=levels, progress=progress, command=command)
    with atomic_output_dir(args.output) as tmp:
        write_handoff_files(result.handoff, tmp)
        if not args.no_preview:
            from ..preview.draw_preview import write_previews
            write_previews(result.handoff, tmp / "preview", storeys=result.storeys, hidden=result.hidden)
        if args.ifc is not None:
            # Written inside the atomic block: a failed IFC leaves no hand-off either.
            from ..ifc.write_ifc import write_ifc
            ifc_path = args.ifc.absolute()
            inside = ifc_path.parent == args.output.absolute()
            write_ifc(result.handoff, tmp / ifc_path.name if inside else ifc_path, settings=settings.get("ifc"))
    total = time.perf_counter() - start
    hand = result.handoff
    print("%s: %d level%s, %d walls, %d windows, %d doors, %d rooms (%.1f s)%s" % (
        args.output, len(hand.manifest.levels), "" if len(hand.manifest.levels) == 1 else "s", len(hand.walls),
        len(hand.windows), len(hand.doors), len(hand.rooms or ()), total,
        "" if args.ifc is None else "; IFC: %s" % args.ifc))
    if args.profile:
        print_profile(result, total)
    return 0
