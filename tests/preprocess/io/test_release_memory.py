"""Giving freed heap memory back to the system between the read's per-station merges."""
from pathlib import Path

import numpy as np
import pytest

from scan2bim.io.release_memory import release_memory


def _resident_bytes():
    return int(Path("/proc/self/statm").read_text().split()[1]) * 4096


@pytest.mark.skipif(not Path("/proc/self/statm").exists(), reason="needs /proc to read the resident size")
def test_freed_small_arrays_stop_counting_against_the_resident_memory():
    if not release_memory():
        pytest.skip("the C library has no malloc_trim (not glibc)")
    # 100 kB arrays live on the C heap; keeping every tenth pins the heap, so freeing the rest gives nothing back
    arrays = [np.ones(12_500) for _ in range(2_000)]
    kept = arrays[::10]
    del arrays
    before = _resident_bytes()
    assert release_memory()
    after = _resident_bytes()
    assert before - after > 100 * 2**20, "only %.0f MB of about 180 MB freed came back" % ((before - after) / 2**20)
    assert all(float(a.sum()) == 12_500.0 for a in kept)  # the arrays in use are untouched
