"""Hand-offs for the IFC tests: the bundled sample and a larger two-storey office.

The simulator's truths (twostorey, nonmanhattan) are built from its floor plan
without scanning. The office has every kind of junction: L corners of exterior walls, T
junctions of partitions and corridor walls, an X crossing and, upstairs, an
angled wall butting into two walls.
"""
import numpy as np
import pytest

from scan2bim.handoff.model import DOOR, WINDOW, Handoff, Level, Manifest, Opening, Wall
from scan2bim.handoff.read_handoff import read_handoff
from scan2bim.handoff.write_handoff import write_handoff
from scan2bim.rooms.detect_rooms import add_rooms
from scan2bim.simulate.build_floor_plan import build_floor_plan
from scan2bim.simulate.make_truth import make_truth
from scan2bim.simulate.presets import get_preset
from scan2bim.simulate.settings import SimulateSettings
from tests.conftest import SAMPLE_HANDOFF

LEVELS = (Level("Level 0", 0.0, 2.8), Level("Level 1", 3.1, 2.7))
EXTERIOR, CORRIDOR, PARTITION = 0.35, 0.15, 0.1


def _walls(level, lines, width, exterior=False):
    return [Wall("%s%d" % ("G" if level == "Level 0" else "U", hash_), level, a, b, width,
                 LEVELS[0].height if level == "Level 0" else LEVELS[1].height, exterior=exterior)
            for hash_, (a, b) in lines]


def office_walls():
    """The office's walls: a 20 × 12 m shell, a corridor from y = 5 to 7 and rooms off it."""
    walls = []
    for level, first in (("Level 0", 0), ("Level 1", 100)):
        shell = [((0.0, 0.0), (20.0, 0.0)), ((20.0, 0.0), (20.0, 12.0)), ((20.0, 12.0), (0.0, 12.0)),
                 ((0.0, 12.0), (0.0, 0.0))]
        corridor = [((0.0, 5.0), (20.0, 5.0)), ((0.0, 7.0), (20.0, 7.0))]
        walls += _walls(level, enumerate(shell, first + 1), EXTERIOR, exterior=True)
        walls += _walls(level, enumerate(corridor, first + 5), CORRIDOR)
        if level == "Level 0":
            partitions = [((5.0, 0.0), (5.0, 5.0)), ((10.0, 0.0), (10.0, 5.0)), ((15.0, 0.0), (15.0, 5.0)),
                          ((6.0, 7.0), (6.0, 12.0)), ((12.0, 7.0), (12.0, 12.0)),
                          ((15.0, 2.5), (20.0, 2.5)), ((17.5, 0.0), (17.5, 5.0))]  # the last two cross (X)
        else:
            partitions = [((10.0, 0.0), (10.0, 5.0)), ((12.0, 7.0), (12.0, 12.0)),
                          ((12.0, 7.0), (20.0, 10.0))]  # an angled wall from one T to another
        walls += _walls(level, enumerate(partitions, first + 7), PARTITION)
    return walls


def office_openings(walls):
    """Windows in the shell's long walls and a door in each corridor wall."""
    by_id = {w.id: w for w in walls}
    found = []
    for level, first in (("Level 0", 0), ("Level 1", 100)):
        south, north = by_id["%s%d" % ("G" if first == 0 else "U", first + 1)], \
            by_id["%s%d" % ("G" if first == 0 else "U", first + 3)]
        for i, x in enumerate((2.5, 7.5, 12.5)):
            # the first window's end jamb hidden from every station, the wall's face resuming 0.35 m past it
            unseen = ("end",) if i == 0 else ()
            found.append(Opening("N%d" % (first + i), WINDOW, south.id, level, (x, 0.0), 1.2, 1.4, 0.9,
                                 confidence=1.0 - 0.25 * len(unseen), unseen_edges=unseen,
                                 unseen_reach=(("end", 0.35),) if unseen else ()))
            found.append(Opening("N%d" % (first + 10 + i), WINDOW, north.id, level, (x + 1.0, 12.0), 1.0, 1.2, 1.0))
        for i, wall_no in enumerate((5, 6)):
            host = by_id["%s%d" % ("G" if first == 0 else "U", first + wall_no)]
            found.append(Opening("D%d" % (first + i), DOOR, host.id, level, (3.0, host.start[1]), 0.9, 2.1, 0.0))
    return found


def office_handoff():
    """The office as a hand-off (without rooms), local origin in a projected CRS."""
    walls = office_walls()
    openings = office_openings(walls)
    return Handoff(Manifest(levels=LEVELS, origin=(691000.0, 5335000.0, 412.5), crs="EPSG:25832"),
                   walls=tuple(walls), windows=tuple(o for o in openings if o.kind == WINDOW),
                   doors=tuple(o for o in openings if o.kind == DOOR))


@pytest.fixture(scope="session")
def office_folder(tmp_path_factory):
    """The office hand-off written (and so validated) as a folder."""
    return write_handoff(office_handoff(), tmp_path_factory.mktemp("office") / "handoff")


def simulated_truth(preset, seed=0):
    """The truth hand-off that ``scan2bim simulate --preset PRESET --seed SEED`` writes, without the scan."""
    settings = SimulateSettings()
    plan_seed = np.random.SeedSequence(seed).spawn(4)[0]  # the plan's share of the seed, as simulate_scan draws it
    plan = build_floor_plan(get_preset(preset), rng=np.random.default_rng(plan_seed), settings=settings)
    return make_truth(plan, command="scan2bim simulate --preset %s --seed %d" % (preset, seed), settings=settings,
                      georeferenced=get_preset(preset).georeferenced)


@pytest.fixture(scope="session", params=["two_rooms", "office", "twostorey_truth", "nonmanhattan_truth"])
def handoff(request, office_folder):
    """Each test hand-off with its rooms: the sample and the office (rooms found from the walls), and two
    simulator truths (rooms as the simulator drew them)."""
    if request.param.endswith("_truth"):
        return simulated_truth(request.param[:-len("_truth")])
    folder = SAMPLE_HANDOFF if request.param == "two_rooms" else office_folder
    return add_rooms(read_handoff(folder))
