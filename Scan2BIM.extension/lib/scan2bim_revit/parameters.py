# -*- coding: utf-8 -*-
"""Read and write built-in parameters, failing loudly when Revit refuses."""
from Autodesk.Revit import DB

from scan2bim_revit.errors import ParameterError


def _parameter(element, bip):
    parameter = element.get_Parameter(bip)
    if parameter is None:
        raise ParameterError("element {} has no parameter {}".format(element.Id, bip))
    return parameter


def has_parameter(element, bip):
    """True when ``element`` itself (not its type) carries the parameter."""
    return element.get_Parameter(bip) is not None


def get_double(element, bip):
    """A Double parameter's value in internal units."""
    return _parameter(element, bip).AsDouble()


def set_double(element, bip, value):
    """Set a Double parameter (internal units); raise if Revit refuses."""
    if not _parameter(element, bip).Set(float(value)):
        raise ParameterError("Revit refused {} = {} on element {}".format(bip, value, element.Id))


def get_string(element, bip):
    """A String parameter's value (``""`` when it has none)."""
    return _parameter(element, bip).AsString() or ""


def set_string(element, bip, value):
    """Set a String parameter; raise if Revit refuses."""
    if not _parameter(element, bip).Set(value):
        raise ParameterError("Revit refused {} = {!r} on element {}".format(bip, value, element.Id))


def set_integer(element, bip, value):
    """Set an Integer (or enum) parameter; raise if Revit refuses."""
    if not _parameter(element, bip).Set(int(value)):
        raise ParameterError("Revit refused {} = {} on element {}".format(bip, value, element.Id))


def set_element_id(element, bip, element_id):
    """Set an ElementId parameter; raise if Revit refuses."""
    if not _parameter(element, bip).Set(element_id):
        raise ParameterError("Revit refused {} = {} on element {}".format(bip, element_id, element.Id))


BIP = DB.BuiltInParameter
