# -*- coding: utf-8 -*-
"""What the scan could not show about an element, kept in its Comments parameter.

The import report is gone once its window is closed; the model stays. So an
opening with an edge no station saw, and a wall whose thickness is assumed,
carry a note in their instance Comments, where a schedule or a filter finds
them ("Comments begins with Scan2BIM:"). A note the import wrote begins with
``PREFIX``; importing again rewrites or clears it. A comment someone wrote in
Revit is never overwritten: the import keeps it and says so in its report.
"""
from scan2bim_revit.parameters import BIP, get_string, set_string

PREFIX = "Scan2BIM: "
WRITTEN, CLEARED, KEPT = "written", "cleared", "kept"


def describe_unseen(edges, reach=None):
    """``'the scan did not see its end edge: check the size on site'``; with ``reach`` (``{"end": 0.35}``),
    ``'... end edge (it may reach 0.35 m farther at its end): ...'``."""
    bounds = ["{:.2f} m farther at its {}".format(reach[edge], edge) for edge in edges if reach and edge in reach]
    told = " (it may reach {})".format(", ".join(bounds)) if bounds else ""
    return "the scan did not see its {} edge{}: check the size on site".format(" and ".join(edges), told)


def opening_note(item):
    """The note for a window or door of the hand-off (``""`` when the scan saw all its edges)."""
    if not item.get("unseen_edges"):
        return ""
    return describe_unseen(item["unseen_edges"], item.get("unseen_reach"))


def wall_note(item):
    """The note for a wall of the hand-off (``""`` when its thickness was measured)."""
    if not item.get("width_assumed"):
        return ""
    return ("its thickness ({:.0f} mm) is assumed: the scan did not show its other face: check it on site"
            .format(item["width"] * 1000.0))


def write_note(element, note):
    """Put ``note`` in ``element``'s Comments (needs an open transaction).

    Returns ``WRITTEN`` or ``CLEARED`` when the Comments changed, ``KEPT`` when
    a comment written in Revit (not beginning with ``PREFIX``) stands where the
    note would go, and ``""`` when nothing had to change.
    """
    current = get_string(element, BIP.ALL_MODEL_INSTANCE_COMMENTS)
    wanted = PREFIX + note if note else ""
    if current == wanted:
        return ""
    if current and not current.startswith(PREFIX):
        return KEPT if note else ""
    set_string(element, BIP.ALL_MODEL_INSTANCE_COMMENTS, wanted)
    return WRITTEN if note else CLEARED


def report_note(outcome, note):
    """What the import report says of ``write_note``'s ``outcome`` (``None`` for nothing)."""
    if outcome == KEPT:
        return "its Comments were written in Revit and are kept (the scan's note: {})".format(note)
    if outcome == CLEARED:
        return "the scan's note in its Comments is cleared"
    return None
