"""Find the wall faces a sparse scan shows only as the edge of its ceiling.

A station sees the ceiling up to the walls, so the footprint's straight
edges run along the inner faces of the outer walls, or a little short of a
far one, whose ceiling is seen at a grazing angle (``edge_reach``). Far from
the station a wall is seen as a few scan lines, scattered by range noise,
that do not make a face of their own; its ceiling edge still does. Where a
long straight stretch of the footprint's edge along one of the storey's
directions has no face on it, but wall-slice columns stand along it and the
outside lies beyond it, it becomes a face where those columns stand (the wall
behind the furniture along it: see ``edge_quantile``). Only the directions that carry
a long face already are searched (a ragged edge along a minor direction is
no wall). Faces already found are left as they are.
"""
import logging

import numpy as np
from scipy import ndimage

from .drop_furniture import is_full_height
from .find_wall_planes import Face, _runs
from .plan_raster import labels_under
from .settings import WallSettings

log = logging.getLogger(__name__)


def _stood_in(interior, sensors):
    """``interior`` cut to its parts (connected regions) that hold a sensor; all of it when none is known."""
    labels, _ = ndimage.label(interior.values)
    held = labels_under(labels, interior, sensors)
    return interior.values.astype(bool) if held is None else np.isin(labels, held)


def _edge_cells(interior, values):
    """Centres (x, y) of the inside cells of ``values`` (on the grid of ``interior``) that touch an outside cell."""
    inside = np.pad(values, 1)
    edge = inside & ~ndimage.binary_erosion(inside, structure=np.ones((3, 3), dtype=bool))
    i, j = np.nonzero(edge[1:-1, 1:-1])
    return np.c_[interior.x0 + (i + 0.5) * interior.cell, interior.y0 + (j + 0.5) * interior.cell]


def _uncovered(t0, t1, offset, k, faces, s):
    """The stretches ``(a, b)`` of ``t0..t1`` on the line ``offset`` of direction ``k`` that no full-height
    face within ``max_thickness`` runs along, each at least ``edge_min_length`` long (a face that stops
    short there is furniture in front of the wall, or the wall's own top seen in part)."""
    step = s.coverage_step
    ts = np.arange(t0 + step / 2, t1, step)
    hit = np.zeros(len(ts), dtype=bool)
    for f in faces:
        if f.direction == k and abs(f.offset - offset) <= s.max_thickness and is_full_height(f, settings=s):
            hit |= (ts >= f.t0 - step) & (ts <= f.t1 + step)
    out = []
    for run in np.split(np.arange(len(ts)), np.flatnonzero(np.diff(hit.astype(np.int8))) + 1):
        if len(run) and not hit[run[0]] and len(run) * step >= s.edge_min_length:
            out.append((float(ts[run[0]] - step / 2), float(ts[run[-1]] + step / 2)))
    return out


def _outward(interior, n, u, offset, t0, t1, s):
    """+1 or -1: the side of the edge ``offset`` (``t0..t1``) where the outside lies ``edge_outside`` beyond it
    along ``edge_outside_share`` of its length; 0 when neither side is outside (the next room)."""
    ts = np.arange(t0 + s.coverage_step / 2, t1, s.coverage_step)
    if not len(ts):
        return 0
    shares = {}
    for sign in (-1, 1):
        probe = (offset + sign * s.edge_outside) * n + np.multiply.outer(ts, u)
        shares[sign] = float(np.mean(interior.sample(probe, outside=False)))
    sign = min(shares, key=shares.get)
    return sign if shares[sign] <= 1.0 - s.edge_outside_share else 0


def _on_faces(xy, faces, s):
    """Whether each point of ``xy`` lies within ``2 * face_band`` of a full-height face (of any direction)."""
    on = np.zeros(len(xy), dtype=bool)
    for f in faces:
        if not is_full_height(f, settings=s):
            continue
        t = np.clip(xy @ f.along, f.t0, f.t1)
        foot = f.offset * f.normal + np.multiply.outer(t, f.along)
        on |= np.hypot(*(xy - foot).T) <= 2 * s.face_band
    return on


def _edge_face(k, theta, centre, t0, t1, columns, tall, interior, faces, s):
    """The face at the columns standing along the edge ``centre`` (``t0..t1``), or ``None``.

    The columns are looked for from ``edge_search / 2`` inside the edge to
    ``edge_reach`` beyond it: the wall stands at the end of the seen ceiling,
    or beyond it where the ceiling far from the station was seen too thinly to
    reach it, and furniture stands in front of it, so the face lies at the
    ``edge_quantile`` of their depths outwards.
    """
    n = np.array([np.cos(theta), np.sin(theta)])
    u = np.array([-np.sin(theta), np.cos(theta)])
    out = _outward(interior, n, u, centre, t0, t1, s)
    if out == 0:
        return None
    xy = columns.xy[tall]
    cd, ct = (xy @ n - centre) * out, xy @ u
    near = (cd >= -s.edge_search / 2) & (cd <= s.edge_reach) & (ct >= t0) & (ct <= t1)
    if near.sum() < s.edge_min_columns * (t1 - t0):
        return None
    if np.mean(_on_faces(xy[near], faces, s)) > 0.5:      # the columns are a wall found already (an angled one)
        return None
    depth = float(np.quantile(cd[near], s.edge_quantile))
    return Face(direction=k, angle=float(theta), offset=centre + out * depth, t0=t0, t1=t1,
                top_share=1.0, top=float(np.percentile(columns.top[tall][near], 90)),
                bottom=float(np.percentile(columns.bottom[tall][near], 10)), coverage=1.0, cells=int(near.sum()))


def find_edge_faces(faces, directions, interior, columns, *, sensors=None, settings=WallSettings()):
    """``faces`` and the faces found along the footprint's edge where no face runs.

    Parameters
    ----------
    faces : sequence of Face
        From :func:`~scan2bim.walls.find_wall_planes.find_wall_planes`.
    directions : tuple of float
        The storey's dominant normal directions (radians).
    interior : Raster
        The footprint (under the seen ceiling, not grown).
    columns : Columns
        The storey's wall-slice columns.
    sensors : (s, 3) float64, optional
        Sensor positions (local). When known, only the edges of the parts of
        the footprint a sensor stood in are searched: the next room seen
        through an opening shows its ceiling only in part, so its edge is no
        wall's face.
    settings : WallSettings
        ``edge_faces`` (only ``"always"`` adds faces: :func:`~scan2bim.walls.adapt_settings.adapt_settings`
        turns the default ``"sparse"`` into it for a sparse scan), ``edge_min_length``,
        ``edge_search``, ``edge_reach``, ``edge_min_columns`` (per metre), ``edge_outside``,
        ``edge_outside_share``, ``max_face_gap``,
        ``max_thickness``, ``coverage_step``, ``min_column_bins``.

    Returns
    -------
    tuple of Face
        The given faces, then the edge faces (marked full height: the ceiling
        was seen up to them).

    Examples
    --------
    >>> from scan2bim.walls.clean_storey import Columns
    >>> from scan2bim.walls.plan_raster import Raster
    >>> room = Raster(0.0, 0.0, 0.1, np.ones((60, 40), dtype=bool))           # 6 x 4 m under the ceiling
    >>> y = np.arange(0.05, 4.0, 0.15)
    >>> xy = np.c_[np.full(len(y), 5.97) + 0.03 * np.sin(7 * y), y]           # the far wall's scattered lines
    >>> cols = Columns(xy, np.full(len(y), 4), np.zeros(len(y)), np.full(len(y), 2.0), np.full(len(y), 9),
    ...                np.zeros(len(y), dtype=bool))
    >>> near_wall = Face(0, 0.0, 0.05, 0.0, 4.0, 1.0, 2.0, 0.0, 1.0, 200)    # the wall by the station was found
    >>> found = find_edge_faces((near_wall,), (0.0,), room, cols, settings=WallSettings(edge_faces="always"))
    >>> [(round(f.offset, 2), round(f.length, 1)) for f in found[1:]]
    [(5.99, 3.9)]
    """
    s = settings
    faces = tuple(faces)
    if s.edge_faces != "always" or not directions or len(columns) == 0:
        return faces
    edge = _edge_cells(interior, _stood_in(interior, sensors))
    tall = columns.bins >= s.min_column_bins
    added = []
    strong = {f.direction for f in faces if f.length >= s.edge_min_length}
    for k, theta in enumerate(directions):
        if k not in strong:             # a ragged edge along a minor direction is no wall
            continue
        d = edge @ np.array([np.cos(theta), np.sin(theta)])
        t = edge @ np.array([-np.sin(theta), np.cos(theta)])
        cell = interior.cell
        if not len(d):
            continue
        bins = np.round(d / cell).astype(np.int64)
        reach = max(int(round(s.edge_search / cell)), 1)       # a ragged edge (rays ending at rings) spreads
        counts = np.convolve(np.bincount(bins - bins.min()), np.ones(2 * reach + 1), mode="same")
        peaks = np.flatnonzero((counts * cell >= s.edge_min_length)
                               & (counts >= np.r_[0, counts[:-1]]) & (counts >= np.r_[counts[1:], 0]))
        for b in peaks + bins.min():
            on = np.flatnonzero(np.abs(bins - b) <= reach)
            for run in _runs(t[on], s.max_face_gap):
                centre = float(np.median(d[on][run]))
                for t0, t1 in _uncovered(float(t[on][run].min()), float(t[on][run].max()), centre, k,
                                         faces + tuple(added), s):
                    face = _edge_face(k, theta, centre, t0, t1, columns, tall, interior, faces + tuple(added), s)
                    if face is not None and _uncovered(t0, t1, face.offset, k, faces + tuple(added), s):
                        added.append(face)
    if added:
        log.info("%d faces taken from the footprint's edge (walls seen only as scattered scan lines)", len(added))
    return faces + tuple(added)
