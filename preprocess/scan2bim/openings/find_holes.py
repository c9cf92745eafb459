"""Holes in a wall's faces: where neither face shows the wall.

The wall's two faces are rasterised in (``u``, ``v``) cells: a cell is solid
when either face has points there (small gaps of sparse scanning closed).
Holes are the cells that are not solid. A hole through which rays passed
(:mod:`.trace_rays`) is an opening; any other hole is a shadow (furniture in
front of the wall) and is not returned (closed doors, which let no rays
through, are found by :mod:`.find_closed_doors`). A hole
grows from its rays only into cells that were visible: cells in the shadow of
a point in front of the wall (and without rays) stop it, so a shadow beside a
window does not join it. This is
the paper's "faces of unusually large perimeter" test, done on an occupancy
raster of the wall face and made robust by the rays.

>>> import numpy as np
>>> from scan2bim.handoff.model import Wall
>>> from scan2bim.openings.project_to_wall import WallPoints, wall_frame
>>> from scan2bim.openings.settings import OpeningSettings
>>> from scan2bim.openings.trace_rays import WallRays
>>> frame = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (4.0, 0.0), 0.2, 2.5), floor=0.0)
>>> u, v = np.meshgrid(np.arange(0.01, 4.0, 0.02), np.arange(0.01, 2.5, 0.02))
>>> wall = ~((u > 1.0) & (u < 2.0) & (v > 1.0) & (v < 2.0))
>>> near = WallPoints(u[wall], np.full(wall.sum(), 0.1), v[wall], np.zeros(wall.sum(), int))
>>> none = np.zeros(0)
>>> rays = WallRays(np.repeat(np.linspace(1.1, 1.9, 5), 10), np.tile(np.linspace(1.1, 1.9, 10), 5), none, none)
>>> [(h.kind, round(h.u0, 2), round(h.u1, 2), h.rays) for h in find_holes(near, rays, frame,
...                                                                       settings=OpeningSettings())]
[('through', 1.0, 2.0, 50)]
>>> find_holes(near, WallRays(none, none, none, none), frame, settings=OpeningSettings())
()
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage

THROUGH = "through"
RECESS = "recess"


@dataclass(frozen=True)
class Hole:
    """A candidate opening on a wall: its rectangle in wall coordinates (m) and the evidence.

    ``kind`` is ``through`` (rays passed) or ``recess`` (a recessed plane fills
    it: a closed door leaf, from :mod:`.find_closed_doors`). ``rays`` counts the rays through it, ``share`` the
    share of its cells with rays or recessed points.
    """

    kind: str
    u0: float
    u1: float
    v0: float
    v1: float
    rays: int
    share: float
    seed: tuple = None      #: (u0, u1, v0, v1) of the cells rays passed through; the whole hole for recesses
    entries: int = 0        #: rays that entered it through the near face and ended inside the wall's thickness
    #: (u0, u1, v0, v1) of its cells rays passed through or nothing hid (not those it took in from a shadow to
    #: join rays nearby): how far it is known to reach where no face shows its edge
    visible: tuple = None
    #: (u0, u1, v0, v1) where the wall's faces resume beyond ``visible`` (median over its middle rows and
    #: columns): how far it could reach where no face shows its edge
    bound: tuple = None
    #: a recess's jambs (``"u0"``, ``"u1"``) a shadow hid from every side that saw it: it may reach up to ``bound``
    unseen: tuple = ()

    def search(self):
        """The rectangle inside which the opening's edges are looked for: the seed, or the hole."""
        return self.seed if self.seed is not None else (self.u0, self.u1, self.v0, self.v1)


def face_masks(near, frame, *, settings):
    """Boolean masks of ``near``'s points on the left face, on the right face, and inside the thickness."""
    return _on_faces(near, frame, settings) + (inside_thickness(near.n, frame, settings=settings),)


def _on_faces(near, frame, settings):
    """Boolean masks of ``near``'s points on the left face and on the right face."""
    depth_left = near.n - frame.half
    depth_right = -near.n - frame.half
    on = lambda d: (d >= -settings.face_inside) & (d <= settings.face_outside)  # noqa: E731
    return on(depth_left), on(depth_right)


def inside_thickness(n, frame, *, settings):
    """Whether each offset ``n`` (from the centre-line) lies inside the wall's thickness, ``reveal_margin``
    behind both faces."""
    return np.abs(n) < frame.half - settings.reveal_margin


def on_either_face(near, frame, *, settings):
    """Whether each of ``near``'s points lies on either face (:func:`face_masks`)."""
    left, right = _on_faces(near, frame, settings)
    return left | right


def face_points(near, frame, *, settings, mask=None):
    """``(u, v)`` of ``near``'s points on either face (:func:`face_masks`; ``mask``: :func:`on_either_face`, if
    already taken), to share among a wall's searches."""
    faces = on_either_face(near, frame, settings=settings) if mask is None else mask
    return near.u[faces], near.v[faces]


def _cell_keys(u, v, shape, cell):
    """The flat index of each (u, v) point's cell in a raster of ``shape`` (``cell`` metres; points beyond its
    edges in its edge cells)."""
    i = np.clip((u / cell).astype(np.int64), 0, shape[0] - 1)
    j = np.clip((v / cell).astype(np.int64), 0, shape[1] - 1)
    return i * shape[1] + j


def cell_counts(u, v, shape, cell):
    """The point counts of the (u, v) cells of a raster of ``shape`` (:func:`_cell_keys`)."""
    return np.bincount(_cell_keys(u, v, shape, cell), minlength=shape[0] * shape[1]).reshape(shape)


def _block_counts(counts, block):
    """``counts`` summed over square blocks of ``block`` cells (the last ones padded with zeros)."""
    nb = (-(-counts.shape[0] // block), -(-counts.shape[1] // block))
    padded = np.zeros((nb[0] * block, nb[1] * block), dtype=np.int64)
    padded[:counts.shape[0], :counts.shape[1]] = counts
    return padded.reshape(nb[0], block, nb[1], block).sum(axis=(1, 3))


def _close(mask, cells):
    """``mask`` closed by a square of ``2 cells + 1`` (``cells`` 3x3 steps), its edges carried on beyond it.

    A square's dilation and erosion are separable running maxima and minima: the same as ``cells``
    iterations of a 3x3 closing, at a cost that does not grow with ``cells``.
    """
    if cells <= 0:
        return mask
    padded = np.pad(mask, cells + 1, mode="edge").view(np.uint8)
    size = 2 * cells + 1
    grown = ndimage.maximum_filter(padded, size=size, mode="constant", cval=0)
    closed = ndimage.minimum_filter(grown, size=size, mode="constant", cval=0).view(bool)
    return closed[cells + 1:-cells - 1, cells + 1:-cells - 1]


def _grow(mask, cells):
    """``mask`` dilated by a square of ``2 cells + 1`` (``cells`` 3x3 steps, nothing beyond the raster)."""
    return ndimage.maximum_filter(mask.view(np.uint8), size=2 * cells + 1, mode="constant", cval=0).view(bool)


def _open(mask, cells):
    """``mask`` opened by a square of ``2 cells + 1`` (patches narrower than that go)."""
    if cells <= 0:
        return mask
    size = 2 * cells + 1
    shrunk = ndimage.minimum_filter(mask.view(np.uint8), size=size, mode="constant", cval=0)
    return ndimage.maximum_filter(shrunk, size=size, mode="constant", cval=0).view(bool)


def _enclosed(mask):
    """The cells off ``mask`` that ``mask`` surrounds (not connected to the raster's border)."""
    labels, count = ndimage.label(~mask)
    enclosed = np.ones(count + 1, dtype=bool)     # by label: 0 is the mask itself, and the border's are open
    enclosed[0] = False
    for edge in (labels[0], labels[-1], labels[:, 0], labels[:, -1]):
        enclosed[edge] = False
    return enclosed[labels]


def _close_sparse(solid, counts, settings):
    """``solid`` closed as far as the face's point spacing asks: ``closing_cells``, more where it was scanned sparsely.

    A face seen from far away (or at a slant) has its points farther apart than
    a cell, and the gaps between them are not holes. The spacing is estimated
    per square block of ``spacing_block`` metres from its point count
    (``block / sqrt(count)``); a block whose points are ``k`` cells apart is
    closed ``ceil(k / 2)`` times, at least ``closing_cells`` and at most
    ``max_closing`` metres' worth of cells (a real opening is wider).
    """
    cell = settings.cell
    block = max(1, int(round(settings.spacing_block / cell)))
    top = max(settings.closing_cells, int(math.ceil(settings.max_closing / cell)))
    n = _block_counts(counts, block)
    with np.errstate(divide="ignore"):
        k = block / np.sqrt(n)
    times = np.where(n > 0, np.clip(np.ceil(k / 2.0), settings.closing_cells, top), settings.closing_cells)
    times = np.repeat(np.repeat(times.astype(np.int64), block, axis=0), block, axis=1)[:solid.shape[0], :solid.shape[1]]
    out = _close(solid, settings.closing_cells)
    for r in np.unique(times[times > settings.closing_cells]):
        out |= _close(solid, int(r)) & (times == r)
    return out


def _niche(near, frame, through, shape, settings):
    """Cells of a niche: a patch of points inside the wall's thickness, above the floor, that no ray passed.

    A recessed panel or a niche (a plane some centimetres behind the face) hides the face as an opening
    does, but it is wall: its cells (whose points lie within a face's band in depth: a plane parallel to
    the wall), in patches at least ``min_niche`` wide and high, are not holes, and an opening beside it
    does not grow into it. Reveals (spread across the thickness), sills and a doorway's floor are narrower
    strips (or lie on the floor) and stay open.
    """
    size = int(math.ceil((settings.min_niche / settings.cell - 1.0) / 2.0))      # 2 size + 1 cells: min_niche
    if size <= 0:
        return np.zeros(shape, dtype=bool)
    inner = inside_thickness(near.n, frame, settings=settings) & (near.v > settings.door_max_sill)
    n = near.n[inner]
    k = _cell_keys(near.u[inner], near.v[inner], shape, settings.cell)
    low, high = np.full(shape[0] * shape[1], np.inf), np.full(shape[0] * shape[1], -np.inf)
    np.minimum.at(low, k, n)
    np.maximum.at(high, k, n)
    # a plane parallel to the wall: each cell's points within a face's band in depth (a reveal seen at a slant
    # spreads across the thickness)
    plane = ((high >= low) & (high - low <= settings.face_inside + settings.face_outside)).reshape(shape)
    return _open(_close(plane, settings.closing_cells) & (through == 0), size)


def _seen_through(views, shape, settings):
    """Cells where a station's rays toward the wall returned nothing: it looked through an opening there.

    Each of ``views`` (one station's rays at the wall, :class:`~.trace_rays.WallRays`) is rasterised and
    closed as its median spacing asks (see :func:`_close_sparse`); the cells it leaves empty where its
    rays surround them, in patches at least ``2 max_closing`` wide (not the gaps of sparse scanning), are
    open: its rays went out into nothing (the sky through a window). A station whose rays lie farther
    apart than that on the wall says nothing.
    """
    cell = settings.cell
    out = np.zeros(shape, dtype=bool)
    size = max(1, int(math.ceil(settings.max_closing / cell)))
    block = max(1, int(round(settings.spacing_block / cell)))
    for u, v in views:
        inside = (u >= 0) & (u <= shape[0] * cell) & (v >= 0) & (v <= shape[1] * cell)
        counts = cell_counts(u[inside], v[inside], shape, cell)
        n = _block_counts(counts, block)
        if not (n > 0).any():
            continue
        spacing = float(np.median(block / np.sqrt(n[n > 0])))       # in cells
        if spacing * cell > 2.0 * settings.max_closing:
            continue
        looked = _close(counts > 0, max(settings.closing_cells, int(math.ceil(spacing / 2.0))))
        # only gaps its rays surround: beyond the scanner's range (or its view) nothing returns either
        out |= _open(_enclosed(looked), size)
    return out


def _rect(sl, cell):
    return sl[0].start * cell, sl[0].stop * cell, sl[1].start * cell, sl[1].stop * cell


def _free_above(open_cells, sl):
    """The row where the free cells above a hole's middle columns end (median over the columns).

    Rays through the top of a window often return nothing (the sky), so the
    hole is followed up to where the wall's face resumes.
    """
    lo, hi = sl[0].start, sl[0].stop
    quarter = (hi - lo) // 4
    cols = open_cells[lo + quarter:hi - quarter, sl[1].stop:]
    if cols.shape[0] == 0 or cols.shape[1] == 0:
        return sl[1].stop
    run = np.cumprod(cols, axis=1).sum(axis=1)
    return sl[1].stop + float(np.median(run))


def _run(strip):
    """The median over ``strip``'s rows of how many ``True`` cells each begins with."""
    if strip.shape[0] == 0 or strip.shape[1] == 0:
        return 0
    return float(np.median(np.cumprod(strip, axis=1).sum(axis=1)))


def _bound(free, visible, cell):
    """Where the faces resume beyond the cells ``visible`` (u0, u1, v0, v1 in m): the cells ``free`` (by u, v:
    no face there) run on from its edges, along the wall in its middle rows and up and down in its middle
    columns (the median over them, as the edge rows are the likeliest hidden); in m."""
    i0, i1, j0, j1 = (int(round(x / cell)) for x in visible)
    j1 = min(j1, free.shape[1])
    qi, qj = (i1 - i0) // 4, (j1 - j0) // 4
    rows = free[:, j0 + qj:j1 - qj]             # (u, v) in the middle rows
    cols = free[i0 + qi:i1 - qi, :]             # (u, v) in the middle columns
    return ((i0 - _run(rows[:i0][::-1].T)) * cell, (i1 + _run(rows[i1:].T)) * cell,
            (j0 - _run(cols[:, :j0][:, ::-1])) * cell, (j1 + _run(cols[:, j1:])) * cell)


@dataclass(frozen=True)
class FaceRasters:
    """One wall's face cells (``cell`` m, u by v), shared by :func:`find_holes` and
    :func:`~.find_hidden_faces.find_hidden_faces`: points on either face (``solid``, sparse gaps
    closed), rays through the wall's plane (``through``), rays into its thickness (``entries``),
    cells in a shadow without rays (``hidden``) and a niche's cells (``niche``)."""

    cell: float
    solid: np.ndarray
    through: np.ndarray
    entries: np.ndarray
    hidden: np.ndarray
    niche: np.ndarray

    @property
    def open_cells(self):
        """Cells no face shows, outside niches: where a hole may be."""
        return ~self.solid & ~self.niche

    @property
    def unseen(self):
        """Open cells in a shadow without rays: wall face no station saw."""
        return self.open_cells & self.hidden


def _wall_counts(u, v, frame, shape, cell):
    """The counts of the (u, v) points on ``frame``'s wall (within its length and height) per cell."""
    inside = (u >= 0) & (u <= frame.length) & (v >= 0) & (v <= frame.height)
    return cell_counts(u[inside], v[inside], shape, cell)


def face_rasters(near, rays, frame, *, settings, faces=None):
    """The :class:`FaceRasters` of ``frame``'s wall from its points ``near`` and ``rays``
    (``faces``: :func:`face_points` of ``near``, if already computed)."""
    cell = settings.cell
    shape = (max(1, int(math.ceil(frame.length / cell))), max(1, int(math.ceil(frame.height / cell))))
    fu, fv = face_points(near, frame, settings=settings) if faces is None else faces
    counts = cell_counts(fu, fv, shape, cell)
    solid = _close_sparse(counts > 0, counts, settings)
    through = _wall_counts(rays.u, rays.v, frame, shape, cell)
    entries = _wall_counts(rays.entry_u, rays.entry_v, frame, shape, cell)
    shadows = _wall_counts(rays.shadow_u, rays.shadow_v, frame, shape, cell)
    hidden = _close_sparse(shadows > 0, shadows, settings) & (through == 0) & (entries == 0)
    return FaceRasters(cell, solid, through, entries, hidden, _niche(near, frame, through, shape, settings))


def find_holes(near, rays, frame, *, settings, faces=None, rasters=None):
    """The candidate openings of one wall: a tuple of :class:`Hole`, ordered along the wall.

    Parameters
    ----------
    near : WallPoints
        The points near the wall (:func:`~.project_to_wall.project_to_wall`).
    rays : WallRays
        Where rays passed through the wall's plane, and the shadows in front of it
        (:func:`~.trace_rays.trace_rays`).
    frame : WallFrame
    faces : (u, v) arrays, optional
        :func:`face_points` of ``near``, if already computed.
    rasters : FaceRasters, optional
        :func:`face_rasters` of the wall, if already computed.

    A wall without points gives no holes.
    """
    if len(near.u) == 0:
        return ()
    r = face_rasters(near, rays, frame, settings=settings, faces=faces) if rasters is None else rasters
    cell, shape = settings.cell, r.solid.shape
    through, entries, niche, open_cells = r.through, r.entries.copy(), r.niche, r.open_cells
    hidden = r.hidden.copy()
    holes = []
    grow = int(math.ceil(settings.seed_gap / cell))
    if niche.any():
        entries[_grow(niche, grow)] = 0         # a niche's own points, where they thin out at its edges
    seeds = ((through > 0) | (entries > 0)) & open_cells
    if grow > 0 and seeds.any():
        seeds = _grow(seeds, grow) & open_cells
    reach = int(math.ceil(settings.hole_reach / cell))
    if reach > 0 and seeds.any():
        # hidden from every station that looked: a station's rays that went out through a cell and returned
        # nothing saw it open, whatever hid it from the others (asked only where a hole could grow into it)
        if rays.views and (r.unseen & _grow(seeds, reach)).any():
            hidden &= ~_seen_through(rays.views, shape, settings)
        seeds = ndimage.binary_dilation(seeds, iterations=reach, mask=open_cells & ~hidden)
    labels, count = ndimage.label(seeds)
    for k, sl in enumerate(ndimage.find_objects(labels), start=1):
        here = labels[sl] == k
        n_rays = int(through[sl][here].sum())
        n_entries = int(entries[sl][here].sum())
        hit = ((through[sl] > 0) | (entries[sl] > 0)) & here
        share = float(hit.sum()) / float(here.sum())
        if n_rays + n_entries >= settings.min_through_rays and share >= settings.min_through_share:
            i, j = np.nonzero(hit)
            seed = ((sl[0].start + i.min()) * cell, (sl[0].start + i.max() + 1) * cell,
                    (sl[1].start + j.min()) * cell, (sl[1].start + j.max() + 1) * cell)
            u0, u1, v0, v1 = _rect(sl, cell)
            v1 = max(v1, _free_above(open_cells, sl) * cell)
            i, j = np.nonzero(here & (hit | ~hidden[sl]))
            visible = ((sl[0].start + i.min()) * cell, (sl[0].start + i.max() + 1) * cell,
                       (sl[1].start + j.min()) * cell, max(v1, (sl[1].start + j.max() + 1) * cell))
            holes.append(Hole(THROUGH, u0, u1, v0, v1, n_rays, share, seed, n_entries, visible,
                              _bound(open_cells, visible, cell)))
    return tuple(sorted(holes, key=lambda h: h.u0))
