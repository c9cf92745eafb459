"""Patches of wall face no station saw, large enough to hide a window or door, are reported."""
import numpy as np

from scan2bim.openings.find_hidden_faces import find_hidden_faces
from scan2bim.openings.find_holes import FaceRasters
from scan2bim.openings.settings import OpeningSettings

CELL = 0.04
SETTINGS = OpeningSettings()


def _wall(shadows, rays=()):
    """Face cells of a 4 m by 2.4 m wall: seen everywhere but in ``shadows`` (u0, u1, v0, v1, m), which lie in a
    shadow; cells in ``rays`` had rays through them."""
    solid = np.ones((100, 60), dtype=bool)
    hidden = np.zeros_like(solid)
    through = np.zeros(solid.shape, dtype=int)
    for u0, u1, v0, v1 in shadows:
        box = (slice(int(round(u0 / CELL)), int(round(u1 / CELL))), slice(int(round(v0 / CELL)), int(round(v1 / CELL))))
        solid[box], hidden[box] = False, True
    for u0, u1, v0, v1 in rays:
        box = (slice(int(round(u0 / CELL)), int(round(u1 / CELL))), slice(int(round(v0 / CELL)), int(round(v1 / CELL))))
        hidden[box], through[box] = False, 1
    return FaceRasters(CELL, solid, through, np.zeros_like(through), hidden, np.zeros_like(solid))


def test_a_wardrobe_s_shadow_is_reported_with_its_extent():
    (patch,) = find_hidden_faces(_wall([(0.8, 2.0, 0.0, 2.0)]), settings=SETTINGS)
    assert np.allclose(patch, (0.8, 2.0, 0.0, 2.0))


def test_a_sideboard_s_low_shadow_and_a_narrow_post_s_cannot_hide_an_opening_and_are_not_reported():
    assert find_hidden_faces(_wall([(0.8, 2.0, 0.0, 0.9), (3.0, 3.4, 0.0, 2.4)]), settings=SETTINGS) == ()


def test_a_shadow_beside_an_opening_is_left_to_the_opening_s_unseen_edge():
    rasters = _wall([(0.8, 2.0, 0.0, 2.0)], rays=[(2.0, 2.8, 0.8, 2.0)])
    assert find_hidden_faces(rasters, settings=SETTINGS, openings=[(2.0, 2.8, 0.8, 2.0)]) == ()


def test_where_another_wall_meets_this_one_its_face_is_not_a_hidden_patch():
    rasters = _wall([(3.5, 4.0, 0.0, 2.4), (3.1, 3.5, 0.0, 2.4)])
    assert len(find_hidden_faces(rasters, settings=SETTINGS)) == 1
    assert find_hidden_faces(rasters, settings=SETTINGS, blocked=[(3.5, np.inf)]) == ()
