"""Triangle meshes of a floor plan: walls with their openings cut, slabs,
door leaves and frames, furniture, and the outside ground with objects.

Every triangle carries the index of the scene object it belongs to, so that a
ray's hit says what it hit (``SceneObject.cls``: wall, floor, ceiling, door,
window, table, bookcase, clutter or outside). Window glass has no triangles:
rays pass through windows and return points outside, as in real scans.

>>> import numpy as np
>>> from scan2bim.simulate.presets import get_preset
>>> from scan2bim.simulate.settings import SimulateSettings
>>> from scan2bim.simulate.build_floor_plan import build_floor_plan
>>> s = SimulateSettings()
>>> plan = build_floor_plan(get_preset("small"), rng=np.random.default_rng(3), settings=s)
>>> scene = build_scene_mesh(plan, rng=np.random.default_rng(4), settings=s)
>>> scene.vertices.dtype, len(scene.triangles) == len(scene.triangle_object)
(dtype('float64'), True)
"""
import math
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Point, Polygon

from .furnish_rooms import furnish_rooms
from .mesh_parts import box_mesh, corners_box_mesh, polygon_cap, ring_sides, tree_mesh


@dataclass(frozen=True)
class SceneObject:
    """What a group of triangles is: class, storey (-1 outside), key (wall or opening id), rooms it belongs to."""

    cls: str
    level: int
    key: str
    rooms: tuple = ()


@dataclass(frozen=True)
class SceneMesh:
    """The whole scene in local metres, plus per-storey obstacle footprints (for placing stations)."""

    vertices: np.ndarray
    triangles: np.ndarray
    triangle_object: np.ndarray
    objects: tuple
    obstacles: tuple


class _Builder:
    def __init__(self):
        self.parts, self.objects, self.index = [], [], {}

    def object(self, obj):
        if obj not in self.index:
            self.index[obj] = len(self.objects)
            self.objects.append(obj)
        return self.index[obj]

    def add(self, mesh, obj):
        self.add_labelled(mesh, np.full(len(mesh[1]), self.object(obj), dtype=np.int32))

    def add_labelled(self, mesh, labels):
        self.parts.append((mesh[0], mesh[1], labels))

    def build(self, obstacles):
        offsets = np.cumsum([0] + [len(p[0]) for p in self.parts])
        return SceneMesh(vertices=np.vstack([p[0] for p in self.parts]).astype(np.float64),
                         triangles=np.vstack([p[1] + o for p, o in zip(self.parts, offsets)]).astype(np.int32),
                         triangle_object=np.concatenate([p[2] for p in self.parts]),
                         objects=tuple(self.objects), obstacles=tuple(obstacles))


def _frame(wall, along, across, size_along, size_across):
    """Plan corners of a rectangle on ``wall``: centred at ``along``/``across`` from the centre-line."""
    ux, uy = wall.direction
    nx, ny = -uy, ux
    cx, cy = wall.point_at(along)
    cx, cy = cx + nx * across, cy + ny * across
    a, b = size_along / 2.0, size_across / 2.0
    return [(cx + ux * su * a + nx * sn * b, cy + uy * su * a + ny * sn * b)
            for su, sn in ((-1, -1), (1, -1), (1, 1), (-1, 1))]


def _walls(builder, plan, level, settings):
    z0, z1 = level.elevation, level.elevation + level.height
    walls = {w.id: w for w in level.walls}
    material = Polygon(plan.outer).difference(shapely.union_all([Polygon(r.outline) for r in level.rooms]))
    cuts = []
    for o in level.openings:
        wall = walls[o.wall_id]
        cut = Polygon(_frame(wall, o.along, 0.0, o.width, wall.thickness + 0.1))
        cuts.append((o, cut))
        material = material.difference(cut)
        rooms = o.rooms
        obj = (o.kind, level.index, o.id, rooms)
        if o.sill > 0:
            _filler(builder, _frame(wall, o.along, 0.0, o.width, wall.thickness), z0, z0 + o.sill,
                    top=SceneObject(*obj), other=SceneObject("wall", level.index, wall.id))
        _filler(builder, _frame(wall, o.along, 0.0, o.width, wall.thickness), z0 + o.sill + o.height, z1,
                top=None, bottom=SceneObject(*obj), other=SceneObject("wall", level.index, wall.id))
    lines = shapely.linestrings([[w.start, w.end] for w in level.walls])
    wall_ids = [w.id for w in level.walls]
    for part in shapely.get_parts(material):
        for ring in [part.exterior] + list(part.interiors):
            coords = list(ring.coords)
            mesh = ring_sides(coords, z0, z1)
            mids = [((coords[i][0] + coords[i + 1][0]) / 2.0, (coords[i][1] + coords[i + 1][1]) / 2.0)
                    for i in range(len(coords) - 1)]
            labels = []
            for m in mids:
                pt = Point(m)
                hit = next((o for o, cut in cuts if cut.buffer(1e-6).contains(pt)), None)
                if hit is not None:
                    labels.append(builder.object(SceneObject(hit.kind, level.index, hit.id, hit.rooms)))
                else:
                    near = wall_ids[int(np.argmin(shapely.distance(lines, pt)))]
                    labels.append(builder.object(SceneObject("wall", level.index, near)))
            builder.add_labelled(mesh, np.repeat(np.asarray(labels, dtype=np.int32), 2))


def _filler(builder, corners, z0, z1, *, top=None, bottom=None, other):
    """A box filling an opening below the sill or above the head; its exposed horizontal face is the opening's."""
    if z1 - z0 <= 1e-6:
        return
    v, t = corners_box_mesh(corners, z0, z1)
    labels = np.full(12, builder.object(other), dtype=np.int32)
    if top is not None:
        labels[2:4] = builder.object(top)
    if bottom is not None:
        labels[0:2] = builder.object(bottom)
    builder.add_labelled((v, t), labels)


def _window_frames(builder, level, settings):
    """Each window's frame, ``window_frame_width`` wide and ``window_frame_depth`` deep, inside the opening in the
    middle of the wall's thickness: its jambs against the reveals, its head under the soffit, its rail on the
    sill (none when the width is 0)."""
    fw, fd = settings.window_frame_width, settings.window_frame_depth
    if fw <= 0.0:
        return
    walls = {w.id: w for w in level.walls}
    for o in level.openings:
        if o.kind != "window":
            continue
        wall = walls[o.wall_id]
        obj = SceneObject("window", level.index, o.id, o.rooms)
        bottom, top = level.elevation + o.sill, level.elevation + o.sill + o.height
        depth = min(fd, wall.thickness)
        for jamb in (-1.0, 1.0):
            builder.add(corners_box_mesh(_frame(wall, o.along + jamb * (o.width - fw) / 2.0, 0.0, fw, depth),
                                         bottom, top), obj)
        for z0 in (bottom, top - fw):
            builder.add(corners_box_mesh(_frame(wall, o.along, 0.0, o.width - 2.0 * fw, depth), z0, z0 + fw), obj)


def _doors(builder, level, rng, settings):
    walls = {w.id: w for w in level.walls}
    z0 = level.elevation
    fw, fd, lt = settings.frame_width, settings.frame_depth, settings.door_leaf_thickness
    for o in level.openings:
        if o.kind != "door":
            continue
        wall = walls[o.wall_id]
        obj = SceneObject("door", level.index, o.id, o.rooms)
        half = wall.thickness / 2.0
        for sign in (-1.0, 1.0):
            across = sign * (half + fd / 2.0)
            for jamb in (-1.0, 1.0):
                builder.add(corners_box_mesh(_frame(wall, o.along + jamb * (o.width + fw) / 2.0, across, fw, fd),
                                             z0, z0 + o.height + fw), obj)
            builder.add(corners_box_mesh(_frame(wall, o.along, across, o.width + 2 * fw, fd),
                                         z0 + o.height, z0 + o.height + fw), obj)
        width, height = o.width - 0.01, o.height - 0.01
        sign = 1.0 if o.side == "left" else -1.0
        if o.state == "closed":
            across = sign * (half - settings.closed_door_recess - lt / 2.0)
            builder.add(corners_box_mesh(_frame(wall, o.along, across, width, lt), z0 + 0.005, z0 + height), obj)
            continue
        ux, uy = wall.direction
        nx, ny = -uy * sign, ux * sign
        hinge_along = o.along - o.width / 2.0 if o.hinge == "start" else o.along + o.width / 2.0
        toward = 1.0 if o.hinge == "start" else -1.0
        hx, hy = wall.point_at(hinge_along)
        hx, hy = hx + nx * half, hy + ny * half
        angle = math.radians(float(rng.uniform(80.0, 100.0)))
        dx = toward * ux * math.cos(angle) + nx * math.sin(angle)
        dy = toward * uy * math.cos(angle) + ny * math.sin(angle)
        px, py = toward * -dy, toward * dx
        corners = [(hx, hy), (hx + dx * width, hy + dy * width),
                   (hx + dx * width + px * lt, hy + dy * width + py * lt), (hx + px * lt, hy + py * lt)]
        builder.add(corners_box_mesh(corners, z0 + 0.005, z0 + height), obj)


def _slabs(builder, plan, settings):
    outer = Polygon(plan.outer)
    for k, level in enumerate(plan.levels):
        below = plan.levels[k - 1] if k > 0 else None
        top = level.elevation
        builder.add(polygon_cap(outer, top), SceneObject("floor", k, "floor"))
        if below is None:
            builder.add(polygon_cap(outer, top - settings.slab_thickness), SceneObject("outside", -1, "slab"))
        builder.add(ring_sides(list(outer.exterior.coords), top - settings.slab_thickness, top),
                    SceneObject("outside", -1, "slab"))
    last = plan.levels[-1]
    ceiling = last.elevation + last.height
    for k, level in enumerate(plan.levels):
        builder.add(polygon_cap(outer, level.elevation + level.height), SceneObject("ceiling", k, "ceiling"))
    builder.add(polygon_cap(outer, ceiling + settings.slab_thickness), SceneObject("outside", -1, "roof"))
    builder.add(ring_sides(list(outer.exterior.coords), ceiling, ceiling + settings.slab_thickness),
                SceneObject("outside", -1, "roof"))


def _outside(builder, plan, rng, settings):
    outer = Polygon(plan.outer)
    ground = outer.envelope.buffer(settings.outside_extent, join_style="mitre")
    builder.add(polygon_cap(ground, plan.ground), SceneObject("outside", -1, "ground"))
    near, far = outer.buffer(2.5), outer.buffer(15.0)
    x0, y0, x1, y1 = far.bounds
    placed = []
    for _ in range(int(rng.integers(6, 13))):
        for _try in range(20):
            p = Point(rng.uniform(x0, x1), rng.uniform(y0, y1))
            if far.contains(p) and not near.contains(p) and all(p.distance(q) > 4.0 for q in placed):
                break
        else:
            continue
        placed.append(p)
        if rng.uniform() < 0.5:
            mesh = tree_mesh((p.x, p.y), plan.ground, float(rng.uniform(4.0, 8.0)), float(rng.uniform(2.0, 4.0)))
        else:
            mesh = box_mesh((p.x, p.y), (float(rng.uniform(1.5, 4.5)), float(rng.uniform(1.5, 2.5))),
                            float(rng.uniform(0, math.pi)), plan.ground, plan.ground + float(rng.uniform(1.2, 2.6)))
        builder.add(mesh, SceneObject("outside", -1, "object"))


def build_scene_mesh(plan, *, rng, settings, furniture=1.0):
    """The :class:`SceneMesh` of ``plan``: furniture drawn from ``rng``, ``furniture`` scales how much."""
    builder = _Builder()
    obstacles = []
    for level in plan.levels:
        _walls(builder, plan, level, settings)
        _window_frames(builder, level, settings)
        _doors(builder, level, rng, settings)
        items, footprints = furnish_rooms(level, rng=rng, amount=furniture, settings=settings)
        for number, (cls, room_id, mesh) in enumerate(items):
            builder.add(mesh, SceneObject(cls, level.index, "item%d" % number, (room_id,)))
        obstacles.append(tuple(tuple(map(tuple, f)) for f in footprints))
    _slabs(builder, plan, settings)
    _outside(builder, plan, rng, settings)
    return builder.build(obstacles)
