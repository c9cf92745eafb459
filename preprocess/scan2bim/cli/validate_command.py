"""``scan2bim validate PATH``: check a hand-off folder or file against the contract."""
from pathlib import Path

from .. import SCHEMA_VERSION
from ..handoff.validate_handoff import load_folder, parse_json, summarise, validate_path, kind_of

HELP = "check a hand-off folder or file against the schemas and the cross-file rules"


def add_arguments(parser):
    parser.add_argument("path", type=Path, help="a hand-off folder, or one of its files")


def run(args):
    problems = validate_path(args.path)
    if problems:
        for p in problems:
            print(p)
        print("%s: %d problem%s" % (args.path, len(problems), "" if len(problems) == 1 else "s"))
        return 1
    if args.path.is_dir():
        docs, _ = load_folder(args.path)
    else:
        docs = {kind_of(args.path): parse_json(args.path)[0]}
    # a folder states its version; a lone file was checked against this version's schemas
    version = (docs.get("manifest.json") or {}).get("schema_version", SCHEMA_VERSION)
    print("%s: valid hand-off (schema %s): %s" % (args.path, version, summarise(docs)))
    return 0
