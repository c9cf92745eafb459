"""Which storey each station stands on, counted on an even sample of the points."""
import numpy as np

from scan2bim.levels.detect_levels import Storey
from scan2bim.openings.station_storeys import station_storeys

STOREYS = [Storey("Level 0", 0.0, 2.6), Storey("Level 1", 2.9, 5.5)]


def test_a_station_the_sample_missed_still_gets_its_row_and_no_storey():
    z = np.array([0.5, 3.5, 1.0, 4.0, 2.0, 4.5])
    points = np.column_stack([np.zeros_like(z), np.zeros_like(z), z])
    # every second point: station 0's (z 0.5, 1.0, 2.0) only; stations 1 and 2 were not sampled
    home = station_storeys(points, STOREYS, station=np.array([0, 1, 0, 1, 0, 2]), every=2)
    assert home.tolist() == [0, -1, -1]
