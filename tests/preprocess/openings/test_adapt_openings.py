"""The openings settings scaled for a sparse scan, as the wall stage's are."""
import math

import pytest

from scan2bim.openings.adapt_openings import adapt_opening_settings
from scan2bim.openings.settings import OpeningSettings

BASE = OpeningSettings()


@pytest.mark.parametrize("spacing", [0.005, 0.015, float("nan")])
def test_a_dense_scan_or_an_unknown_spacing_keeps_the_settings(spacing):
    assert adapt_opening_settings(BASE, spacing) == BASE


def test_switching_the_adaptation_off_keeps_the_settings_of_a_sparse_scan():
    off = OpeningSettings(adapt_to_spacing=False)
    assert adapt_opening_settings(off, 0.05) == off


def test_points_three_times_farther_apart_get_cells_and_bands_three_times_larger():
    s = adapt_opening_settings(BASE, 3 * BASE.reference_spacing)
    for name in ("cell", "max_closing", "face_inside", "face_outside", "face_search", "beyond_margin"):
        assert math.isclose(getattr(s, name), 3 * getattr(BASE, name)), name


def test_counts_on_an_area_fall_with_the_square_and_rays_with_the_factor():
    s = adapt_opening_settings(BASE, 2 * BASE.reference_spacing)
    assert s.min_face_points == round(BASE.min_face_points / 4)
    assert s.min_reveal_points == round(BASE.min_reveal_points / 4)
    assert s.min_through_rays == round(BASE.min_through_rays / 2)


def test_a_very_sparse_scan_is_scaled_at_most_max_adapt_scale_and_keeps_a_few_points_per_count():
    s = adapt_opening_settings(BASE, 100 * BASE.reference_spacing)
    assert math.isclose(s.cell, BASE.cell * BASE.max_adapt_scale)
    assert min(s.min_face_points, s.min_reveal_points, s.min_leaf_points, s.min_edge_points,
               s.min_through_rays) >= BASE.min_adapt_count
