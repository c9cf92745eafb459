"""Entry point of the ``scan2bim`` command.

Each subcommand lives in its own module ``scan2bim.cli.<name>_command`` with
``HELP``, ``add_arguments(parser)`` and ``run(args) -> int``. Errors the library
raises on purpose (:class:`~scan2bim.errors.Scan2BIMError`) are printed as one
clear message with a non-zero exit; they never show a traceback.
"""
import argparse
import importlib
import importlib.util
import logging
import os
import sys

# Before numpy is imported (it reads this once): no transparent huge pages for its large arrays. On Linux
# with THP "madvise" and defrag "madvise", each new huge page is compacted for synchronously, and a run on the
# large preset spent 6-7 s of its 20-22 s in the kernel doing so (1.3 s without them; 13-14 s in all). A
# user's own NUMPY_MADVISE_HUGEPAGE wins.
os.environ.setdefault("NUMPY_MADVISE_HUGEPAGE", "0")
# And one thread for numpy's BLAS (the OpenBLAS its wheels bring), read when it loads: the stages run their own
# threads (``[openings] threads``), and BLAS's threads on top of them oversubscribe the cores. On a 2-core
# machine a (2 M, 2) @ (2,) product took 36 ms with BLAS's two threads and 8 ms with one, and the openings stage
# of the large preset 3.5-4.2 s against 3.0-3.1 s. A user's own OPENBLAS_NUM_THREADS wins.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

from .. import __version__
from ..errors import Scan2BIMError

COMMANDS = ("validate", "run", "simulate", "evaluate", "preview", "ifc", "csg", "config", "benchmark")

log = logging.getLogger("scan2bim")


def _command_modules(only=None):
    for name in COMMANDS:
        if only is not None and name != only:
            continue
        module_name = "scan2bim.cli.%s_command" % name
        if importlib.util.find_spec(module_name) is not None:
            yield name, importlib.import_module(module_name)


def _requested_command(argv):
    """The subcommand named in ``argv``, if it is a known one.

    Global options take no value, so the first word that is not an option is
    the command. Knowing it early lets the parser import only that command's
    module: ``scan2bim validate`` then starts without loading open3d.

    >>> _requested_command(["-v", "validate", "x"])
    'validate'
    >>> _requested_command(["--help"]) is None
    True
    """
    for arg in argv:
        if not arg.startswith("-"):
            return arg if arg in COMMANDS else None
    return None


def build_parser(only=None):
    """The argument parser with every available subcommand (or just ``only``)."""
    parser = argparse.ArgumentParser(
        prog="scan2bim",
        description="Turn a laser scan of an existing building into a BIM hand-off (GeoJSON, IFC).")
    parser.add_argument("--version", action="version", version="scan2bim " + __version__)
    parser.add_argument("-v", "--verbose", action="count", default=0, help="say more (-vv for debug output)")
    parser.add_argument("-q", "--quiet", action="store_true", help="only print errors")
    parser.add_argument("--debug", action="store_true", help="show a traceback on unexpected errors")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for name, module in _command_modules(only):
        cmd = sub.add_parser(name, help=module.HELP, description=getattr(module, "DESCRIPTION", module.HELP))
        module.add_arguments(cmd)
        cmd.set_defaults(handler=module.run)
    return parser


def _configure_logging(args):
    level = logging.WARNING
    if args.quiet:
        level = logging.ERROR
    elif args.verbose == 1:
        level = logging.INFO
    elif args.verbose >= 2:
        level = logging.DEBUG
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("%(levelname)s: %(message)s"))
    log.addHandler(handler)
    log.setLevel(level)


def main(argv=None):
    """Run the command line; return the exit code."""
    argv = sys.argv[1:] if argv is None else list(argv)
    parser = build_parser(only=_requested_command(argv))
    args = parser.parse_args(argv)
    if not getattr(args, "handler", None):
        parser.print_help()
        return 2
    _configure_logging(args)
    try:
        return int(args.handler(args) or 0)
    except Scan2BIMError as exc:
        print("error: %s" % exc, file=sys.stderr)
        return exc.exit_code
    except KeyboardInterrupt:
        print("interrupted: nothing was written", file=sys.stderr)
        return 130
    except MemoryError:
        print("error: out of memory: try a larger voxel size in the settings, or fewer files at once", file=sys.stderr)
        return 1
    except Exception as exc:  # an unexpected bug: report it briefly, keep the traceback behind --debug
        if args.debug:
            raise
        print("internal error: %s: %s\nThis is a bug in scan2bim; run again with --debug and report the traceback."
              % (type(exc).__name__, exc), file=sys.stderr)
        return 3


def console():
    """Console-script entry point."""
    sys.exit(main())


if __name__ == "__main__":
    console()
