"""What a measured hole is: a narrow hole with rays through it is a window when its unseen jamb can reach far
enough, and nothing when even the wall's faces leave no room for one."""
from scan2bim.openings.classify_holes import classify_hole
from scan2bim.openings.find_holes import THROUGH, Hole
from scan2bim.openings.measure_openings import Measured
from scan2bim.openings.settings import OpeningSettings

SETTINGS = OpeningSettings()
HOLE = Hole(THROUGH, 1.0, 1.25, 0.9, 1.8, 300, 0.8)


def _measured(limits):
    # 0.25 m of rays through a window whose start jamb an open door leaf hid from every station
    return Measured(1.0, 1.25, 0.9, 1.8, 1, unseen=("u0",), limits=limits)


def test_a_narrow_hole_whose_unseen_jamb_can_reach_an_opening_s_width_is_a_window():
    assert classify_hole(HOLE, _measured((("u0", 0.5),)), settings=SETTINGS) == ("window", None)


def test_a_narrow_hole_the_wall_s_faces_leave_no_room_to_widen_is_not_an_opening():
    assert classify_hole(HOLE, _measured((("u0", 0.95),)), settings=SETTINGS) is None
    assert classify_hole(HOLE, _measured(()), settings=SETTINGS) is None
