"""Draw one plan PNG per level of a hand-off, for a person to check the result.

Each plan shows the point density of the storey's wall slice seen from above
(when known), the walls drawn with their thickness and their ids, the windows
(thin lines in the wall) and doors (the leaf and its swing arc where the leaf
was seen) with architect's plan symbols, a red ``?`` at each opening edge no
station saw, the stretches of wall whose face no station saw where a window
or door may hide (hatched orange), and the rooms with their names and areas.
The density and those stretches are stored beside the PNGs
(``density_<n>.npz``, ``hidden_<n>.json``) so that ``scan2bim preview`` can
redraw the plans later without the cloud.
"""
import json
import logging
from pathlib import Path

import numpy as np

from ..handoff.model import EDGE_OUTWARD

log = logging.getLogger(__name__)

WALL_COLOUR = "#2b4c7e"
EXTERIOR_COLOUR = "#7e2b2b"
ASSUMED_COLOUR = "#c98a8a"
OPENING_COLOUR = "#1a8a3a"


def _pyplot():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def density_file(folder, index):
    """The path of level ``index``'s stored density raster in the preview ``folder``."""
    return Path(folder) / ("density_%d.npz" % index)


def save_density(raster, path):
    """Store a density :class:`~scan2bim.walls.plan_raster.Raster` as a small ``.npz``."""
    np.savez_compressed(path, x0=raster.x0, y0=raster.y0, cell=raster.cell, values=raster.values.astype(np.int32))


def load_density(path):
    """A density raster stored by :func:`save_density`, or ``None`` if there is none."""
    from ..walls.plan_raster import Raster
    path = Path(path)
    if not path.is_file():
        return None
    with np.load(path) as data:
        return Raster(float(data["x0"]), float(data["y0"]), float(data["cell"]), data["values"])


def hidden_file(folder, index):
    """The path of level ``index``'s stored patches of wall face no station saw in the preview ``folder``."""
    return Path(folder) / ("hidden_%d.json" % index)


def save_hidden(patches, path):
    """Store ``patches`` (``(wall_id, u0, u1, v0, v1)``: m along the wall and above its floor) as JSON."""
    rows = [{"wall": w, "start": float(u0), "end": float(u1), "bottom": float(v0), "top": float(v1)}
            for w, u0, u1, v0, v1 in patches]
    Path(path).write_text(json.dumps({"hidden_faces": rows}, indent=1), encoding="utf-8")


def load_hidden(path):
    """The patches stored by :func:`save_hidden`, or ``()`` if there is no such file."""
    path = Path(path)
    if not path.is_file():
        return ()
    rows = json.loads(path.read_text(encoding="utf-8"))["hidden_faces"]
    return tuple((r["wall"], r["start"], r["end"], r["bottom"], r["top"]) for r in rows)


def _unit(wall):
    d = np.subtract(wall.end, wall.start)
    length = float(np.hypot(*d))
    return (d / length if length > 0 else np.array([1.0, 0.0])), length


def _meets(point, wall, others, tol=0.01):
    """Whether ``point`` (an end of ``wall``) lies on another wall's centre-line (a junction)."""
    p = np.asarray(point, dtype=float)
    for o in others:
        if o is wall:
            continue
        a, b = np.asarray(o.start, dtype=float), np.asarray(o.end, dtype=float)
        d = b - a
        L2 = float(d @ d)
        if L2 == 0:
            continue
        t = float(np.clip((p - a) @ d / L2, 0.0, 1.0))
        if np.linalg.norm(a + t * d - p) <= tol:
            return True
    return False


def _draw_wall(ax, wall, others=()):
    u, length = _unit(wall)
    n = np.array([-u[1], u[0]])
    h = wall.width / 2
    s, e = np.asarray(wall.start, dtype=float), np.asarray(wall.end, dtype=float)
    # at a junction the wall's body runs on to the outer corner (square cap), as Revit joins walls
    if _meets(wall.start, wall, others):
        s = s - u * h
    if _meets(wall.end, wall, others):
        e = e + u * h
    ring = np.array([s + n * h, e + n * h, e - n * h, s - n * h])
    colour = (ASSUMED_COLOUR if wall.width_assumed else EXTERIOR_COLOUR) if wall.exterior else WALL_COLOUR
    ax.fill(ring[:, 0], ring[:, 1], color=colour, alpha=0.85, lw=0.6, ec="black", zorder=3)
    mid = (np.asarray(wall.start) + np.asarray(wall.end)) / 2
    angle = np.degrees(np.arctan2(u[1], u[0]))
    if angle > 90:
        angle -= 180
    elif angle < -90:
        angle += 180
    ax.text(mid[0], mid[1], wall.id, fontsize=6, ha="center", va="center", rotation=angle, color="white",
            zorder=6, bbox=dict(boxstyle="round,pad=0.1", fc=colour, ec="none", alpha=0.9))


def _gap(ax, wall, centre, width):
    u, _ = _unit(wall)
    n = np.array([-u[1], u[0]])
    h = wall.width / 2 + 0.005
    a, b = centre - u * width / 2, centre + u * width / 2
    ring = np.array([a + n * h, b + n * h, b - n * h, a - n * h])
    ax.fill(ring[:, 0], ring[:, 1], color="white", lw=0, zorder=4)
    return u, n, a, b, h


def _draw_window(ax, wall, opening):
    u, n, a, b, h = _gap(ax, wall, np.asarray(opening.position), opening.width)
    for off in (h, -h):
        ax.plot([a[0] + n[0] * off, b[0] + n[0] * off], [a[1] + n[1] * off, b[1] + n[1] * off],
                color="black", lw=0.6, zorder=5)
    ax.plot([a[0], b[0]], [a[1], b[1]], color=OPENING_COLOUR, lw=1.4, zorder=5)
    for p in (a, b):
        ax.plot([p[0] + n[0] * h, p[0] - n[0] * h], [p[1] + n[1] * h, p[1] - n[1] * h], color="black", lw=0.6,
                zorder=5)


def _draw_door(ax, wall, opening):
    u, n, a, b, h = _gap(ax, wall, np.asarray(opening.position), opening.width)
    for p in (a, b):
        ax.plot([p[0] + n[0] * h, p[0] - n[0] * h], [p[1] + n[1] * h, p[1] - n[1] * h], color="black", lw=0.8,
                zorder=5)
    swing = opening.swing
    if swing is None:
        ax.plot([a[0], b[0]], [a[1], b[1]], color=OPENING_COLOUR, lw=1.0, ls="--", zorder=5)
        return
    hinge, free = (a, b) if swing.hinge == "start" else (b, a)
    side = n if swing.side == "left" else -n
    hinge = hinge + side * h
    leaf_end = hinge + side * opening.width
    ax.plot([hinge[0], leaf_end[0]], [hinge[1], leaf_end[1]], color=OPENING_COLOUR, lw=1.6, zorder=5)
    start = np.arctan2(*(leaf_end - hinge)[::-1])
    stop = np.arctan2(*((free + side * h) - hinge)[::-1])
    sweep = (stop - start + np.pi) % (2 * np.pi) - np.pi
    ang = start + np.linspace(0.0, sweep, 24)
    ax.plot(hinge[0] + opening.width * np.cos(ang), hinge[1] + opening.width * np.sin(ang), color=OPENING_COLOUR,
            lw=0.7, ls=(0, (3, 2)), zorder=5)


UNSEEN_COLOUR = "#d0342c"


def _mark_unseen(ax, wall, opening):
    """A red ``?`` at each edge of ``opening`` no station saw: at a jamb for ``start`` / ``end``, at the
    middle for ``head`` / ``sill`` (the size there is a lower bound; check it on site). From an unseen jamb
    whose reach is known, a dotted red line runs along the wall as far as the opening may reach."""
    u, _ = _unit(wall)
    centre = np.asarray(opening.position)
    reach = dict(opening.unseen_reach)
    for edge in opening.unseen_edges:
        jamb = edge in ("start", "end")
        outward = EDGE_OUTWARD[edge] * u
        at = centre + outward * opening.width / 2 if jamb else centre
        # on a white disc: red on an exterior wall's dark red would not be read
        ax.text(at[0], at[1], "?", color=UNSEEN_COLOUR, fontsize=8, fontweight="bold", ha="center", va="center",
                zorder=8, bbox=dict(boxstyle="circle,pad=0.15", fc="white", ec=UNSEEN_COLOUR, lw=0.6))
        if jamb and reach.get(edge, 0.0) > 0.0:
            far = at + outward * reach[edge]
            ax.plot([at[0], far[0]], [at[1], far[1]], color="white", lw=2.4, solid_capstyle="butt", zorder=7)
            ax.plot([at[0], far[0]], [at[1], far[1]], color=UNSEEN_COLOUR, lw=1.4, ls=(0, (1, 1)), zorder=7,
                    gid="unseen_reach")


HIDDEN_COLOUR = "#e07b00"


def _draw_hidden(ax, wall, patch):
    """A hatched orange band over ``wall`` along the stretch ``patch`` (``(wall_id, u0, u1, v0, v1)``) whose face
    no station saw."""
    u, _ = _unit(wall)
    n = np.array([-u[1], u[0]])
    h = wall.width / 2.0 + 0.04
    a, b = np.asarray(wall.start) + u * patch[1], np.asarray(wall.start) + u * patch[2]
    ring = np.array([a + n * h, b + n * h, b - n * h, a - n * h])
    ax.fill(ring[:, 0], ring[:, 1], facecolor="none", edgecolor=HIDDEN_COLOUR, hatch="////", lw=0.8, zorder=6)


def draw_level(handoff, level, *, density=None, hidden=()):
    """A matplotlib figure of the plan of ``level`` (a :class:`~scan2bim.handoff.model.Level`); ``hidden``:
    the patches of wall face no station saw (``(wall_id, u0, u1, v0, v1)``), hatched."""
    plt = _pyplot()
    walls = [w for w in handoff.walls if w.level == level.name]
    openings = [o for o in handoff.windows + handoff.doors if o.level == level.name]
    rooms = [r for r in (handoff.rooms or ()) if r.level == level.name]
    pts = [p for w in walls for p in (w.start, w.end)] + [p for r in rooms for p in r.outline]
    pts = np.array(pts) if pts else np.zeros((0, 2))
    if density is not None and density.values.any():
        # frame the bulk of the points too (not the sparse rays far outside)
        i, j = np.nonzero(density.values)
        w = density.values[i, j].astype(float)
        xy = np.column_stack([density.x0 + (i + 0.5) * density.cell, density.y0 + (j + 0.5) * density.cell])
        order = [np.argsort(xy[:, k]) for k in (0, 1)]
        lo_hi = []
        for k in (0, 1):
            c = np.cumsum(w[order[k]]) / w.sum()
            lo_hi.append((xy[order[k], k][np.searchsorted(c, 0.01)], xy[order[k], k][min(np.searchsorted(c, 0.99),
                                                                                       len(c) - 1)]))
        bulk = np.array([[lo_hi[0][0], lo_hi[1][0]], [lo_hi[0][1], lo_hi[1][1]]])
        pts = np.concatenate([pts, bulk])
    if len(pts):
        lo, hi = pts.min(axis=0) - 1.0, pts.max(axis=0) + 1.0
    elif density is not None:
        x0, x1, y0, y1 = density.extent()
        lo, hi = np.array([x0, y0]), np.array([x1, y1])
    else:
        lo, hi = np.array([-5.0, -5.0]), np.array([5.0, 5.0])
    span = np.maximum(hi - lo, 1.0)
    scale = min(14.0 / span.max(), 1.2)
    fig, ax = plt.subplots(figsize=(max(span[0] * scale, 6.0), max(span[1] * scale, 5.0) + 0.6), dpi=110)
    if density is not None and density.values.any():
        img = np.log1p(density.values.T.astype(float))
        ax.imshow(img, origin="lower", extent=density.extent(), cmap="Greys", vmin=0, vmax=max(img.max(), 1e-9),
                  interpolation="nearest", zorder=1)
    for r in rooms:
        ring = np.array(list(r.outline) + [r.outline[0]])
        ax.fill(ring[:, 0], ring[:, 1], color="#f2d16b", alpha=0.18, zorder=2)
        ax.plot(ring[:, 0], ring[:, 1], color="#b8962e", lw=0.8, ls="--", zorder=2)
        c = ring[:-1].mean(axis=0)
        from shapely.geometry import Polygon
        poly = Polygon(r.outline)
        if poly.is_valid and not poly.is_empty:
            c = np.array(poly.representative_point().coords[0])
        ax.text(c[0], c[1], "%s\n%.1f m²" % (r.name, r.area), fontsize=7, ha="center", va="center", zorder=7,
                color="#6b5413")
    for w in walls:
        _draw_wall(ax, w, walls)
    by_id = {w.id: w for w in handoff.walls}
    for o in openings:
        host = by_id.get(o.host_wall_id)
        if host is None:
            continue
        (_draw_door if o.kind == "door" else _draw_window)(ax, host, o)
        _mark_unseen(ax, host, o)
    for patch in hidden:
        if patch[0] in by_id:
            _draw_hidden(ax, by_id[patch[0]], patch)
    ax.set_xlim(lo[0], hi[0])
    ax.set_ylim(lo[1], hi[1])
    ax.set_aspect("equal")
    ax.grid(True, lw=0.3, alpha=0.5)
    ax.set_xlabel("x (m, local)")
    ax.set_ylabel("y (m, local)")
    n_win = sum(1 for o in openings if o.kind != "door")
    ax.set_title("%s: floor z = %.2f m, clear height %.2f m; %d walls, %d windows, %d doors%s%s" % (
        level.name, level.elevation, level.height, len(walls), n_win, len(openings) - n_win,
        ", %d rooms" % len(rooms) if rooms else "",
        "; hatched: wall no station saw (%d)" % len(hidden) if hidden else ""), fontsize=9)
    fig.tight_layout()
    return fig


def level_file(folder, index):
    """The path of level ``index``'s PNG in the preview ``folder``."""
    return Path(folder) / ("level_%d.png" % index)


def write_previews(handoff, folder, *, storeys=None, densities=None, hidden=None):
    """Draw one PNG per level of ``handoff`` into ``folder``; return the paths written.

    ``storeys`` (from the pipeline) or ``densities`` (one raster or ``None`` per
    level) give the point density to draw under the plan; the densities from
    ``storeys`` are stored beside the PNGs for later redraws. ``hidden`` (from
    the pipeline: ``(level, wall_id, u0, u1, v0, v1)``) are the patches of wall
    face no station saw, drawn and stored beside the PNGs too.
    """
    plt = _pyplot()
    folder = Path(folder)
    folder.mkdir(parents=True, exist_ok=True)
    by_name = {s.level: s.density for s in (storeys or ())}
    written = []
    for index, level in enumerate(handoff.manifest.levels):
        density = by_name.get(level.name)
        if density is not None:
            save_density(density, density_file(folder, index))
        elif densities is not None and index < len(densities):
            density = densities[index]
        patches = ()
        if hidden is not None:
            patches = tuple(h[1:] for h in hidden if h[0] == level.name)
            save_hidden(patches, hidden_file(folder, index))
        fig = draw_level(handoff, level, density=density, hidden=patches)
        path = level_file(folder, index)
        fig.savefig(path)
        plt.close(fig)
        written.append(path)
        log.info("drew %s", path)
    return written
