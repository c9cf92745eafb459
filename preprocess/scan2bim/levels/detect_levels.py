"""Find the storeys of a building from its horizontal surfaces: :func:`detect_levels`.

Normals are estimated on a downsampled cloud; the points whose normal is
near vertical are histogrammed by elevation and the peaks are the candidate
surfaces. A candidate is kept when it covers enough plan area in cells dense
enough (table tops are small, outside ground seen through windows is sparse).
It is a floor when the non-horizontal points crowd the thin layer just above
it and the layer just below is empty (the slab), a ceiling in the reverse
case. Each ceiling is paired with the largest floor at least ``min_clear``
below it and above the previous storey's ceiling, so two storeys with a slab
between them give two storeys. A ceiling with no such floor takes the lowest
smaller or ambiguous surface under it whose own cells lie under the ceiling
and on which the room stands (at most ``max_below_share`` of the points under
the ceiling lie below it) or a known scanner station stands 1-2 m high: a
floor hidden under furniture. The elevations are then refined on the full cloud's
points of each surface (the median elevation in its band and plan cells; a
bounded seeded sample of them on a large cloud).

:func:`parse_levels` reads the ``--levels`` override instead.
"""
import logging
from dataclasses import dataclass, replace

import numpy as np

from ..errors import ConfigError, InsufficientPointsError
from .level_cloud import sample_normals
from .settings import LevelSettings

log = logging.getLogger(__name__)
log.addHandler(logging.NullHandler())


@dataclass(frozen=True)
class Storey:
    """A storey: its name and the local z of its floor and ceiling surfaces."""

    name: str
    floor: float
    ceiling: float

    @property
    def height(self):
        """Clear height, floor to ceiling."""
        return self.ceiling - self.floor


@dataclass(frozen=True)
class _Surface:
    z: float
    area: float
    cells: frozenset
    side: float      # (above - below) / (above + below)
    cell: float      # the plan cell size its cells are counted in
    large: bool = True   # at least min_area_share of the largest ceiling


@dataclass(frozen=True)
class _Sample:
    xyz: np.ndarray          # the downsampled, sampled points
    keys: np.ndarray         # their plan cell keys


def _cells_of(xy, cell):
    return np.floor(xy / cell).astype(np.int64)


def _cell_keys(cells):
    return (cells[:, 0] << 32) ^ (cells[:, 1] & 0xFFFFFFFF)


def _downsample(points, settings):
    """The voxel-downsampled cloud (a bounded seeded sample), its normals' |z| and the plan cell size."""
    xyz, normals, share = sample_normals(points, settings=settings)
    # A sample of a share of the points holds that share of them per cell:
    # cells larger by 1 / sqrt(share) keep the expected counts, so a wider
    # footprint (several buildings) is judged like a single one.
    return xyz, np.abs(normals[:, 2]), settings.cell / np.sqrt(share)


def _peaks(counts, distance):
    """Local maxima of ``counts`` at least ``distance`` bins apart, the highest kept first."""
    from scipy.ndimage import maximum_filter1d

    order = np.argsort(-counts, kind="stable")
    order = order[counts[order] > 0]
    local = counts[order] >= maximum_filter1d(counts, 3, mode="constant")[order]
    kept = []
    taken = np.zeros(len(counts), dtype=bool)
    for i in order[local]:
        if not taken[i]:
            kept.append(i)
            taken[max(0, i - distance + 1):i + distance] = True
    return np.sort(np.asarray(kept, dtype=np.int64))


def _candidates(xyz, vertical_normal, cell, settings):
    """The horizontal surfaces of the downsampled cloud, bottom up."""
    from scipy.ndimage import gaussian_filter1d

    flat = vertical_normal >= np.cos(np.radians(settings.max_tilt))
    if flat.sum() < settings.min_cell_points:
        return []
    z = xyz[flat, 2]
    low, high = z.min() - settings.band, z.max() + settings.band
    edges = np.arange(low, high + settings.bin, settings.bin)
    counts, _ = np.histogram(z, edges)
    smooth = gaussian_filter1d(counts.astype(float), 1.5)
    peaks = _peaks(smooth, max(1, int(round(settings.min_separation / settings.bin))))
    centres = (edges[:-1] + edges[1:]) / 2
    flat_xyz, other = xyz[flat], xyz[~flat]
    flat_keys = _cell_keys(_cells_of(flat_xyz[:, :2], cell))
    other_order = np.argsort(other[:, 2])
    other_z, other_keys = other[other_order, 2], _cell_keys(_cells_of(other[other_order, :2], cell))
    surfaces = []
    for z0 in centres[peaks]:
        near = np.abs(flat_xyz[:, 2] - z0) <= settings.band
        if near.sum() < settings.min_cell_points:
            continue
        z0 = float(np.median(flat_xyz[near, 2]))
        keys, counts = np.unique(flat_keys[near], return_counts=True)
        dense = keys[counts >= settings.min_cell_points]
        area = len(dense) * cell ** 2
        # Only the layers within side_gap + side_depth of z0 matter: a slice of the z-sorted points.
        reach = settings.side_gap + settings.side_depth
        lo, hi = np.searchsorted(other_z, [z0 - reach, z0 + reach])
        dz = other_z[lo:hi] - z0
        inside = np.isin(other_keys[lo:hi], dense)
        above = np.count_nonzero(inside & (dz > settings.side_gap))
        below = np.count_nonzero(inside & (dz < -settings.side_gap))
        side = (above - below) / max(above + below, 1)
        surfaces.append(_Surface(z=z0, area=area, cells=frozenset(dense.tolist()), side=side, cell=cell))
        log.debug("horizontal surface at z=%.3f: %.1f m2, %d above, %d below", z0, area, above, below)
    # Ceilings exist only inside the building, so the largest ceiling sets the
    # scale: outside ground seen through the openings can cover more plan area
    # than the building itself and must not push the real floor out.
    ceilings = [s.area for s in surfaces if s.side < -settings.side_margin]
    largest = max(ceilings or [s.area for s in surfaces], default=0.0)
    share = settings.min_area_share * largest
    return [replace(s, large=s.area >= share) for s in surfaces if s.area >= settings.min_area]


def _overlap(a, b):
    return len(a.cells & b.cells) / max(min(len(a.cells), len(b.cells)), 1)


def _hidden_floor(surface, ceiling, last, sample, sensors, settings):
    """Whether a small or ambiguous ``surface`` is the floor under ``ceiling`` all the same.

    Its own cells must lie mostly under the ceiling (outside ground does not),
    and either the bulk of the ceiling's points between the storey below and
    the ceiling lie above it, or a known station stands 1.2-1.8 m above it.
    """
    if len(surface.cells & ceiling.cells) < settings.min_overlap * len(surface.cells):
        return False
    cells = np.fromiter(ceiling.cells, dtype=np.int64)
    if sensors is not None and len(sensors):
        mine = np.isin(_cell_keys(_cells_of(sensors[:, :2], surface.cell)), cells)
        rise = sensors[mine, 2] - surface.z
        if np.any((rise >= settings.station_low) & (rise <= settings.station_high)):
            return True
    z = sample.xyz[:, 2]
    between = (z > last + settings.band) & (z < ceiling.z - settings.band)
    z = z[between][np.isin(sample.keys[between], cells)]
    below = np.count_nonzero(z < surface.z - settings.band)
    return len(z) > 0 and below <= settings.max_below_share * len(z)


def _pair(surfaces, sample, sensors, settings):
    floors = [s for s in surfaces if s.large and s.side > settings.side_margin]
    ceilings = [s for s in surfaces if s.large and s.side < -settings.side_margin]
    # A floor hidden under furniture may show little of itself (not large) or
    # give an ambiguous side test; it must then prove itself another way.
    unclear = [s for s in surfaces if s not in floors and s not in ceilings]
    pairs, last = [], -np.inf
    for ceiling in sorted(ceilings, key=lambda s: s.z):
        if ceiling.z <= last:
            continue

        def fits(f):
            return (last < f.z <= ceiling.z - settings.min_clear and ceiling.z - f.z <= settings.max_clear
                    and _overlap(f, ceiling) >= settings.min_overlap)

        under = [f for f in floors if fits(f)]
        if not under:
            under = [f for f in unclear if fits(f) and _hidden_floor(f, ceiling, last, sample, sensors, settings)]
            under = sorted(under, key=lambda s: s.z)[:1]        # the lowest: the room stands on it
        if not under:
            continue
        floor = max(under, key=lambda s: (len(s.cells & ceiling.cells), s.area, s.z))
        pairs.append((floor, ceiling))
        last = ceiling.z
    return pairs


def _refine(points, surface, settings):
    """The median elevation of the points in ``surface``'s band and plan cells (at most ``refine_points``)."""
    z0 = surface.z
    cells = np.fromiter(surface.cells, dtype=np.int64)
    z = points[:, 2]
    wide = np.flatnonzero((z >= z0 - 2 * settings.band) & (z <= z0 + 2 * settings.band))
    if len(wide) > settings.refine_points:
        rng = np.random.default_rng(0)
        wide = np.sort(rng.choice(wide, settings.refine_points, replace=False))
    wide = points[wide]
    for _ in range(2):
        chosen = wide[np.abs(wide[:, 2] - z0) <= settings.band]
        chosen = chosen[np.isin(_cell_keys(_cells_of(chosen[:, :2], surface.cell)), cells)]
        if len(chosen):
            z0 = float(np.median(chosen[:, 2]))
    return z0


def detect_levels(points, *, settings=LevelSettings(), source=None, sensors=None):
    """Find the storeys of ``points`` (local metres, z up), bottom up.

    Parameters
    ----------
    points : (N, 3) float64 array
        The building's points.
    settings : LevelSettings
        The thresholds of section ``[levels]``.
    source : str, optional
        The file(s) the points came from, named in the error message.
    sensors : (s, 3) float64, optional
        The scanner stations' positions (local, NaN where unknown); a floor
        hidden under furniture is confirmed by a station standing on it.

    Returns
    -------
    tuple of Storey
        Named "Level 0", "Level 1", ... from the bottom.

    Raises
    ------
    InsufficientPointsError
        When no floor with a ceiling above it is found (for example a scan of
        equipment, a single wall or an empty cloud).

    Examples
    --------
    >>> rng = np.random.default_rng(0)
    >>> def plane(z, n=20000):
    ...     return np.column_stack([rng.uniform(0, 6, n), rng.uniform(0, 5, n), rng.normal(z, 0.003, n)])
    >>> def wall(x, n=20000):
    ...     return np.column_stack([np.full(n, x), rng.uniform(0, 5, n), rng.uniform(0, 2.7, n)])
    >>> room = np.concatenate([plane(0.0), plane(2.7), wall(0.0), wall(6.0)])
    >>> [(s.name, round(s.floor, 2), round(s.ceiling, 2)) for s in detect_levels(room)]
    [('Level 0', 0.0, 2.7)]
    >>> detect_levels(np.zeros((0, 3)))
    Traceback (most recent call last):
    ...
    scan2bim.errors.InsufficientPointsError: no storey found in the cloud: ...
    """
    points = np.asarray(points, dtype=np.float64).reshape(-1, 3)
    where = source or "the cloud"
    hint = ("it needs a floor and a ceiling at least %.1f m above it, each larger than %.0f m². If the scan is "
            "of a building, check --up and --units, or give the levels with --levels FLOOR:HEIGHT,... "
            "(for example --levels 0.0:2.7,3.0:2.8, local z in metres)" % (settings.min_clear, settings.min_area))
    if len(points) < 10:
        raise InsufficientPointsError("no storey found in %s: %d points; %s" % (where, len(points), hint))
    xyz, vertical, cell = _downsample(points, settings)
    surfaces = _candidates(xyz, vertical, cell, settings)
    if sensors is not None:
        sensors = np.asarray(sensors, dtype=np.float64).reshape(-1, 3)
        sensors = sensors[np.isfinite(sensors).all(axis=1)]
    sample = _Sample(xyz=xyz, keys=_cell_keys(_cells_of(xyz[:, :2], cell)))
    pairs = _pair(surfaces, sample, sensors, settings)
    if not pairs:
        found = ", ".join("%s at z=%.2f (%.0f m²)" % (
            "floor" if s.side > settings.side_margin else "ceiling" if s.side < -settings.side_margin
            else "surface", s.z, s.area) for s in surfaces) or "no large horizontal surface"
        raise InsufficientPointsError("no storey found in %s (found %s); %s" % (where, found, hint))
    storeys = []
    for index, (floor, ceiling) in enumerate(pairs):
        storeys.append(Storey(name="Level %d" % index, floor=_refine(points, floor, settings),
                              ceiling=_refine(points, ceiling, settings)))
        log.info("%s: floor z=%.3f, ceiling z=%.3f", storeys[-1].name, storeys[-1].floor, storeys[-1].ceiling)
    return tuple(storeys)


def parse_levels(text):
    """Storeys from the ``--levels`` text ``"FLOOR:HEIGHT,FLOOR:HEIGHT,..."`` (local z, metres).

    >>> parse_levels("0.0:2.7,3.0:2.8")
    (Storey(name='Level 0', floor=0.0, ceiling=2.7), Storey(name='Level 1', floor=3.0, ceiling=5.8))
    >>> parse_levels("0:2.7,2.5:3")
    Traceback (most recent call last):
    ...
    scan2bim.errors.ConfigError: --levels: Level 1 starts at 2.5, below the ceiling of Level 0 at 2.7; ...
    """
    example = "give FLOOR:HEIGHT pairs bottom up, separated by commas, e.g. --levels 0.0:2.7,3.0:2.8"
    items = [item.strip() for item in str(text).split(",") if item.strip()]
    if not items:
        raise ConfigError("--levels is empty; %s" % example)
    storeys = []
    for index, item in enumerate(items):
        parts = item.split(":")
        try:
            floor, height = (float(p) for p in parts)
        except ValueError:
            raise ConfigError("--levels: %r is not FLOOR:HEIGHT; %s" % (item, example)) from None
        if not (np.isfinite(floor) and np.isfinite(height)) or height <= 0:
            raise ConfigError("--levels: %r needs a finite floor and a positive clear height; %s"
                              % (item, example))
        if storeys and floor < storeys[-1].ceiling:
            raise ConfigError("--levels: Level %d starts at %g, below the ceiling of Level %d at %g; %s"
                              % (index, floor, index - 1, storeys[-1].ceiling, example))
        storeys.append(Storey(name="Level %d" % index, floor=floor, ceiling=round(floor + height, 9)))
    return tuple(storeys)
