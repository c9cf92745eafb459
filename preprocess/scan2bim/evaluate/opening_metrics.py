"""Window and door scores.

Within each pair of matched levels, predicted openings of one kind are paired
one-to-one with the true ones whose centres lie within ``distance`` in plan
(:func:`~scan2bim.evaluate.assign_pairs.assign_pairs`, least total distance).
Precision = pairs / predicted, recall = pairs / true, F1 their harmonic mean;
width, height and sill MAE are over the pairs (and the width's and height's bias,
their mean signed error, predicted minus true: a systematic error shows there
where the MAE mixes it with the scatter), and again over the pairs whose
predicted size was measured on both of its edges (no ``unseen_edges`` there:
no station saw an edge the others are bounds). Host accuracy is the share of
pairs whose predicted host is the best predicted wall of the true host (the
predicted wall whose buffer holds the longest part of the true host's
centre-line, see :mod:`.match_walls`). An unseen edge with an ``unseen_reach``
holds its reach when the true edge lies between the predicted edge and as far
past it as the reach says, within ``reach_tolerance``.
"""
from dataclasses import dataclass

import numpy as np
from scipy.spatial.distance import cdist

from ..handoff.model import EDGE_OUTWARD
from .assign_pairs import assign_pairs
from .ratios import f1_score, mean_or_nan, ratio


@dataclass(frozen=True)
class OpeningScores:
    """The figures for one kind of opening; lengths in metres."""

    kind: str
    truth_openings: int
    result_openings: int
    matched: int
    precision: float
    recall: float
    f1: float
    width_mae: float
    height_mae: float
    sill_mae: float
    host_accuracy: float
    unseen: int = 0                    #: matched openings with an edge no station saw
    width_mae_seen: float = float("nan")     #: over the pairs with both jambs seen
    height_mae_seen: float = float("nan")    #: ... with the head (and a window's sill) seen
    sill_mae_seen: float = float("nan")      #: ... with the sill seen
    reach_edges: int = 0               #: unseen edges of matched openings that give how far they may reach
    reach_held: int = 0                #: ... whose true edge lies within that reach
    width_bias: float = float("nan")   #: mean signed width error over the pairs, predicted minus true
    height_bias: float = float("nan")  #: ... height error


def _positions(openings):
    return np.array([o.position for o in openings], dtype=np.float64).reshape(-1, 2)


def _edge(opening, edge, along):
    """Where ``edge`` of ``opening`` is: along ``along`` (the host's direction) for the jambs, height for the others."""
    if edge in ("start", "end"):
        return float(np.dot(opening.position, along)) + EDGE_OUTWARD[edge] * opening.width / 2.0
    return opening.sill + (opening.height if edge == "head" else 0.0)


def _reaches(pairs, walls, tolerance):
    """``(edges, held)``: the unseen edges with a reach among the ``pairs`` whose predicted host is in ``walls``
    (id -> Wall), and how many of them have the true edge within their reach."""
    edges = held = 0
    for t, r in pairs:
        host = walls.get(r.host_wall_id)
        if host is None or not r.unseen_reach:
            continue
        along = np.subtract(host.end, host.start) / max(host.length, 1e-12)
        for edge, reach in r.unseen_reach:
            out = EDGE_OUTWARD[edge] * (_edge(t, edge, along) - _edge(r, edge, along))
            edges += 1
            held += bool(-tolerance <= out <= reach + tolerance)
    return edges, held


def score_openings(kind, truth_openings, result_openings, level_pairs, wall_matching, *, distance=0.35,
                   result_walls=(), reach_tolerance=0.05):
    """Score ``result_openings`` against ``truth_openings``, both of ``kind``.

    Parameters
    ----------
    kind : str
        ``"window"`` or ``"door"``, for the record.
    truth_openings, result_openings : sequence of Opening
        Expressed with the same origin.
    level_pairs : sequence of (str, str)
        Matched level names ``(truth level, result level)``.
    wall_matching : WallMatching
        The walls' matching, for the host accuracy.
    distance : float
        Largest plan distance (m) between the centres of a matched pair.
    result_walls : sequence of Wall
        The result's walls: the hosts along which an unseen jamb's reach runs.
    reach_tolerance : float
        Slack (m) at both ends of an unseen edge's reach.

    Examples
    --------
    >>> from scan2bim.handoff import Opening
    >>> from scan2bim.evaluate.match_walls import WallMatching
    >>> walls = WallMatching({}, {}, {}, {}, (), {"T1": "A"})
    >>> true = [Opening("N1", "window", "T1", "L0", (1.0, 0.0), 1.2, 1.4, 0.9)]
    >>> found = [Opening("X", "window", "A", "L0", (1.1, 0.0), 1.0, 1.4, 0.9)]
    >>> s = score_openings("window", true, found, [("L0", "L0")], walls)
    >>> s.f1, round(s.width_mae, 6), s.host_accuracy, round(s.width_bias, 6)
    (1.0, 0.2, 1.0, -0.2)
    >>> score_openings("window", true, [], [("L0", "L0")], walls).precision
    0.0
    >>> hidden = [Opening("X", "window", "A", "L0", (1.1, 0.0), 1.0, 1.4, 0.9, unseen_edges=("end",))]
    >>> s = score_openings("window", true, hidden, [("L0", "L0")], walls)
    >>> s.unseen, round(s.width_mae, 6), s.width_mae_seen, s.height_mae_seen
    (1, 0.2, nan, 0.0)
    >>> from scan2bim.handoff import Wall
    >>> host = Wall("A", "L0", (0.0, 0.0), (5.0, 0.0), 0.2, 2.5)
    >>> reach = [Opening("X", "window", "A", "L0", (1.1, 0.0), 1.0, 1.4, 0.9, unseen_edges=("start",),
    ...                  unseen_reach=(("start", 0.3),))]
    >>> s = score_openings("window", true, reach, [("L0", "L0")], walls, result_walls=[host])
    >>> s.reach_edges, s.reach_held       # the true start (0.4 m) lies 0.2 m back from the found one (0.6 m)
    (1, 1)
    """
    pairs = []
    for truth_level, result_level in level_pairs:
        t = [o for o in truth_openings if o.level == truth_level]
        r = [o for o in result_openings if o.level == result_level]
        if not t or not r:
            continue
        d = cdist(_positions(t), _positions(r))
        pairs.extend((t[i], r[j]) for i, j in assign_pairs(d, d <= distance))
    precision = ratio(len(pairs), len(result_openings))
    recall = ratio(len(pairs), len(truth_openings))
    hosts = [wall_matching.best_result.get(t.host_wall_id) == r.host_wall_id for t, r in pairs]
    reach_edges, reach_held = _reaches(pairs, {w.id: w for w in result_walls}, reach_tolerance)
    return OpeningScores(
        kind=kind,
        truth_openings=len(truth_openings),
        result_openings=len(result_openings),
        matched=len(pairs),
        precision=precision,
        recall=recall,
        f1=f1_score(precision, recall),
        width_mae=mean_or_nan([abs(t.width - r.width) for t, r in pairs]),
        height_mae=mean_or_nan([abs(t.height - r.height) for t, r in pairs]),
        sill_mae=mean_or_nan([abs(t.sill - r.sill) for t, r in pairs]),
        host_accuracy=ratio(sum(hosts), len(pairs)),
        unseen=sum(bool(r.unseen_edges) for _, r in pairs),
        width_mae_seen=mean_or_nan([abs(t.width - r.width) for t, r in pairs
                                    if not {"start", "end"} & set(r.unseen_edges)]),
        height_mae_seen=mean_or_nan([abs(t.height - r.height) for t, r in pairs
                                     if not {"head", "sill"} & set(r.unseen_edges)]),
        sill_mae_seen=mean_or_nan([abs(t.sill - r.sill) for t, r in pairs if "sill" not in r.unseen_edges]),
        reach_edges=reach_edges,
        reach_held=reach_held,
        width_bias=mean_or_nan([r.width - t.width for t, r in pairs]),
        height_bias=mean_or_nan([r.height - t.height for t, r in pairs]),
    )
