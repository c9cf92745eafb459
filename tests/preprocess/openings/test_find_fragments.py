"""Pieces of one wall: collinear walls with rays through the gap between their ends."""
import numpy as np

from scan2bim.handoff.model import Wall
from scan2bim.openings.find_fragments import find_fragments
from scan2bim.openings.project_to_wall import wall_frame
from scan2bim.openings.settings import OpeningSettings
from scan2bim.openings.trace_rays import WallRays

SETTINGS = OpeningSettings()
NONE = np.zeros(0)
PIECES = [Wall("W1", "Level 0", (0.0, 0.0), (2.0, 0.0), 0.2, 2.5), Wall("W2", "Level 0", (2.9, 0.0), (5.0, 0.0), 0.2, 2.5)]


def _rays_in_the_gap(count):
    """The rays at each piece: ``count`` through the gap between them, seen along the first piece."""
    u = np.linspace(2.1, 2.8, count)
    return [WallRays(u, np.full(count, 1.0), NONE, NONE), WallRays(NONE, NONE, NONE, NONE)]


def test_collinear_pieces_with_rays_through_the_gap_between_them_are_one_wall_to_merge():
    frames = [wall_frame(w, floor=0.0) for w in PIECES]
    assert find_fragments(frames, PIECES, _rays_in_the_gap(40), settings=SETTINGS) == (("W1", "W2"),)


def test_a_gap_fewer_rays_pass_through_than_an_opening_needs_is_no_merge():
    frames = [wall_frame(w, floor=0.0) for w in PIECES]
    few = SETTINGS.min_through_rays - 1
    assert find_fragments(frames, PIECES, _rays_in_the_gap(few), settings=SETTINGS) == ()


def test_pieces_with_a_wall_standing_across_the_gap_are_two_walls():
    across = Wall("W3", "Level 0", (2.45, -3.0), (2.45, 3.0), 0.12, 2.5)
    frames = [wall_frame(w, floor=0.0) for w in PIECES]
    assert find_fragments(frames, PIECES + [across], _rays_in_the_gap(40), settings=SETTINGS) == ()


def test_a_wall_ending_just_short_of_the_gap_does_not_stand_across_it():
    # its body ends 4 cm from the gap's line: half its width would carry a square or round end across it
    short = Wall("W3", "Level 0", (2.06, 3.0), (2.06, 0.04), 0.12, 2.5)
    frames = [wall_frame(w, floor=0.0) for w in PIECES]
    assert find_fragments(frames, PIECES + [short], _rays_in_the_gap(40), settings=SETTINGS) == (("W1", "W2"),)
