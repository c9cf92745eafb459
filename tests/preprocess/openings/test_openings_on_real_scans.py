"""The real room scans (one station each, points 3-5 cm apart): the openings the rays leaving the room show.

The rays that leave the room (points beyond its walls, traced back to the
scanner) cross its four walls at four places, the same on both scans: a wide
doorway in the north wall, the opening to the next room in the south wall, a
window high in the east wall and a window in the west wall. Walls are told
apart by their length and their distance from the scanner, which stood at the
same place for both scans (of the long walls the south one is nearer, of the
short ones the west one); positions along a wall
are measured from its corner with the east wall (north, south) or the north
wall (east, west).
"""
import numpy as np
import pytest

from scan2bim.handoff.model import DOOR
from scan2bim.pipeline.run_pipeline import run_pipeline
from scan2bim.settings import load_settings

from tests.conftest import REAL_DATA

ROOM = REAL_DATA / "pcl_room"      # missing, these tests fail naming it, as the others on real scans do

#: per wall: kind, where the rays leave along it (m), width range (m), sill range (m). Through the south
#: opening they cross the wall's centre-line at 3.13-7.15 m (scan1) and 3.84-7.24 m (scan2) along it
RAYS = {"north": (DOOR, (3.0, 5.75), (2.0, 3.0), (0.0, 0.0)),
        "south": (DOOR, (3.25, 7.25), (3.0, 4.2), (0.0, 0.0)),
        "east": ("window", (3.75, 4.5), (0.4, 1.3), (0.8, 1.5)),
        "west": ("window", (3.25, 3.75), (0.3, 1.0), (0.5, 1.6))}


def _named_walls(handoff, sensor):
    """The four walls by name, each with the corner its positions are measured from."""
    by_length = sorted(handoff.walls, key=lambda w: w.length)
    south, north = sorted(by_length[2:], key=lambda w: _distance(w, sensor))
    west, east = sorted(by_length[:2], key=lambda w: _distance(w, sensor))
    named = {"north": north, "south": south, "east": east, "west": west}
    corner = {"north": named["east"], "south": named["east"], "east": named["north"], "west": named["north"]}
    return {name: (w, _shared_end(w, corner[name])) for name, w in named.items()}


def _distance(wall, point):
    a, b = np.asarray(wall.start), np.asarray(wall.end)
    d = (b - a) / np.linalg.norm(b - a)
    r = np.asarray(point[:2]) - a
    return abs(float(d[0] * r[1] - d[1] * r[0]))


def _shared_end(wall, other):
    ends = [np.asarray(wall.start), np.asarray(wall.end)]
    return min(ends, key=lambda e: min(np.linalg.norm(e - np.asarray(p)) for p in (other.start, other.end)))


@pytest.fixture(scope="module", params=["room_scan1.pcd", "room_scan2.pcd"])
def real_room(request):
    from scan2bim.io.read_cloud import read_clouds
    path = ROOM / request.param
    sensor = read_clouds([path], settings=load_settings(None).get("read"), progress=False).sensors[0]
    handoff = run_pipeline([path], settings=load_settings(None), progress=False).handoff
    return handoff, sensor - np.asarray(handoff.manifest.origin)


def test_each_wall_has_the_one_opening_its_rays_show_and_no_other(real_room):
    handoff, sensor = real_room
    walls = _named_walls(handoff, sensor)
    openings = handoff.windows + handoff.doors
    for name, (wall, corner) in walls.items():
        kind, (lo, hi), widths, sills = RAYS[name]
        mine = [o for o in openings if o.host_wall_id == wall.id]
        assert len(mine) == 1, (name, mine)
        found = mine[0]
        centre = float(np.linalg.norm(np.asarray(found.position) - corner))
        assert found.kind == kind, name
        assert abs(centre - (lo + hi) / 2) <= 0.4, (name, centre)
        assert widths[0] <= found.width <= widths[1], (name, found.width)
        assert sills[0] <= found.sill <= sills[1], (name, found.sill)
    assert len(openings) == 4


def test_the_doorways_are_door_high_and_the_windows_end_below_the_ceiling(real_room):
    handoff, _ = real_room
    (level,) = handoff.manifest.levels
    assert all(2.0 <= d.height <= level.height for d in handoff.doors)
    assert all(w.sill + w.height <= level.height - 0.3 for w in handoff.windows)


def test_the_doorways_wider_than_any_leaf_get_no_swing(real_room):
    # the south opening (3.7-4.2 m) once got a leaf of its whole width from a bookcase's side beside it, and the
    # preview drew a 4 m swing
    handoff, _ = real_room
    assert all(d.width > 2.0 for d in handoff.doors)
    assert [d.swing for d in handoff.doors] == [None] * len(handoff.doors)
