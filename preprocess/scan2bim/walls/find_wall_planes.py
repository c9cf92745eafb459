"""Find the vertical faces of a storey: dominant directions, then face lines along each.

A vertical surface projects to a thin, dense line of voxel columns in plan. Each
column's plan normal comes from a PCA of its neighbours; the histogram of the
normal directions gives the building's dominant directions (any angle, not only
right angles). Along each direction, a 1D histogram of the columns' offsets
gives the face lines, and each line is cut into faces where its columns leave a
gap. This is the plan-view form of "estimate normals, cluster points into
planes and keep the vertical planes". A piece too short to be a face on its
own still belongs to the face it continues past a door (the rest of a wall
between a door and the junction): the door's lintel bridges the gap.
"""
import logging
from dataclasses import dataclass, replace

import numpy as np
from scipy import ndimage
from scipy.spatial import cKDTree

from .find_peaks import find_peaks
from .settings import WallSettings
from .wall_line import PlanLine

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Face(PlanLine):
    """A vertical planar face: a segment of the line ``x·n = offset``, from ``t0`` to ``t1`` along ``u``.

    ``n = (cos angle, sin angle)`` and ``u = (-sin angle, cos angle)``.
    """

    direction: int
    angle: float
    offset: float
    t0: float
    t1: float
    top_share: float      #: share of the length whose columns reach right under the ceiling
    top: float            #: z of the face's top (90th percentile of its columns' tops)
    bottom: float         #: z of its bottom (10th percentile)
    coverage: float       #: share of the length backed by columns
    cells: int
    #: the face's own line, up to ``face_tilt`` off its direction (its band followed it): the offset is
    #: ``offset + slope * (t - slope_at)`` along it
    slope: float = 0.0
    slope_at: float = 0.0

    def point(self, t, offset=None):
        """The plan point at ``t`` along the face (at ``offset`` if given)."""
        o = self.offset if offset is None else offset
        return o * self.normal + np.multiply.outer(t, self.along)


@dataclass(frozen=True)
class WallFaces:
    """The dominant directions (normal angles in radians, in [0, pi)) and the faces found along them."""

    directions: tuple
    faces: tuple


def plan_normals(xy, *, neighbours, radius):
    """Plan normal angle (in [0, pi)) and linearity of each point's neighbourhood.

    >>> xy = np.c_[np.linspace(0, 1, 50), np.zeros(50)]
    >>> ang, lin = plan_normals(xy, neighbours=8, radius=0.2)
    >>> round(float(np.degrees(ang[25])), 3), bool(lin[25] > 0.99)
    (90.0, True)
    >>> plan_normals(np.zeros((0, 2)), neighbours=8, radius=0.2)[0].shape
    (0,)
    """
    n = len(xy)
    if n == 0:
        return np.zeros(0), np.zeros(0)
    k = min(neighbours, n)
    _, idx = cKDTree(xy).query(xy, k=k, distance_upper_bound=radius, workers=-1)
    idx = np.asarray(idx).reshape(n, k)
    valid = idx < n
    safe = np.where(valid, idx, 0)
    pts = xy[safe]
    cnt = valid.sum(axis=1)
    mean = (pts * valid[..., None]).sum(axis=1) / cnt[:, None]
    d = (pts - mean[:, None, :]) * valid[..., None]
    cxx = (d[..., 0] ** 2).sum(axis=1)
    cyy = (d[..., 1] ** 2).sum(axis=1)
    cxy = (d[..., 0] * d[..., 1]).sum(axis=1)
    major = 0.5 * np.arctan2(2 * cxy, cxx - cyy)
    half = 0.5 * (cxx + cyy)
    root = np.sqrt((0.5 * (cxx - cyy)) ** 2 + cxy ** 2)
    lmax, lmin = half + root, half - root
    lin = np.where((lmax > 0) & (cnt >= 3), 1.0 - lmin / np.where(lmax > 0, lmax, 1.0), 0.0)
    return np.mod(major + np.pi / 2, np.pi), lin


def dominant_directions(angles, *, settings=WallSettings(), min_mass):
    """The dominant normal directions (radians in [0, pi)) of ``angles``, strongest first.

    A direction needs at least ``min_mass`` angles within ``direction_tolerance``.

    >>> a = np.radians(np.r_[np.full(100, 10.0), np.full(100, 100.0), np.full(40, 145.0), [60.0]])
    >>> [round(float(np.degrees(d)), 1) for d in dominant_directions(a, min_mass=20)]
    [10.0, 100.0, 145.0]
    >>> dominant_directions(np.zeros(0), min_mass=1)
    ()
    """
    if len(angles) == 0:
        return ()
    nb = int(round(180.0 / settings.angle_bin))
    deg = np.degrees(angles)
    hist, _ = np.histogram(deg, bins=nb, range=(0.0, 180.0))
    sep = settings.direction_separation
    half = max(int(round(sep / 2 / settings.angle_bin)), 1)
    mass = ndimage.convolve1d(hist.astype(float), np.ones(2 * half + 1), mode="wrap")
    smooth = ndimage.gaussian_filter1d(hist.astype(float), max(half / 2.0, 1.0), mode="wrap")
    padded = np.r_[smooth[-3:], smooth, smooth[:3]]
    peaks = find_peaks(padded)
    peaks = np.unique((peaks - 3) % nb)
    peaks = peaks[np.argsort(-smooth[peaks], kind="stable")]
    found = []
    for b in peaks:
        if mass[b] < min_mass:
            continue
        centre = (b + 0.5) * settings.angle_bin
        if any(abs((centre - np.degrees(f) + 90.0) % 180.0 - 90.0) < sep for f in found):
            continue
        diff = (deg - centre + 90.0) % 180.0 - 90.0
        near = np.abs(diff) <= sep / 2
        refined = (centre + np.mean(diff[near])) % 180.0 if near.any() else centre
        found.append(np.radians(refined))
    return tuple(float(f) for f in found)


def _angle_gap(a, b):
    return np.abs((a - b + np.pi / 2) % np.pi - np.pi / 2)


def _runs(t, max_gap):
    order = np.argsort(t)
    cut = np.flatnonzero(np.diff(t[order]) > max_gap) + 1
    return np.split(order, cut)


def find_wall_planes(columns, *, ceiling, settings=WallSettings()):
    """The vertical faces among the voxel ``columns`` of a storey's wall slice.

    Parameters
    ----------
    columns : Columns
        From :func:`~scan2bim.walls.clean_storey.clean_storey`.
    ceiling : float
        The storey's ceiling elevation (kept for the log).
    settings : WallSettings

    Returns
    -------
    WallFaces
        Directions and faces; empty when no column is tall or straight enough.

    Examples
    --------
    >>> from scan2bim.walls.clean_storey import voxel_columns
    >>> rng = np.random.default_rng(1)
    >>> pts = np.c_[rng.uniform(0, 3, 20000), rng.normal(0, 0.002, 20000), rng.uniform(0.1, 2.4, 20000)]
    >>> wf = find_wall_planes(voxel_columns(pts, voxel_size=0.02, z_bin=0.1, reach_z=2.35), ceiling=2.5)
    >>> [(round(f.offset, 3), round(f.length, 1), round(f.top_share, 1)) for f in wf.faces]
    [(0.0, 3.0, 1.0)]
    >>> find_wall_planes(voxel_columns(np.zeros((0, 3)), voxel_size=0.02, z_bin=0.1), ceiling=2.5).faces
    ()
    """
    s = settings
    tall = columns.take(columns.bins >= s.min_column_bins)
    if len(tall) < 3:
        return WallFaces((), ())
    angle, lin = plan_normals(tall.xy, neighbours=s.normal_neighbours, radius=s.normal_radius)
    flat = lin >= s.min_linearity
    min_cells = 0.5 * s.min_face_length / s.voxel_size
    directions = dominant_directions(angle[flat], settings=s, min_mass=2 * min_cells)
    if not directions:
        return WallFaces((), ())
    lintels = Lintels(tall)        # sorted once per direction for all the passes below
    lines = _FaceLines(tall.xy, s)  # the cells sorted along each face angle, once for the three fits below
    faces = _faces_of(tall, angle, flat, directions, min_cells, lintels, s)
    extra = directions_off_faces(tall.xy, faces, directions, settings=s, min_mass=2 * min_cells, lines=lines)
    if extra:
        log.debug("directions %s shown by faces off their own", [round(float(np.degrees(d)), 2) for d in extra])
        directions = directions + extra
        faces = _faces_of(tall, angle, flat, directions, min_cells, lintels, s)
    claimed = _claim_along_faces(tall.xy, angle, flat, faces, directions, s, lines)
    if claimed is not None:
        angle = claimed
        faces = _faces_of(tall, angle, flat, directions, min_cells, lintels, s)
    refined = refine_directions(tall.xy, faces, directions, settings=s, lines=lines)
    if refined != directions:
        directions = refined
        faces = _faces_of(tall, angle, flat, directions, min_cells, lintels, s)
    faces = _over_doorways(faces, lintels, s)
    log.debug("%d directions, %d faces", len(directions), len(faces))
    return WallFaces(directions, tuple(faces))


def _over_doorways(faces, lintels, s):
    """``faces``, each end that its line's lintel carries on to another face moved there.

    Beside a door near a junction the wall may be a stub a few decimetres long,
    seen only as a few columns at a grazing angle: too few cells for a face, so
    the face stops at the door's jamb and the wall short of its junction. Over
    the door and the stub, columns reaching the ceiling run on along the face's
    line. Where they do so without a gap longer than ``max_face_gap``, for at
    most ``max_door_gap``, covering ``min_top_coverage`` of the way, up to a
    column within ``max_face_gap`` of a face of another direction, the face runs
    on to that column; the wall stage then snaps its end onto the junction. An
    end already at another face is left as it is.
    """
    if not faces:
        return []
    lines = _Lines(faces, s.max_face_gap)
    out = []
    for f in faces:
        # the face's own line (its slope): a face a little off its direction drifts off the direction's line
        reach = max(abs(f.t0 - f.slope_at), abs(f.t1 - f.slope_at)) + s.max_door_gap
        on_line = lintels.on(f.angle, f.offset, s.face_band, f.slope, f.slope_at, reach)
        ends = {}
        for end, sign in (("t1", 1.0), ("t0", -1.0)):
            edge = getattr(f, end)
            ahead = np.sort((on_line[(on_line - edge) * sign > 0] - edge) * sign)
            gaps = np.diff(np.r_[0.0, ahead])
            run = ahead[:np.argmax(gaps > s.max_face_gap)] if (gaps > s.max_face_gap).any() else ahead
            run = run[run <= s.max_door_gap]
            if not len(run) or lines.near(_on_own_line(f, np.array([edge])), f.direction)[0]:
                continue            # no lintel runs on, or it ends at a junction already
            # the first of the run's columns within max_face_gap of another face: the junction is reached
            # (the wall stage snaps the end onto it)
            at = run[lines.near(_on_own_line(f, edge + sign * run), f.direction)]
            if not len(at) or at[0] < s.coverage_step:
                continue
            lo, hi = sorted((edge, edge + sign * float(at[0])))
            if lintel_bridges(lo, hi, on_line, settings=s):
                ends[end] = edge + sign * float(at[0])
        if ends:
            log.debug("face at offset %.3f runs on over a doorway to %s", f.offset, ends)
            f = replace(f, **ends)
        out.append(f)
    return out


def _on_own_line(f, t):
    """The plan points at ``t`` along face ``f``'s own line (its offset following its slope)."""
    t = np.asarray(t, dtype=float)
    return np.multiply.outer(f.offset_at(t), f.normal) + np.multiply.outer(t, f.along)


class _Lines:
    """The faces' lines, to ask which points lie within ``reach`` of a face of another direction."""

    def __init__(self, faces, reach):
        self.normals = np.array([f.normal for f in faces])
        self.alongs = np.array([f.along for f in faces])
        self.offsets = np.array([f.offset for f in faces])
        self.t0 = np.array([f.t0 for f in faces]) - reach
        self.t1 = np.array([f.t1 for f in faces]) + reach
        self.directions = np.array([f.direction for f in faces])
        self.reach = reach

    def near(self, points, direction):
        """Per point of ``points`` ``(m, 2)``: whether it lies within reach of a face not along ``direction``."""
        other = self.directions != direction
        off = np.abs(points @ self.normals[other].T - self.offsets[other])
        t = points @ self.alongs[other].T
        return ((off <= self.reach) & (t >= self.t0[other]) & (t <= self.t1[other])).any(axis=1)


def _claim_along_faces(xy, angle, flat, faces, directions, s, lines):
    """The cells' normal ``angle`` with those lying on a long face's own line taken as that face's direction, or
    ``None`` when no cell changes direction.

    A wall a few degrees off the voxel grid has noisy plan normals: a share of its cells lands nearer another
    direction (one that spread may have made), and those cells make short pieces along it beside the wall,
    paired into thin slivers. A cell within ``face_band`` of the line fitted through a face at least
    ``refine_length`` long, within the face's length and ``direction_tolerance`` of its direction, is that
    face's; longer faces claim first. ``lines`` is a :class:`_FaceLines` of ``xy``.
    """
    out = angle.copy()
    claimed = np.zeros(len(angle), dtype=bool)
    tol = np.radians(s.direction_tolerance)
    for f in sorted(faces, key=lambda f: -f.length):
        if f.length < s.refine_length:
            continue
        normal, count = lines.fit(f)
        if count < 3:
            continue
        rows = lines.within(f)
        d = (xy[rows] - f.point(0.5 * (f.t0 + f.t1))) @ np.array([np.cos(normal), np.sin(normal)])
        theta = directions[f.direction]
        on = rows[flat[rows] & ~claimed[rows] & (np.abs(d) <= s.face_band)
                  & (_angle_gap(angle[rows], theta) <= tol)]
        out[on] = theta
        claimed[on] = True
    # only a change of the nearest direction changes the faces
    dirs = np.array(directions)
    before = np.argmin(_angle_gap(angle[:, None], dirs[None, :]), axis=1)
    after = np.argmin(_angle_gap(out[:, None], dirs[None, :]), axis=1)
    return out if bool((before != after)[flat].any()) else None


def _faces_of(tall, angle, flat, directions, min_cells, lintels, s):
    """The faces of the columns ``tall`` along each of ``directions``, sorted by direction, offset and start."""
    dirs = np.array(directions)
    gaps = _angle_gap(angle[:, None], dirs[None, :])
    nearest = np.argmin(gaps, axis=1)
    member = flat & (gaps[np.arange(len(angle)), nearest] <= np.radians(s.direction_tolerance))
    faces = []
    for k, theta in enumerate(directions):
        sel = np.flatnonzero(member & (nearest == k))
        faces.extend(_faces_along(tall, sel, k, theta, min_cells, lintels, s))
    faces.sort(key=lambda f: (f.direction, f.offset, f.t0))
    return faces


class _FaceLines:
    """Straight lines fitted (total least squares) through the cells ``xy`` of faces, for their angles."""

    def __init__(self, xy, settings):
        self.xy, self.s = xy, settings
        self.along = {}     # per face angle: the cells' positions along it, sorted, and their order

    def within(self, f):
        """The rows of the cells within face ``f``'s length (``t0`` to ``t1`` along it), in their own order."""
        if f.angle not in self.along:
            t = self.xy @ f.along
            order = np.argsort(t, kind="stable")
            self.along[f.angle] = (t[order], order)
        t, order = self.along[f.angle]
        lo, hi = np.searchsorted(t, f.t0, side="left"), np.searchsorted(t, f.t1, side="right")
        return np.sort(order[lo:hi])

    def fit(self, f):
        """The normal angle of the line through face ``f``'s cells and how many cells it holds (< 3: no line)."""
        s = self.s
        span = self.xy[self.within(f)]
        normal, centre, near = f.angle, f.point(0.5 * (f.t0 + f.t1)), span[:0]
        for _ in range(s.refine_rounds):     # the band follows the line as its angle is corrected
            n = np.array([np.cos(normal), np.sin(normal)])
            near = span[np.abs((span - centre) @ n) <= 2 * s.face_band]
            if len(near) < 3:
                break
            centre = near.mean(axis=0)
            _, _, vt = np.linalg.svd(near - centre, full_matrices=False)
            normal = float(np.arctan2(vt[1, 1], vt[1, 0]))
        return normal, len(near)


def directions_off_faces(xy, faces, directions, *, settings=WallSettings(), min_mass, lines=None):
    """Directions the faces' own lines show that ``directions`` lack: a tuple of normal angles (radians).

    A wall a few degrees off a much longer one may make no peak of its own in
    the histogram of plan normals, only a shoulder on the longer one's: its cells
    then join the longer one's direction, and a band at a fixed offset holds
    only a short piece of it, so it comes out as a staircase of pieces. Each
    piece's own line still has the wall's angle. The faces that reach the
    ceiling (``min_top_coverage`` of their length: walls, not furniture, whose
    odd angles make no wall) and whose fitted line lies more than ``face_tilt``
    and ``direction_separation`` off their direction are grouped by that angle
    (within ``direction_separation``); a group of at least ``min_mass`` cells,
    ``direction_separation`` or more from every direction, is a direction (the
    cells' weighted mean angle). ``lines`` (a :class:`_FaceLines` of ``xy``, if one is
    shared with other fits) keeps the cells sorted along each face angle.

    >>> rng = np.random.default_rng(2)
    >>> a = np.radians(3.5)       # a wall 3.5 degrees off the x axis, cut into two pieces along direction 90
    >>> t = rng.uniform(0, 2, 400)
    >>> xy = np.c_[t * np.cos(a), t * np.sin(a)] + rng.normal(0, 0.003, (400, 2))
    >>> pieces = [Face(0, np.radians(90.0), np.sin(a) * m, -m - 0.5, -m + 0.5, 1.0, 2.4, 0.1, 1.0, 200)
    ...           for m in (0.5, 1.5)]        # along u = (-1, 0): t = -x
    >>> [round(float(np.degrees(d)), 1) for d in directions_off_faces(xy, pieces, (np.radians(90.0),), min_mass=50)]
    [93.5]
    """
    s = settings
    tol = np.radians(max(s.face_tilt, s.direction_separation))
    sep = np.radians(s.direction_separation)
    lines = _FaceLines(xy, s) if lines is None else lines
    off = []
    for f in faces:
        if f.top_share < s.min_top_coverage:
            continue
        normal, count = lines.fit(f)
        if count >= 3 and _angle_gap(normal, directions[f.direction]) > tol:
            off.append((float(np.mod(normal, np.pi)), count))
    found = []
    for normal, _ in sorted(off, key=lambda o: -o[1]):
        group = [(a, c) for a, c in off if _angle_gap(a, normal) <= sep]
        mass = sum(c for _, c in group)
        doubled = sum(c * np.array([np.cos(2 * a), np.sin(2 * a)]) for a, c in group)
        mean = float(np.mod(0.5 * np.arctan2(doubled[1], doubled[0]), np.pi))
        if mass >= min_mass and all(_angle_gap(mean, d) >= sep for d in tuple(directions) + tuple(found)):
            found.append(mean)
    return tuple(found)


def refine_directions(xy, faces, directions, *, settings=WallSettings(), lines=None):
    """``directions`` corrected by a line fit through the cells of their long faces.

    The histogram of plan normals gives each dominant direction to within the
    normals' noise, which on a sparse scan is several degrees: enough to split
    one long wall into short pieces at different offsets. Here each direction
    takes the length-weighted mean angle of the straight lines fitted (total
    least squares) through the cells of its faces at least ``refine_length``
    long. A direction with no such face is kept as it was. A direction is
    turned, never flipped: one near 0 may become slightly negative, so that its
    faces keep the sign of their offsets. ``lines`` is as for :func:`directions_off_faces`.

    >>> rng = np.random.default_rng(3)
    >>> t = rng.uniform(0, 6, 300)
    >>> a = np.radians(2.0)
    >>> xy = np.c_[np.cos(a) * 1.0 - np.sin(a) * t, np.sin(a) * 1.0 + np.cos(a) * t] + rng.normal(0, 0.01, (300, 2))
    >>> face = Face(0, np.radians(6.0), 1.0, -1.0, 7.0, 1.0, 2.4, 0.1, 1.0, 300)
    >>> round(float(np.degrees(refine_directions(xy, [face], (np.radians(6.0),))[0])), 1)
    2.0
    """
    s = settings
    sums = np.zeros((len(directions), 2))
    lines = _FaceLines(xy, s) if lines is None else lines
    for f in faces:
        if f.length < s.refine_length:
            continue
        normal, count = lines.fit(f)
        if count < 3 or _angle_gap(normal, directions[f.direction]) > np.radians(s.direction_tolerance):
            continue
        w = f.length * count
        sums[f.direction] += w * np.array([np.cos(2 * normal), np.sin(2 * normal)])
    out = []
    for k, theta in enumerate(directions):
        if not sums[k].any():
            out.append(float(theta))
            continue
        fitted = 0.5 * np.arctan2(sums[k, 1], sums[k, 0])
        out.append(float(theta + ((fitted - theta + np.pi / 2) % np.pi - np.pi / 2)))   # the turn, not a flip
    return tuple(out)


def _faces_along(cols, sel, k, theta, min_cells, lintels, s):
    """The faces of direction ``k`` (angle ``theta``) among the columns ``sel`` of ``cols``: one per peak of
    their offsets' histogram, its band following its own line, split where its cells leave a gap.

    Peaks closer than ``min_thickness`` are one to :func:`find_peaks`, but two walls in one line may stand a
    few centimetres apart (two partitions, each a little off the other's line): the cells no face took form
    peaks of their own, and their faces are kept along the stretches no face of the first round holds."""
    if len(sel) == 0:
        return []
    n = np.array([np.cos(theta), np.sin(theta)])
    u = np.array([-np.sin(theta), np.cos(theta)])
    d = cols.xy[sel] @ n
    t = cols.xy[sel] @ u
    free = np.ones(len(sel), dtype=bool)
    out, peaks = _peak_faces(cols, sel, k, theta, d, t, free, min_cells, lintels, s)
    # only the free cells near a peak (within the peaks' least distance and a face's band each side) can
    # have been one peak with it
    reach = _peak_distance(s) * s.offset_bin + 2.0 * s.face_band
    beside = np.zeros(len(sel), dtype=bool)
    for centre in peaks:
        beside |= np.abs(d - centre) <= reach
    for face in _peak_faces(cols, sel, k, theta, d, t, free & beside, min_cells, lintels, s)[0]:
        if not any(abs(face.offset - f.offset) < s.min_thickness and min(face.t1, f.t1) > max(face.t0, f.t0)
                   for f in out):
            out.append(face)
    return out


def _peak_distance(s):
    """The least distance (offset bins) between two peaks of a direction's offsets."""
    return max(int(s.min_thickness / s.offset_bin * 0.8), 1)


def _peak_faces(cols, sel, k, theta, d, t, free, min_cells, lintels, s):
    """The faces of the peaks of the offsets ``d`` of the ``free`` columns (its cells taken from ``free``),
    and the peaks' offsets."""
    lo = d.min() - 3 * s.face_band
    nb = int(np.ceil((d.max() - lo + 3 * s.face_band) / s.offset_bin)) + 1
    hist = np.bincount(((d[free] - lo) / s.offset_bin).astype(np.int64), minlength=nb).astype(float)
    half = max(int(round(s.face_band / s.offset_bin)), 1)
    mass = ndimage.convolve1d(hist, np.ones(2 * half + 1), mode="constant")
    peaks = find_peaks(mass, height=min_cells, distance=_peak_distance(s))
    peaks = peaks[np.argsort(-mass[peaks])]
    top_band = max(s.top_search, s.face_band)
    max_slope = np.tan(np.radians(s.face_tilt))
    out = []
    for p in peaks:
        centre = lo + (p + 0.5) * s.offset_bin
        near = free & (np.abs(d - centre) <= s.face_band)
        if near.sum() < min_cells:
            continue
        centre, slope, mid = float(np.median(d[near])), 0.0, float(np.median(t[near]))
        near = free & (np.abs(d - centre) <= s.face_band)
        # the band follows the face's own line, up to face_tilt off its direction: a wall a degree off the
        # walls it is taken as parallel to drifts out of a band at one offset, and its far end would be lost
        for _ in range(s.refine_rounds if max_slope > 0 else 0):
            if near.sum() < 3:
                break
            dt = t[near] - mid
            fitted = float(np.polyfit(dt, d[near], 1)[0]) if np.ptp(dt) > 0 else 0.0
            slope = fitted if abs(fitted) <= max_slope else 0.0
            centre = float(np.median(d[near] - slope * dt))
            near = free & (np.abs(d - centre - slope * (t - mid)) <= s.face_band)
        free &= ~near
        idx = np.flatnonzero(near)
        lintel = lintels.on(theta, centre, s.face_band)
        for r in _past_doors([idx[run] for run in _runs(t[idx], s.max_face_gap)], t, lintel, s):
            t0, t1 = float(t[r].min()), float(t[r].max())
            if t1 - t0 < s.min_face_length:
                continue
            face = _face(cols, sel[r], k, theta, float(np.mean(d[r])), t0, t1, t[r], lintels.on(theta, centre, top_band),
                         s)
            out.append(replace(face, slope=slope, slope_at=float(np.mean(t[r]))) if slope else face)
    return out, lo + (peaks + 0.5) * s.offset_bin


class Lintels:
    """The columns that reach the ceiling (a door's lintel among them), sorted by their offset across each
    direction (once per direction)."""

    def __init__(self, cols):
        self.xy = cols.xy[np.flatnonzero(cols.reach)]
        self.sorted = {}        # per direction angle: the columns' offsets, sorted, and their t along it

    def on(self, theta, centre, band, slope=0.0, at=0.0, reach=0.0):
        """The sorted ``t`` of the columns within ``band`` of the line at offset ``centre`` along direction
        ``theta`` (``centre + slope (t - at)``, for ``t`` within ``reach`` of ``at``)."""
        if theta not in self.sorted:
            d = self.xy @ np.array([np.cos(theta), np.sin(theta)])
            order = np.argsort(d)
            self.sorted[theta] = d[order], (self.xy @ np.array([-np.sin(theta), np.cos(theta)]))[order]
        d, t = self.sorted[theta]
        drift = abs(slope) * reach
        lo, hi = np.searchsorted(d, [centre - band - drift, centre + band + drift])
        if not slope:
            return np.sort(t[lo:hi])
        tt, dd = t[lo:hi], d[lo:hi]
        return np.sort(tt[np.abs(dd - centre - slope * (tt - at)) <= band])


def lintel_bridges(t0, t1, lintel_t, *, settings):
    """Whether the columns ``lintel_t`` (sorted positions along a line, reaching the ceiling: a door's lintel)
    cover ``min_top_coverage`` of the gap ``t0..t1`` on it."""
    s = settings
    nb = max(int(np.ceil((t1 - t0) / s.coverage_step)), 1)
    inside = lintel_t[np.searchsorted(lintel_t, t0):np.searchsorted(lintel_t, t1)]
    if not len(inside):
        return False
    b = np.minimum(((inside - t0) / (t1 - t0) * nb).astype(np.int64), nb - 1)
    return len(np.unique(b)) >= s.min_top_coverage * nb


def _past_doors(runs, t, lintel_t, s):
    """``runs`` (index arrays in ``t`` order), a short run joined to the long run it continues past a door.

    A run shorter than ``min_face_length`` joins its neighbour longer than that
    when the gap between them is at most ``max_door_gap`` and bridged by
    columns reaching the ceiling on the face's line (the door's lintel).
    """
    span = [(float(t[r].min()), float(t[r].max())) for r in runs]
    long_ = [b - a >= s.min_face_length for a, b in span]
    groups = [[r] for r in runs]
    for i, r in enumerate(runs):
        if long_[i] or span[i][1] - span[i][0] < s.coverage_step:
            continue
        for j in (i - 1, i + 1):
            if not (0 <= j < len(runs)) or not long_[j]:
                continue
            g0, g1 = (span[j][1], span[i][0]) if j < i else (span[i][1], span[j][0])
            if g1 - g0 <= s.max_door_gap and lintel_bridges(g0, g1, lintel_t, settings=s):
                groups[j].append(r)
                groups[i] = []
                break
    return [np.concatenate(g) for g in groups if g]


def _face(cols, rows, k, theta, offset, t0, t1, t, top_t, s):
    """The face of the columns ``rows`` (at ``t`` along it); ``top_t`` are the columns near it reaching the ceiling."""
    step = s.coverage_step
    nb = max(int(np.ceil((t1 - t0) / step)), 1)
    b = np.minimum(((t - t0) / step).astype(np.int64), nb - 1)
    covered = np.zeros(nb, dtype=bool)
    covered[b] = True
    reached = np.zeros(nb, dtype=bool)
    reached[b[cols.reach[rows]]] = True
    top_t = top_t[(top_t >= t0) & (top_t <= t1)]
    reached[np.minimum(((top_t - t0) / step).astype(np.int64), nb - 1)] = True
    return Face(direction=k, angle=float(theta), offset=offset, t0=t0, t1=t1,
                top_share=float(reached.mean()), top=float(np.percentile(cols.top[rows], 90)),
                bottom=float(np.percentile(cols.bottom[rows], 10)), coverage=float(covered.mean()),
                cells=int(len(rows)))
