"""The thresholds of ``scan2bim evaluate``.

They are fixed by the benchmarks the figures are compared with (the ISPRS
indoor modelling benchmark for walls, the CVPR Scan-to-BIM challenge for wall
endpoints), so they are not a section of the user's settings file: change them
only to study how a figure depends on its threshold, and say so when you
publish it.
"""
import dataclasses
import math
from dataclasses import dataclass
from typing import Tuple

from ..errors import ConfigError


@dataclass(frozen=True)
class EvaluateSettings:
    """Thresholds of the evaluation. Lengths are metres, angles degrees.

    >>> EvaluateSettings().endpoint_radii
    (0.05, 0.1, 0.2)
    >>> try:
    ...     EvaluateSettings(opening_distance=-1.0)
    ... except ConfigError as exc:
    ...     print(exc)
    evaluate setting opening_distance is -1.0; it must be a positive number
    """

    #: The wall buffer is half the true wall's thickness plus this (ISPRS: 10 cm).
    buffer_extra: float = 0.10
    #: Two walls have a similar direction if their centre-lines differ by at most this angle.
    angle_tolerance: float = 10.0
    #: A predicted wall matches a true wall only if at least this length of it lies in the true wall's buffer.
    min_wall_overlap: float = 0.10
    #: Radii at which wall endpoints count as found (CVPR Scan-to-BIM challenge: 5, 10, 20 cm).
    endpoint_radii: Tuple[float, ...] = (0.05, 0.10, 0.20)
    #: A predicted opening matches a true one of the same kind within this plan distance.
    opening_distance: float = 0.35
    #: An unseen edge's true position may lie this far beyond either end of its reach and still be within it
    #: (half the openings' 0.10 m cell).
    reach_tolerance: float = 0.05
    #: Two levels match if their floors (scan z) differ by at most this.
    level_tolerance: float = 0.5
    #: Two rooms match if their floor polygons overlap with at least this IoU.
    room_min_iou: float = 0.5

    def __post_init__(self):
        for f in dataclasses.fields(self):
            value = getattr(self, f.name)
            values = value if isinstance(value, tuple) else (value,)
            if not values or any(isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v)
                                 or v <= 0 for v in values):
                raise ConfigError("evaluate setting %s is %r; it must be a positive number%s" % (
                    f.name, value, "s" if isinstance(value, tuple) else ""))
        if self.room_min_iou > 1:
            raise ConfigError("evaluate setting room_min_iou is %r; an IoU is at most 1" % self.room_min_iou)
