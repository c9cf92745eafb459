"""Which storey each scanner station stands on.

A station's sensor, when the file does not give it, is estimated from the
density of its points on the ceiling above it (:func:`.trace_rays.estimate_sensors`).
That works on the station's own storey only: a ground-floor station's few
points in the upper storey's heights are what it saw through the windows
outside, and their density peak puts a sensor metres outside the building,
from which its points look like rays through the upper walls. So each station
is given the storey that holds most of its points, and its sensor is
estimated there only.

>>> import numpy as np
>>> from scan2bim.levels.detect_levels import Storey
>>> storeys = [Storey("Level 0", 0.0, 2.6), Storey("Level 1", 2.9, 5.5)]
>>> z = np.array([0.5, 1.0, 2.0, 3.5, 4.0, 4.5, 5.0, 1.2, 8.0])
>>> points = np.column_stack([np.zeros_like(z), np.zeros_like(z), z])
>>> station_storeys(points, storeys, station=np.array([0, 0, 0, 0, 1, 1, 1, 1, 2]), every=1).tolist()
[0, 1, -1]
"""
import numpy as np


def station_storeys(points, storeys, *, station, every):
    """Per station, the index into ``storeys`` of the one from whose floor to ceiling most of its points lie:
    ``(s,)`` int, -1 for a station with no point on any storey.

    ``station`` is each point's station (``None``: one station); ``every`` counts every ``every``-th point only
    (the share on each storey shows in an even sample as well).
    """
    z = np.asarray(points)[::every, 2]
    st = np.zeros(len(z), dtype=np.int64) if station is None else np.asarray(station)[::every].astype(np.int64)
    # every station gets a row, also one with no point in the sample
    count = (1 if station is None else int(np.max(station)) + 1) if len(z) else 0
    tally = np.zeros((count, len(storeys)), dtype=np.int64)
    for k, storey in enumerate(storeys):
        on = (z >= storey.floor) & (z <= storey.ceiling)
        tally[:, k] = np.bincount(st[on], minlength=count)
    home = np.argmax(tally, axis=1) if len(storeys) else np.zeros(count, dtype=np.int64)
    home[tally.sum(axis=1) == 0] = -1
    return home
