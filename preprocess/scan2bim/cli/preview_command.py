"""``scan2bim preview OUTDIR``: draw one plan PNG per level of a hand-off."""
from pathlib import Path

HELP = "draw one plan PNG per level of a hand-off (walls, openings, rooms, point density)"
DESCRIPTION = (
    "Draw OUTDIR/preview/level_<n>.png for each level of the hand-off OUTDIR: the walls with their thickness "
    "and ids, windows and doors with plan symbols, rooms with names and areas, over the point density seen "
    "from above. The density comes from --cloud FILE... when given, else from the density_<n>.npz that "
    "`scan2bim run` stored in OUTDIR/preview/, else it is left out. The stretches of wall no station saw "
    "(hidden_<n>.json, stored there by `scan2bim run`) are hatched.")


def add_arguments(parser):
    parser.add_argument("handoff", type=Path, metavar="OUTDIR", help="a hand-off folder")
    parser.add_argument("--cloud", type=Path, nargs="+", metavar="FILE",
                        help="the scans, to draw their point density under the plan")
    parser.add_argument("-o", "--output", type=Path, metavar="DIR", help="where to write the PNGs "
                        "(default: OUTDIR/preview)")
    parser.add_argument("--config", type=Path, metavar="FILE", help="settings used to read --cloud")


def _densities_from_cloud(handoff, paths, config):
    import numpy as np

    from ..io.read_cloud import read_clouds
    from ..settings import load_settings
    from ..walls.plan_raster import count_points, grid_for

    settings = load_settings(config)
    cloud = read_clouds(paths, settings=settings.get("read"), progress=False)
    shift = np.asarray(cloud.origin) - np.asarray(handoff.manifest.origin)
    points = cloud.points + shift
    ws = settings.get("walls")
    out = []
    for level in handoff.manifest.levels:
        z = points[:, 2]
        sl = points[(z > level.elevation + ws.slice_bottom) & (z < level.elevation + level.height - ws.slice_top)]
        out.append(count_points(sl[:, :2], grid_for(sl[:, :2], ws.free_cell, pad=2)) if len(sl) else None)
    return out


def run(args):
    from ..atomic import write_bytes_atomic
    from ..errors import HandoffError
    from ..handoff.read_handoff import read_handoff
    from ..preview.draw_preview import (_pyplot, density_file, draw_level, hidden_file, level_file, load_density,
                                        load_hidden)

    handoff = read_handoff(args.handoff)
    stored = args.handoff / "preview"
    out = args.output or stored
    if args.cloud:
        densities = _densities_from_cloud(handoff, args.cloud, args.config)
    else:
        densities = [load_density(density_file(stored, i)) for i in range(len(handoff.manifest.levels))]
    if not handoff.manifest.levels:
        raise HandoffError("%s has no levels to draw" % args.handoff)
    plt = _pyplot()
    import io
    for index, level in enumerate(handoff.manifest.levels):
        fig = draw_level(handoff, level, density=densities[index], hidden=load_hidden(hidden_file(stored, index)))
        buf = io.BytesIO()
        fig.savefig(buf, format="png")
        plt.close(fig)
        path = level_file(out, index)
        write_bytes_atomic(path, buf.getvalue())
        print(path)
    return 0
