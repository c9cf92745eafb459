"""Read one or more point-cloud files as one building: :func:`read_clouds`.

The format is chosen by the file extension. Coordinates are converted to
metres and rotated z-up as the settings say, a rounded origin common to all
files is subtracted (float64 throughout), non-finite points are dropped and
counted, and the points are downsampled to one centroid per occupied voxel and
station chunk by chunk, so that the memory is bounded by the occupied voxels,
not by the size of the input. The result is checked (empty, units, up axis).
"""
import logging
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

import numpy as np

from ..errors import InputFileError, UnknownFormatError
from ..handoff.model import Source
from .check_cloud import check_cloud
from .file_digest import file_sha256
from .read_settings import UNIT_SCALES, ReadSettings
from .reduce_voxels import VoxelSums

log = logging.getLogger(__name__)
log.addHandler(logging.NullHandler())

#: Reader module and function by file extension.
FORMATS = {
    ".e57": ("read_e57", "open_e57"),
    ".las": ("read_las", "open_las"),
    ".laz": ("read_las", "open_las"),
    ".ply": ("read_ply_pcd", "open_ply_pcd"),
    ".pcd": ("read_ply_pcd", "open_ply_pcd"),
    ".xyz": ("read_text", "open_text"),
    ".pts": ("read_text", "open_text"),
    ".txt": ("read_text", "open_text"),
}

#: Rotation taking each named file axis to +z (proper rotations, determinant +1).
UP_ROTATIONS = {
    "z": ((1, 0, 0), (0, 1, 0), (0, 0, 1)),
    "-z": ((1, 0, 0), (0, -1, 0), (0, 0, -1)),
    "y": ((1, 0, 0), (0, 0, -1), (0, 1, 0)),
    "-y": ((1, 0, 0), (0, 0, 1), (0, -1, 0)),
    "x": ((0, 0, -1), (0, 1, 0), (1, 0, 0)),
    "-x": ((0, 0, 1), (0, 1, 0), (-1, 0, 0)),
}

@dataclass(frozen=True)
class Cloud:
    """A building's points in local metres, z up, with where they came from."""

    points: np.ndarray             # (N, 3) float64, local metres (scan coordinates minus origin), z up
    origin: tuple                  # (x, y, z): the rounded origin that was subtracted
    station: Optional[np.ndarray]  # (N,) station index per point (uint8 up to 256 stations), or None when none
    sensors: Optional[np.ndarray]  # (S, 3) float64 local sensor positions by station (NaN where unknown)
    sources: tuple                 # one scan2bim.handoff.model.Source per input file
    dropped: int                   # non-finite points dropped
    #: (N,) uint16 how many points read each voxel centroid stands for (at most 65535), or None when all are
    #: kept: where a sensor stood shows in the density of its points, which the voxels even out
    counts: Optional[np.ndarray] = None


def supported_formats():
    """The file extensions :func:`read_clouds` reads, as one string.

    >>> supported_formats()
    '.e57, .las, .laz, .ply, .pcd, .xyz, .pts, .txt'
    """
    return ", ".join(FORMATS)


def open_cloud(path):
    """Open one file with the reader its extension names (an ``OpenedCloud``)."""
    import importlib

    path = Path(path)
    suffix = path.suffix.lower()
    if suffix not in FORMATS:
        raise UnknownFormatError("%s: unknown point-cloud format %r; Scan2BIM reads %s"
                                 % (path, path.suffix or "(no extension)", supported_formats()))
    if not path.is_file():
        raise InputFileError("%s does not exist or is not a file" % path)
    if path.stat().st_size == 0:
        from ..errors import EmptyCloudError
        raise EmptyCloudError("%s is empty (0 bytes); export the scan again" % path)
    module_name, function = FORMATS[suffix]
    module = importlib.import_module("." + module_name, __package__)
    return getattr(module, function)(path)


def _transform(settings):
    return np.asarray(UP_ROTATIONS[settings.up], dtype=np.float64) * UNIT_SCALES[settings.units]


def _transform_bounds(bounds, matrix):
    corners = np.array([[bounds[i, 0], bounds[j, 1], bounds[k, 2]]
                        for i in (0, 1) for j in (0, 1) for k in (0, 1)])
    moved = corners @ matrix.T
    return np.stack([moved.min(axis=0), moved.max(axis=0)])


def _origin(bounds, step):
    centre = (bounds[0] + bounds[1]) / 2.0
    return tuple(float(v) + 0.0 for v in np.floor(centre / step + 0.5) * step)


def _apply(xyz, settings):
    """``xyz`` in metres with the named up axis turned to +z (axis permutations and signs only)."""
    matrix = _transform(settings)
    if np.array_equal(matrix, np.eye(3)):
        return xyz
    out = np.empty_like(xyz)
    for row in range(3):
        column = int(np.flatnonzero(matrix[row])[0])
        np.multiply(xyz[:, column], matrix[row, column], out=out[:, row])
    return out


def read_clouds(paths, *, settings=ReadSettings(), progress=True):
    """Read point-cloud files of one building into one :class:`Cloud`.

    Parameters
    ----------
    paths : path or sequence of paths
        The files; their extension names the format (see :func:`supported_formats`).
    settings : ReadSettings
        Units, up axis, voxel size, chunk size, origin rounding and the checks.
    progress : bool
        Show a progress bar on standard error while reading.

    Returns
    -------
    Cloud
        The points (one centroid per voxel and station unless ``voxel`` is 0),
        the origin subtracted, the station per point and the sensor positions
        (``None`` when no file gives stations), one Source per file and the
        number of non-finite points dropped.

    Raises
    ------
    UnknownFormatError, TruncatedFileError, EmptyCloudError, UnitsError, OrientationError
        With a message naming the file and the fix.
    """
    from concurrent.futures import ThreadPoolExecutor

    from tqdm import tqdm

    if isinstance(paths, (str, Path)):
        paths = [paths]
    paths = [Path(p) for p in paths]
    if not paths:
        raise InputFileError("no point-cloud file given; Scan2BIM reads %s" % supported_formats())
    opened = [open_cloud(p) for p in paths]
    matrix = _transform(settings)
    known = [_transform_bounds(o.bounds, matrix) for o in opened if o.bounds is not None]
    origin = _origin(np.stack([np.min([b[0] for b in known], axis=0), np.max([b[1] for b in known], axis=0)]),
                     settings.origin_round) if known else None
    expected = None
    if origin is not None and len(known) == len(opened):
        expected = np.stack([np.min([b[0] for b in known], axis=0), np.max([b[1] for b in known], axis=0)])
        expected -= np.asarray(origin)
    sums = VoxelSums(settings.voxel, 4 * settings.chunk_points, bounds=expected)
    sources, sensor_rows, stationed, dropped, first_station = [], [], False, 0, 0
    total = sum(max(o.count, 0) for o in opened)
    with tqdm(total=total or None, unit="pt", unit_scale=True, desc="reading", disable=not progress,
              leave=False) as bar, ThreadPoolExecutor(max_workers=1) as hasher:
        digests = [hasher.submit(file_sha256, path) for path in paths]  # hashlib lets the reading go on meanwhile
        for path, cloud, digest in zip(paths, opened, digests):
            read, stations_here = 0, 1
            for xyz, station in cloud.chunks(settings.chunk_points):
                read += len(xyz)
                bar.update(len(xyz))
                if not cloud.finite:
                    good = np.isfinite(xyz[:, 0] + xyz[:, 1] + xyz[:, 2])
                    if not good.all():
                        dropped += int(len(xyz) - good.sum())
                        xyz = xyz[good]
                        station = None if station is None else station[good]
                xyz = _apply(xyz, settings)
                if not len(xyz):
                    continue
                if origin is None:
                    origin = _origin(np.stack([xyz.min(axis=0), xyz.max(axis=0)]), settings.origin_round)
                for axis in range(3):  # column by column: the readers may hand over column-major chunks
                    xyz[:, axis] -= origin[axis]
                if station is None:
                    sums.add(xyz, first_station)
                else:
                    stations_here = max(stations_here, int(station.max()) + 1)
                    sums.add(xyz, station + first_station if first_station else station)
            if cloud.sensors is not None:
                stations_here = max(stations_here, len(cloud.sensors))
                stationed = True
            stationed = stationed or stations_here > 1
            rows = np.full((stations_here, 3), np.nan)
            if cloud.sensors is not None:
                rows[:len(cloud.sensors)] = cloud.sensors @ matrix.T
            sensor_rows.append(rows)
            first_station += stations_here
            sources.append(Source(file=path.name, size=path.stat().st_size, sha256=digest.result(), points=read))
            log.info("read %s: %d points", path, read)
    points, station, counts = sums.result(with_counts=True)
    origin = origin if origin is not None else (0.0, 0.0, 0.0)
    sensors = np.concatenate(sensor_rows) - np.asarray(origin) if sensor_rows else None
    if not stationed or sensors is None:
        station = None
    if sensors is not None and np.isnan(sensors).all():
        sensors = None
    if dropped:
        log.warning("dropped %d non-finite (NaN or infinite) points", dropped)
    result = Cloud(points=points, origin=tuple(origin), station=station, sensors=sensors,
                   sources=tuple(sources), dropped=dropped, counts=counts)
    check_cloud(result, settings=settings, names=[str(p) for p in paths])
    return result
