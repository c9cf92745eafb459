"""The plan index that gathers the points near each wall."""
import numpy as np

from scan2bim.openings.project_to_wall import PlanIndex


def test_each_cell_of_the_index_holds_exactly_its_own_rows_in_their_order():
    rng = np.random.default_rng(3)
    points = rng.uniform([0.0, 0.0, 0.0], [6.0, 4.0, 3.0], (4000, 3))
    rows = np.flatnonzero(points[:, 2] < 2.0)
    index = PlanIndex(points, cell=0.5, rows=rows)
    ij = np.floor((points[rows, :2] - points[rows, :2].min(axis=0)) / 0.5).astype(int)
    assert index.starts[-1] == len(rows)
    for c in range(index.shape[0] * index.shape[1]):
        mine = index.order[index.starts[c]:index.starts[c + 1]]
        i, j = divmod(c, index.shape[1])
        expected = rows[(ij[:, 0] == i) & (ij[:, 1] == j)]
        assert np.array_equal(mine, expected)
