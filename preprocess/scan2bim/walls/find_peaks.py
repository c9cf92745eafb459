"""Find the peaks of a 1-D histogram: scipy.signal.find_peaks's answer for ``height`` and ``distance``.

The wall stages find their directions and face offsets as histogram peaks.
``scipy.signal`` would do it, but importing it pulls in ``scipy.stats`` too:
half a second on every run, a twentieth of the time a 15 M point scan takes
from file to hand-off. This module gives the same peaks, in the same order, by
scipy's own rules (the middle of a flat top; the higher peak wins within
``distance``, ties broken by scipy's sort), and the tests compare the two on
thousands of random histograms.
"""
import numpy as np


def _local_maxima(x):
    """Indices of the local maxima of ``x``: for a flat top, its middle (left-biased), as scipy does."""
    n = len(x)
    if n < 3:
        return np.zeros(0, dtype=np.intp)
    change = np.flatnonzero(np.diff(x) != 0) + 1
    starts = np.r_[0, change]
    ends = np.r_[change - 1, n - 1]
    inner = (starts > 0) & (ends < n - 1)
    starts, ends = starts[inner], ends[inner]
    top = (x[starts - 1] < x[starts]) & (x[ends + 1] < x[starts])
    return ((starts[top] + ends[top]) // 2).astype(np.intp)


def _by_distance(peaks, priority, distance):
    """Which of ``peaks`` survive when a higher one lies closer than ``distance`` samples."""
    distance = np.ceil(distance)
    keep = np.ones(len(peaks), dtype=bool)
    for j in np.argsort(priority)[::-1]:
        if not keep[j]:
            continue
        lo = np.searchsorted(peaks, peaks[j] - distance, side="right")
        hi = np.searchsorted(peaks, peaks[j] + distance, side="left")
        keep[lo:j] = False
        keep[j + 1:hi] = False
    return keep


def find_peaks(x, *, height=None, distance=None):
    """The peaks of ``x`` (indices, ascending) at least ``height`` high and ``distance`` samples apart.

    Parameters
    ----------
    x : (n,) array
    height : float, optional
        Lowest peak kept.
    distance : float, optional
        Fewest samples between two kept peaks (at least 1): the higher wins.

    Examples
    --------
    >>> find_peaks(np.array([0, 2, 1, 3, 3, 0, 1, 0, 5, 5, 5, 4]), height=1.5).tolist()
    [1, 3, 9]
    >>> find_peaks(np.array([0, 2, 1, 3, 0, 1, 0]), distance=3).tolist()
    [3]
    >>> find_peaks(np.zeros(2)).tolist()
    []
    """
    x = np.asarray(x, dtype=float)
    peaks = _local_maxima(x)
    if height is not None:
        peaks = peaks[x[peaks] >= height]
    if distance is not None and len(peaks) > 1:
        if distance < 1:
            raise ValueError("distance must be at least 1, not %r" % distance)
        peaks = peaks[_by_distance(peaks, x[peaks], distance)]
    return peaks
