"""A wall's faces where its points are, not where its width says.

The wall stage's width and centre-line can be a few centimetres off (more on
walls it measured from one side or from a shadowed stretch), and every
threshold of the openings stage is measured from the faces: a face placed
10 cm inside the real one makes its points look like reveals and their rays
like entries into an opening. Each side's face is the densest plane of points
within ``face_search`` of its nominal position (its mode on a fine histogram
across the wall, refined by the median of the points near it); a side with
too few points, or without a bin ``face_contrast`` times denser than the
median one, or whose plane covers less than ``face_cover`` of the wall's length
(a closed door leaf, a cabinet's front), keeps its nominal face. A wall drawn
along its direction may run up to ``face_turn`` off its scanned faces, and a
long one spreads its face over the histogram: a face that shows no flat plane
is looked for again along its line (:func:`_slope`). Where both faces' lines
turn alike, the frame turns with them; where one face alone was seen (an
exterior wall scanned from inside), it turns with that face when the face
would otherwise leave its band (``face_inside``) at the wall's ends.

>>> import numpy as np
>>> from scan2bim.handoff.model import Wall
>>> from scan2bim.openings.project_to_wall import WallPoints, wall_frame
>>> from scan2bim.openings.settings import OpeningSettings
>>> frame = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (4.0, 0.0), 0.15, 2.5), floor=0.0)
>>> rng = np.random.default_rng(1)
>>> n = np.concatenate([np.full(3000, 0.14), np.full(3000, -0.08)]) + rng.normal(0, 0.002, 6000)
>>> near = WallPoints(rng.uniform(0, 4, 6000), n, rng.uniform(0, 2.5, 6000), np.arange(6000))
>>> fitted = fit_faces(near, frame, settings=OpeningSettings())
>>> round(2 * fitted.half, 2), round(float(fitted.start[1]), 2)      # 0.22 m thick, centre 3 cm to the left
(0.22, 0.03)
"""
import logging
from dataclasses import replace

import numpy as np

log = logging.getLogger(__name__)


def _face(n, u, length, nominal, side, settings):
    """The offset of one face (``side`` +1 left, -1 right) from the points' offsets ``n``, or ``nominal``; and
    the points (``n``, ``u``) within ``face_search`` of ``nominal`` it was found among (``None`` for nominal).

    A face turning off the wall's line spreads over the histogram's bins: where no flat plane is found, the
    offsets are taken along the line through the points (:func:`_slope`) and the plane looked for again;
    its offset is then the line's at mid-length."""
    lo, hi = sorted((nominal - settings.face_search, nominal + settings.face_search))
    sel = (n >= lo) & (n <= hi) & (n * side > 0)
    pick, along = n[sel], u[sel]
    if len(pick) < settings.min_face_points:
        return nominal, None
    offset = _plane(pick, along, length, lo, hi, settings)
    if offset is None:
        line = _slope(pick, along, length, float(np.median(pick)), settings)
        if line is not None:
            level = pick - line[0] * (along - length / 2.0)
            offset = _plane(level, along, length, lo, hi, settings)
    return (nominal, None) if offset is None else (offset, (pick, along))


def _plane(pick, along, length, lo, hi, settings):
    """The offset of the densest plane of offsets ``pick`` (at ``along``) in [lo, hi], or ``None`` where no bin
    stands out ``face_contrast`` times over the median (an exterior face seen only through openings) or the
    plane covers less than ``face_cover`` of the wall's ``length`` (a door leaf or a cabinet, not the face)."""
    edges = np.arange(lo, hi + settings.face_bin, settings.face_bin)
    counts, edges = np.histogram(pick, bins=edges)
    best = int(np.argmax(counts))
    if counts[best] < settings.face_contrast * max(float(np.median(counts)), 1.0):
        return None
    mode = (edges[best] + edges[best + 1]) / 2.0
    close = np.abs(pick - mode) <= 2.0 * settings.face_bin
    if _covered(along[close], settings) < settings.face_cover * length:
        return None
    return float(np.median(pick[close]))


def _covered(along, settings):
    """The length (m) of the cells along a wall that hold one of the points at ``along`` (u >= 0: truncation is
    the floor; counted without sorting)."""
    return np.count_nonzero(np.bincount((along / settings.cell).astype(np.int64))) * settings.cell


def _slope(n, u, length, offset, settings):
    """The slope (dn/du) of the line through one face's points (``n``, ``u``) near ``offset``,
    and that line's offset at mid-length; ``None`` where too little of the face was seen or the slope exceeds
    ``face_turn``.

    The line runs through the medians of the face's points (at most ``face_turn_points`` of them, an even
    sample) in steps of ``face_turn_step`` along the wall
    (Theil-Sen, which a few steps off the line do not sway); steps whose median lies more than ``face_bin``
    off it (a closed leaf in its frame, furniture against the face) are left out and the line fitted again.
    """
    mid, step = length / 2.0, settings.face_turn_step
    every = max(1, len(n) // settings.face_turn_points)     # an even sample shows the line as well
    n, u = n[::every], u[::every]
    sel = np.abs(n - offset) <= 2.0 * settings.face_bin + np.tan(np.radians(settings.face_turn)) * mid
    n, u = n[sel], u[sel] - mid
    if len(n) * every < settings.min_face_points:
        return None
    k = np.floor(u / step).astype(np.int64)
    order = np.lexsort((n, k))              # by step, then by offset: each step's median is in its middle
    k, r = k[order], n[order]
    starts = np.flatnonzero(np.r_[True, k[1:] != k[:-1]])
    counts = np.diff(np.r_[starts, len(k)])
    centres = (k[starts] + 0.5) * step
    medians = (r[starts + (counts - 1) // 2] + r[starts + counts // 2]) / 2.0
    full = counts >= settings.min_edge_points
    centres, medians = centres[full], medians[full]
    if len(centres) < 3 or np.ptp(centres) < length / 2.0:
        return None
    # Theil-Sen: the median of the slopes between all pairs of steps (as scipy.stats.theilslopes, without the
    # second it takes to import scipy.stats)
    i, j = np.triu_indices(len(centres), k=1)
    slope = float(np.median((medians[j] - medians[i]) / (centres[j] - centres[i])))
    offset = float(np.median(medians - slope * centres))
    keep = np.abs(medians - offset - slope * centres) <= settings.face_bin
    if keep.sum() < 3 or np.ptp(centres[keep]) < length / 2.0:
        return None
    slope, offset = (float(x) for x in np.polyfit(centres[keep], medians[keep], 1))
    return (slope, offset) if abs(slope) <= np.tan(np.radians(settings.face_turn)) else None


def fit_faces(near, frame, *, settings):
    """``frame`` moved across and resized so that its faces lie on ``near``'s points: a WallFrame.

    Only the offset across the wall, the half width and, where both faces turn
    alike off the centre-line, its ``tilt`` change (``u`` and ``v`` keep their
    meaning, so openings measured in the fitted frame sit at the same place
    along the original one). Faces that moved less than ``face_bin`` are left
    as they were.
    """
    left, left_points = _face(near.n, near.u, frame.length, frame.half, 1.0, settings)
    right, right_points = _face(near.n, near.u, frame.length, -frame.half, -1.0, settings)
    # a wall drawn along its direction may run a fraction of a degree off its scanned faces: where both faces'
    # lines turn alike, by face_bin or more over the wall's half length, the frame turns with them
    turns = [_slope(*points, frame.length, face, settings)
             for face, points in ((left, left_points), (right, right_points)) if points is not None]
    tilt = 0.0
    if len(turns) == 2 and None not in turns:
        (a, left_mid), (b, right_mid) = turns
        if abs(a - b) * frame.length / 2.0 < settings.face_bin and abs(a + b) / 2.0 * frame.length / 2.0 >= settings.face_bin:
            tilt, left, right = (a + b) / 2.0, left_mid, right_mid
    elif len(turns) == 1 and turns[0] is not None and abs(turns[0][0]) * frame.length / 2.0 > settings.face_inside:
        # one face seen (an exterior wall scanned from inside) that, with the frame left straight, would leave its
        # band at the wall's ends (face_inside): the frame turns with it, the unseen face where the width puts it
        tilt, mid = turns[0]
        left, right = (mid, right) if left_points is not None else (left, mid)
    if not tilt and abs(left - frame.half) < settings.face_bin and abs(right + frame.half) < settings.face_bin:
        return frame
    if left - right < settings.face_bin:
        return frame
    centre, half = (left + right) / 2.0, (left - right) / 2.0
    log.debug("wall %s: faces fitted at %+.3f / %+.3f m (nominal +-%.3f m), turning %.5f", frame.wall_id, left,
              right, frame.half, tilt)
    return replace(frame, start=frame.start + frame.normal * centre, half=half, tilt=tilt)
