"""Patches of a wall's faces that no station saw: where a window or door may hide.

A shadow (furniture in front of the wall, an open door leaf, a column) is not
an opening, and the pipeline reports nothing there. But nothing was seen
there either: behind a wardrobe may stand a blocked door, behind a leaf a
window. So each patch that no face shows, that some station's view of the wall
was blocked in front of (its cells in the shadow of points in front of the
wall, with no rays through them), and that is large enough to hide an opening
(``hidden_min_width`` by ``hidden_min_height``), is returned, so that the
user can scan there again or check on site. Patches beside an opening found
already are part of that opening's unseen edges (reported with it), not
returned again.

>>> import numpy as np
>>> from scan2bim.openings.find_holes import FaceRasters
>>> from scan2bim.openings.settings import OpeningSettings
>>> solid = np.ones((100, 60), bool)
>>> solid[20:50, 0:45] = False                   # 1.2 m of wall, 1.8 m high, hidden by a wardrobe
>>> none = np.zeros(solid.shape, int)
>>> rasters = FaceRasters(0.04, solid, none, none, ~solid, np.zeros_like(solid))
>>> [tuple(round(x, 2) for x in p) for p in find_hidden_faces(rasters, settings=OpeningSettings())]
[(0.8, 2.0, 0.0, 1.8)]
"""
import math

import numpy as np
from scipy import ndimage


def _cells(length, cell):
    """The odd number of cells (so that a filter of them is centred) at least ``length`` long."""
    return 2 * max(0, int(math.ceil((length / cell - 1.0) / 2.0))) + 1


def _rectangle_open(mask, width, height):
    """``mask`` opened by a ``width`` by ``height`` rectangle of cells (odd counts): the cells of ``mask`` that
    some such rectangle inside ``mask`` covers."""
    size = (width, height)
    shrunk = ndimage.minimum_filter(mask.view(np.uint8), size=size, mode="constant", cval=0)
    return ndimage.maximum_filter(shrunk, size=size, mode="constant", cval=0).view(bool)


def find_hidden_faces(rasters, *, settings, openings=(), blocked=()):
    """The patches of one wall's faces that no station saw, each large enough to hide an opening.

    Parameters
    ----------
    rasters : FaceRasters
        The wall's face cells (:func:`~.find_holes.face_rasters`).
    settings : OpeningSettings
    openings : sequence of (u0, u1, v0, v1)
        The openings found in the wall (m): patches touching one are left to it.
    blocked : sequence of (u0, u1)
        Stretches along the wall (m) where other walls meet it: their face is the other wall's.

    Returns a tuple of ``(u0, u1, v0, v1)`` (m along the wall and above its
    floor), ordered along the wall. A patch is the bounding box of connected
    cells that no face shows and that lie in a shadow without rays, where a
    ``hidden_min_width`` by ``hidden_min_height`` rectangle fits; niches are wall.
    """
    cell = rasters.cell
    width, height = _cells(settings.hidden_min_width, cell), _cells(settings.hidden_min_height, cell)
    unseen = rasters.unseen
    size = unseen.shape[0]
    for lo, hi in blocked:
        lo, hi = (min(max(x / cell, 0.0), float(size)) for x in (lo, hi))
        unseen[int(math.floor(lo)):int(math.ceil(hi))] = False
    if width > unseen.shape[0] or height > unseen.shape[1] or not unseen.any():
        return ()
    fits = _rectangle_open(unseen, width, height)
    if not fits.any():
        return ()
    labels, _ = ndimage.label(fits)
    taken = np.zeros(unseen.shape, dtype=bool)
    for u0, u1, v0, v1 in openings:
        i0, i1 = max(0, int(math.floor(u0 / cell)) - 1), int(math.ceil(u1 / cell)) + 1
        j0, j1 = max(0, int(math.floor(v0 / cell)) - 1), int(math.ceil(v1 / cell)) + 1
        taken[i0:i1, j0:j1] = True
    beside = set(np.unique(labels[taken & fits]).tolist())
    out = []
    for k, sl in enumerate(ndimage.find_objects(labels), start=1):
        if k in beside:
            continue
        out.append((sl[0].start * cell, sl[0].stop * cell, sl[1].start * cell, sl[1].stop * cell))
    return tuple(sorted(out))
