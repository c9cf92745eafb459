# -*- coding: utf-8 -*-
"""Checks across the hand-off files that JSON Schema cannot express.

This module is shared, unchanged, by the preprocessor and by the Revit
extension (``Scan2BIM.extension/lib/scan2bim_revit/cross_checks.py`` is a copy
that a test keeps identical). It therefore runs on IronPython 2.7 as well as
CPython 3: no f-strings, no annotations, no imports beyond ``math``.

Every check takes the parsed documents (``dict`` objects, or ``None`` for a
file that is absent) and returns problems as dictionaries with the keys
``file``, ``id``, ``path``, ``message`` and ``fix``.
"""
import math

# Python 2 (IronPython 2.7) has ``unicode`` strings, which json returns, and
# ``long`` integers; on Python 3 both collapse into str and int. Named through
# literals so that the module reads the same to vermin on either.
STRING_TYPES = tuple(set([str, type(u"")]))
NUMBER_TYPES = tuple(set([int, type(2 ** 64), float]))

MANIFEST = "manifest.json"
WALLS = "walls.geojson"
WINDOWS = "windows.geojson"
DOORS = "doors.geojson"
ROOMS = "rooms.geojson"

#: An opening's centre may lie this far (m) from its host's centre-line.
ON_LINE_TOLERANCE = 0.01
#: Slack (m) when checking that an opening fits inside its wall.
FIT_TOLERANCE = 0.001
#: Walls shorter than this (m) are zero-length.
MIN_WALL_LENGTH = 0.01
#: Two walls this close to parallel (degrees) and this close (m) are collinear.
COLLINEAR_ANGLE = 1.0
COLLINEAR_DISTANCE = 0.01
#: Overlap (m) along two collinear walls that counts as overlapping.
OVERLAP_LENGTH = 0.01
#: Hand-off coordinates are local: farther than this (m) from the origin means
#: the origin was not subtracted, or the values are in millimetres.
MAX_LOCAL_COORDINATE = 10000.0

# Plausible ranges (m), by what is measured: (low, high).
PLAUSIBLE = {
    "wall width": (0.02, 2.0),
    "wall height": (0.1, 30.0),
    "opening width": (0.1, 10.0),
    "opening height": (0.1, 10.0),
    "sill": (0.0, 10.0),
    "level height": (0.5, 30.0),
}


def is_truncated(text):
    """Whether JSON ``text`` ends inside a string or with brackets still open.

    Both validators use it to tell a file cut short (an interrupted copy or
    export) from one that is malformed.

    >>> is_truncated('{"a": [1, 2')
    True
    >>> is_truncated('{"a": "x')
    True
    >>> is_truncated('{"a": 1}}')
    False
    """
    depth = 0
    in_string = escaped = False
    for ch in text:
        if in_string:
            if escaped:
                escaped = False
            elif ch == "\\":
                escaped = True
            elif ch == '"':
                in_string = False
        elif ch == '"':
            in_string = True
        elif ch in "[{":
            depth += 1
        elif ch in "]}":
            depth -= 1
    return in_string or depth > 0


def line_column(text, pos):
    """1-based line and column of the character offset ``pos`` in ``text``."""
    return text.count("\n", 0, pos) + 1, pos - (text.rfind("\n", 0, pos) + 1) + 1


def problem(file_name, feature_id, path, message, fix):
    """One problem, as the dictionary both validators report."""
    return {"file": file_name, "id": feature_id, "path": path, "message": message, "fix": fix}


def _features(doc):
    """``(index, feature)`` for every feature that is an object; the index is its
    position in the file, so that JSON paths stay right past a broken feature."""
    if not isinstance(doc, dict):
        return []
    feats = doc.get("features")
    if not isinstance(feats, list):
        return []
    return [(i, f) for i, f in enumerate(feats) if isinstance(f, dict)]


def _props(feature):
    p = feature.get("properties")
    return p if isinstance(p, dict) else {}


def _is_number(value):
    """A finite JSON number (not a boolean, not NaN or infinite, not beyond float range)."""
    if isinstance(value, bool) or not isinstance(value, NUMBER_TYPES):
        return False
    try:
        value = float(value)
    except OverflowError:
        return False
    return not (math.isnan(value) or math.isinf(value))


def _xy(value):
    if isinstance(value, list) and len(value) >= 2 and _is_number(value[0]) and _is_number(value[1]):
        return (float(value[0]), float(value[1]))
    return None


def _wall_line(feature):
    geom = feature.get("geometry")
    if not isinstance(geom, dict):
        return None
    coords = geom.get("coordinates")
    if not isinstance(coords, list) or len(coords) != 2:
        return None
    a = _xy(coords[0])
    b = _xy(coords[1])
    if a is None or b is None:
        return None
    return a, b


def _fmt(value):
    return "%g" % value


def check_ids(docs):
    """Ids are unique across all files, and each matches its Feature id if that is given."""
    out = []
    seen = {}
    for name in (WALLS, WINDOWS, DOORS, ROOMS):
        for i, feature in _features(docs.get(name)):
            fid = _props(feature).get("id")
            if not isinstance(fid, STRING_TYPES):
                continue
            path = "/features/%d/properties/id" % i
            if fid in seen:
                out.append(problem(
                    name, fid, path,
                    "id '%s' is used twice (first in %s)" % (fid, seen[fid]),
                    "give every wall, window, door and room its own id"))
            else:
                seen[fid] = name
            outer = feature.get("id")
            if isinstance(outer, STRING_TYPES) and outer != fid:
                out.append(problem(
                    name, fid, "/features/%d/id" % i,
                    "the Feature id '%s' differs from properties.id '%s'" % (outer, fid),
                    "make the two ids equal, or drop the Feature id"))
    return out


def _level_names(docs):
    manifest = docs.get(MANIFEST)
    if not isinstance(manifest, dict) or not isinstance(manifest.get("levels"), list):
        return None
    return set(lv.get("name") for lv in manifest["levels"]
               if isinstance(lv, dict) and isinstance(lv.get("name"), STRING_TYPES))


def check_levels(docs):
    """Every level a feature names exists in the manifest, and level names are unique."""
    out = []
    manifest = docs.get(MANIFEST)
    if isinstance(manifest, dict) and isinstance(manifest.get("levels"), list):
        names = []
        for i, lv in enumerate(manifest["levels"]):
            if not isinstance(lv, dict):
                continue
            name = lv.get("name")
            if name in names:
                out.append(problem(MANIFEST, name, "/levels/%d/name" % i,
                                   "level '%s' is listed twice" % name,
                                   "give every level its own name"))
            names.append(name)
            height = lv.get("height")
            if _is_number(height):
                out.extend(_plausible(MANIFEST, name, "/levels/%d/height" % i, "level height", height))
    names = _level_names(docs)
    if names is None:
        return out
    for fname in (WALLS, WINDOWS, DOORS, ROOMS):
        for i, feature in _features(docs.get(fname)):
            p = _props(feature)
            level = p.get("level")
            if isinstance(level, STRING_TYPES) and level not in names:
                out.append(problem(
                    fname, p.get("id"), "/features/%d/properties/level" % i,
                    "level '%s' is not in manifest.json (levels: %s)" % (
                        level, ", ".join(sorted(n for n in names if isinstance(n, STRING_TYPES)))),
                    "add the level to manifest.json, or name one of its levels"))
    return out


def _plausible(fname, fid, path, what, value):
    low, high = PLAUSIBLE[what]
    if low <= value <= high:
        return []
    if value > high and low <= value / 1000.0 <= high:
        return [problem(fname, fid, path,
                        "%s %s m is implausible: it looks like millimetres written as metres" % (what, _fmt(value)),
                        "divide by 1000 (%s m); the hand-off is in metres" % _fmt(value / 1000.0))]
    return [problem(fname, fid, path,
                    "%s %s m is outside the plausible range %s to %s m" % (what, _fmt(value), _fmt(low), _fmt(high)),
                    "check the measurement; the hand-off is in metres")]


def _check_coordinates(fname, fid, path, points):
    for pt in points:
        if pt is not None and (abs(pt[0]) > MAX_LOCAL_COORDINATE or abs(pt[1]) > MAX_LOCAL_COORDINATE):
            return [problem(fname, fid, path,
                            "coordinates (%s, %s) lie more than %g m from the origin" % (
                                _fmt(pt[0]), _fmt(pt[1]), MAX_LOCAL_COORDINATE),
                            "hand-off coordinates are local metres: subtract the manifest origin "
                            "(or divide millimetres by 1000)")]
    return []


def check_walls(docs):
    """No zero-length walls, no overlapping collinear walls, plausible sizes."""
    out = []
    lines = []
    for i, feature in _features(docs.get(WALLS)):
        p = _props(feature)
        fid = p.get("id")
        base = "/features/%d" % i
        for key, what in (("width", "wall width"), ("height", "wall height")):
            if _is_number(p.get(key)):
                out.extend(_plausible(WALLS, fid, base + "/properties/" + key, what, p[key]))
        line = _wall_line(feature)
        if line is None:
            continue
        out.extend(_check_coordinates(WALLS, fid, base + "/geometry/coordinates", line))
        (ax, ay), (bx, by) = line
        length = math.hypot(bx - ax, by - ay)
        if length < MIN_WALL_LENGTH:
            out.append(problem(WALLS, fid, base + "/geometry/coordinates",
                               "the wall is %s m long: its two ends coincide" % _fmt(length),
                               "delete the wall or move one of its ends"))
            continue
        lines.append((fid, p.get("level"), line, length, base))
    out.extend(_check_overlaps(lines))
    return out


def _check_overlaps(lines):
    out = []
    cos_tol = math.cos(math.radians(COLLINEAR_ANGLE))
    for i in range(len(lines)):
        fid_a, level_a, ((ax, ay), (bx, by)), len_a, base_a = lines[i]
        ux, uy = (bx - ax) / len_a, (by - ay) / len_a
        for j in range(i + 1, len(lines)):
            fid_b, level_b, ((cx, cy), (dx, dy)), len_b, base_b = lines[j]
            if level_a != level_b:
                continue
            if (max(cx, dx) < min(ax, bx) - COLLINEAR_DISTANCE or min(cx, dx) > max(ax, bx) + COLLINEAR_DISTANCE or
                    max(cy, dy) < min(ay, by) - COLLINEAR_DISTANCE or min(cy, dy) > max(ay, by) + COLLINEAR_DISTANCE):
                continue
            vx, vy = (dx - cx) / len_b, (dy - cy) / len_b
            if abs(ux * vx + uy * vy) < cos_tol:
                continue
            dist_c = abs((cx - ax) * uy - (cy - ay) * ux)
            dist_d = abs((dx - ax) * uy - (dy - ay) * ux)
            if max(dist_c, dist_d) > COLLINEAR_DISTANCE:
                continue
            tc = (cx - ax) * ux + (cy - ay) * uy
            td = (dx - ax) * ux + (dy - ay) * uy
            overlap = min(len_a, max(tc, td)) - max(0.0, min(tc, td))
            if overlap > OVERLAP_LENGTH:
                out.append(problem(WALLS, fid_b, base_b + "/geometry/coordinates",
                                   "the wall overlaps wall '%s' for %s m along the same line" % (fid_a, _fmt(overlap)),
                                   "merge the two walls into one, or shorten one so that they only meet"))
    return out


def _wall_index(docs):
    walls = {}
    for _, feature in _features(docs.get(WALLS)):
        p = _props(feature)
        line = _wall_line(feature)
        if isinstance(p.get("id"), STRING_TYPES):
            walls[p["id"]] = (p, line)  # line is None where the geometry is broken
    return walls


def check_openings(docs):
    """Each opening's host exists, its centre is on the host's centre-line, it fits
    inside the host's length and height, and openings in one wall do not overlap."""
    out = []
    have_walls = isinstance(docs.get(WALLS), dict)
    walls = _wall_index(docs)
    spans = {}
    for fname, kind in ((WINDOWS, "window"), (DOORS, "door")):
        for i, feature in _features(docs.get(fname)):
            p = _props(feature)
            fid = p.get("id")
            base = "/features/%d" % i
            for key, what in (("width", "opening width"), ("height", "opening height"), ("sill", "sill")):
                if _is_number(p.get(key)):
                    out.extend(_plausible(fname, fid, base + "/properties/" + key, what, p[key]))
            reach, unseen = p.get("unseen_reach"), p.get("unseen_edges", [])
            if isinstance(reach, dict) and isinstance(unseen, list):
                for edge in sorted(k for k in reach if k not in unseen):
                    out.append(problem(fname, fid, base + "/properties/unseen_reach/" + edge,
                                       "unseen_reach gives a bound for the %s's %s edge, which unseen_edges does "
                                       "not list as unseen" % (kind, edge),
                                       "add '%s' to unseen_edges, or remove it from unseen_reach" % edge))
            geom = feature.get("geometry")
            centre = _xy(geom.get("coordinates")) if isinstance(geom, dict) else None
            if centre is not None:
                out.extend(_check_coordinates(fname, fid, base + "/geometry/coordinates", [centre]))
            host_id = p.get("host_wall_id")
            if not have_walls or not isinstance(host_id, STRING_TYPES):
                continue
            if host_id not in walls:
                out.append(problem(fname, fid, base + "/properties/host_wall_id",
                                   "host wall '%s' does not exist in walls.geojson" % host_id,
                                   "set host_wall_id to the id of the wall the %s sits in" % kind))
                continue
            wp, line = walls[host_id]
            if isinstance(p.get("level"), STRING_TYPES) and isinstance(wp.get("level"), STRING_TYPES) and p["level"] != wp["level"]:
                out.append(problem(fname, fid, base + "/properties/level",
                                   "the %s is on level '%s' but its host wall '%s' is on level '%s'" % (
                                       kind, p["level"], host_id, wp["level"]),
                                   "give the %s its host wall's level" % kind))
            if centre is None or line is None:
                continue
            (ax, ay), (bx, by) = line
            length = math.hypot(bx - ax, by - ay)
            if length < MIN_WALL_LENGTH:
                continue
            ux, uy = (bx - ax) / length, (by - ay) / length
            t = (centre[0] - ax) * ux + (centre[1] - ay) * uy
            off = abs((centre[0] - ax) * uy - (centre[1] - ay) * ux)
            if off > ON_LINE_TOLERANCE:
                out.append(problem(fname, fid, base + "/geometry/coordinates",
                                   "the %s's centre is %s m off the centre-line of its host wall '%s'" % (
                                       kind, _fmt(round(off, 4)), host_id),
                                   "move the point onto the wall's centre-line (within %g m), or fix host_wall_id" % ON_LINE_TOLERANCE))
                continue
            width = p.get("width")
            if _is_number(width):
                lo, hi = t - width / 2.0, t + width / 2.0
                if lo < -FIT_TOLERANCE or hi > length + FIT_TOLERANCE:
                    if width > length + FIT_TOLERANCE:
                        msg = "the %s is %s m wide but its host wall '%s' is only %s m long" % (
                            kind, _fmt(width), host_id, _fmt(round(length, 4)))
                    else:
                        msg = "the %s runs past the end of its host wall '%s' (from %s to %s m along a %s m wall)" % (
                            kind, host_id, _fmt(round(lo, 4)), _fmt(round(hi, 4)), _fmt(round(length, 4)))
                    out.append(problem(fname, fid, base + "/properties/width", msg,
                                       "check the width, the position and host_wall_id"))
                elif _is_number(p.get("height")) and _is_number(p.get("sill")):
                    spans.setdefault(host_id, []).append((lo, hi, p["sill"], p["sill"] + p["height"], fid, fname, base))
            height, sill = p.get("height"), p.get("sill")
            wall_height, wall_base = wp.get("height"), wp.get("base_offset", 0.0)
            if _is_number(height) and _is_number(sill) and _is_number(wall_height) and _is_number(wall_base):
                top = sill + height
                if sill < wall_base - FIT_TOLERANCE or top > wall_base + wall_height + FIT_TOLERANCE:
                    out.append(problem(fname, fid, base + "/properties/height",
                                       "the %s reaches from %s to %s m above the level, outside its host wall '%s' (%s to %s m)" % (
                                           kind, _fmt(sill), _fmt(round(top, 4)), host_id, _fmt(wall_base),
                                           _fmt(round(wall_base + wall_height, 4))),
                                       "check sill and height, or the wall's height"))
    for host_id in sorted(spans):
        items = sorted(spans[host_id], key=lambda span: span[:4])
        for i in range(len(items)):
            for j in range(i + 1, len(items)):
                a, b = items[i], items[j]
                if b[0] >= a[1] - FIT_TOLERANCE:
                    break
                if min(a[3], b[3]) - max(a[2], b[2]) > FIT_TOLERANCE:
                    out.append(problem(b[5], b[4], b[6] + "/geometry/coordinates",
                                       "the opening overlaps opening '%s' in wall '%s'" % (a[4], host_id),
                                       "merge the two openings or move one of them"))
    return out


def check_rooms(docs):
    """Rooms have closed rings and plausible heights."""
    out = []
    for i, feature in _features(docs.get(ROOMS)):
        p = _props(feature)
        geom = feature.get("geometry")
        if not isinstance(geom, dict) or not isinstance(geom.get("coordinates"), list) or not geom["coordinates"]:
            continue
        ring = geom["coordinates"][0]
        if isinstance(ring, list) and len(ring) >= 2 and ring[0] != ring[-1]:
            out.append(problem(ROOMS, p.get("id"), "/features/%d/geometry/coordinates/0" % i,
                               "the room's outline is not closed",
                               "repeat the first point at the end of the ring"))
        if _is_number(p.get("height")):
            out.extend(_plausible(ROOMS, p.get("id"), "/features/%d/properties/height" % i, "level height", p["height"]))
    return out


def _non_finite(value):
    if isinstance(value, bool) or not isinstance(value, NUMBER_TYPES):
        return None
    if isinstance(value, float):
        if math.isnan(value):
            return "NaN"
        if math.isinf(value):
            return "Infinity" if value > 0 else "-Infinity"
        return None
    try:
        float(value)
    except OverflowError:
        return "a number too large for a float"
    return None


def _walk(value, parts, found):
    if isinstance(value, dict):
        for key in value:
            _walk(value[key], parts + [key], found)
    elif isinstance(value, list):
        for i, item in enumerate(value):
            _walk(item, parts + [i], found)
    else:
        what = _non_finite(value)
        if what is not None:
            found.append((parts, what))


def check_numbers(docs):
    """Every number is finite: no NaN, no Infinity, nothing beyond float range.

    A parser rejects these in JSON text; this catches them in documents built in
    memory (for example a NaN that a stage computed).
    """
    out = []
    for fname in (MANIFEST, WALLS, WINDOWS, DOORS, ROOMS):
        found = []
        _walk(docs.get(fname), [], found)
        for parts, what in found:
            fid = None
            if len(parts) >= 2 and parts[0] == "features":
                feature = docs[fname]["features"][parts[1]]
                fid = _props(feature).get("id") if isinstance(feature, dict) else None
            label = "'%s'" % parts[-1] if parts and isinstance(parts[-1], STRING_TYPES) else "the value"
            out.append(problem(fname, fid, "/" + "/".join(str(p) for p in parts),
                               "%s is %s, which is not a finite number" % (label, what),
                               "write a finite number; lengths are metres"))
    return out


ROTATION_TOLERANCE = 1e-5


def check_rotation(docs):
    """The manifest's optional ``rotation`` is a rotation: its rows are orthonormal and it does not mirror."""
    manifest = docs.get(MANIFEST)
    rows = manifest.get("rotation") if isinstance(manifest, dict) else None
    if not (isinstance(rows, list) and len(rows) == 3 and all(
            isinstance(r, list) and len(r) == 3 and all(_is_number(v) for v in r) for r in rows)):
        return []       # absent, or the schema reports its shape
    worst = 0.0
    for i in range(3):
        for j in range(3):
            dot = sum(rows[i][k] * rows[j][k] for k in range(3))
            worst = max(worst, abs(dot - (1.0 if i == j else 0.0)))
    det = (rows[0][0] * (rows[1][1] * rows[2][2] - rows[1][2] * rows[2][1])
           - rows[0][1] * (rows[1][0] * rows[2][2] - rows[1][2] * rows[2][0])
           + rows[0][2] * (rows[1][0] * rows[2][1] - rows[1][1] * rows[2][0]))
    if worst > ROTATION_TOLERANCE or det < 0:
        return [problem(MANIFEST, None, "/rotation",
                        "rotation is not a rotation (rows off orthonormal by %s, determinant %s)" % (
                            _fmt(worst), _fmt(det)),
                        "write the 3 x 3 rotation with at least 6 decimals, or remove it if the scan was not "
                        "levelled")]
    return []


def cross_check(docs):
    """Run every cross-file check on ``docs`` (file name to parsed document)."""
    out = []
    for check in (check_numbers, check_ids, check_levels, check_rotation, check_walls, check_openings,
                  check_rooms):
        out.extend(check(docs))
    return out
