"""Simulated scans look like real ones: walls where the truth has them, no glass,
points outside through the windows, one station index per point."""
import dataclasses
from pathlib import Path

import matplotlib
import numpy as np
import pytest
import shapely
from shapely.geometry import LineString, Polygon

from scan2bim.simulate.presets import PRESETS
from scan2bim.simulate.settings import SimulateSettings
from scan2bim.simulate.simulate_scan import simulate_scan

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after choosing the Agg backend)

#: Coarse scans keep the tests quick; the truth does not depend on the resolution.
COARSE = SimulateSettings(resolution_factor=5.0)
_CACHE = {}


def coarse_scan(name, seed=0, settings=COARSE):
    key = (name, seed, settings)
    if key not in _CACHE:
        _CACHE[key] = simulate_scan(name, seed=seed, settings=settings)
    return _CACHE[key]


def draw_plan(scan, path):
    """A top view of each storey's points (a slice between floor and ceiling, black; outside points
    under the lowest storey, blue) with the true wall outlines (red), openings and stations over it."""
    levels = scan.truth.manifest.levels
    fig, axes = plt.subplots(1, len(levels), figsize=(9 * len(levels), 9), squeeze=False)
    local = scan.points - np.asarray(scan.origin)
    outer = Polygon(scan.plan.outer)
    x0, y0, x1, y1 = outer.buffer(8.0).bounds
    outside = np.array([o.cls == "outside" for o in scan.objects])[scan.label]
    for ax, level in zip(axes[0], levels):
        z = local[:, 2]
        keep = (z > level.elevation + 0.2) & (z < level.elevation + level.height - 0.2)
        keep &= (local[:, 0] > x0) & (local[:, 0] < x1) & (local[:, 1] > y0) & (local[:, 1] < y1)
        pts = local[keep & ~outside]
        ax.scatter(pts[:, 0], pts[:, 1], s=0.15, c="k", alpha=0.25, linewidths=0)
        if levels.index(level) == 0:
            far = local[outside & (local[:, 0] > x0) & (local[:, 0] < x1) & (local[:, 1] > y0) & (local[:, 1] < y1)]
            ax.scatter(far[:, 0], far[:, 1], s=0.15, c="tab:blue", alpha=0.25, linewidths=0)
        for w in scan.truth.walls:
            if w.level == level.name:
                solid = LineString([w.start, w.end]).buffer(w.width / 2, cap_style="flat")
                ax.plot(*solid.exterior.xy, color="red", lw=0.5)
        for o in scan.truth.windows + scan.truth.doors:
            if o.level == level.name:
                ax.plot(*o.position, "s" if o.kind == "window" else "o", mfc="none", ms=5,
                        color="tab:blue" if o.kind == "window" else "tab:green")
        mine = scan.station_levels == levels.index(level)
        st = scan.station_positions[mine] - np.asarray(scan.origin)
        ax.plot(st[:, 0], st[:, 1], "m^")
        ax.set_aspect("equal")
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_title("%s %s (seed %d): %d points" % (scan.preset, level.name, scan.seed, len(scan.points)))
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return Path(path)


def _classes(scan):
    return np.array([o.cls for o in scan.objects])[scan.label]


def test_the_same_seed_gives_the_same_scan_and_another_seed_another():
    a = coarse_scan("small", 3)
    b = simulate_scan("small", seed=3, settings=COARSE)
    assert np.array_equal(a.points, b.points) and np.array_equal(a.station, b.station)
    assert a.truth == b.truth
    assert not np.array_equal(a.points[:100], coarse_scan("small", 4).points[:100])


def test_the_truth_does_not_depend_on_the_scan_resolution():
    fine = simulate_scan("small", seed=3, settings=SimulateSettings(resolution_factor=3.0))
    coarse = coarse_scan("small", 3).truth
    for part in ("walls", "windows", "doors", "rooms"):
        assert getattr(fine.truth, part) == getattr(coarse, part)
    assert fine.truth.manifest.levels == coarse.manifest.levels
    assert len(fine.points) > len(coarse_scan("small", 3).points)


def test_every_point_has_a_station_inside_a_room_at_scanner_height():
    scan = coarse_scan("twostorey")
    assert scan.points.dtype == np.float64 and scan.station.shape == (len(scan.points),)
    assert set(np.unique(scan.station)) == set(range(len(scan.station_positions)))
    levels = scan.truth.manifest.levels
    for pos, k in zip(scan.station_positions - np.asarray(scan.origin), scan.station_levels):
        rooms = [Polygon(r.outline) for r in scan.truth.rooms if r.level == levels[k].name]
        assert any(p.contains(shapely.Point(pos[:2])) for p in rooms)
        assert 1.2 <= pos[2] - levels[k].elevation <= 1.8


def test_a_georeferenced_scan_is_offset_and_the_truth_is_local():
    scan = coarse_scan("office")
    assert scan.points[:, 0].min() > 499000 and scan.points[:, 1].min() > 5399000
    local = scan.points - np.asarray(scan.origin)
    assert np.abs(local[:, :2]).max() < 200


@pytest.mark.parametrize("name", ["small", "nonmanhattan", "cluttered"])
def test_wall_points_lie_on_the_true_wall_faces(name):
    scan = coarse_scan(name)
    local = (scan.points - np.asarray(scan.origin))[_classes(scan) == "wall"]
    walls = scan.truth.walls
    lines = shapely.linestrings([[w.start, w.end] for w in walls])
    dist = shapely.distance(lines[:, None], shapely.points(local[:, :2])[None, :]).min(axis=0)
    half = np.array([w.width / 2 for w in walls])
    nearest = shapely.distance(lines[:, None], shapely.points(local[:, :2])[None, :]).argmin(axis=0)
    assert np.mean(np.abs(dist - half[nearest]) < 0.02) > 0.98


def _around_windows(scan):
    """Per true window: the window, half its host's thickness, and every point's position along the host from
    the window's centre, across it from its centre-line and above the window's floor."""
    local = scan.points - np.asarray(scan.origin)
    floors = {lv.name: lv.elevation for lv in scan.truth.manifest.levels}
    walls = {w.id: w for w in scan.truth.walls}
    for win in scan.truth.windows:
        w = walls[win.host_wall_id]
        u = (np.asarray(w.end) - np.asarray(w.start)) / w.length
        rel = local[:, :2] - np.asarray(win.position)
        yield win, w.width / 2, rel @ u, rel @ np.array([-u[1], u[0]]), local[:, 2] - floors[win.level]


def _pane(win, along, z, inset):
    """Whether each point lies within ``win``'s opening, ``inset`` in from its edges."""
    return (np.abs(along) < win.width / 2 - inset) & (z > win.sill + inset) & (z < win.sill + win.height - inset)


def test_window_glass_returns_no_points():
    scan = coarse_scan("office", settings=dataclasses.replace(COARSE, outlier_share=0.0))
    for win, half, along, across, z in _around_windows(scan):
        assert not np.any(_pane(win, along, z, 0.03) & (np.abs(across) < half - 0.01)), win.id


def test_window_frames_when_asked_stand_in_the_middle_of_the_wall_around_glass_that_returns_nothing():
    frame = 0.06
    scan = coarse_scan("office", settings=dataclasses.replace(COARSE, outlier_share=0.0, window_frame_width=frame))
    on_frames = 0
    for win, half, along, across, z in _around_windows(scan):
        assert not np.any(_pane(win, along, z, frame + 0.03) & (np.abs(across) < half - 0.01)), win.id
        # what lies in the opening, inside the wall's thickness (clear of the reveals), is the frame: 7 cm deep
        # about the centre-line
        held = _pane(win, along, z, 0.02) & ~_pane(win, along, z, frame + 0.03) & (np.abs(across) < half - 0.01)
        assert not held.any() or np.mean(np.abs(across[held]) <= 0.035 + 0.015) > 0.99, win.id
        on_frames += int(held.sum())
    assert on_frames > 500
    plain = coarse_scan("office", settings=dataclasses.replace(COARSE, outlier_share=0.0))
    assert len(plain.points) != len(scan.points)        # the frames are there only when asked for


def test_rays_through_the_windows_return_outside_points():
    scan = coarse_scan("small")
    local = scan.points - np.asarray(scan.origin)
    outside = _classes(scan) == "outside"
    assert outside.sum() > 100
    beyond = ~shapely.contains_xy(Polygon(scan.plan.outer).buffer(0.5), local[outside, 0], local[outside, 1])
    assert beyond.mean() > 0.9


def test_furniture_hides_parts_of_the_walls_in_the_cluttered_preset():
    scan = coarse_scan("cluttered")
    classes = _classes(scan)
    assert {"table", "clutter", "door"} <= set(classes)
    assert np.mean(np.isin(classes, ["table", "bookcase", "clutter"])) > 0.03


@pytest.mark.parametrize("name", sorted(PRESETS))
def test_a_top_view_of_each_preset_shows_its_walls(name, tmp_path):
    if name == "large":
        scan = simulate_scan(name, seed=0, settings=SimulateSettings(resolution_factor=10.0))
    else:
        scan = coarse_scan(name)
    png = draw_plan(scan, tmp_path / ("%s.png" % name))
    assert png.stat().st_size > 10000
