"""Every bad input of the catalogue (``bad_inputs.py``, issue 12) ends in exit 2 with one line naming its key.

The cases run in-process (``cli.main``) with a per-case alarm, so that a hang fails the test instead of
stalling it; a traceback fails it too (an exception other than ``SystemExit`` leaves ``main``).
"""

from __future__ import annotations

import collections

import pytest
from bad_inputs import CASES, expand, fixtures, outcome, run_in_process


@pytest.fixture(scope="module")
def paths(tmp_path_factory):
    return fixtures(tmp_path_factory.mktemp("bad_inputs"))


def test_catalogue_is_large_and_distinct():
    assert len(CASES) >= 200
    assert len({tuple(argv) for _, argv, _ in CASES}) == len(CASES)


@pytest.mark.parametrize("case", range(len(CASES)), ids=lambda k: f"{k}-{' '.join(CASES[k][1])[:60]}")
def test_bad_input_is_one_clear_line(case, paths, tmp_path):
    cls, argv, key = CASES[case]
    status, stdout, stderr = run_in_process(expand(argv, paths, str(tmp_path / "new")))
    result = outcome(status, stdout, stderr, key)
    assert result == "clear", f"[{cls}] {argv}: {result}\n{stderr[-2000:]}"
    assert not list(tmp_path.glob("**/*.part")) and not list(tmp_path.glob("new*"))  # nothing written


def test_catalogue_covers_every_class():
    counts = collections.Counter(cls for cls, _, _ in CASES)
    assert set(counts) >= {"model key (--set, jeffcott)", "shaft-line file", "bearing file", "option value",
                           "resource guard", "file", "unknown key / --set syntax"}


def test_closed_output_pipe_ends_quietly():
    """``antiresonance … | head``: the reader has gone; one line on stderr, no traceback."""
    import subprocess
    import sys

    from bad_inputs import J

    process = subprocess.Popen([sys.executable, "-m", "antiresonance.cli", "modes", str(J), "--json"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    process.stdout.close()  # closed before anything is written
    stderr = process.stderr.read()
    assert process.wait(timeout=120) == 141
    assert stderr.strip().splitlines() == ["antiresonance: stopped: the output pipe was closed"]
