"""Convert between a :class:`~scan2bim.handoff.model.Handoff` and its JSON documents.

The documents are plain ``dict`` objects ready for :func:`json.dumps`, keyed by
their file name in the hand-off folder. Numbers stay numbers and are rounded to
the micrometre, which removes float noise and loses nothing a building needs.
"""
from .. import SCHEMA_VERSION, __version__
from .model import DOOR, WINDOW, Handoff, Level, Manifest, Opening, Room, Source, Swing, Wall

MANIFEST = "manifest.json"
WALLS = "walls.geojson"
WINDOWS = "windows.geojson"
DOORS = "doors.geojson"
ROOMS = "rooms.geojson"

_DIGITS = 6


def _num(value):
    return round(float(value), _DIGITS)


def _xy(point):
    return [_num(point[0]), _num(point[1])]


def _collection(name, features):
    return {"type": "FeatureCollection", "name": name, "features": features}


def _wall_feature(wall):
    props = {
        "id": wall.id,
        "level": wall.level,
        "width": _num(wall.width),
        "height": _num(wall.height),
        "base_offset": _num(wall.base_offset),
        "exterior": bool(wall.exterior),
        "confidence": _num(wall.confidence),
    }
    if wall.width_assumed:
        props["width_assumed"] = True
    return {
        "type": "Feature",
        "id": wall.id,
        "geometry": {"type": "LineString", "coordinates": [_xy(wall.start), _xy(wall.end)]},
        "properties": props,
    }


def _opening_feature(opening):
    props = {
        "id": opening.id,
        "host_wall_id": opening.host_wall_id,
        "level": opening.level,
        "width": _num(opening.width),
        "height": _num(opening.height),
        "sill": _num(opening.sill),
        "confidence": _num(opening.confidence),
    }
    if opening.state is not None:
        props["state"] = opening.state
    if opening.swing is not None:
        props["swing"] = {"hinge": opening.swing.hinge, "side": opening.swing.side}
    if opening.unseen_edges:
        props["unseen_edges"] = list(opening.unseen_edges)
    if opening.unseen_reach:
        props["unseen_reach"] = {edge: _num(reach) for edge, reach in opening.unseen_reach}
    return {
        "type": "Feature",
        "id": opening.id,
        "geometry": {"type": "Point", "coordinates": _xy(opening.position)},
        "properties": props,
    }


def _room_feature(room):
    ring = [_xy(p) for p in room.outline]
    ring.append(list(ring[0]))
    props = {
        "id": room.id,
        "level": room.level,
        "name": room.name,
        "height": _num(room.height),
        "area": _num(room.area),
        "volume": _num(room.volume),
    }
    if room.confidence is not None:
        props["confidence"] = _num(room.confidence)
    return {
        "type": "Feature",
        "id": room.id,
        "geometry": {"type": "Polygon", "coordinates": [ring]},
        "properties": props,
    }


def manifest_document(manifest, *, with_rooms=False):
    """The ``manifest.json`` document of ``manifest``."""
    files = {"walls": WALLS, "windows": WINDOWS, "doors": DOORS}
    if with_rooms:
        files["rooms"] = ROOMS
    tool = {"name": manifest.tool_name, "version": manifest.tool_version or __version__}
    if manifest.command:
        tool["command"] = manifest.command
    doc = {
        "schema_version": SCHEMA_VERSION,
        "units": "m",
        "origin": [float(v) for v in manifest.origin],
        "levels": [
            {"name": lv.name, "elevation": _num(lv.elevation), "height": _num(lv.height)}
            for lv in manifest.levels
        ],
        "sources": [
            {"file": s.file, "size": int(s.size), "sha256": s.sha256, "points": int(s.points)}
            for s in manifest.sources
        ],
        "tool": tool,
        "settings": manifest.settings,
        "files": files,
    }
    if manifest.created:
        doc["created"] = manifest.created
    if manifest.crs:
        doc["crs"] = manifest.crs
    if manifest.rotation is not None:
        doc["rotation"] = [[float(v) for v in row] for row in manifest.rotation]
    return doc


def handoff_to_documents(handoff):
    """All documents of ``handoff``, keyed by file name.

    >>> docs = handoff_to_documents(Handoff(Manifest(levels=(Level("L0", 0.0, 2.7),))))
    >>> sorted(docs)
    ['doors.geojson', 'manifest.json', 'walls.geojson', 'windows.geojson']
    >>> docs['walls.geojson']['features']
    []
    """
    with_rooms = handoff.rooms is not None
    docs = {
        MANIFEST: manifest_document(handoff.manifest, with_rooms=with_rooms),
        WALLS: _collection("walls", [_wall_feature(w) for w in handoff.walls]),
        WINDOWS: _collection("windows", [_opening_feature(o) for o in handoff.windows]),
        DOORS: _collection("doors", [_opening_feature(o) for o in handoff.doors]),
    }
    if with_rooms:
        docs[ROOMS] = _collection("rooms", [_room_feature(r) for r in handoff.rooms])
    return docs


def _pt(coords):
    return (float(coords[0]), float(coords[1]))


def _wall(feature):
    p = feature["properties"]
    a, b = feature["geometry"]["coordinates"]
    return Wall(
        id=p["id"], level=p["level"], start=_pt(a), end=_pt(b), width=p["width"],
        height=p["height"], base_offset=p["base_offset"], exterior=p["exterior"],
        confidence=p["confidence"], width_assumed=p.get("width_assumed", False))


def _opening(feature, kind):
    p = feature["properties"]
    swing = p.get("swing")
    return Opening(
        id=p["id"], kind=kind, host_wall_id=p["host_wall_id"], level=p["level"],
        position=_pt(feature["geometry"]["coordinates"]), width=p["width"], height=p["height"],
        sill=p["sill"], confidence=p["confidence"], state=p.get("state"),
        swing=Swing(swing["hinge"], swing["side"]) if swing else None,
        unseen_edges=tuple(p.get("unseen_edges", ())),
        unseen_reach=tuple((edge, float(reach)) for edge, reach in p.get("unseen_reach", {}).items()))


def _room(feature):
    p = feature["properties"]
    ring = feature["geometry"]["coordinates"][0]
    if ring and ring[0] == ring[-1]:
        ring = ring[:-1]
    return Room(
        id=p["id"], level=p["level"], name=p["name"], outline=tuple(_pt(c) for c in ring),
        height=p["height"], area=p["area"], volume=p["volume"], confidence=p.get("confidence"))


def documents_to_handoff(docs):
    """Build a :class:`Handoff` from documents that have passed validation."""
    m = docs[MANIFEST]
    tool = m.get("tool", {})
    manifest = Manifest(
        levels=tuple(Level(lv["name"], lv["elevation"], lv["height"]) for lv in m["levels"]),
        origin=tuple(float(v) for v in m["origin"]),
        sources=tuple(Source(s["file"], s["size"], s["sha256"], s["points"]) for s in m["sources"]),
        settings=m.get("settings", {}),
        tool_name=tool.get("name", "scan2bim"),
        tool_version=tool.get("version", ""),
        command=tool.get("command"),
        created=m.get("created"),
        crs=m.get("crs"),
        rotation=tuple(tuple(float(v) for v in row) for row in m["rotation"]) if "rotation" in m else None,
    )
    rooms = None
    if ROOMS in docs and docs[ROOMS] is not None:
        rooms = tuple(_room(f) for f in docs[ROOMS]["features"])
    return Handoff(
        manifest=manifest,
        walls=tuple(_wall(f) for f in docs[WALLS]["features"]),
        windows=tuple(_opening(f, WINDOW) for f in docs[WINDOWS]["features"]),
        doors=tuple(_opening(f, DOOR) for f in docs[DOORS]["features"]),
        rooms=rooms,
    )
