# -*- coding: utf-8 -*-
"""Place or update one window or door in its host wall.

Width and height are usually *type* parameters of a window or door family
(``WINDOW_WIDTH`` / ``WINDOW_HEIGHT``, the same ids as ``DOOR_*`` and
``FAMILY_*_PARAM``). Then each size gets its own type, "Scan2BIM 900 x 2100"
(millimetres), duplicated from the chosen family type and reused later. When
the chosen type has no such type parameters the family is taken to have them
per instance, and they are set on each instance.

The instance is made with ``NewFamilyInstance(point, symbol, host, level,
NonStructural)`` at the opening's centre projected on the host's location line,
at the sill height above the level, after ``FamilySymbol.Activate`` (inside the
transaction); the sill is then set through ``INSTANCE_SILL_HEIGHT_PARAM``, and
a door's swing is applied with :func:`scan2bim_revit.door_swing.apply_swing`.
``origin`` is the internal point (feet) where the hand-off's local origin goes.
"""
from Autodesk.Revit import DB
from Autodesk.Revit.DB.Structure import StructuralType

from scan2bim_revit.compat import element_name
from scan2bim_revit.door_swing import apply_swing, describe_swing
from scan2bim_revit.errors import OpeningTypeError
from scan2bim_revit.parameters import BIP, get_double, has_parameter, set_double
from scan2bim_revit.report import CREATED
from scan2bim_revit.scan_notes import opening_note
from scan2bim_revit.units import millimetres, to_feet

NAME_FORMAT = "Scan2BIM {} x {}"
CATEGORY = {"window": DB.BuiltInCategory.OST_Windows, "door": DB.BuiltInCategory.OST_Doors}


def opening_type_name(width, height):
    """The type name for a size in metres: ``(0.9, 2.1)`` -> ``'Scan2BIM 900 x 2100'``."""
    return NAME_FORMAT.format(millimetres(width), millimetres(height))


def symbol_label(symbol):
    """"Family: Type", as the settings list and store family types."""
    return "{}: {}".format(element_name(symbol.Family), element_name(symbol))


def family_symbols(doc, kind):
    """The window (or door) family types of the document, by label."""
    symbols = (DB.FilteredElementCollector(doc).OfClass(DB.FamilySymbol)
               .OfCategory(CATEGORY[kind]).ToElements())
    return dict((symbol_label(s), s) for s in symbols)


def find_symbol(doc, kind, label):
    """The chosen family type (label "Family: Type"), or the first non-Scan2BIM one."""
    symbols = family_symbols(doc, kind)
    if label:
        if label not in symbols:
            raise OpeningTypeError(
                "The {} type '{}' is not loaded in this model. Load the family or choose another "
                "type in the Scan2BIM settings (shift-click a button).".format(kind, label))
        return symbols[label]
    for name in sorted(symbols):
        if not element_name(symbols[name]).startswith("Scan2BIM "):
            return symbols[name]
    raise OpeningTypeError("The model has no {0} family loaded. Load a {0} family "
                           "(Insert > Load Family) and import again.".format(kind))


def sizes_by_type(symbol):
    """True when width and height are type parameters of ``symbol``."""
    return has_parameter(symbol, BIP.FAMILY_WIDTH_PARAM) and has_parameter(symbol, BIP.FAMILY_HEIGHT_PARAM)


def sibling_symbol(doc, base, kind, name):
    """The type called ``name`` in the same family as ``base``, or ``None``."""
    for symbol in family_symbols(doc, kind).values():
        if symbol.Family.Id == base.Family.Id and element_name(symbol) == name:
            return symbol
    return None


def ensure_size_type(doc, base, kind, width, height, report):
    """The family type for one size, duplicated from ``base`` if missing."""
    name = opening_type_name(width, height)
    existing = sibling_symbol(doc, base, kind, name)
    if existing is not None:
        return existing
    symbol = base.Duplicate(name)
    set_double(symbol, BIP.FAMILY_WIDTH_PARAM, to_feet(width))
    set_double(symbol, BIP.FAMILY_HEIGHT_PARAM, to_feet(height))
    report.add(CREATED, kind + " type", name, symbol, "duplicated from '{}'".format(symbol_label(base)))
    return symbol


def point_on_host(host, item, level, origin):
    """The opening's centre projected on the host's location line, at sill height (feet)."""
    curve = host.Location.Curve
    start, end = curve.GetEndPoint(0), curve.GetEndPoint(1)
    x = origin.X + to_feet(item["coordinates"][0])
    y = origin.Y + to_feet(item["coordinates"][1])
    dx, dy = end.X - start.X, end.Y - start.Y
    length2 = dx * dx + dy * dy
    t = ((x - start.X) * dx + (y - start.Y) * dy) / length2
    t = min(1.0, max(0.0, t))
    return DB.XYZ(start.X + t * dx, start.Y + t * dy, level.Elevation + to_feet(item["sill"]))


def _activate(doc, symbol):
    if not symbol.IsActive:
        symbol.Activate()


def _set_instance_size(instance, item, label):
    if not (has_parameter(instance, BIP.FAMILY_WIDTH_PARAM) and has_parameter(instance, BIP.FAMILY_HEIGHT_PARAM)):
        raise OpeningTypeError(
            "The family type '{}' has neither type nor instance Width and Height parameters; "
            "use a family whose Width/Height are built-in parameters (see the README).".format(label))
    set_double(instance, BIP.FAMILY_WIDTH_PARAM, to_feet(item["width"]))
    set_double(instance, BIP.FAMILY_HEIGHT_PARAM, to_feet(item["height"]))


def target_symbol(doc, base, kind, item, report):
    """The type to place for ``item``: a per-size type, or ``base`` itself."""
    if sizes_by_type(base):
        return ensure_size_type(doc, base, kind, item["width"], item["height"], report)
    return base


def create_opening(doc, item, base, kind, host, level, report, origin):
    """A new window or door in ``host`` (needs an open transaction).

    Returns ``(instance, notes)``; ``notes`` describes the door swing applied
    (or why it could not be) and the edges the scan did not see, empty when
    there is neither.
    """
    symbol = target_symbol(doc, base, kind, item, report)
    _activate(doc, symbol)
    instance = doc.Create.NewFamilyInstance(point_on_host(host, item, level, origin), symbol, host, level,
                                            StructuralType.NonStructural)
    if not sizes_by_type(base):
        _set_instance_size(instance, item, symbol_label(base))
    set_double(instance, BIP.INSTANCE_SILL_HEIGHT_PARAM, to_feet(item["sill"]))
    notes = []
    if kind == "door" and item.get("swing"):
        _flips, refused = apply_swing(instance, item["swing"])
        notes.append(describe_swing(item["swing"]))
        notes.extend(refused)
    unseen = opening_note(item)
    if unseen:
        notes.append(unseen)
    return instance, notes


def update_opening(doc, instance, item, base, kind, level, report, tolerance, origin):
    """Bring a tagged window or door in line with ``item``; return the changes.

    A door whose hinge or swing side differs from the hand-off's ``swing`` is
    flipped (``"swing"`` in the changes); one that already matches is left as
    it is, so importing again never flips twice. Returns ``(changes, notes)``,
    ``notes`` saying which flips the family refused.
    """
    changes, notes = [], []
    symbol = target_symbol(doc, base, kind, item, report)
    if instance.Symbol.Id != symbol.Id:
        _activate(doc, symbol)
        instance.Symbol = symbol
        changes.append("type")
    if not sizes_by_type(base):
        for bip, key in ((BIP.FAMILY_WIDTH_PARAM, "width"), (BIP.FAMILY_HEIGHT_PARAM, "height")):
            if abs(get_double(instance, bip) - to_feet(item[key])) > tolerance:
                set_double(instance, bip, to_feet(item[key]))
                changes.append(key)
    target = point_on_host(instance.Host, item, level, origin)
    current = instance.Location.Point
    if abs(current.X - target.X) > tolerance or abs(current.Y - target.Y) > tolerance:
        instance.Location.Point = DB.XYZ(target.X, target.Y, current.Z)
        changes.append("moved")
    if abs(get_double(instance, BIP.INSTANCE_SILL_HEIGHT_PARAM) - to_feet(item["sill"])) > tolerance:
        set_double(instance, BIP.INSTANCE_SILL_HEIGHT_PARAM, to_feet(item["sill"]))
        changes.append("sill")
    if kind == "door" and item.get("swing"):
        flips, refused = apply_swing(instance, item["swing"])
        if flips:
            changes.append("swing ({})".format(describe_swing(item["swing"])))
        notes.extend(refused)
    return changes, notes


def planned_types(doc, base, kind, items):
    """Size type names for ``items``: ``(existing, missing)`` sets (empty if sized per instance)."""
    if not sizes_by_type(base):
        return set(), set()
    names = set(opening_type_name(i["width"], i["height"]) for i in items)
    existing = set(n for n in names if sibling_symbol(doc, base, kind, n) is not None)
    return existing, names - existing
