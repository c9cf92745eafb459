"""A wall while it is being built: a centre-line along one of the storey's directions."""
from dataclasses import dataclass, replace

import numpy as np


class PlanLine:
    """Directions of a line in plan given by ``angle`` (of its normal), ``offset`` and ``t0``/``t1`` along it.

    Shared by the faces and the walls being built, which both live in this frame:
    a point is ``offset * normal + t * along``. Both also carry how their faces' own line turns off the
    direction (``slope``, about ``slope_at``).
    """

    @property
    def normal(self):
        return np.array([np.cos(self.angle), np.sin(self.angle)])

    @property
    def along(self):
        return np.array([-np.sin(self.angle), np.cos(self.angle)])

    @property
    def length(self):
        return self.t1 - self.t0

    def offset_at(self, t, offset=None):
        """The offset (``offset``, else the line's own) carried to ``t`` along the faces' own line, which turns
        ``slope`` off the direction about ``slope_at``.

        >>> WallLine(0, 0.0, 1.0, 0.0, 2.0, 0.1, slope=0.01, slope_at=1.0).offset_at(3.0)
        1.02
        """
        return (self.offset if offset is None else offset) + self.slope * (t - self.slope_at)


@dataclass(frozen=True)
class WallLine(PlanLine):
    """A straight wall: the segment ``t0..t1`` of the line ``x·n = offset``, with ``n = (cos angle, sin angle)``.

    ``u = (-sin angle, cos angle)`` runs along the wall; the centre-line runs
    from ``point(t0)`` to ``point(t1)``.
    """

    direction: int
    angle: float
    offset: float
    t0: float
    t1: float
    width: float
    exterior: bool = False
    width_assumed: bool = False
    top: float = float("inf")     #: z of the wall's top as seen (inf: not known)
    support: float = 0.0          #: length backed by scanned faces
    faces: int = 0
    body: int = 0                 #: seen from one side only: +1/-1, the side (along n) the wall lies behind its face
    reveals: int = 0              #: seen from one side only: the reveal columns its width was measured on
    #: how its faces' own line turns off its direction (as :class:`~.find_wall_planes.Face`): its offset at
    #: ``t`` is ``offset + slope * (t - slope_at)``. The wall is drawn along its direction; this only tells
    #: whether two pieces along one direction lie on one line where they meet
    slope: float = 0.0
    slope_at: float = 0.0

    @property
    def seen_face(self):
        """Offset of the face seen of a wall seen from one side only (its centre for others)."""
        return self.offset - self.body * self.width / 2

    def point(self, t):
        """The plan point at ``t`` along the centre-line.

        >>> WallLine(0, 0.0, 1.0, 0.0, 2.0, 0.1).point(2.0).tolist()
        [1.0, 2.0]
        """
        return self.offset * self.normal + np.multiply.outer(t, self.along)

    @property
    def start(self):
        return self.point(self.t0)

    @property
    def end(self):
        return self.point(self.t1)

    def with_ends(self, t0, t1):
        return replace(self, t0=float(t0), t1=float(t1))
