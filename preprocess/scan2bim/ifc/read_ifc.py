"""Read the levels, walls, openings and rooms of an IFC file back into a hand-off.

Made for the round-trip check of :func:`~scan2bim.ifc.write_ifc.write_ifc`
and for IFC files from other tools that model walls the same way (a 2-point
Axis, a layer-set usage for the thickness, an extruded body).
"""
import logging
from pathlib import Path

import ifcopenshell
import ifcopenshell.util.element
import ifcopenshell.util.placement
import numpy as np

from ..errors import InputFileError
from ..handoff.model import DOOR, WINDOW, Handoff, Level, Manifest, Opening, Room, Swing, Wall
from .add_openings import REACH_PROPERTY
from .add_walls import HANDOFF_PSET
from .settings import IfcSettings

log = logging.getLogger(__name__)


def _matrix(product):
    return ifcopenshell.util.placement.get_local_placement(product.ObjectPlacement)


def _points(curve):
    if curve.is_a("IfcIndexedPolyCurve"):
        return np.asarray(curve.Points.CoordList, dtype=np.float64)
    return np.asarray([p.Coordinates for p in curve.Points], dtype=np.float64)


def _representation(product, identifier):
    for rep in product.Representation.Representations if product.Representation else ():
        if rep.RepresentationIdentifier == identifier:
            return rep
    return None


def _extrusions(product):
    body = _representation(product, "Body")
    return [item for item in (body.Items if body else ()) if item.is_a("IfcExtrudedAreaSolid")]


def _to_plan(matrix, points):
    xyz = np.column_stack([points[:, :2], np.zeros(len(points)), np.ones(len(points))])
    return (xyz @ matrix.T)[:, :2]


def _storey_of(product):
    container = ifcopenshell.util.element.get_container(product)
    if container is None:
        aggregate = ifcopenshell.util.element.get_aggregate(product)
        container = aggregate if aggregate is not None and aggregate.is_a("IfcBuildingStorey") else None
    return container


def _read_levels(model):
    levels = []
    for storey in model.by_type("IfcBuildingStorey"):
        qto = ifcopenshell.util.element.get_pset(storey, "Qto_BuildingStoreyBaseQuantities") or {}
        elevation = storey.Elevation if storey.Elevation is not None else _matrix(storey)[2, 3]
        levels.append(Level(storey.Name, float(elevation), float(qto.get("NetHeight") or 0.0)))
    return tuple(sorted(levels, key=lambda level: level.elevation))


def _read_wall(wall, path):
    name = wall.Tag or wall.Name or wall.GlobalId
    axis = _representation(wall, "Axis")
    if axis is None or not axis.Items:
        raise InputFileError("%s: wall %s has no Axis representation, so its centre-line is unknown" % (path, name))
    matrix = _matrix(wall)
    ends = _to_plan(matrix, _points(axis.Items[0])[[0, -1]])
    usage = ifcopenshell.util.element.get_material(wall)
    layer_set = getattr(usage, "ForLayerSet", None)
    if layer_set is None:
        raise InputFileError("%s: wall %s has no material layer set usage, so its thickness is unknown"
                             % (path, name))
    storey = _storey_of(wall)
    own = ifcopenshell.util.element.get_pset(wall, HANDOFF_PSET) or {}
    common = ifcopenshell.util.element.get_pset(wall, "Pset_WallCommon") or {}
    bodies = _extrusions(wall)
    height = own.get("Height") or (max(b.Depth for b in bodies) if bodies else 0.0)
    return Wall(id=own.get("Id") or name, level=storey.Name if storey else "",
                start=tuple(float(v) for v in ends[0]), end=tuple(float(v) for v in ends[1]),
                width=float(sum(layer.LayerThickness for layer in layer_set.MaterialLayers)),
                height=float(height), base_offset=float(matrix[2, 3] - ((storey.Elevation or 0.0) if storey else 0.0)),
                exterior=bool(common.get("IsExternal", False)), confidence=float(own.get("Confidence", 1.0)),
                width_assumed=bool(own.get("WidthAssumed", False)))


def _read_opening(element, path):
    name = element.Tag or element.Name or element.GlobalId
    kind = DOOR if element.is_a("IfcDoor") else WINDOW
    own = ifcopenshell.util.element.get_pset(element, HANDOFF_PSET) or {}
    host = None
    for fills in element.FillsVoids:
        for voids in fills.RelatingOpeningElement.VoidsElements:
            host = voids.RelatingBuildingElement
    if host is None:
        raise InputFileError("%s: %s %s fills no opening of a wall" % (path, kind, name))
    host_own = ifcopenshell.util.element.get_pset(host, HANDOFF_PSET) or {}
    storey = _storey_of(element) or _storey_of(host)
    matrix = _matrix(element)
    width = float(element.OverallWidth)
    centre = matrix[:2, 3] + matrix[:2, 0] * width / 2.0
    swing = Swing(own["SwingHinge"], own["SwingSide"]) if "SwingHinge" in own and "SwingSide" in own else None
    unseen = tuple(e for e in own.get("UnseenEdges", "").split(",") if e)
    return Opening(id=own.get("Id") or name, kind=kind, host_wall_id=host_own.get("Id") or host.Tag or host.Name,
                   level=storey.Name if storey else "", position=(float(centre[0]), float(centre[1])),
                   width=width, height=float(element.OverallHeight),
                   sill=float(matrix[2, 3] - ((storey.Elevation or 0.0) if storey else 0.0)),
                   confidence=float(own.get("Confidence", 1.0)), state=own.get("State"), swing=swing,
                   unseen_edges=unseen,
                   unseen_reach=tuple((e, float(own[REACH_PROPERTY % e.capitalize()])) for e in unseen
                                      if REACH_PROPERTY % e.capitalize() in own))


def _read_room(space):
    qto = ifcopenshell.util.element.get_pset(space, "Qto_SpaceBaseQuantities") or {}
    own = ifcopenshell.util.element.get_pset(space, HANDOFF_PSET) or {}
    bodies = _extrusions(space)
    outline = ()
    if bodies:
        ring = _to_plan(_matrix(space), _points(bodies[0].SweptArea.OuterCurve))
        outline = tuple((float(x), float(y)) for x, y in ring[:-1])
    height = float(qto.get("Height") or (bodies[0].Depth if bodies else 0.0))
    storey = _storey_of(space)
    return Room(id=own.get("Id") or space.Name, level=storey.Name if storey else "",
                name=space.LongName or space.Name, outline=outline, height=height,
                area=float(qto.get("NetFloorArea") or 0.0), volume=float(qto.get("NetVolume") or 0.0),
                confidence=own.get("Confidence"))


def read_ifc(path, *, settings=IfcSettings()):
    """Read ``path`` back into a :class:`~scan2bim.handoff.model.Handoff`.

    Levels come from the storeys (elevation, and the clear height from
    ``Qto_BuildingStoreyBaseQuantities.NetHeight``); walls from each IfcWall's
    Axis (centre-line), layer-set thickness, body height and property sets;
    windows and doors from the fillings of the walls' openings; rooms from the
    IfcSpaces; the origin and CRS from the IfcMapConversion (a CRS named
    ``settings.unknown_crs_name`` reads as none). Coordinates are the file's
    own, that is the hand-off's local ones.

    Raises :class:`~scan2bim.errors.InputFileError` for a file that is not
    IFC or a wall without an axis or layer set.
    """
    path = Path(path)
    try:
        model = ifcopenshell.open(str(path))
    except (OSError, RuntimeError, ifcopenshell.Error) as exc:
        raise InputFileError("cannot read %s as IFC: %s; give an IFC file (STEP physical file, .ifc)"
                             % (path, exc)) from exc
    origin, crs = (0.0, 0.0, 0.0), None
    conversions = model.by_type("IfcMapConversion")
    if conversions:
        c = conversions[0]
        origin = (float(c.Eastings), float(c.Northings), float(c.OrthogonalHeight or 0.0))
        if c.TargetCRS is not None and c.TargetCRS.Name != settings.unknown_crs_name:
            crs = c.TargetCRS.Name
    walls = tuple(_read_wall(w, path) for w in model.by_type("IfcWall"))
    openings = [_read_opening(e, path) for e in model.by_type("IfcWindow") + model.by_type("IfcDoor")]
    spaces = model.by_type("IfcSpace")
    log.debug("read %d walls and %d openings from %s", len(walls), len(openings), path)
    return Handoff(manifest=Manifest(levels=_read_levels(model), origin=origin, crs=crs), walls=walls,
                   windows=tuple(o for o in openings if o.kind == WINDOW),
                   doors=tuple(o for o in openings if o.kind == DOOR),
                   rooms=tuple(_read_room(s) for s in spaces) if spaces else None)
