"""Where each row of points ends: the last (or first) value in each row, the edge of a face row by row.

The edge measures of :mod:`.measure_openings` and :mod:`.find_closed_doors`
take a quantile or median of these.

>>> import numpy as np
>>> row_ends(np.array([1.0, 3.0, 2.0, 5.0]), np.array([0.01, 0.02, 0.05, 0.06]), 0.04, True).tolist()
[3.0, 5.0]
>>> row_ends(np.array([1.0, 3.0, 2.0, 5.0]), np.array([0.01, 0.02, 0.05, 0.06]), 0.04, False).tolist()
[1.0, 2.0]
"""
import numpy as np


def row_ends(values, across, cell, upper):
    """Each row's highest (``upper``) or lowest of ``values``, the rows being ``cell`` wide bins of ``across``,
    in row order (rows without a point left out). Taken in one pass, without sorting the points."""
    rows = np.floor(across / cell).astype(np.int64)
    if not len(rows):
        return np.zeros(0)
    rows -= rows.min()
    ends = np.full(int(rows.max()) + 1, -np.inf if upper else np.inf)
    (np.maximum if upper else np.minimum).at(ends, rows, values)
    return ends[np.isfinite(ends)]
