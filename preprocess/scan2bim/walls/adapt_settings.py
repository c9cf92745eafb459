"""Adapt the wall settings to a sparse scan: coarser cells and wider bands where points are far apart.

The defaults suit a terrestrial scan reduced to about a centimetre between
points. A sparser scan (a few centimetres between points, as in many
hand-held or low-resolution scans) leaves gaps in the voxel columns, so the
plan cells, bands, gaps and the direction separation are scaled by how much
sparser it is than ``reference_spacing``.
"""
from dataclasses import replace

import numpy as np
from scipy.spatial import cKDTree

from .settings import WallSettings


def point_spacing(points, *, sample=20000, seed=0):
    """Median distance from a point to its nearest neighbour, on a seeded sample; ``nan`` for < 2 points.

    >>> g = np.stack(np.meshgrid(np.arange(10) * 0.02, np.arange(10) * 0.02, [0.0]), -1).reshape(-1, 3)
    >>> round(point_spacing(g), 3)
    0.02
    >>> point_spacing(np.zeros((1, 3)))
    nan
    """
    points = np.asarray(points, dtype=float).reshape(-1, 3)
    if len(points) < 2:
        return float("nan")
    rng = np.random.default_rng(seed)
    probe = points[rng.choice(len(points), min(sample, len(points)), replace=False)]
    d, _ = cKDTree(points).query(probe, k=2, workers=-1)
    return float(np.median(d[:, 1]))


def spacing_factor(settings, spacing):
    """How much sparser than ``settings.reference_spacing`` a scan whose points lie ``spacing`` apart is (at
    most ``max_adapt_scale``), or ``None`` when its settings stay as they are: adapting is off, the spacing is
    unknown, or the scan is dense enough. ``settings`` is any stage's with those three fields (the walls',
    the openings').

    >>> [spacing_factor(WallSettings(), d) for d in (0.03, 0.5, 0.01, float("nan"))]
    [2.0, 4.0, None, None]
    """
    s = settings
    if not s.adapt_to_spacing or not np.isfinite(spacing) or spacing <= s.reference_spacing:
        return None
    return min(spacing / s.reference_spacing, s.max_adapt_scale)


def adapt_settings(settings, spacing):
    """``settings`` scaled for a scan whose points lie ``spacing`` apart (unchanged when dense enough).

    The plan cells, bands and gaps grow with the spacing ratio ``f``. The plan
    normals of a sparse scan are noisier, so the direction tolerance grows with
    ``f`` and the separation of dominant directions with ``f²`` (one noisy wall
    must not split into near-duplicate directions); the floor and ceiling
    bands grow with ``f`` too (a sparse scan is often a hand-held one, not
    quite level). The tops of a sparse scan's walls lean out of their cells
    and its pieces of one wall lie further apart, so ``top_search`` and
    ``merge_offset`` grow with ``f²``; it sees less of its corners
    (``exterior_extension`` grows with ``f``), and its far walls are taken from
    the footprint's edge (``edge_faces``). Its faces keep their direction's angle
    (``face_tilt`` 0): their bands, ``f`` times wider, take in a wall a degree off,
    and a slope fitted through their few cells would follow furniture as well.

    >>> s = adapt_settings(WallSettings(), 0.036)
    >>> round(s.voxel_size, 3), s.min_column_bins, round(s.direction_separation, 1)
    (0.048, 2, 10.4)
    >>> round(s.direction_tolerance, 1), round(s.surface_band, 3)
    (19.2, 0.192)
    >>> adapt_settings(WallSettings(), 0.01) == WallSettings()
    True
    """
    s = settings
    f = spacing_factor(s, spacing)
    if f is None:
        return s
    return replace(
        s, voxel_size=s.voxel_size * f, normal_radius=s.normal_radius * f, face_band=s.face_band * f,
        max_face_gap=s.max_face_gap * f, top_band=s.top_band * f, top_search=s.top_search * f * f,
        merge_offset=s.merge_offset * f * f, exterior_extension=s.exterior_extension * f,
        edge_faces="always" if s.edge_faces == "sparse" else s.edge_faces, reveal_gap=s.reveal_gap * f,
        reveal_tail_depth=s.reveal_tail_depth * f,
        isolation_radius=s.isolation_radius * f,
        direction_separation=max(min(s.direction_separation * f * f, s.max_adapt_separation), s.direction_separation),
        direction_tolerance=max(min(s.direction_tolerance * f, s.max_adapt_tolerance), s.direction_tolerance),
        surface_band=s.surface_band * f, min_column_bins=max(2, int(round(s.min_column_bins / f))),
        free_cell=s.free_cell * f ** 0.5, face_tilt=0.0)
