"""The ``scan2bim`` entry point's process-wide choices."""
import os
import subprocess
import sys

import pytest

# numpy advises huge pages only on Linux: elsewhere there is nothing to turn off
linux_only = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="madvise huge pages are Linux's")

PROBE = ("import scan2bim.cli.main, numpy; "
         "print(os.environ['NUMPY_MADVISE_HUGEPAGE'], int(numpy._core.multiarray._get_madvise_hugepage()))")


def _probe(env):
    out = subprocess.run([sys.executable, "-c", "import os; " + PROBE], env=env, capture_output=True, text=True,
                         check=True)
    return out.stdout.split()


@linux_only
def test_the_command_line_turns_numpys_huge_pages_off_before_numpy_loads():
    env = {k: v for k, v in os.environ.items() if k != "NUMPY_MADVISE_HUGEPAGE"}
    assert _probe(env) == ["0", "0"]


@linux_only
def test_a_users_own_huge_page_choice_is_kept():
    env = dict(os.environ, NUMPY_MADVISE_HUGEPAGE="1")
    assert _probe(env) == ["1", "1"]


BLAS_PROBE = ("import scan2bim.cli.main, numpy; from threadpoolctl import threadpool_info; "
              "print(*sorted({i['num_threads'] for i in threadpool_info() if i['user_api'] == 'blas'}))")


def _blas_threads(env):
    out = subprocess.run([sys.executable, "-c", BLAS_PROBE], env=env, capture_output=True, text=True, check=True)
    return out.stdout.split()


def test_the_command_line_runs_numpys_blas_in_one_thread_beside_its_own_threads():
    env = {k: v for k, v in os.environ.items() if k != "OPENBLAS_NUM_THREADS"}
    assert _blas_threads(env) == ["1"]


@pytest.mark.skipif((os.cpu_count() or 1) < 2, reason="OpenBLAS runs one thread on one core whatever is asked")
def test_a_users_own_blas_thread_count_is_kept():
    env = dict(os.environ, OPENBLAS_NUM_THREADS="2")
    assert _blas_threads(env) == ["2"]
