"""Drop the faces of furniture: vertical, but not floor to ceiling, and in front of a wall.

A face only a hand or two tall (a beam or a lamp under the ceiling, a table's
edge) is no wall at all. A wall face reaches the ceiling along most of its
length (above a door or a window its lintel does). A cabinet, a desk or a wardrobe does not; it stands in
front of a parallel wall face, or touches one with its side. A face that stops
short but stands free and tall is kept: a wall that does not reach the ceiling.
"""
import logging

import numpy as np

from .settings import WallSettings

log = logging.getLogger(__name__)


def _overlap(a, b):
    return min(a.t1, b.t1) - max(a.t0, b.t0)


def _segment_distance(a, b):
    """Shortest plan distance between the segments of faces ``a`` and ``b``."""
    from shapely import LineString, distance
    pa = a.point(np.array([a.t0, a.t1]))
    pb = b.point(np.array([b.t0, b.t1]))
    return float(distance(LineString(pa), LineString(pb)))


def is_full_height(face, *, settings=WallSettings()):
    """Whether ``face`` reaches the ceiling along at least ``min_top_coverage`` of its length."""
    return face.top_share >= settings.min_top_coverage


def _floor_both_sides(face, floor_seen, s):
    n = max(int(np.ceil(face.length / s.coverage_step)), 1)
    ts = face.t0 + (np.arange(n) + 0.5) * face.length / n
    sides = [np.mean(floor_seen.sample(face.point(ts, face.offset + sign * s.free_probe), outside=False))
             for sign in (-1.0, 1.0)]
    return min(sides) >= s.min_floor_share


def _hidden_below(face, g, columns, s):
    """Whether the full-height face ``g`` was seen, beside ``face``, only above ``face``'s top: fewer than half
    of ``g``'s columns over ``face``'s stretch reach ``min_face_height`` below that top. Then ``face`` hid the
    lower part of ``g`` from the scanner: it stands in front of ``g`` (a cabinet), not behind it as the far
    face of ``g``'s wall."""
    t = columns.xy @ g.along
    on = ((np.abs(columns.xy @ g.normal - g.offset) <= s.face_band) & (t >= max(face.t0, g.t0))
          & (t <= min(face.t1, g.t1)))
    count = int(np.count_nonzero(on))
    low = int(np.count_nonzero(on & (columns.bottom < face.top - s.min_face_height)))
    return count > 0 and low < 0.5 * count


def _other_face_of_a_wall(face, full, free, s, columns=None):
    """Whether ``face`` runs a wall's thickness from a full-height face with no free space between them (and,
    with ``columns``, did not hide that face's lower part: :func:`_hidden_below`)."""
    from .pair_faces import candidate_pairs
    for g in full:
        if g.direction != face.direction or not (s.min_thickness <= abs(g.offset - face.offset) <= s.max_thickness):
            continue
        if _overlap(face, g) <= 0:
            continue
        if columns is not None and _hidden_below(face, g, columns, s):
            continue
        if candidate_pairs([face, g], free, settings=s):
            return True
    return False


def drop_furniture(faces, *, floor, floor_seen=None, free=None, columns=None, settings=WallSettings()):
    """The faces of ``faces`` that are walls, in their order; furniture faces are left out.

    Parameters
    ----------
    faces : sequence of Face
        From :func:`~scan2bim.walls.find_wall_planes.find_wall_planes`.
    floor : float
        The storey's floor elevation: a face that stops short is kept only when
        its top is ``min_short_wall_height`` above it.
    floor_seen : Raster, optional
        Where floor points were seen: a face that stops short is kept only
        when the floor was seen on both sides of it (a partition one can walk
        round, not a cabinet hiding the wall behind it).
    free : Raster, optional
        Where the ceiling (or floor) was seen: a face that stops short is
        kept when it is the other face of a full-height face's wall (no free
        space between them): the far face of a wall seen through a door.
    columns : Columns, optional
        The storey's voxel columns: a face that stops short is not the
        other face of a full-height face's wall when that face was seen
        beside it only above its top (it hid the face: a cabinet in front).
    settings : WallSettings
        ``min_top_coverage``, ``min_short_wall_height``, ``furniture_depth``.

    Returns
    -------
    tuple of Face
        Full-height faces, the other faces of their walls, and faces that
        stop short but stand free (not in
        front of a parallel full-height face nor touching one with a side no
        longer than ``furniture_depth``). An empty input gives ``()``.

    Examples
    --------
    >>> from scan2bim.walls.find_wall_planes import Face
    >>> wall = Face(0, 0.0, 0.0, 0.0, 4.0, 1.0, 2.4, 0.1, 1.0, 200)
    >>> cabinet = Face(0, 0.0, 0.6, 1.0, 2.2, 0.0, 0.9, 0.1, 1.0, 60)
    >>> partition = Face(0, 0.0, 3.0, 0.0, 3.0, 0.0, 1.6, 0.1, 1.0, 150)
    >>> [f.offset for f in drop_furniture([wall, cabinet, partition], floor=0.0)]
    [0.0, 3.0]
    >>> drop_furniture([], floor=0.0)
    ()
    """
    s = settings
    deep = [f for f in faces if f.top - f.bottom >= s.min_face_height]
    if len(deep) < len(faces):
        log.debug("%d faces shallower than %.2f m (beams, lamps, table edges) left out", len(faces) - len(deep),
                  s.min_face_height)
    faces = deep
    full = [f for f in faces if is_full_height(f, settings=s)]
    kept = []
    for f in faces:
        if is_full_height(f, settings=s):
            kept.append(f)
            continue
        if free is not None and _other_face_of_a_wall(f, full, free, s, columns):
            kept.append(f)
            continue
        if f.top - floor < s.min_short_wall_height:
            continue
        in_front = any(
            g.direction == f.direction and abs(g.offset - f.offset) <= s.furniture_depth
            and _overlap(f, g) >= 0.5 * f.length for g in full)
        side_of_cabinet = f.length <= s.furniture_depth and any(
            g.direction != f.direction and _segment_distance(f, g) <= s.face_band * 2 for g in full)
        walk_round = floor_seen is None or _floor_both_sides(f, floor_seen, s)
        if not (in_front or side_of_cabinet) and walk_round:
            kept.append(f)
    log.debug("kept %d of %d faces (%d full height)", len(kept), len(faces), len(full))
    return tuple(kept)
