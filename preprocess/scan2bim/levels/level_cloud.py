"""Level a tilted scan: turn the cloud so that its floors and ceilings are horizontal.

A scanner that was not levelled on its tripod, or a hand-held or tilting-head
scan, gives floors that rise across the room: one degree is 9 cm over 5 m,
enough to push a wall's top out of the band under the ceiling and to spread a
floor over several elevations. The up direction is measured on the cloud: the
median normal of the points on near-horizontal surfaces (floors, ceilings,
table tops), refined in narrowing cones. The rotation is applied about the
local origin and recorded in the manifest, so that the hand-off maps back onto
the scan.
"""
import logging
from dataclasses import dataclass, replace

import numpy as np

from .settings import LevelSettings

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Levelling:
    """The rotation that levels a cloud (local = rotation @ unlevelled local) and the tilt it removed."""

    rotation: np.ndarray      #: (3, 3) float64
    tilt: float               #: degrees between the measured up direction and +z

    @property
    def applied(self):
        """Whether the rotation is not the identity."""
        return bool(self.tilt > 0.0)


def sample_normals(points, *, settings=LevelSettings()):
    """A bounded, seeded, voxel-downsampled sample of ``points``, its unit normals, and the share it keeps.

    The share is that of the voxel-downsampled points kept by the cut to
    ``max_points`` (1 when none were cut).

    >>> rng = np.random.default_rng(0)
    >>> xyz, normals, share = sample_normals(np.c_[rng.uniform(0, 4, 5000), rng.uniform(0, 4, 5000), np.zeros(5000)])
    >>> bool(np.all(np.abs(normals[:, 2]) > 0.99))
    True
    """
    import open3d as o3d

    rng = np.random.default_rng(0)
    limit = settings.presample * settings.max_points
    if len(points) > limit:
        points = points[rng.random(len(points)) < limit / len(points)]
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.ascontiguousarray(points, dtype=np.float64)))
    cloud = cloud.voxel_down_sample(settings.voxel)
    share = 1.0
    if len(cloud.points) > settings.max_points:
        share = settings.max_points / len(cloud.points)
        keep = np.sort(rng.choice(len(cloud.points), settings.max_points, replace=False))
        cloud = cloud.select_by_index(keep)
    cloud.estimate_normals(o3d.geometry.KDTreeSearchParamKNN(settings.neighbours))
    return np.asarray(cloud.points), np.asarray(cloud.normals), share


def _rotation_onto_z(up):
    """The rotation turning the unit vector ``up`` onto +z about the horizontal axis ``up × z``."""
    from scipy.spatial.transform import Rotation

    axis = np.cross(up, [0.0, 0.0, 1.0])
    s = np.linalg.norm(axis)
    if s == 0:
        return np.eye(3)
    angle = np.arctan2(s, up[2])
    return Rotation.from_rotvec(axis / s * angle).as_matrix()


def measure_tilt(points, *, settings=LevelSettings()):
    """The :class:`Levelling` of ``points`` (local, roughly z up): identity when the tilt is negligible.

    Below ``min_level_tilt`` degrees the cloud is taken as level (simulated
    and levelled scans stay bit-identical); above ``max_level_tilt`` it is not
    a tilted scan but a wrongly oriented one, which the reader's ``--up``
    check deals with, so it is left alone too.

    >>> rng = np.random.default_rng(0)
    >>> floor = np.c_[rng.uniform(0, 5, 20000), rng.uniform(0, 5, 20000), np.zeros(20000)]
    >>> turn = _rotation_onto_z(np.array([np.sin(np.radians(1.5)), 0.0, np.cos(np.radians(1.5))])).T
    >>> lev = measure_tilt(floor @ turn.T)
    >>> round(lev.tilt, 2), bool(np.allclose(lev.rotation @ turn, np.eye(3), atol=1e-4))
    (1.5, True)
    >>> measure_tilt(floor).applied
    False
    """
    s = settings
    identity = Levelling(np.eye(3), 0.0)
    if not s.level_scan or len(points) < s.neighbours:
        return identity
    limit = s.presample * s.level_points
    if len(points) > limit:      # every k-th point: no random draw over 100 M points, and enough for a median
        points = points[::int(np.ceil(len(points) / limit))]
    _, normals, _ = sample_normals(points, settings=replace(s, max_points=s.level_points))
    normals = normals * np.where(normals[:, 2:3] < 0, -1.0, 1.0)
    up = np.array([0.0, 0.0, 1.0])
    for cone in (s.max_tilt, s.level_cone):
        near = normals @ up >= np.cos(np.radians(cone))
        if np.count_nonzero(near) < s.neighbours:
            return identity
        up = np.median(normals[near], axis=0)
        up /= np.linalg.norm(up)
    tilt = float(np.degrees(np.arccos(np.clip(up[2], -1.0, 1.0))))
    if tilt < s.min_level_tilt or tilt > s.max_level_tilt:
        if tilt > s.max_level_tilt:
            log.warning("the floors lean %.1f degrees: more than max_level_tilt, left as they are", tilt)
        return identity
    return Levelling(_rotation_onto_z(up), tilt)


def level_cloud(points, levelling, *, chunk=4_000_000):
    """Rotate ``points`` (``(N, 3)`` float64, local) in place by ``levelling``, ``chunk`` rows at a time.

    >>> pts = np.array([[1.0, 0.0, 0.0]])
    >>> lev = Levelling(np.array([[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]), 90.0)
    >>> level_cloud(pts, lev).tolist()
    [[0.0, 1.0, 0.0]]
    """
    if not levelling.applied:
        return points
    r = levelling.rotation.T
    for start in range(0, len(points), chunk):
        block = points[start:start + chunk]
        block[:] = block @ r
    return points
