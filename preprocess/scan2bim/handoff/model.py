"""The hand-off as plain, frozen data.

These classes mirror the JSON Schemas in ``schemas/`` one to one. Lengths are in
metres and plan coordinates are local: the scan's coordinates minus
``Manifest.origin``.
"""
from dataclasses import dataclass, field
from typing import Optional, Tuple

Point2 = Tuple[float, float]

WINDOW = "window"
DOOR = "door"

#: which way each named edge of an opening moves out of it, as ``unseen_reach`` runs: back along the host's
#: direction (start) or on along it (end), down (sill) or up (head)
EDGE_OUTWARD = {"start": -1.0, "end": 1.0, "sill": -1.0, "head": 1.0}


@dataclass(frozen=True)
class Level:
    """A storey: its name, floor elevation (local z) and clear height to the ceiling."""

    name: str
    elevation: float
    height: float


@dataclass(frozen=True)
class Wall:
    """A straight wall by its centre-line, thickness and height."""

    id: str
    level: str
    start: Point2
    end: Point2
    width: float
    height: float
    base_offset: float = 0.0
    exterior: bool = False
    confidence: float = 1.0
    width_assumed: bool = False

    @property
    def length(self) -> float:
        return ((self.end[0] - self.start[0]) ** 2 + (self.end[1] - self.start[1]) ** 2) ** 0.5


@dataclass(frozen=True)
class Swing:
    """Where a door leaf was seen: hinge at the ``start`` or ``end`` of the opening
    (along its host wall's direction), opening to the ``left`` or ``right``."""

    hinge: str
    side: str


@dataclass(frozen=True)
class Opening:
    """A window or door: its centre on the host wall's centre-line and its clear size."""

    id: str
    kind: str
    host_wall_id: str
    level: str
    position: Point2
    width: float
    height: float
    sill: float
    confidence: float = 1.0
    state: Optional[str] = None
    swing: Optional[Swing] = None
    #: edges no station saw ("start", "end" along the host's direction, "head", "sill"): the size is a lower
    #: bound there
    unseen_edges: Tuple[str, ...] = ()
    #: ``(edge, metres)`` for the unseen edges whose bound is known: how far past the edge the opening may reach
    #: (along the host for start and end, up for the head, down for the sill) before the wall's faces resume
    unseen_reach: Tuple[Tuple[str, float], ...] = ()


@dataclass(frozen=True)
class Room:
    """A room: its outline (outer ring, not repeated at the end), clear height, area and volume."""

    id: str
    level: str
    name: str
    outline: Tuple[Point2, ...]
    height: float
    area: float
    volume: float
    confidence: Optional[float] = None


@dataclass(frozen=True)
class Source:
    """A source point cloud: file name, size in bytes, SHA-256 and point count."""

    file: str
    size: int
    sha256: str
    points: int


@dataclass(frozen=True)
class Manifest:
    """What a hand-off holds and where it came from."""

    levels: Tuple[Level, ...]
    origin: Tuple[float, float, float] = (0.0, 0.0, 0.0)
    sources: Tuple[Source, ...] = ()
    settings: dict = field(default_factory=dict, hash=False, compare=True)
    tool_name: str = "scan2bim"
    tool_version: str = ""
    command: Optional[str] = None
    created: Optional[str] = None
    crs: Optional[str] = None
    rotation: Optional[Tuple[Tuple[float, float, float], ...]] = None   #: local = rotation @ (scan - origin)


@dataclass(frozen=True)
class Handoff:
    """A whole hand-off: the manifest, walls, windows, doors and (optionally) rooms."""

    manifest: Manifest
    walls: Tuple[Wall, ...] = ()
    windows: Tuple[Opening, ...] = ()
    doors: Tuple[Opening, ...] = ()
    rooms: Optional[Tuple[Room, ...]] = None

    def level(self, name):
        """The :class:`Level` called ``name``, or ``None``."""
        for level in self.manifest.levels:
            if level.name == name:
                return level
        return None

    def wall(self, wall_id):
        """The :class:`Wall` with id ``wall_id``, or ``None``."""
        for wall in self.walls:
            if wall.id == wall_id:
                return wall
        return None
