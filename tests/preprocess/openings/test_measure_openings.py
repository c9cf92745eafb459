"""Measuring an opening: around its hole on a dense scan, around its rays on a sparse one."""
import numpy as np

from scan2bim.handoff.model import Wall
from scan2bim.openings.adapt_openings import adapt_opening_settings
from scan2bim.openings.find_holes import THROUGH, Hole, face_rasters
from scan2bim.openings.measure_openings import measure_opening
from scan2bim.openings.project_to_wall import WallPoints, wall_frame
from scan2bim.openings.settings import OpeningSettings
from scan2bim.openings.trace_rays import WallRays

FRAME = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (5.0, 0.0), 0.2, 2.5), floor=0.0)


def _window_beside_a_cupboard(rng):
    """A window at 1.0-1.8 m, 1.0-2.0 m high, the rays through it, and no face beside it from 1.8 m to 3.0 m
    (a cupboard hid it): the hole ran on to 3.0 m."""
    u, v = np.meshgrid(np.arange(0.02, 5.0, 0.04), np.arange(0.02, 2.5, 0.04))
    u, v = u.ravel(), v.ravel()
    keep = ~(((u > 1.0) & (u < 1.8) & (v > 1.0) & (v < 2.0)) | ((u > 1.8) & (u < 3.0) & (v < 2.2)))
    near = WallPoints(u[keep], np.full(keep.sum(), 0.1), v[keep], np.zeros(keep.sum(), int))
    ru, rv = rng.uniform(1.02, 1.78, 80), rng.uniform(1.02, 1.98, 80)
    hole = Hole(THROUGH, 1.0, 3.0, 1.0, 2.0, 80, 0.4, seed=(1.0, 1.8, 1.0, 2.0))
    return near, hole, WallRays(ru, rv, np.zeros(0), np.zeros(0))


def test_a_sparse_scans_opening_ends_where_its_rays_end_when_no_face_is_seen_beside_it():
    near, hole, rays = _window_beside_a_cupboard(np.random.default_rng(5))
    m = measure_opening(near, FRAME, hole, rays, settings=OpeningSettings(edges_from="rays"))
    assert abs(m.u0 - 1.0) <= 0.05 and abs(m.u1 - 1.8) <= 0.05


def test_a_dense_scans_opening_keeps_the_holes_edge_there():
    near, hole, rays = _window_beside_a_cupboard(np.random.default_rng(5))
    m = measure_opening(near, FRAME, hole, rays, settings=OpeningSettings())
    assert abs(m.u0 - 1.0) <= 0.05 and m.u1 >= 2.9


def _both_faces(holes, hidden=(), step=0.02):
    """Points on both faces (n = +-0.1) of FRAME's wall except inside ``holes`` and ``hidden`` (u0, u1, v0, v1)."""
    u, v = np.meshgrid(np.arange(step / 2, 5.0, step), np.arange(step / 2, 2.5, step))
    u, v = u.ravel(), v.ravel()
    keep = np.ones(u.size, bool)
    for u0, u1, v0, v1 in tuple(holes) + tuple(hidden):
        keep &= ~((u > u0) & (u < u1) & (v > v0) & (v < v1))
    u, v = u[keep], v[keep]
    return np.r_[u, u], np.r_[np.full(u.size, 0.1), np.full(u.size, -0.1)], np.r_[v, v]


def _points(u, n, v):
    return WallPoints(np.asarray(u, float), np.asarray(n, float), np.asarray(v, float), np.zeros(len(u), int))


def test_a_line_of_points_inside_the_thickness_where_both_faces_run_on_is_not_the_jamb():
    # a scan line of the wall's far face, which the thickness band took in, 15 cm past the window's end jamb:
    # both faces show wall between it and the window, so it is not a reveal and the jamb stays where they stop
    window = (1.0, 2.0, 1.0, 2.0)
    u, n, v = _both_faces([window])
    line_v = np.arange(1.05, 1.95, 0.02)
    u, n, v = np.r_[u, np.full(line_v.size, 2.15)], np.r_[n, np.full(line_v.size, 0.075)], np.r_[v, line_v]
    hole = Hole(THROUGH, *window, 80, 0.4, seed=window, visible=window)
    m = measure_opening(_points(u, n, v), FRAME, hole, settings=OpeningSettings())
    assert abs(m.u1 - 2.0) <= 0.03 and abs(m.u0 - 1.0) <= 0.03


def test_a_true_reveal_where_the_faces_stop_still_measures_the_jamb():
    window = (1.0, 2.0, 1.0, 2.0)
    u, n, v = _both_faces([window])
    depth, height = np.meshgrid(np.arange(-0.07, 0.071, 0.01), np.arange(1.05, 1.95, 0.02))
    u = np.r_[u, np.full(depth.size, 2.005)]
    n, v = np.r_[n, depth.ravel()], np.r_[v, height.ravel()]
    hole = Hole(THROUGH, *window, 80, 0.4, seed=window, visible=window)
    m = measure_opening(_points(u, n, v), FRAME, hole, settings=OpeningSettings())
    assert abs(m.u1 - 2.005) <= 0.003 and "u1" not in m.unseen


def test_a_hole_grown_far_above_its_window_along_a_shadow_is_measured_where_its_rays_crossed():
    # a tall box hid the wall left of 0.6 m at every height; the hole crept up the strip between its shadow and
    # the face to 2.4 m: measured in the hole's rows, both jambs came out at its middle. Its start jamb is in the
    # shadow, so it is listed unseen, and the window reaches at least as far as the rays through it.
    window = (0.5, 1.4, 0.8, 1.7)
    u, n, v = _both_faces([window], hidden=[(0.0, 0.6, 0.0, 2.5)])
    strip = ~((u > 0.6) & (u < 0.68) & (v > 0.6) & (v < 2.4))
    u, n, v = u[strip], n[strip], v[strip]
    rng = np.random.default_rng(3)
    ru, rv = rng.uniform(0.68, 1.38, 300), rng.uniform(0.82, 1.68, 300)
    hole = Hole(THROUGH, 0.6, 1.4, 0.6, 2.4, 300, 0.3, seed=(0.68, 1.38, 0.8, 1.7), visible=(0.6, 1.4, 0.6, 2.4))
    m = measure_opening(_points(u, n, v), FRAME, hole, WallRays(ru, rv, np.zeros(0), np.zeros(0)),
                        settings=OpeningSettings())
    assert abs(m.u1 - 1.4) <= 0.03 and abs(m.v0 - 0.8) <= 0.03 and abs(m.v1 - 1.7) <= 0.03
    assert "u0" in m.unseen and m.u0 <= 0.69


def _window_with_a_shadowed_end(reveal_at, rays_beyond=False):
    """A window from 1.0 m whose end jamb stands at ``reveal_at`` (its reveal scanned across the thickness), the
    wall's faces hidden from 1.7 m (where the rays through it stopped) to 2.8 m: a shelf stood in front."""
    window = (1.0, reveal_at, 1.0, 2.0)
    u, n, v = _both_faces([window], hidden=[(1.7, 2.8, 0.0, 2.5)])
    depth, height = np.meshgrid(np.arange(-0.07, 0.071, 0.01), np.arange(1.05, 1.95, 0.02))
    u = np.r_[u, np.full(depth.size, reveal_at)]
    n, v = np.r_[n, depth.ravel()], np.r_[v, height.ravel()]
    rng = np.random.default_rng(4)
    ru, rv = rng.uniform(1.02, 1.68, 200), rng.uniform(1.02, 1.98, 200)
    if rays_beyond:         # another opening's rays just past the plane
        ru, rv = np.r_[ru, rng.uniform(reveal_at + 0.06, reveal_at + 0.2, 100)], np.r_[rv, rng.uniform(1.1, 1.9, 100)]
    hole = Hole(THROUGH, 1.0, 1.7, 1.0, 2.0, 200, 0.4, seed=(1.0, 1.7, 1.0, 2.0), visible=(1.0, 1.7, 1.0, 2.0),
                bound=(0.9, 2.8, 0.9, 2.1))
    return _points(u, n, v), hole, WallRays(ru, rv, np.zeros(0), np.zeros(0))


def test_a_jamb_beyond_where_the_rays_stopped_is_measured_on_its_reveal_up_to_where_the_faces_resume():
    near, hole, rays = _window_with_a_shadowed_end(2.3)
    m = measure_opening(near, FRAME, hole, rays, settings=OpeningSettings())
    assert abs(m.u1 - 2.3) <= 0.01 and "u1" not in m.unseen and abs(m.u0 - 1.0) <= 0.03


def test_a_reveal_with_rays_through_the_wall_beyond_it_is_another_opening_s_and_the_jamb_stays_unseen():
    near, hole, rays = _window_with_a_shadowed_end(2.3, rays_beyond=True)
    m = measure_opening(near, FRAME, hole, rays, settings=OpeningSettings())
    assert "u1" in m.unseen and m.u1 < 2.0


def test_a_scan_barely_sparser_than_the_reference_still_measures_a_jamb_on_its_reveal_beyond_the_rays():
    # 0.2 % sparser than reference_spacing: the settings scale by 1.002, and the edges are still looked for
    # around the hole, as on a dense scan (before, any spacing above the reference switched to edges_from "rays"
    # and left the jamb at where the rays stopped, 0.6 m short)
    settings = adapt_opening_settings(OpeningSettings(), 1.002 * OpeningSettings().reference_spacing)
    near, hole, rays = _window_with_a_shadowed_end(2.3)
    m = measure_opening(near, FRAME, hole, rays, settings=settings)
    assert abs(m.u1 - 2.3) <= 0.01 and "u1" not in m.unseen


def _window_over_a_table(rng):
    """A window at 1.0-2.0 m along, 0.9-2.0 m high, on one face; a table in front hides the face from 0.5 m to
    1.1 m high beneath and across it (its shadow, where its points' rays would have met the wall), so the
    rays through the window begin at 1.1 m and the face below stops at 0.5 m."""
    u, n, v = _both_faces([(1.0, 2.0, 0.9, 2.0)], hidden=[(0.6, 2.4, 0.5, 1.1)])
    ru, rv = rng.uniform(1.02, 1.98, 300), rng.uniform(1.12, 1.98, 300)
    su, sv = rng.uniform(0.6, 2.4, 3000), rng.uniform(0.5, 1.1, 3000)
    hole = Hole(THROUGH, 1.0, 2.0, 0.5, 2.0, 300, 0.5, seed=(1.0, 2.0, 1.1, 2.0), visible=(1.0, 2.0, 1.1, 2.0),
                bound=(1.0, 2.0, 0.5, 2.0))
    return _points(u, n, v), hole, WallRays(ru, rv, su, sv)


def test_a_sill_whose_face_stops_at_a_table_s_shadow_is_unseen_not_the_shadow_s_edge():
    near, hole, rays = _window_over_a_table(np.random.default_rng(6))
    rasters = face_rasters(near, rays, FRAME, settings=OpeningSettings())
    m = measure_opening(near, FRAME, hole, rays, settings=OpeningSettings(), rasters=rasters)
    assert "v0" in m.unseen and abs(m.v0 - 1.1) <= 0.05 and abs(m.v1 - 2.0) <= 0.03
    # without the shadow's cells, the face's last point below the table was the sill: 0.4 m low
    assert measure_opening(near, FRAME, hole, rays, settings=OpeningSettings()).v0 <= 0.55


def test_a_sill_whose_face_stops_at_the_opening_stays_measured_there():
    near, hole, rays = _window_over_a_table(np.random.default_rng(6))
    seen = WallRays(rays.u, rays.v, np.zeros(0), np.zeros(0))      # nothing in front: the face's end was seen
    rasters = face_rasters(near, seen, FRAME, settings=OpeningSettings())
    m = measure_opening(near, FRAME, hole, seen, settings=OpeningSettings(), rasters=rasters)
    assert "v0" not in m.unseen and m.v0 <= 0.55


def test_where_one_face_stops_short_at_a_shadow_the_jamb_is_the_other_face_s_edge():
    # a window at 1.0-2.0 m; the right face (n = -0.1) is hidden from 0.85 m to the jamb by an open leaf's shadow:
    # its points stop 15 cm short, and the mean of the two faces' edges put the jamb 7.5 cm out
    window = (1.0, 2.0, 0.8, 2.0)
    u, n, v = _both_faces([window])
    shadow = (n < 0) & (u > 0.85) & (u < 1.0)
    u, n, v = u[~shadow], n[~shadow], v[~shadow]
    rng = np.random.default_rng(8)
    ru, rv = rng.uniform(1.02, 1.98, 300), rng.uniform(0.82, 1.98, 300)
    hole = Hole(THROUGH, 1.0, 2.0, 0.8, 2.0, 300, 0.5, seed=(1.0, 2.0, 0.8, 2.0))
    m = measure_opening(_points(u, n, v), FRAME, hole, WallRays(ru, rv, np.zeros(0), np.zeros(0)),
                        settings=OpeningSettings())
    assert abs(m.u0 - 1.0) <= 0.02 and abs(m.u1 - 2.0) <= 0.02


def test_a_hole_running_past_a_jamb_beside_a_shadow_is_measured_again_over_the_rays_not_a_thin_band():
    # the hole ran 0.4 m past the start jamb, where a shelf hid the face beside the window at 0.75-0.85 m: in
    # the hole's columns the faces there stop at the shelf's shadow, so the first measure puts the sill at
    # 0.75 m and the head at 0.85 m. Measured again in that thin band alone, the start jamb's reveal had too few
    # points and its face stopped at the shadow, 0.4 m out; measured again over the rays, it is the reveal
    window = (1.0, 2.0, 0.3, 1.3)
    u, n, v = _both_faces([window], hidden=[(0.6, 1.0, 0.75, 0.85)])
    depth, height = np.meshgrid(np.arange(-0.07, 0.071, 0.035), np.arange(0.35, 1.26, 0.05))
    across, along = np.meshgrid(np.arange(-0.07, 0.071, 0.035), np.arange(1.05, 1.96, 0.05))
    u = np.r_[u, np.full(depth.size, 1.0), np.full(depth.size, 2.0), along.ravel(), along.ravel()]
    n = np.r_[n, depth.ravel(), depth.ravel(), across.ravel(), across.ravel()]
    v = np.r_[v, height.ravel(), height.ravel(), np.full(along.size, 0.3), np.full(along.size, 1.3)]
    rng = np.random.default_rng(6)
    ru, rv = rng.uniform(1.02, 1.98, 300), rng.uniform(0.32, 1.28, 300)
    hole = Hole(THROUGH, 0.6, 2.0, 0.3, 1.3, 300, 0.5, seed=window, visible=(0.6, 2.0, 0.3, 1.3))
    m = measure_opening(_points(u, n, v), FRAME, hole, WallRays(ru, rv, np.zeros(0), np.zeros(0)),
                        settings=OpeningSettings())
    assert abs(m.u0 - 1.0) <= 0.01 and abs(m.u1 - 2.0) <= 0.01
    assert abs(m.v0 - 0.3) <= 0.01 and abs(m.v1 - 1.3) <= 0.01 and m.unseen == ()


def test_a_face_scanned_in_columns_5_cm_apart_puts_each_jamb_half_a_column_in_from_its_last_column():
    # one face of the wall, scanned from afar: columns 5 cm apart, 1 cm high rows, at five offsets to the
    # window's jambs (1.0 and 2.0 m). Its last column beside a jamb stands 0-5 cm outside it; half a column in,
    # the jamb is at most 2.5 cm off and 1.25 cm on average, where the last columns were 2.5 cm on average
    rng = np.random.default_rng(8)
    window, errors = (1.0, 2.0, 1.0, 2.0), []
    for phase in (0.003, 0.013, 0.023, 0.033, 0.043):
        u, v = [g.ravel() for g in np.meshgrid(np.arange(phase, 5.0, 0.05), np.arange(0.005, 2.5, 0.01))]
        keep = ~((u > window[0]) & (u < window[1]) & (v > window[2]) & (v < window[3]))
        u, v = u[keep] + rng.normal(0.0, 0.001, keep.sum()), v[keep]
        hole = Hole(THROUGH, *window, 80, 0.4, seed=window, visible=window)
        m = measure_opening(_points(u, np.full(u.size, 0.1), v), FRAME, hole, settings=OpeningSettings())
        errors += [m.u0 - window[0], m.u1 - window[1]]
    errors = np.abs(errors)
    assert errors.max() <= 0.026 and errors.mean() <= 0.015


def test_a_sill_and_head_on_a_face_seen_in_columns_23_cm_apart_are_measured_between_the_jambs():
    # a face seen at a grazing angle, as columns 23 cm apart, beside and under and over a window (1.0-2.05 m,
    # sill 1.09, head 2.70 m); the start jamb's reveal seen face-on; no ray through it, entries only near the
    # end. The hole ran on past the end jamb and down and up the sparse face. Measured in its columns, the face
    # beside the window put the sill and head at mid-height; measured again in a thin band, no column stood
    # in it: both were left unseen, at the hole's 0.24 and 2.88 m, and the window read as a doorway. Between
    # the jambs, over the hole's rows, the face's columns under and over the window show both
    frame = wall_frame(Wall("W1", "Level 0", (0.0, 0.0), (5.0, 0.0), 0.4, 2.9), floor=0.0)
    window = (1.0, 2.05, 1.09, 2.70)
    for phase in (0.05, 0.1, 0.15, 0.2):
        u, v = [g.ravel() for g in np.meshgrid(np.arange(phase, 5.0, 0.23), np.arange(0.005, 2.9, 0.04))]
        keep = ~((u > window[0]) & (u < window[1]) & (v > window[2]) & (v < window[3]))
        depth, height = np.meshgrid(np.arange(-0.18, -0.03, 0.03), np.arange(1.1, 2.7, 0.05))
        u = np.r_[u[keep], np.full(depth.size, 1.0)]
        n, v = np.r_[np.full(keep.sum(), -0.2), depth.ravel()], np.r_[v[keep], height.ravel()]
        hole = Hole(THROUGH, 1.0, 2.52, 0.24, 2.88, 0, 0.05, seed=(1.76, 2.0, 1.12, 2.56), entries=92,
                    visible=(1.0, 2.52, 0.24, 2.88))
        m = measure_opening(_points(u, n, v), frame, hole, settings=OpeningSettings())
        assert abs(m.v0 - 1.09) <= 0.01 and abs(m.v1 - 2.70) <= 0.03 and m.unseen == (), phase
        assert abs(m.u0 - 1.0) <= 0.01 and 2.05 <= m.u1 <= 2.05 + 0.23, phase
