"""Trace the walls of a storey from regions: the paper's route from faces to centre-lines.

*Automated Transformation of 3D Point Cloud to BIM* projects the wall planes to
2D, fits a line through each, extends the lines and intersects them into closed
regions. Some regions are rooms, the building is their union with the walls
between them, and the walls are the building minus the rooms (a region Boolean
difference). The exterior boundary of the building separates the exterior walls
from the interior ones, and each wall's centre-line and width come from its
strip of the wall region: the axis midway between the strip's long sides, the
width the mean of the sampled distances across it ("extract central line from
buffer").

Here the lines are the faces' plan lines, each extended by half ``merge_gap``
past its ends (closing doorways) and capped across at its ends (so that a
wall's strip closes at a free end or a door jamb), plus the outline of the
storey's footprint a cell out (closing what no face closes, such as an
entrance); :func:`shapely.polygonize` makes the regions. A region is a wall
strip where it is a wall's thickness across between two face lines, backed by
a face on at least one side (on both unless the faces are full height), with
no ceiling seen inside it; a room where floor or ceiling points were seen in
it (gaps up to ``footprint_closing`` closed, for sparse far rooms). A face has
its wall on one side: of two strips either side of one face line the thinner
is kept. Where a room meets no wall strip along a face, the face is a wall
seen from one side only: on the building's exterior boundary an exterior wall
(as deep as its reveals show, or ``exterior_thickness``), inside an interior
wall of ``interior_thickness`` (both marked assumed). The result is
the same :class:`~scan2bim.walls.wall_line.WallLine` list as
:func:`~scan2bim.walls.pair_faces.pair_faces` gives, for
:func:`~scan2bim.walls.regularise_walls.regularise_walls`.
"""
import logging

import numpy as np
import shapely
from scipy import ndimage
from shapely.geometry import LineString, Polygon

from .pair_faces import one_sided_width, snap_door_leaves
from .plan_raster import Raster
from .settings import WallSettings
from .wall_line import WallLine

log = logging.getLogger(__name__)


def face_lines(faces, *, extend, cap):
    """The plan lines of ``faces``, each extended by ``extend`` past both ends, and a cap across each end.

    A cap runs ``cap`` to either side of the face at its end, so that the strip
    between a wall's two faces closes where the wall ends.

    >>> from scan2bim.walls.find_wall_planes import Face
    >>> f = Face(0, 0.0, 1.0, 0.0, 2.0, 1.0, 2.4, 0.1, 1.0, 100)
    >>> [np.round(shapely.get_coordinates(g), 2).tolist() for g in face_lines([f], extend=0.5, cap=0.3)][:2]
    [[[1.0, -0.5], [1.0, 2.5]], [[0.7, 0.0], [1.3, 0.0]]]
    >>> face_lines([], extend=0.5, cap=0.3)
    []
    """
    out = []
    for f in faces:
        out.append(LineString(f.point(np.array([f.t0 - extend, f.t1 + extend]))))
        for t in (f.t0, f.t1):
            out.append(LineString([f.point(t, f.offset - cap), f.point(t, f.offset + cap)]))
    return out


def make_regions(lines, *, margin):
    """The closed regions (polygons) into which ``lines`` cut the plane within their box grown by ``margin``.

    >>> sq = [LineString([(0, -1), (0, 3)]), LineString([(2, -1), (2, 3)]),
    ...       LineString([(-1, 0), (3, 0)]), LineString([(-1, 2), (3, 2)])]
    >>> sorted(round(p.area, 2) for p in make_regions(sq, margin=1.0))[:1]
    [4.0]
    >>> make_regions([], margin=1.0)
    []
    """
    if not lines:
        return []
    x0, y0, x1, y1 = shapely.total_bounds(np.array(lines, dtype=object))
    frame = shapely.box(x0 - margin, y0 - margin, x1 + margin, y1 + margin).exterior
    noded = shapely.union_all(np.array(list(lines) + [frame], dtype=object))
    return list(shapely.get_parts(shapely.polygonize(shapely.get_parts(noded))))


def raster_outline(raster, *, grow=0.0):
    """The outline (lines) of the set cells of the boolean ``raster``, grown by ``grow``.

    >>> from scan2bim.walls.plan_raster import Raster
    >>> r = Raster(0.0, 0.0, 1.0, np.array([[True, True], [True, False]]))
    >>> round(shapely.Polygon(raster_outline(r).geoms[0]).area, 2)
    3.0
    >>> raster_outline(Raster(0.0, 0.0, 1.0, np.zeros((2, 2), dtype=bool))).is_empty
    True
    """
    values = np.pad(np.asarray(raster.values, dtype=bool), ((0, 0), (1, 1)))
    step = np.diff(values.astype(np.int8), axis=1)
    si, sj = np.nonzero(step == 1)
    ei, ej = np.nonzero(step == -1)
    if not len(si):
        return shapely.MultiLineString()
    c = raster.cell
    boxes = shapely.box(raster.x0 + si * c, raster.y0 + sj * c, raster.x0 + (ei + 1) * c, raster.y0 + ej * c)
    area = shapely.union_all(boxes)
    if grow > 0:
        area = area.buffer(grow, join_style="mitre")
    return shapely.MultiLineString([p.exterior for p in shapely.get_parts(area)])


def raster_share(raster, polygon, *, shrink=0.0):
    """Share of ``raster``'s cells (centres) in ``polygon`` that are set and lie ``shrink`` inside its edge.

    With ``shrink``, only cells whose centre is that far inside the polygon
    count as set: a cell straddling a wall's face also holds what was seen
    beside the wall. A polygon holding no cell centre gives 0.

    >>> from scan2bim.walls.plan_raster import Raster
    >>> r = Raster(0.0, 0.0, 1.0, np.array([[True, False], [True, True]]))
    >>> round(raster_share(r, shapely.box(0, 0, 2, 2)), 2), raster_share(r, shapely.box(5, 5, 6, 6))
    (0.75, 0.0)
    """
    x0, y0, x1, y1 = polygon.bounds
    i0, j0, _ = raster.index([(x0, y0)])
    i1, j1, _ = raster.index([(x1, y1)])
    nx, ny = raster.shape
    ii = np.arange(max(int(i0[0]), 0), min(int(i1[0]), nx - 1) + 1)
    jj = np.arange(max(int(j0[0]), 0), min(int(j1[0]), ny - 1) + 1)
    if not len(ii) or not len(jj):
        return 0.0
    gi, gj = np.meshgrid(ii, jj, indexing="ij")
    cx = raster.x0 + (gi.ravel() + 0.5) * raster.cell
    cy = raster.y0 + (gj.ravel() + 0.5) * raster.cell
    inside = shapely.contains_xy(polygon, cx, cy)
    if not inside.any():
        return 0.0
    seen = raster.values[gi.ravel(), gj.ravel()].astype(bool) & inside
    if shrink > 0 and seen.any():
        core = polygon.buffer(-shrink)
        seen &= shapely.contains_xy(core, cx, cy) if not core.is_empty else False
    return float(seen.sum() / inside.sum())


def _cross_sections(poly, angle, step):
    """``(t, lo, hi)`` of the sections across ``poly`` along the normal at ``angle``, every ``step`` along it."""
    n = np.array([np.cos(angle), np.sin(angle)])
    u = np.array([-np.sin(angle), np.cos(angle)])
    xy = shapely.get_coordinates(poly)
    d, t = xy @ n, xy @ u
    tmin, tmax = float(t.min()), float(t.max())
    k = max(int(np.ceil((tmax - tmin) / step)), 1)
    ts = tmin + (np.arange(k) + 0.5) * (tmax - tmin) / k
    pad = 1.0 + float(d.max() - d.min())
    a = np.outer(d.min() - pad, n) + np.multiply.outer(ts, u)
    b = np.outer(d.max() + pad, n) + np.multiply.outer(ts, u)
    cuts = shapely.intersection(shapely.linestrings(np.stack([a, b], axis=1)), poly)
    keep = ~shapely.is_empty(cuts)
    if not keep.any():
        return tmin, tmax, np.zeros(0), np.zeros(0)
    pts = [shapely.get_coordinates(c) @ n for c in cuts[keep]]
    return tmin, tmax, np.array([p.min() for p in pts]), np.array([p.max() for p in pts])


def _covered(faces, t0, t1):
    """Length of ``t0..t1`` that the faces ``faces`` run along."""
    spans = sorted((max(f.t0, t0), min(f.t1, t1)) for f in faces if min(f.t1, t1) > max(f.t0, t0))
    total, end = 0.0, -np.inf
    for a, b in spans:
        a = max(a, end)
        if b > a:
            total += b - a
            end = b
    return total


def _strip_wall(poly, faces, angles, s):
    """The :class:`WallLine` of a region that is a wall's strip (two faces a wall's thickness apart), or None."""
    best = None
    for k, angle in angles.items():
        n = np.array([np.cos(angle), np.sin(angle)])
        d = shapely.get_coordinates(poly) @ n
        if best is None or d.max() - d.min() < best[0]:
            best = (float(d.max() - d.min()), k, angle)
    extent, k, angle = best
    if not (s.min_thickness <= extent <= s.max_thickness + 2 * s.face_band):
        return None
    t0, t1, lo, hi = _cross_sections(poly, angle, s.coverage_step)
    if not len(lo) or t1 - t0 <= extent:
        return None
    width = float(np.mean(hi - lo))
    centre = float(np.mean(0.5 * (lo + hi)))
    if not (s.min_thickness <= width <= s.max_thickness):
        return None
    sides = [[f for f in faces if f.direction == k and abs(f.offset - (centre + side * width / 2)) <= s.face_band]
             for side in (-1.0, 1.0)]
    cover = [_covered(side, t0, t1) for side in sides]
    if not (sides[0] and sides[1]) or max(cover) < s.coverage_step:
        return None
    if min(cover) < s.coverage_step and any(f.top_share < s.min_top_coverage for f in sides[0] + sides[1]):
        return None     # seen on one side only: it runs on between the lines of a wall's full-height faces
    backing = sides[0] + sides[1]
    return WallLine(k, float(angle), centre, t0, t1, width, exterior=False, width_assumed=False,
                    top=max(f.top for f in backing), support=max(cover), faces=len(backing))


def _one_sided_walls(faces, room_cells, strips, outline, free, columns, s):
    """Walls seen from one side only: the edges of rooms along a face that border no wall strip.

    The wall lies on the side of the face where less free space was seen; it
    is exterior where the edge is on the building's ``outline``.
    """
    edges = shapely.union_all([p.boundary for p in room_cells])
    if not strips.is_empty:
        edges = edges.difference(strips.buffer(s.face_band))
    near_outline = outline.buffer(s.face_band)
    out = []
    for f in faces:
        band = LineString(f.point(np.array([f.t0, f.t1]))).buffer(s.face_band, cap_style="flat")
        piece = edges.intersection(band)
        if piece.is_empty or piece.length < s.coverage_step:
            continue
        t = shapely.get_coordinates(piece) @ f.along
        t0, t1 = float(t.min()), float(t.max())
        exterior = piece.intersection(near_outline).length > 0.5 * piece.length
        if not exterior and t1 - t0 < s.min_single_length:
            continue
        n = max(int(np.ceil((t1 - t0) / s.coverage_step)), 1)
        ts = t0 + (np.arange(n) + 0.5) * (t1 - t0) / n
        lo, hi = (float(np.mean(free.sample(f.point(ts, f.offset + side * s.free_probe), outside=False)))
                  for side in (-1.0, 1.0))
        body = +1.0 if hi < lo else -1.0
        width, assumed, seen = one_sided_width(f, body, exterior, columns, settings=s)
        out.append(WallLine(f.direction, f.angle, f.offset + body * width / 2, t0, t1, width, exterior=exterior,
                            width_assumed=assumed, top=f.top, support=float(piece.length), faces=1,
                            body=int(body), reveals=seen))
    return out


def _one_wall_behind_each_face(strips, walls, s):
    """The strips less those sharing a long side with a thinner strip beside them.

    A face has its wall behind it, on one side only: two strips on either side
    of one face line are a wall and the gap between it and a face in front
    of it (a shelf seen through sparse ceiling points); the thinner is the wall.
    """
    drop = set()
    for i, a in enumerate(walls):
        for j, b in enumerate(walls):
            if a.direction != b.direction or b.width <= a.width or min(a.t1, b.t1) <= max(a.t0, b.t0):
                continue
            gap = abs(a.offset - b.offset) - 0.5 * (a.width + b.width)
            if abs(gap) <= s.face_band:
                drop.add(j)
    keep = [k for k in range(len(walls)) if k not in drop]
    return [strips[k] for k in keep], [walls[k] for k in keep]


def classify_regions(faces, free, interior, *, ceiling_seen=None, settings=WallSettings()):
    """The regions the extended lines of ``faces`` make, each as ``(polygon, kind, wall)``.

    ``kind`` is ``"wall"`` for a wall's strip (``wall`` its :class:`WallLine`),
    ``"room"`` where floor or ceiling points were seen (or under the seen
    ceiling), ``"outside"`` otherwise (``wall`` is then None).
    """
    s = settings
    wall_free = free if ceiling_seen is None else ceiling_seen
    angles = {f.direction: f.angle for f in faces}
    # extended by half the gap across which two pieces are one wall, the lines close doorways
    lines = face_lines(faces, extend=s.merge_gap / 2, cap=s.max_thickness)
    # the footprint's outline, a cell out, closes what no face closes (an entrance, an unseen wall)
    lines.extend(shapely.get_parts(raster_outline(interior, grow=interior.cell)))
    margin = s.face_band + free.cell * np.sqrt(0.5)
    # a room seen sparsely (far from the scanner) shows free space in stripes: close them
    radius = int(round(s.footprint_closing / free.cell / 2))
    yy, xx = np.mgrid[-radius:radius + 1, -radius:radius + 1]
    seen = ndimage.binary_closing(np.pad(free.values.astype(bool), radius + 1),
                                  structure=xx * xx + yy * yy <= radius * radius)[radius + 1:-radius - 1,
                                                                                  radius + 1:-radius - 1]
    rooms = Raster(free.x0, free.y0, free.cell, seen)
    out = []
    for poly in make_regions(lines, margin=1.0 + s.max_thickness):
        wall = _strip_wall(poly, faces, angles, s)
        if wall is not None and raster_share(wall_free, poly, shrink=margin) <= s.max_free_share:
            out.append((poly, "wall", wall))
        elif raster_share(rooms, poly) > s.max_free_share:
            out.append((poly, "room", None))
        else:
            out.append((poly, "outside", None))
    return out


def trace_regions(faces, free, interior, *, columns=None, ceiling_seen=None, settings=WallSettings()):
    """Walls (:class:`WallLine`, centre-lines and widths) of a storey from the regions its ``faces`` enclose.

    Parameters
    ----------
    faces : sequence of Face
        Wall faces (furniture dropped).
    free : Raster
        Free space: where floor or ceiling points were seen inside (rooms).
    interior : Raster
        The building's inside (under the seen ceiling): its outline closes
        the regions the faces leave open.
    columns : Columns, optional
        The storey's columns: the reveals behind an exterior wall's inside
        face show how deep it is where its outside was not scanned.
    ceiling_seen : Raster, optional
        Where the ceiling was seen: never inside a wall, even at a door
        (``free`` is used when not given).
    settings : WallSettings
        ``merge_gap`` (lines are extended by half of it), ``max_thickness``
        (cap length, thickest strip), ``min_thickness``, ``max_free_share``,
        ``face_band``, ``coverage_step``, ``free_probe`` and the assumed
        thicknesses.

    Returns
    -------
    list of WallLine
        One per wall strip (measured width; exterior where it lies on the
        building's exterior boundary) and one per face edge of a room seen
        from one side only (assumed width unless the reveals show it). No
        faces give ``[]``.

    Examples
    --------
    >>> from scan2bim.walls.find_wall_planes import Face
    >>> from scan2bim.walls.plan_raster import Raster
    >>> def face(offset, t0, t1):
    ...     return Face(0, 0.0, offset, t0, t1, 1.0, 2.4, 0.1, 1.0, 150)
    >>> free = Raster(-5.0, -5.0, 0.05, np.ones((200, 200), dtype=bool))
    >>> free.values[119:123, :] = False   # no floor under the wall (x = 0.95 .. 1.15)
    >>> inside = Raster(-5.0, -5.0, 0.1, np.ones((100, 100), dtype=bool))
    >>> walls = trace_regions([face(1.0, 0.0, 3.0), face(1.12, 0.0, 3.0)], free, inside)
    >>> [(round(w.offset, 3), round(w.width, 3), w.width_assumed) for w in walls if not w.body]
    [(1.06, 0.12, False)]
    >>> trace_regions([], free, inside)
    []
    """
    s = settings
    if not len(faces):
        return []
    faces = snap_door_leaves(faces, settings=s)
    regions = classify_regions(faces, free, interior, ceiling_seen=ceiling_seen, settings=s)
    strips = [poly for poly, kind, _ in regions if kind == "wall"]
    walls = [wall for _, kind, wall in regions if kind == "wall"]
    room_cells = [poly for poly, kind, _ in regions if kind == "room"]
    rooms = shapely.union_all(room_cells) if room_cells else Polygon()
    building = shapely.union_all(room_cells + strips) if room_cells or strips else Polygon()
    outline = shapely.union_all([p.exterior for p in shapely.get_parts(building) if not p.is_empty]) \
        if not building.is_empty else LineString()
    # the paper's region Boolean difference: the wall region is the building less its rooms
    wall_region = shapely.union_all([Polygon(p.exterior) for p in shapely.get_parts(building)]).difference(rooms) \
        if not building.is_empty else Polygon()
    strips, walls = _one_wall_behind_each_face(strips, walls, s)
    strip_union = shapely.union_all(strips) if strips else Polygon()
    near_outline = outline.buffer(s.face_band)
    out = []
    for poly, wall in zip(strips, walls):
        if not wall_region.buffer(s.face_band).contains(poly.representative_point()):
            continue
        exterior = poly.boundary.intersection(near_outline).length > 0.5 * wall.length   # a long side on it
        out.append(WallLine(wall.direction, wall.angle, wall.offset, wall.t0, wall.t1, wall.width,
                            exterior=exterior, width_assumed=False, top=wall.top, support=wall.support,
                            faces=wall.faces))
    out.extend(_one_sided_walls(faces, room_cells, strip_union, outline, free, columns, s))
    out.sort(key=lambda w: (w.direction, w.offset, w.t0))
    log.debug("%d faces -> %d regions (%d rooms, %d wall strips) -> %d walls", len(faces), len(regions),
              len(room_cells), len(strips), len(out))
    return out
