"""draw_preview: one PNG per level, the density stored for later redraws."""
import numpy as np

from scan2bim.handoff.read_handoff import read_handoff
from scan2bim.preview.draw_preview import density_file, load_density, save_density, write_previews
from scan2bim.walls.plan_raster import Raster


def test_the_sample_handoff_is_drawn_as_one_png_per_level(sample_handoff, tmp_path):
    handoff = read_handoff(sample_handoff)
    paths = write_previews(handoff, tmp_path)
    assert [p.name for p in paths] == ["level_%d.png" % i for i in range(len(handoff.manifest.levels))]
    data = paths[0].read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20000


def test_a_density_raster_survives_its_round_trip(tmp_path):
    r = Raster(1.5, -2.0, 0.05, np.arange(12, dtype=np.int32).reshape(3, 4))
    save_density(r, density_file(tmp_path, 0))
    back = load_density(density_file(tmp_path, 0))
    assert (back.x0, back.y0, back.cell) == (1.5, -2.0, 0.05) and back.values.tolist() == r.values.tolist()
    assert load_density(density_file(tmp_path, 1)) is None


def test_an_opening_edge_no_station_saw_is_marked_at_that_jamb(sample_handoff):
    import dataclasses

    from scan2bim.preview.draw_preview import draw_level
    handoff = read_handoff(sample_handoff)
    window = handoff.windows[0]
    hidden = dataclasses.replace(window, unseen_edges=("end",), confidence=0.75)
    level = next(lv for lv in handoff.manifest.levels if lv.name == window.level)
    host = next(w for w in handoff.walls if w.id == window.host_wall_id)

    def marks(h):
        fig = draw_level(h, level)
        return [t.get_position() for t in fig.axes[0].texts if t.get_text() == "?"]

    assert marks(handoff) == []
    (mark,) = marks(dataclasses.replace(handoff, windows=(hidden,) + handoff.windows[1:]))
    d = np.subtract(host.end, host.start) / host.length
    end_jamb = np.asarray(window.position) + d * window.width / 2
    assert np.allclose(mark, end_jamb)


def test_an_unseen_jamb_s_reach_is_drawn_along_its_wall_from_the_jamb(sample_handoff):
    import dataclasses

    from scan2bim.preview.draw_preview import draw_level
    handoff = read_handoff(sample_handoff)
    window = handoff.windows[0]
    level = next(lv for lv in handoff.manifest.levels if lv.name == window.level)
    host = next(w for w in handoff.walls if w.id == window.host_wall_id)

    def reaches(opening):
        fig = draw_level(dataclasses.replace(handoff, windows=(opening,) + handoff.windows[1:]), level)
        return [np.column_stack(line.get_data()) for line in fig.axes[0].lines if line.get_gid() == "unseen_reach"]

    assert reaches(dataclasses.replace(window, unseen_edges=("end",))) == []     # no bound known: no line
    (line,) = reaches(dataclasses.replace(window, unseen_edges=("start",), unseen_reach=(("start", 0.3),)))
    d = np.subtract(host.end, host.start) / host.length
    start_jamb = np.asarray(window.position) - d * window.width / 2
    assert np.allclose(line, [start_jamb, start_jamb - 0.3 * d])


def test_stretches_of_wall_no_station_saw_survive_their_round_trip(tmp_path):
    from scan2bim.preview.draw_preview import hidden_file, load_hidden, save_hidden
    patches = (("L0-W6", 4.08, 5.4, 0.0, 2.24), ("L0-W2", 0.5, 1.25, 0.3, 1.9))
    save_hidden(patches, hidden_file(tmp_path, 0))
    assert load_hidden(hidden_file(tmp_path, 0)) == patches
    assert load_hidden(hidden_file(tmp_path, 1)) == ()


def test_a_stretch_of_wall_no_station_saw_is_hatched_over_that_stretch_of_its_host(sample_handoff):
    from scan2bim.preview.draw_preview import HIDDEN_COLOUR, draw_level
    handoff = read_handoff(sample_handoff)
    wall = handoff.walls[0]
    level = next(lv for lv in handoff.manifest.levels if lv.name == wall.level)

    def hatched(patches):
        fig = draw_level(handoff, level, hidden=patches)
        return [p for p in fig.axes[0].patches if p.get_hatch() and
                np.allclose(p.get_edgecolor()[:3], matplotlib.colors.to_rgb(HIDDEN_COLOUR))], fig

    import matplotlib.colors
    assert hatched(())[0] == []
    (band,), fig = hatched(((wall.id, 1.0, 2.0, 0.0, 2.1),))
    d = np.subtract(wall.end, wall.start) / wall.length
    along = (band.get_xy()[:, :2] - np.asarray(wall.start)) @ d
    assert np.isclose(along.min(), 1.0) and np.isclose(along.max(), 2.0)
    assert "no station saw (1)" in fig.axes[0].get_title()
