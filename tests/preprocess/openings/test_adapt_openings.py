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


def test_points_twice_as_far_apart_get_cells_and_bands_twice_as_large():
    s = adapt_opening_settings(BASE, 2 * BASE.reference_spacing)
    for name in ("cell", "max_closing", "face_inside", "face_outside", "face_search", "beyond_margin"):
        assert math.isclose(getattr(s, name), 2 * getattr(BASE, name)), name


def test_counts_on_an_area_fall_with_the_square_and_rays_and_reveals_with_the_factor():
    s = adapt_opening_settings(BASE, 2 * BASE.reference_spacing)
    assert s.min_face_points == round(BASE.min_face_points / 4)
    assert s.min_reveal_points == round(BASE.min_reveal_points / 2)
    assert s.min_through_rays == round(BASE.min_through_rays / 2)


def test_a_very_sparse_scan_is_scaled_at_most_max_adapt_scale_and_keeps_a_few_points_per_count():
    s = adapt_opening_settings(BASE, 100 * BASE.reference_spacing)
    assert math.isclose(s.face_inside, BASE.face_inside * BASE.max_adapt_scale)
    assert min(s.min_face_points, s.min_reveal_points, s.min_leaf_points, s.min_edge_points,
               s.min_through_rays) >= BASE.min_adapt_count


def test_the_cells_of_a_sparse_scan_stay_small_enough_for_the_narrowest_opening():
    s = adapt_opening_settings(BASE, 0.05)
    assert s.cell < BASE.cell * 0.05 / BASE.reference_spacing
    assert s.min_width / s.cell >= BASE.min_width_cells


def test_a_sparse_scans_openings_are_measured_around_their_rays():
    assert BASE.edges_from == "hole" and adapt_opening_settings(BASE, 0.05).edges_from == "rays"


def test_a_sparse_scans_widest_opening_allows_for_its_coarser_cells_at_both_edges():
    s = adapt_opening_settings(BASE, 0.03)
    assert math.isclose(s.max_width, BASE.max_width + 2 * s.cell)
