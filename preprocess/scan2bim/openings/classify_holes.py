"""What a measured hole is: a window, an open door, a closed door, or nothing.

* A hole that rays passed through is an opening, at least ``min_width`` wide and ``min_height``
  high (or able to reach that far, where an edge no station saw may lie farther out). It is a door when it reaches
  the floor and is at least ``door_min_height`` high (a French window reaching
  the floor counts as a door, in an exterior wall as anywhere); it is a window
  when it has a sill. A hole that reaches the floor but is too low for a door
  is left out, and so is one with a sill below ``door_suspect_sill`` reaching
  a door's height (a doorway whose foot was hidden: never a wrong window). A hole reaching the floor whose only evidence is points inside
  the wall's thickness (rays that entered it but did not pass through) is
  judged as a hole without rays.
* A hole without rays is a closed door only when
  :mod:`.find_closed_doors` found its recessed leaf in a frame (kind
  ``recess``); otherwise it is a shadow (furniture in front of the wall) and
  nothing is reported, never a wrong window.

>>> from scan2bim.openings.measure_openings import Measured
>>> from scan2bim.openings.find_holes import Hole
>>> from scan2bim.openings.settings import OpeningSettings
>>> s = OpeningSettings()
>>> hole = Hole("through", 1.0, 2.0, 0.0, 2.1, 500, 0.8)
>>> classify_hole(hole, Measured(1.0, 1.9, 0.0, 2.05, 2), settings=s)
('door', 'open')
>>> classify_hole(hole, Measured(1.0, 2.0, 0.9, 2.0, 1), settings=s)
('window', None)
>>> classify_hole(hole, Measured(1.0, 2.0, 0.0, 1.0, 1), settings=s) is None
True
"""
from ..handoff.model import DOOR, WINDOW
from .find_holes import RECESS


def classify_hole(hole, measured, *, settings):
    """``(kind, state)`` of a measured hole, or ``None`` when it is not an opening.

    ``kind`` is ``window`` or ``door``; ``state`` is ``open`` or ``closed`` for
    doors and ``None`` for windows.
    """
    m = measured
    width, height = m.u1 - m.u0, m.v1 - m.v0
    # an edge no station saw may lie as far out as the wall's faces resume: a hole narrower than an opening
    # is one only if it can reach that wide (its rays say an opening is there; its size is flagged)
    reach = dict(m.limits)
    widest, tallest = reach.get("u1", m.u1) - reach.get("u0", m.u0), reach.get("v1", m.v1) - reach.get("v0", m.v0)
    if widest < settings.min_width or tallest < settings.min_height or width > settings.max_width:
        return None
    reaches_floor = m.v0 <= settings.door_max_sill
    if hole.kind == RECESS:
        # found by find_closed_doors, which checked its leaf, frame and size
        return DOOR, "closed"
    if reaches_floor and hole.rays < settings.min_through_rays:
        # no rays right through a doorway: a closed door (found from its leaf) or things standing there
        return None
    if reaches_floor:
        return (DOOR, "open") if height >= settings.door_min_height else None
    if m.v0 < settings.door_suspect_sill and m.v1 >= settings.door_min_height:
        return None     # a doorway whose foot was hidden, not a window
    return WINDOW, None
