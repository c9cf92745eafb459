"""Import a hand-off into a fresh mock Revit document and print the result as JSON.

Usage::

    python -m tests.revit_replay HANDOFFDIR [--revit 2025]

Runs the Import All button script unmodified through the mock harness
(scripted answers: the folder, then "yes"), then reads the document back
through the (mock) Revit API and prints wall types with widths, walls with
their ends, type, height and tag, and windows and doors with their host, type,
size, sill and orientation (facing and hand vectors, flip state), in feet
and in metres. Exit status 1, with the problems or the
alert text on stderr, if the hand-off does not validate or the import fails.
"""
import argparse
import json
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
IMPORT_ALL = REPO / "Scan2BIM.extension" / "Scan2BIM.tab" / "Import.panel" / "ImportAll.pushbutton" / "script.py"
EXTENSION_LIB = REPO / "Scan2BIM.extension" / "lib"
DIGITS = 4


def _length(feet):
    return {"ft": round(feet, DIGITS), "m": round(feet * 0.3048, DIGITS)}


def _point(xyz):
    return {"ft": [round(xyz.X, DIGITS), round(xyz.Y, DIGITS), round(xyz.Z, DIGITS)],
            "m": [round(v * 0.3048, DIGITS) for v in (xyz.X, xyz.Y, xyz.Z)]}


def _direction(xyz):
    return [round(xyz.X, DIGITS) + 0.0, round(xyz.Y, DIGITS) + 0.0, round(xyz.Z, DIGITS) + 0.0]


def describe_document(doc):
    """The document's levels, wall types, walls, windows and doors as plain data.

    Call inside a mock Revit session; reads only through the Revit API.
    """
    from Autodesk.Revit import DB
    from scan2bim_revit.compat import element_id_value, element_name
    from scan2bim_revit.tagging import read_tag

    def collect(cls, category=None):
        collector = DB.FilteredElementCollector(doc).OfClass(cls)
        if category is not None:
            collector = collector.OfCategory(category)
        return sorted(collector.ToElements(), key=lambda e: element_id_value(e.Id))

    def tag(element):
        found = read_tag(element)
        return None if found is None else {"kind": found[0], "id": found[1], "source": found[2]}

    def double(element, bip):
        parameter = element.get_Parameter(bip)
        return None if parameter is None else _length(parameter.AsDouble())

    bip = DB.BuiltInParameter
    result = {
        "revit": str(doc.Application.VersionNumber),
        "levels": [{"id": element_id_value(l.Id), "name": element_name(l), "elevation": _length(l.Elevation)}
                   for l in collect(DB.Level)],
        "wall_types": [{"id": element_id_value(t.Id), "name": element_name(t), "kind": str(t.Kind),
                        "width": _length(t.Width),
                        "layers": (t.GetCompoundStructure().LayerCount
                                   if t.GetCompoundStructure() is not None else 0)}
                       for t in collect(DB.WallType)],
        "walls": [],
        "windows": [],
        "doors": [],
    }
    for wall in collect(DB.Wall):
        curve = wall.Location.Curve
        result["walls"].append({
            "id": element_id_value(wall.Id), "tag": tag(wall), "type": element_name(wall.WallType),
            "width": _length(wall.WallType.Width),
            "level": element_name(doc.GetElement(wall.LevelId)),
            "start": _point(curve.GetEndPoint(0)), "end": _point(curve.GetEndPoint(1)),
            "unconnected_height": double(wall, bip.WALL_USER_HEIGHT_PARAM),
            "base_offset": double(wall, bip.WALL_BASE_OFFSET),
            "location_line": wall.get_Parameter(bip.WALL_KEY_REF_PARAM).AsInteger(),
            "comments": wall.get_Parameter(bip.ALL_MODEL_INSTANCE_COMMENTS).AsString(),
        })
    for key, category in (("windows", DB.BuiltInCategory.OST_Windows), ("doors", DB.BuiltInCategory.OST_Doors)):
        for instance in collect(DB.FamilyInstance, category):
            symbol = instance.Symbol
            size_owner = symbol if symbol.get_Parameter(bip.FAMILY_WIDTH_PARAM) is not None else instance
            result[key].append({
                "id": element_id_value(instance.Id), "tag": tag(instance),
                "family": element_name(symbol.Family), "type": element_name(symbol),
                "host": {"id": element_id_value(instance.Host.Id), "tag": tag(instance.Host)},
                "level": element_name(doc.GetElement(instance.LevelId)),
                "point": _point(instance.Location.Point),
                "width": double(size_owner, bip.FAMILY_WIDTH_PARAM),
                "height": double(size_owner, bip.FAMILY_HEIGHT_PARAM),
                "sill": double(instance, bip.INSTANCE_SILL_HEIGHT_PARAM),
                "size_from": "type" if size_owner is symbol else "instance",
                "facing": _direction(instance.FacingOrientation), "hand": _direction(instance.HandOrientation),
                "facing_flipped": instance.FacingFlipped, "hand_flipped": instance.HandFlipped,
                "comments": instance.get_Parameter(bip.ALL_MODEL_INSTANCE_COMMENTS).AsString(),
            })
    return result


def describe(session):
    """:func:`describe_document` of a harness session's document."""
    sys.path.insert(0, str(EXTENSION_LIB))
    try:
        return describe_document(session.doc)
    finally:
        sys.path.remove(str(EXTENSION_LIB))


def validation_problems(handoff):
    """The extension validator's problems with ``handoff``, as text lines."""
    before = set(sys.modules)
    sys.path.insert(0, str(EXTENSION_LIB))
    try:
        from scan2bim_revit.validate import format_problem, load_and_validate
        _docs, problems = load_and_validate(str(handoff))
        return [format_problem(p) for p in problems]
    finally:
        sys.path.remove(str(EXTENSION_LIB))
        for name in set(sys.modules) - before:
            del sys.modules[name]


def replay(handoff, revit=2025):
    """Run Import All on ``handoff`` in a fresh mock document: ``(description, run)``."""
    from tests.revit_mock.harness import folder, ok, revit_session, yes

    # the folder, "yes" to the summary, and "ok" to the alert if the import fails
    with revit_session(version=revit, answers=[folder(str(handoff)), yes(), ok()]) as session:
        run = session.run(str(IMPORT_ALL))
        description = describe(session)
    return description, run


def main(argv=None):
    parser = argparse.ArgumentParser(prog="python -m tests.revit_replay", description=__doc__.splitlines()[0])
    parser.add_argument("handoff", help="hand-off folder (manifest.json, walls/windows/doors.geojson)")
    parser.add_argument("--revit", type=int, default=2025, choices=(2022, 2024, 2025, 2026),
                        help="Revit version to emulate (default 2025)")
    args = parser.parse_args(argv)
    problems = validation_problems(Path(args.handoff).resolve())
    if problems:
        sys.stderr.write("the hand-off has problems; nothing was imported:\n" + "\n".join(problems) + "\n")
        return 1
    description, run = replay(Path(args.handoff).resolve(), revit=args.revit)
    if run.exit_code not in (None, 0) or run.errors:
        messages = [d[1].get("msg", "") + "\n" + (d[1].get("sub_msg") or "") for d in run.dialogs
                    if d[0] == "alert"]
        sys.stderr.write("the import did not go through:\n" + "\n".join(messages + run.errors) + "\n")
        return 1
    json.dump(description, sys.stdout, indent=2, sort_keys=False)
    sys.stdout.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
