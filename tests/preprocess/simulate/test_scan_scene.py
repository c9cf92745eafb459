"""Stations stand as a surveyor would set them up: clear of furniture and door swings,
and along a corridor, not in one spot of it."""
import math

import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Polygon

from scan2bim.simulate.build_floor_plan import build_floor_plan
from scan2bim.simulate.build_scene_mesh import build_scene_mesh
from scan2bim.simulate.presets import get_preset
from scan2bim.simulate.scan_scene import OBSTACLE_CLEARANCE, WALL_CLEARANCE, place_stations
from scan2bim.simulate.settings import SimulateSettings

SETTINGS = SimulateSettings()


def _stations(preset, seed):
    """The plan, the obstacles and the stations of ``preset`` and ``seed``, as ``simulate`` makes them."""
    chosen = get_preset(preset)
    plan_seq, scene_seq, station_seq, _scan_seq = np.random.SeedSequence(seed).spawn(4)
    plan = build_floor_plan(chosen, rng=np.random.default_rng(plan_seq), settings=SETTINGS)
    scene = build_scene_mesh(plan, rng=np.random.default_rng(scene_seq), settings=SETTINGS,
                             furniture=chosen.furniture)
    stations = place_stations(plan, scene.obstacles, rng=np.random.default_rng(station_seq), settings=SETTINGS)
    return plan, scene.obstacles, stations


# Each of these once had a station that found no free spot among its candidates and was put
# at its room's representative point: in a cabinet (cluttered 1) or a door's swing (office 2).
@pytest.mark.parametrize("preset, seed", [("cluttered", 1), ("office", 2), ("nonmanhattan", 3), ("twostorey", 2)])
def test_no_station_stands_in_furniture_or_a_door_swing_or_by_a_wall(preset, seed):
    plan, obstacles, stations = _stations(preset, seed)
    for station in stations:
        spot = shapely.Point(station.position[:2])
        room = next(r for r in plan.levels[station.level].rooms if r.id == station.room)
        assert Polygon(room.outline).exterior.distance(spot) >= WALL_CLEARANCE - 1e-9, station
        near = [Polygon(f).distance(spot) for f in obstacles[station.level]]
        assert min(near) >= OBSTACLE_CLEARANCE - 1e-9, station


def _corridor(plan):
    rooms = plan.levels[0].rooms
    return max(rooms, key=lambda r: shapely.minimum_bounding_radius(Polygon(r.outline)) ** 2
               / Polygon(r.outline).area)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_a_corridor_gets_a_station_for_every_ten_metres_spread_along_it(seed):
    plan, _obstacles, stations = _stations("office", seed)
    corridor = _corridor(plan)
    outline = Polygon(corridor.outline)
    box = shapely.get_coordinates(shapely.oriented_envelope(outline).exterior)[:3]
    sides = np.hypot(*np.diff(box, axis=0).T)
    length = sides.max()
    assert length > 2 * SETTINGS.station_spacing  # the office corridor runs the building's length
    mine = [s for s in stations if s.room == corridor.id]
    assert len(mine) >= math.ceil(length / SETTINGS.station_spacing)
    # Along the corridor's centre-line, no point is farther than a station's stretch from a station.
    long_side = int(np.argmax(sides))
    a, b = box[long_side], box[long_side + 1]
    across = (box[2 - long_side] - box[1]) / 2.0 if long_side == 0 else (box[0] - box[1]) / 2.0
    centre = LineString([a + across, b + across])
    ticks = [centre.interpolate(t, normalized=True) for t in np.linspace(0.0, 1.0, 41)]
    gap = max(min(t.distance(shapely.Point(s.position[:2])) for s in mine) for t in ticks)
    assert gap < SETTINGS.station_spacing, (corridor.id, gap)


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_the_stations_of_each_room_of_the_l_shaped_flat_see_nearly_all_its_walls(seed):
    # apartment seed 1's L-shaped room once had one station, in one arm, behind the plane of a wall of the
    # other: no station saw that wall or its window
    plan, _obstacles, stations = _stations("apartment", seed)
    for room in plan.levels[0].rooms:
        outline = Polygon(room.outline)
        ring = outline.buffer(-0.05).exterior
        targets = [ring.interpolate(d) for d in np.arange(0.0, ring.length, 0.2)]
        mine = [shapely.Point(s.position[:2]) for s in stations if s.room == room.id]
        seen = [any(LineString([p, q]).within(outline.buffer(1e-6)) for p in mine) for q in targets]
        assert np.mean(seen) >= 0.9, (room.id, np.mean(seen))
