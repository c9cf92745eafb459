"""Compare a result hand-off with a true one: every figure of ``scan2bim evaluate``."""
import dataclasses
import logging
import math
from dataclasses import dataclass
from typing import Optional

from ..handoff import DOOR, WINDOW
from .endpoint_metrics import EndpointScores, score_endpoints
from .evaluate_settings import EvaluateSettings
from .level_metrics import LevelScores, score_levels
from .match_levels import match_levels
from .match_walls import match_walls
from .opening_metrics import OpeningScores, score_openings
from .room_metrics import RoomScores, score_rooms
from .shift_handoff import shift_handoff
from .wall_metrics import WallScores, score_walls

log = logging.getLogger(__name__)


def _plain(value):
    if isinstance(value, float):
        return None if math.isnan(value) or math.isinf(value) else value
    if isinstance(value, dict):
        return {k: _plain(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


@dataclass(frozen=True)
class Evaluation:
    """Every figure of one evaluation, as plain numbers.

    Shares (completeness, precision, IoU, ...) are between 0 and 1 and are 0.0
    when their denominator is empty; errors (m, m³) averaged over nothing are
    ``nan``. ``rooms`` is ``None`` unless both hand-offs have rooms.
    """

    walls: WallScores
    endpoints: EndpointScores
    windows: OpeningScores
    doors: OpeningScores
    levels: LevelScores
    rooms: Optional[RoomScores]
    settings: EvaluateSettings

    def to_dict(self):
        """The figures as JSON-ready data: nested dicts and lists, ``nan`` as ``None``.

        >>> from scan2bim.handoff import Handoff, Level, Manifest
        >>> empty = Handoff(Manifest(levels=(Level("Level 0", 0.0, 2.7),)))
        >>> d = evaluate_handoffs(empty, empty).to_dict()
        >>> sorted(d)
        ['doors', 'endpoints', 'levels', 'rooms', 'settings', 'walls', 'windows']
        >>> d["walls"]["completeness"], d["walls"]["offset"], d["levels"]["floor_mae"]
        (0.0, None, 0.0)
        """
        return _plain(dataclasses.asdict(self))


def evaluate_handoffs(truth, result, *, settings=None):
    """Score the hand-off ``result`` against the ground truth ``truth``.

    Both are first expressed with the truth's origin, so hand-offs written with
    different origins compare in scan coordinates. Levels are paired by floor
    elevation, and walls, openings and rooms are compared only within paired
    levels. See the modules of :mod:`scan2bim.evaluate` for each figure.

    Parameters
    ----------
    truth, result : Handoff
        As read by :func:`~scan2bim.handoff.read_handoff`.
    settings : EvaluateSettings, optional
        The benchmark thresholds; the defaults follow the published benchmarks.

    Returns
    -------
    Evaluation

    Examples
    --------
    >>> from scan2bim.handoff import Handoff, Level, Manifest, Wall
    >>> truth = Handoff(Manifest(levels=(Level("Level 0", 0.0, 2.7),)),
    ...                 walls=(Wall("W1", "Level 0", (0.0, 0.0), (4.0, 0.0), 0.2, 2.7),))
    >>> e = evaluate_handoffs(truth, truth)
    >>> e.walls.completeness, e.walls.correctness, e.endpoints.radii[0].f1
    (1.0, 1.0, 1.0)
    """
    settings = settings or EvaluateSettings()
    if (truth.manifest.rotation or None) != (result.manifest.rotation or None):
        log.warning("the result was levelled (its manifest has a rotation) and the truth was not, or the other "
                    "way round: the two are compared as they are, so a tilt of a degree shifts walls by about "
                    "2 cm per metre of height")
    result = shift_handoff(result, truth.manifest.origin)
    level_pairs = match_levels(truth.manifest.levels, result.manifest.levels, tolerance=settings.level_tolerance)
    if not level_pairs and truth.manifest.levels and result.manifest.levels:
        log.warning("no level of the result lies within %g m of a true level: every element scores as missed",
                    settings.level_tolerance)
    matching = match_walls(truth, result, level_pairs, buffer_extra=settings.buffer_extra,
                           angle_tolerance=settings.angle_tolerance, min_overlap=settings.min_wall_overlap)
    evaluation = Evaluation(
        walls=score_walls(truth, result, matching),
        endpoints=score_endpoints(truth, result, level_pairs, radii=settings.endpoint_radii),
        windows=score_openings(WINDOW, truth.windows, result.windows, level_pairs, matching,
                               distance=settings.opening_distance, result_walls=result.walls,
                               reach_tolerance=settings.reach_tolerance),
        doors=score_openings(DOOR, truth.doors, result.doors, level_pairs, matching,
                             distance=settings.opening_distance, result_walls=result.walls,
                             reach_tolerance=settings.reach_tolerance),
        levels=score_levels(truth, result, level_pairs),
        rooms=score_rooms(truth, result, level_pairs, min_iou=settings.room_min_iou),
        settings=settings,
    )
    log.info("evaluated %d true walls against %d predicted: completeness %.3f, correctness %.3f",
             evaluation.walls.truth_walls, evaluation.walls.result_walls, evaluation.walls.completeness,
             evaluation.walls.correctness)
    return evaluation
