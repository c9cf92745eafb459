"""Run the whole pipeline, from point-cloud files to a :class:`~scan2bim.handoff.model.Handoff`.

Stages: read the files, find the levels (or take ``--levels``), then per storey
clean it, find the vertical faces, drop furniture, pair faces into walls,
regularise the junctions and measure. The openings and rooms stages plug in at
the marked places. The result is plain data: the hand-off, what the preview
needs of each storey, and each stage's time and point counts.
"""
import datetime
import logging
import time
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass

import numpy as np

from .. import __version__
from ..errors import InsufficientPointsError
from ..handoff.model import Handoff, Level, Manifest
from ..openings.adapt_openings import adapt_opening_settings
from ..walls.adapt_settings import adapt_settings, point_spacing
from ..walls.clean_storey import clean_storey
from ..walls.drop_furniture import drop_furniture
from ..walls.find_edge_faces import find_edge_faces
from ..walls.find_wall_planes import find_wall_planes
from ..walls.measure_walls import measure_walls
from ..walls.pair_faces import pair_faces
from ..walls.regularise_walls import regularise_walls
from ..walls.trace_regions import trace_regions

log = logging.getLogger(__name__)


@dataclass(frozen=True)
class StageRecord:
    """One stage's run: its name, the level it worked on (or ``None``), seconds and point/element counts."""

    name: str
    level: object
    seconds: float
    count_in: int
    count_out: int


@dataclass(frozen=True)
class StoreyView:
    """What the preview draws of one storey besides the hand-off: the plan density of its wall slice."""

    level: str
    floor: float
    ceiling: float
    density: object        #: Raster of point counts per plan cell


@dataclass(frozen=True)
class PipelineResult:
    """The hand-off, the storeys' plan densities, each stage's record, and the patches of wall face no station
    saw (``hidden``: ``(level, wall_id, u0, u1, v0, v1)``, where a window or door may hide)."""

    handoff: Handoff
    storeys: tuple
    stages: tuple
    points: int
    hidden: tuple = ()

    def stage_seconds(self):
        """Total seconds per stage name, in the order the stages first ran."""
        out = {}
        for rec in self.stages:
            out[rec.name] = out.get(rec.name, 0.0) + rec.seconds
        return out


class _Stages:
    def __init__(self):
        self.records = []

    def run(self, stage, on, count_in, func, *args, count=len, **kwargs):
        start = time.perf_counter()
        result = func(*args, **kwargs)
        seconds = time.perf_counter() - start
        out = count(result)
        self.records.append(StageRecord(stage, on, seconds, int(count_in), int(out)))
        log.info("%-16s %-8s %7.2f s  %9d -> %d", stage, on or "", seconds, count_in, out)
        return result


def _located_sensors(points, levels, cloud, sensors, home, settings):
    """The sensors, those the files do not give estimated from the points (on the storey each station stands
    on: the density peak on its ceiling, then the height, :mod:`~scan2bim.openings.locate_sensors`), once for
    the walls and openings stages: pairing faces then knows where every station stood, as with an E57 file's
    poses. ``sensors`` itself where all are known or the cloud has no stations."""
    from ..openings.locate_sensors import fit_located_heights, locate_stations

    if cloud.station is None or (sensors is not None and bool(np.isfinite(sensors).all())):
        return sensors
    out = None if sensors is None else np.array(sensors, dtype=np.float64)
    for k, storey in enumerate(levels):
        low, high = storey.floor - settings.face_outside, storey.ceiling + settings.face_outside
        found = locate_stations(points, low, high, station=cloud.station, sensors=sensors, floor=storey.floor,
                                settings=settings, here=home == k, weights=cloud.counts)
        fitted, _ = fit_located_heights(found, storey, settings=settings)
        if out is None:
            out = np.full_like(fitted, np.nan)
        mine = np.flatnonzero(home[:len(fitted)] == k)
        out[mine] = fitted[mine]
    return out


def _on_storey(located, sensors, home, k):
    """``located`` for the openings of storey ``k``: the sensors estimated for stations of other storeys
    unknown again, as the openings stage leaves them (their few points here do not place them)."""
    if located is None or located is sensors:
        return located
    out = np.array(located, dtype=np.float64)
    given = np.zeros(len(out), dtype=bool)
    if sensors is not None:
        given[:len(sensors)] = np.isfinite(np.asarray(sensors, dtype=np.float64)[:len(out)]).all(axis=1)
    out[~given & (np.asarray(home)[:len(out)] != k)] = np.nan
    return out


def _storey_walls(points, storey, settings, stages, first_id, sensors=None, located=None):
    name = storey.name
    z = points[:, 2]
    margin = (1.0 - settings.spacing_share) / 2 * storey.height
    middle = points[(z > storey.floor + margin) & (z < storey.ceiling - margin)]
    spacing = point_spacing(middle)
    del middle
    ws = adapt_settings(settings, spacing)
    if ws != settings:
        log.info("%s: points %.3f m apart, sparser than %.3f m: wall cells of %.3f m", name, spacing,
                 settings.reference_spacing, ws.voxel_size)
    clean = stages.run("clean_storey", name, len(points), clean_storey, points, storey.floor, storey.ceiling,
                       sensors=sensors, settings=ws, count=lambda c: len(c.columns))
    faces = stages.run("find_wall_planes", name, len(clean.columns), find_wall_planes, clean.columns,
                       ceiling=storey.ceiling, settings=ws, count=lambda f: len(f.faces))
    found = stages.run("find_edge_faces", name, len(faces.faces), find_edge_faces, faces.faces, faces.directions,
                       clean.interior, clean.columns, sensors=sensors, settings=ws)
    kept = stages.run("drop_furniture", name, len(found), drop_furniture, found, floor=storey.floor,
                      floor_seen=clean.floor_seen, free=clean.ceiling_seen, columns=clean.columns, settings=ws)
    # only pairing tells furniture from an outer wall's other face by where the stations stood; it is told where
    # the files did not say (``located``, a callable: they may still be being located): which side of a face a
    # station stood on does not need its sensor to the centimetre, as tracing the footprint's rays does
    if ws.route == "regions":
        route, own = trace_regions, {}
    else:
        route, own = pair_faces, {"sensors": sensors if located is None else located()}
    lines = stages.run(route.__name__, name, len(kept), route, kept, clean.free, clean.interior,
                       columns=clean.columns, ceiling_seen=clean.ceiling_seen, settings=ws, **own)
    lines = stages.run("regularise_walls", name, len(lines), regularise_walls, lines, interior=clean.interior,
                       columns=clean.columns, settings=ws)
    walls = stages.run("measure_walls", name, len(lines), measure_walls, lines, level=name, floor=storey.floor,
                       ceiling=storey.ceiling, settings=ws, first_id=first_id)
    view = StoreyView(name, storey.floor, storey.ceiling, clean.density)
    return walls, view, spacing


def run_pipeline(paths, *, settings, levels=None, progress=True, command=None):
    """Turn the point-cloud files ``paths`` (one building) into a hand-off.

    Parameters
    ----------
    paths : sequence of path
        The scans; several files are one building.
    settings : scan2bim.settings.Settings
        Loaded once by the caller (:func:`scan2bim.settings.load_settings`).
    levels : tuple of Storey, optional
        The storeys (``--levels``); found from the cloud when ``None``.
    progress : bool
        Show progress bars on standard error.
    command : str, optional
        The command line, recorded in the manifest.

    Returns
    -------
    PipelineResult

    Raises
    ------
    InsufficientPointsError
        When no storey is found, or fewer than ``min_walls`` walls.
    """
    from tqdm import tqdm

    from ..io.read_cloud import read_clouds
    from ..levels.detect_levels import detect_levels
    from ..levels.level_cloud import level_cloud, measure_tilt

    stages = _Stages()
    names = ", ".join(str(p) for p in paths)
    cloud = stages.run("read", None, 0, read_clouds, list(paths), settings=settings.get("read"),
                       progress=progress, count=lambda c: len(c.points))
    points, sensors = cloud.points, cloud.sensors
    levelling = stages.run("level_cloud", None, len(points), measure_tilt, points, settings=settings.get("levels"),
                           count=lambda lev: int(lev.applied))
    if levelling.applied:
        log.warning("%s: the floors lean %.2f degrees; the cloud is levelled (the manifest records the rotation)",
                    names, levelling.tilt)
        level_cloud(points, levelling)
        sensors = None if sensors is None else sensors @ levelling.rotation.T
    if levels is None:
        levels = stages.run("detect_levels", None, len(points), detect_levels, points,
                            settings=settings.get("levels"), source=names, sensors=sensors)
    ws = settings.get("walls")
    walls, views, spacings = [], [], []
    from ..openings.station_storeys import station_storeys
    from ..openings.trace_rays import sample_stride
    # each station's sensor, where the file does not give it, is estimated on the storey it stands on only (a
    # cloud without stations is taken as one on every storey: its points may come from several scanners)
    home = None if cloud.station is None else station_storeys(
        points, levels, station=cloud.station, every=sample_stride(len(points), settings.get("openings")))
    # located in a thread of its own while the walls' columns and faces are found: pairing the faces waits for it
    with ThreadPoolExecutor(max_workers=1) as ahead:
        pending = ahead.submit(stages.run, "locate_sensors", None, len(points), _located_sensors, points, levels,
                               cloud, sensors, home, settings.get("openings"),
                               count=lambda found: 0 if found is None else len(found))
        for storey in tqdm(levels, desc="walls", unit="storey", disable=not progress, leave=False):
            found, view, spacing = _storey_walls(points, storey, ws, stages, 1, sensors, pending.result)
            spacings.append(spacing)
            if not found:
                log.warning("%s (floor z=%.2f): no walls found", storey.name, storey.floor)
            walls.extend(found)
            views.append(view)
        located = pending.result()
    if len(walls) < ws.min_walls:
        raise InsufficientPointsError(
            "%s: found %d wall%s, a building needs at least %d: the scan shows no enclosed space (a single wall, "
            "or an object rather than a building). Check that the files are a scan of a building's storeys, or "
            "lower [walls] min_walls in a --config file." % (names, len(walls), "" if len(walls) == 1 else "s",
                                                           ws.min_walls))
    windows, doors = (), ()
    # --- openings (issue 5, scan2bim.openings) plug in here: -------------------------------------
    from ..openings.detect_openings import detect_openings
    windows, doors, hidden = [], [], []
    for k, (storey, spacing) in enumerate(zip(levels, spacings)):
        opening_settings = adapt_opening_settings(settings.get("openings"), spacing)
        if opening_settings != settings.get("openings"):
            log.info("%s: points %.3f m apart: opening cells of %.3f m", storey.name, spacing,
                     opening_settings.cell)
        found = stages.run("detect_openings", storey.name, len(points), detect_openings, points, walls, storey,
                           station=cloud.station, sensors=_on_storey(located, sensors, home, k),
                           settings=opening_settings,
                           first_ids=(len(windows) + 1, len(doors) + 1), here=None if home is None else home == k,
                           weights=cloud.counts,
                           count=lambda r: len(r.windows) + len(r.doors))
        windows.extend(found.windows)
        doors.extend(found.doors)
        hidden.extend((storey.name,) + patch for patch in found.hidden)
        for pair in found.merge:
            log.warning("%s: walls %s and %s are one wall split at an opening", storey.name, *pair)
    # --- rooms (issue 7): the closed regions between the walls' faces ----------------------------
    from ..rooms.detect_rooms import detect_rooms
    manifest_levels = tuple(Level(s.name, float(s.floor), float(s.ceiling - s.floor)) for s in levels)
    rooms = stages.run("detect_rooms", None, len(walls), detect_rooms, tuple(walls), manifest_levels,
                       settings=settings.get("rooms"))
    manifest = Manifest(
        levels=manifest_levels,
        origin=tuple(float(v) for v in cloud.origin), sources=tuple(cloud.sources), settings=settings.to_dict(),
        rotation=tuple(tuple(float(v) for v in row) for row in levelling.rotation) if levelling.applied else None,
        tool_version=__version__, command=command,
        created=datetime.datetime.now(datetime.timezone.utc).replace(microsecond=0).isoformat())
    handoff = Handoff(manifest=manifest, walls=tuple(walls), windows=tuple(windows), doors=tuple(doors),
                      rooms=rooms)
    return PipelineResult(handoff, tuple(views), tuple(stages.records), int(len(points)), tuple(hidden))
