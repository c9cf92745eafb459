"""One centroid per occupied voxel and station, reduced chunk by chunk: :class:`VoxelSums`.

Each point gets the integer cell ``floor(xyz / voxel)``. The station and the
three cell indices are packed into one 64-bit key, each field offset by its
minimum and given just the bits its range needs, station first: sorting the
keys therefore orders the voxels by station, then x, y and z cell, whatever the
packing. A chunk is sorted once (the point index rides in the low bits of the
key when it fits, so that a plain sort stands in for an argsort), the
coordinates are summed per voxel by ``np.bincount`` and only the per-voxel
keys, sums and counts are kept. The kept parts are merged the same way when
they outgrow a budget, so memory follows the occupied voxels, not the input.

>>> sums = VoxelSums(1.0, budget=10)
>>> sums.add(np.array([[0.2, 0.2, 0.2], [0.4, 0.4, 0.4], [1.5, 0.5, 0.5]]), np.array([0, 0, 0]))
>>> sums.add(np.array([[0.6, 0.6, 0.6], [1.5, 0.5, 0.5]]), np.array([0, 1]))
>>> points, station = sums.result()
>>> points.round(3).tolist(), station.tolist()
([[0.4, 0.4, 0.4], [1.5, 0.5, 0.5], [1.5, 0.5, 0.5]], [0, 0, 1])
"""
import numpy as np

from ..errors import InputFileError
from .release_memory import release_memory

#: Cells per axis (either side of the origin) accepted before the span is refused.
_CELL_LIMIT = 1 << 20
#: Key bits left for the point index when the station range is reserved up front (a chunk of 4 M points).
_INDEX_BITS = 22
#: Bytes of parts freed while the result is built after which the heap's free pages are given back: often
#: enough that parts and result are not held side by side, seldom enough that few pages fault in again.
_RELEASE_BYTES = 256 << 20


class _Packing:
    """Offsets and bit widths of the fields (station, cell x, cell y, cell z) of a key."""

    def __init__(self, low, high):
        self.low = np.asarray(low, dtype=np.int64)
        self.high = np.asarray(high, dtype=np.int64)
        self.bits = [int(v).bit_length() for v in self.high - self.low]
        self.shifts = [sum(self.bits[i + 1:]) for i in range(4)]
        self.total = sum(self.bits)

    def covers(self, low, high):
        return bool(np.all(self.low <= low) and np.all(high <= self.high))

    def widened(self, low, high):
        return _Packing(np.minimum(self.low, low), np.maximum(self.high, high))

    def pack(self, fields):
        """The keys (uint64) of ``fields``: a sequence of four int64 arrays, station first."""
        key = np.zeros(len(fields[0]), dtype=np.uint64)
        for field, low, shift in zip(fields, self.low, self.shifts):
            part = np.subtract(field, low, dtype=np.int64).view(np.uint64)
            key |= part << np.uint64(shift) if shift else part
        return key

    def pack_cells(self, station, cells):
        """The keys of ``station`` (one int or an int array) and the three float64 ``cells`` (consumed)."""
        if self.total > 53:  # beyond float64 integers: pack in integers
            stations = np.broadcast_to(np.asarray(station, dtype=np.int64), cells[0].shape)
            return self.pack([stations] + [c.astype(np.int64) for c in cells])
        key = cells[2]
        key -= self.low[3]
        for cell, low, shift in zip(cells[:2], self.low[1:3], self.shifts[1:3]):
            cell -= low
            cell *= float(1 << shift)
            key += cell
        if np.ndim(station) == 0:
            key += float((int(station) - self.low[0]) << self.shifts[0])
        else:
            key += (np.asarray(station, dtype=np.float64) - self.low[0]) * float(1 << self.shifts[0])
        return key.astype(np.uint64)

    def unpack(self, key):
        """The four fields (int64 arrays) of ``key``."""
        fields = []
        for bits, low, shift in zip(self.bits, self.low, self.shifts):
            part = (key >> np.uint64(shift)) & np.uint64((1 << bits) - 1)
            fields.append(part.view(np.int64) + low)
        return fields


def _sorted_order(key):
    """``(order, sorted keys)`` of uint64 ``key``; a plain sort of key and index packed together when they fit."""
    n = len(key)
    index_bits = max(int(n - 1).bit_length(), 1)
    if key.size and int(key.max()).bit_length() + index_bits <= 64:
        packed = key << np.uint64(index_bits)
        packed |= np.arange(n, dtype=np.uint64)
        packed.sort()
        order = (packed & np.uint64((1 << index_bits) - 1)).view(np.int64)
        return order, packed >> np.uint64(index_bits)
    order = np.argsort(key)
    return order, key[order]


def _reduce(key, columns, counts):
    """Unique ``key`` (uint64) with the three ``columns`` (float64) and the ``counts`` summed per key.

    ``counts`` is ``None`` for single points. The result is ordered by key.
    """
    order, ordered = _sorted_order(key)
    first = np.empty(len(key), dtype=bool)
    first[:1] = True
    np.not_equal(ordered[1:], ordered[:-1], out=first[1:])
    starts = np.flatnonzero(first)
    group = np.cumsum(first, dtype=np.int64)
    group -= 1
    inverse = np.empty(len(key), dtype=np.int64)
    inverse[order] = group
    size = len(starts)
    sums = [np.bincount(inverse, weights=c, minlength=size) for c in columns]
    if counts is None:
        total = np.diff(starts, append=len(key)).astype(np.int64)
    else:
        total = np.bincount(inverse, weights=counts, minlength=size).astype(np.int64)
    return ordered[starts], sums, total


class VoxelSums:
    """Per-voxel, per-station coordinate sums and counts, reduced chunk by chunk.

    ``voxel`` is the cell size (0 keeps every point, grouped by station);
    ``budget`` is the number of rows of a station held beyond twice its last
    reduced size before its parts are merged again; ``bounds`` ((2, 3), the
    expected min and max of the points, when known) sizes the key at once.
    """

    def __init__(self, voxel, budget, bounds=None):
        self.voxel = voxel
        self.budget = budget
        self.packing = None
        if bounds is not None and voxel > 0 and np.isfinite(bounds).all():
            cells = np.floor(np.asarray(bounds, dtype=np.float64) / voxel)
            if np.abs(cells).max() < _CELL_LIMIT:
                packing = _Packing([0, *(cells[0] - 1)], [0, *(cells[1] + 1)])
                spare = 64 - packing.total - _INDEX_BITS  # station bits that leave a chunk's index room
                self.packing = _Packing(packing.low, [(1 << min(max(spare, 1), 16)) - 1, *packing.high[1:]])
        self.parts = {}    # station -> list of (keys, [sx, sy, sz], counts) ordered by key, or raw points (voxel 0)
        self.held = {}     # station -> rows held
        self.reduced = {}  # station -> rows after its last merge

    def add(self, xyz, station):
        """Add the ``(n, 3)`` float64 points ``xyz`` of int ``station`` (an ``(n,)`` array or one int)."""
        if not len(xyz):
            return
        if self.voxel <= 0:
            self._keep(xyz, station)
            return
        cells = []  # float64 cell indices: exact integers, cast once as part of the key
        for axis in range(3):
            cell = np.divide(xyz[:, axis], self.voxel)
            np.floor(cell, out=cell)
            cells.append(cell)
        low = np.array([c.min() for c in cells])
        high = np.array([c.max() for c in cells])
        if not (low.min() >= -_CELL_LIMIT and high.max() < _CELL_LIMIT):
            raise InputFileError("the cloud spans more than %.0f m at a voxel of %g m; check the units "
                                 "(--units) or use a larger [read] voxel" % (2 * _CELL_LIMIT * self.voxel,
                                                                             self.voxel))
        if np.ndim(station) == 0:
            first = last = int(station)
        else:
            first, last = int(station.min()), int(station.max())
        self._repack(np.concatenate([[first], low]).astype(np.int64), np.concatenate([[last], high]).astype(np.int64))
        key = self.packing.pack_cells(station, cells)
        columns = [np.ascontiguousarray(xyz[:, axis]) for axis in range(3)]
        keys, sums, counts = _reduce(key, columns, None)
        if first == last:
            self._push(first, (keys, sums, counts))
            return
        shift = np.uint64(self.packing.shifts[0])
        inner = (np.arange(first + 1, last + 1, dtype=np.uint64) - np.uint64(self.packing.low[0])) << shift
        bounds = np.concatenate([[0], np.searchsorted(keys, inner), [len(keys)]])
        for s, start, stop in zip(range(first, last + 1), bounds[:-1], bounds[1:]):
            if stop > start:
                self._push(s, (keys[start:stop], [c[start:stop] for c in sums], counts[start:stop]))

    def _keep(self, xyz, station):
        if np.ndim(station) == 0:
            self.parts.setdefault(int(station), []).append(xyz)
            return
        present = np.flatnonzero(np.bincount(station))
        for s in present.tolist():
            self.parts.setdefault(s, []).append(xyz if len(present) == 1 else xyz[station == s])

    def _repack(self, low, high):
        if self.packing is not None and self.packing.covers(low, high):
            return
        if self.packing is None:
            packing = _Packing(low, high)
        else:  # grow with slack, so that the held keys are packed anew only a few times
            span = self.packing.high - self.packing.low + 1
            packing = _Packing(np.where(low < self.packing.low, np.minimum(low, self.packing.low - span),
                                        self.packing.low),
                               np.where(high > self.packing.high, np.maximum(high, self.packing.high + span),
                                        self.packing.high))
            packing = _Packing(np.maximum(packing.low, [0, -_CELL_LIMIT, -_CELL_LIMIT, -_CELL_LIMIT]),
                               np.minimum(packing.high, [1 << 16, _CELL_LIMIT, _CELL_LIMIT, _CELL_LIMIT]))
        if packing.total > 64:
            raise InputFileError("the cloud spans too many voxels of %g m for its %d stations; check the units "
                                 "(--units) or use a larger [read] voxel" % (self.voxel, high[0] + 1))
        if self.packing is not None:
            self.parts = {s: [(packing.pack(self.packing.unpack(k)), c, n) for k, c, n in parts]
                          for s, parts in self.parts.items()}
        self.packing = packing

    def _push(self, station, part):
        parts = self.parts.setdefault(station, [])
        parts.append(part)
        self.held[station] = self.held.get(station, 0) + len(part[0])
        if self.held[station] > 2 * self.reduced.get(station, 0) + self.budget and len(parts) > 1:
            self.parts[station] = [_merged(parts)]
            self.held[station] = self.reduced[station] = len(self.parts[station][0][0])

    def result(self, *, with_counts=False):
        """``(points, station)``: the ``(m, 3)`` centroids (or points) and their stations, by station; with
        ``with_counts``, also how many points each centroid stands for (``uint16``, at most 65535), or ``None``
        when every point is kept.

        The stations come in the smallest unsigned type that holds them
        (``uint8`` up to 256 stations): a 100 M point scan keeps tens of
        millions of points, and the station array is with them to the end.
        Called once: the held parts are let go station by station as the
        result is written, so that the parts and the whole result are never
        held side by side. The result is allocated for the rows held (at
        least the voxels), which take memory only once written, and cut to
        the voxels at the end.
        """
        stations = sorted(self.parts)
        held = sum(len(part) if self.voxel <= 0 else len(part[0]) for parts in self.parts.values() for part in parts)
        points = np.empty((held, 3))
        station = np.empty(held, dtype=np.min_scalar_type(stations[-1] if stations else 0))
        weight = np.empty(held, dtype=np.uint16) if with_counts and self.voxel > 0 else None
        stop = 0
        freed = 0
        for s in stations:
            parts = self.parts.pop(s)
            freed += sum(_nbytes(part) for part in parts)
            if self.voxel > 0:
                _, sums, counts = _merged(parts) if len(parts) > 1 else parts[0]
                for column in sums:  # centroids in place of the sums; keys and counts go
                    column /= counts
                if weight is not None:
                    weight[stop:stop + len(counts)] = np.minimum(counts, np.iinfo(np.uint16).max)
                parts = [sums]
                del sums, counts
            parts.reverse()
            while parts:
                block = parts.pop()  # (n, 3) points, or three centroid columns
                start, stop = stop, stop + len(block if self.voxel <= 0 else block[0])
                if self.voxel <= 0:
                    points[start:stop] = block
                else:
                    for axis in range(3):
                        points[start:stop, axis] = block[axis]
                station[start:stop] = s
                del block
            if freed >= _RELEASE_BYTES:  # the parts freed on the heap go back before the result grows more
                release_memory()
                freed = 0
        points.resize((stop, 3), refcheck=False)  # in place: nothing else refers to them
        station.resize(stop, refcheck=False)
        if not with_counts:
            return points, station
        if weight is not None:
            weight.resize(stop, refcheck=False)
        return points, station, weight


def _nbytes(part):
    """Bytes of one held part: raw points, or keys, three sums and counts."""
    if isinstance(part, np.ndarray):
        return part.nbytes
    keys, sums, counts = part
    return keys.nbytes + sum(c.nbytes for c in sums) + counts.nbytes


def _merged(parts):
    keys = np.concatenate([p[0] for p in parts])
    columns = [np.concatenate([p[1][axis] for p in parts]) for axis in range(3)]
    counts = np.concatenate([p[2] for p in parts])
    return _reduce(keys, columns, counts)
