"""find_peaks gives scipy.signal.find_peaks's peaks for height and distance, without importing scipy.signal."""
import numpy as np
import pytest
from scipy import signal

from scan2bim.walls.find_peaks import find_peaks


@pytest.mark.parametrize("seed", range(20))
def test_the_peaks_are_scipys_on_random_histograms_with_flat_tops(seed):
    rng = np.random.default_rng(seed)
    for _ in range(100):
        x = rng.integers(0, 6, rng.integers(0, 80)).astype(float)      # small integers: many ties and plateaus
        height = float(rng.integers(0, 5))
        distance = float(rng.uniform(1, 9))
        assert find_peaks(x).tolist() == signal.find_peaks(x)[0].tolist()
        assert find_peaks(x, height=height, distance=distance).tolist() == \
            signal.find_peaks(x, height=height, distance=distance)[0].tolist()


def test_a_distance_below_one_sample_is_refused():
    with pytest.raises(ValueError):
        find_peaks(np.array([0.0, 1.0, 0.0, 1.0, 0.0]), distance=0.5)
