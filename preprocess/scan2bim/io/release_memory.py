"""Give the free pages of the C heap back to the system: :func:`release_memory`.

numpy keeps arrays below glibc's mmap threshold (which grows to 32 MB as
large arrays are freed) on the C heap, and freed heap pages stay resident for
the next allocations of that size. When a large array is filled as small ones
are freed, as the read's result is while the per-station voxel sums are turned
into it (:meth:`scan2bim.io.reduce_voxels.VoxelSums.result`), the two are held
side by side unless the freed pages go back (large preset: 786 -> 450 MB held
after reading, 847 -> 801 MB at the peak): ``malloc_trim(0)`` hands every
free heap page back (glibc 2.8 and later trim inside the heap, not only at
its top) for one walk over the heap's free chunks. Between pipeline stages it
buys nothing (the next stage reuses the freed pages), and a fixed mmap
threshold instead (freeing at every allocation) cost the 15 M point preset two
seconds of page faults.
"""
import ctypes
import ctypes.util
import functools
import logging

log = logging.getLogger(__name__)
log.addHandler(logging.NullHandler())


@functools.lru_cache(maxsize=1)
def _malloc_trim():
    """glibc's ``malloc_trim``, or ``None`` where the C library has none (macOS, musl, Windows)."""
    name = ctypes.util.find_library("c")
    if name is None:
        return None
    try:
        trim = ctypes.CDLL(name).malloc_trim
    except (OSError, AttributeError):
        return None
    trim.argtypes = [ctypes.c_size_t]
    trim.restype = ctypes.c_int
    return trim


def release_memory():
    """Return the C heap's free pages to the system; whether the C library could (glibc only).

    The arrays in use are untouched; only memory already freed is given back.

    >>> release_memory() in (True, False)
    True
    """
    trim = _malloc_trim()
    if trim is None:
        return False
    trim(0)
    return True
