"""BLAS threads of a command (issue 22 item 2): one by default, ANTIRESONANCE_BLAS_THREADS otherwise, restored
afterwards; a library loaded inside the block (a subprocess here, whose NumPy loads after the setting) is limited
too."""

import json
import os
import subprocess
import sys

import numpy as np
import pytest
from threadpoolctl import threadpool_info

from antiresonance.errors import InputError
from antiresonance.solvers.threads import VARIABLE, blas_thread_count, blas_threads


def blas_counts():
    return {lib["num_threads"] for lib in threadpool_info() if lib["user_api"] == "blas"}


def test_loaded_libraries_are_limited_and_restored(monkeypatch):
    monkeypatch.delenv(VARIABLE, raising=False)
    np.ones((2, 2)) @ np.ones((2, 2))  # OpenBLAS loaded before the block, as in a test runner
    before = blas_counts()
    with blas_threads():
        assert blas_counts() == {1}
        assert os.environ["OPENBLAS_NUM_THREADS"] == "1"
    assert blas_counts() == before
    monkeypatch.setenv(VARIABLE, "2")
    with blas_threads():
        assert blas_counts() <= {1, 2}


def test_a_library_loaded_inside_the_block_reads_the_setting(monkeypatch):
    monkeypatch.delenv(VARIABLE, raising=False)
    code = ("import json, numpy, scipy.linalg; from threadpoolctl import threadpool_info; "
            "print(json.dumps(sorted({l['num_threads'] for l in threadpool_info() if l['user_api'] == 'blas'})))")
    with blas_threads():
        done = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert json.loads(done.stdout) == [1]


def test_a_bad_setting_is_refused(monkeypatch):
    for bad in ("0", "-1", "two", "1.5"):
        monkeypatch.setenv(VARIABLE, bad)
        with pytest.raises(InputError, match=VARIABLE):
            blas_thread_count()
