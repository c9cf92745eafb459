"""Add windows and doors: an IfcOpeningElement voiding the host wall, filled
by an IfcWindow or IfcDoor of the opening's clear size, placed at its sill."""
import logging

import ifcopenshell.api.attribute
import ifcopenshell.api.feature
import ifcopenshell.api.geometry
import ifcopenshell.api.pset
import ifcopenshell.api.root
import ifcopenshell.api.spatial
import ifcopenshell.util.representation
import numpy as np

from ..errors import HandoffError
from ..handoff.model import DOOR
from .add_walls import HANDOFF_PSET, wall_frame
from .create_project import placement_matrix
from .settings import IfcSettings

#: the property (in HANDOFF_PSET) holding how far (m) past an unseen edge an opening may reach, by edge name
REACH_PROPERTY = "UnseenReach%s"

log = logging.getLogger(__name__)


def _box(model, context, width, height, depth):
    """A box ``width`` along x, ``depth`` across (centred on y = 0) and ``height`` up."""
    return ifcopenshell.api.geometry.add_wall_representation(
        model, context=context, length=float(width), height=float(height), thickness=float(depth),
        offset=-float(depth) / 2.0)


def _add_opening(model, opening, wall, host, storey, body, settings):
    start, axis = wall_frame(wall)
    along = float(np.dot(np.asarray(opening.position, dtype=np.float64) - start, axis))
    corner = start + axis * (along - opening.width / 2.0)
    matrix = placement_matrix((corner[0], corner[1], (storey.Elevation or 0.0) + opening.sill), axis)

    void = ifcopenshell.api.root.create_entity(model, ifc_class="IfcOpeningElement", predefined_type="OPENING",
                                               name="Opening " + opening.id)
    ifcopenshell.api.geometry.assign_representation(model, product=void, representation=_box(
        model, body, opening.width, opening.height, wall.width + 2.0 * settings.opening_margin))
    ifcopenshell.api.feature.add_feature(model, feature=void, element=host)
    ifcopenshell.api.geometry.edit_object_placement(model, product=void, matrix=matrix)

    is_door = opening.kind == DOOR
    filling = ifcopenshell.api.root.create_entity(
        model, ifc_class="IfcDoor" if is_door else "IfcWindow", predefined_type="DOOR" if is_door else "WINDOW",
        name=opening.id)
    ifcopenshell.api.attribute.edit_attributes(model, filling, attributes={
        "Tag": opening.id, "OverallWidth": float(opening.width), "OverallHeight": float(opening.height)})
    ifcopenshell.api.spatial.assign_container(model, products=[filling], relating_structure=storey)
    ifcopenshell.api.geometry.assign_representation(model, product=filling, representation=_box(
        model, body, opening.width, opening.height,
        min(settings.door_thickness if is_door else settings.window_thickness, wall.width)))
    ifcopenshell.api.feature.add_filling(model, opening=void, element=filling)
    ifcopenshell.api.geometry.edit_object_placement(model, product=filling, matrix=matrix)

    common = ifcopenshell.api.pset.add_pset(model, product=filling,
                                            name="Pset_DoorCommon" if is_door else "Pset_WindowCommon")
    ifcopenshell.api.pset.edit_pset(model, pset=common, properties={
        "IsExternal": bool(wall.exterior), "Reference": opening.id})
    own = {"Id": opening.id, "HostWallId": opening.host_wall_id, "Confidence": float(opening.confidence),
           "Sill": float(opening.sill)}
    if opening.state is not None:
        own["State"] = opening.state
    if opening.swing is not None:
        own["SwingHinge"] = opening.swing.hinge
        own["SwingSide"] = opening.swing.side
    if opening.unseen_edges:
        own["UnseenEdges"] = ",".join(opening.unseen_edges)    # a modeller reads it in the property panel
    for edge, reach in opening.unseen_reach:
        own[REACH_PROPERTY % edge.capitalize()] = float(reach)  # metres past the edge the opening may reach
    ifcopenshell.api.pset.edit_pset(
        model, pset=ifcopenshell.api.pset.add_pset(model, product=filling, name=HANDOFF_PSET), properties=own)
    return filling


def add_openings(model, openings, walls, wall_elements, storeys, *, settings=IfcSettings()):
    """Add each window and door of ``openings`` to its host wall.

    The IfcOpeningElement is a box of the opening's clear width and height,
    as deep as the wall plus ``settings.opening_margin`` on each side,
    starting at its sill above the storey's floor; it voids the host
    (IfcRelVoidsElement) and is filled (IfcRelFillsElement) by an IfcWindow
    or IfcDoor with OverallWidth and OverallHeight, a thin box body and the
    hand-off attributes (id, host, confidence, door state and swing) in the
    ``Scan2BIM_Handoff`` property set.

    Parameters
    ----------
    model : ifcopenshell.file
    openings : sequence of :class:`~scan2bim.handoff.model.Opening`
    walls : sequence of :class:`~scan2bim.handoff.model.Wall`
    wall_elements : dict
        Wall id to IfcWall, from :func:`~scan2bim.ifc.add_walls.add_walls`.
    storeys : dict
        Level name to IfcBuildingStorey.
    settings : IfcSettings

    Returns
    -------
    dict
        Opening id to its IfcWindow or IfcDoor (no openings give an empty dict).
    """
    body = ifcopenshell.util.representation.get_context(model, "Model", "Body")
    by_id = {w.id: w for w in walls}
    elements = {}
    for opening in openings:
        if opening.host_wall_id not in wall_elements:
            raise HandoffError("%s %s: its host wall %s is not in the model; fix host_wall_id in the hand-off"
                               % (opening.kind, opening.id, opening.host_wall_id))
        wall = by_id[opening.host_wall_id]
        elements[opening.id] = _add_opening(model, opening, wall, wall_elements[wall.id],
                                            storeys[opening.level], body, settings)
    log.info("added %d openings", len(elements))
    return elements
