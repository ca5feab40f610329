"""The numbers the docs quote come from the code (``docs/numbers.py``, issue 19 item 2).

* Every marked block of README.md and docs/*.md is exactly what its snapshot (``docs/numbers/*.json``)
  renders, every block is written once, and every snapshot is used: a block cannot drift from its snapshot.
* The command sources are recomputed here and must equal their snapshots within ``TOLERANCE`` (relative 1e-6:
  the same code on another machine differs in the last bits of an eigensolution, not more): a change of the
  code that moves a quoted number fails here until ``make docs`` writes the new one.
* The reproduction sources (``results/<study>`` of ``make run``, minutes of run-ups) are compared with the
  snapshot when ``make run`` has written them, else skipped with the reason.
"""

import importlib.util
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
spec = importlib.util.spec_from_file_location("doc_numbers", ROOT / "docs" / "numbers.py")
numbers = sys.modules["doc_numbers"] = importlib.util.module_from_spec(spec)
spec.loader.exec_module(numbers)

COMMANDS = sorted(name for name, source in numbers.SOURCES.items() if source.command)
STUDIES = sorted(name for name, source in numbers.SOURCES.items() if source.study)


def test_every_block_is_what_its_snapshot_renders():
    assert numbers.stale() == []


def test_every_snapshot_has_a_source_and_a_block():
    snapshots = {path.stem for path in numbers.SNAPSHOTS.glob("*.json")}
    assert snapshots == set(numbers.SOURCES)
    assert {source for source, _ in numbers.BLOCKS.values()} == set(numbers.SOURCES)


def test_a_changed_number_is_caught(tmp_path):
    """The check is not vacuous: a digit changed inside a block is reported."""
    readme = (ROOT / "README.md").read_text()
    name, body = numbers.blocks_in(readme)[0]
    changed = readme.replace(body, body.replace("0.9724", "0.9725"), 1)
    assert changed != readme
    assert numbers.blocks_in(changed)[0][1] != numbers.render(name)


@pytest.mark.slow
@pytest.mark.parametrize("source", COMMANDS)
def test_a_command_source_gives_its_snapshot_today(source):
    assert numbers.differences(numbers.snapshot(source), numbers.SOURCES[source].compute()) == []


@pytest.mark.parametrize("source", STUDIES)
def test_a_reproduction_snapshot_is_what_make_run_wrote(source):
    folder = ROOT / "results" / numbers.SOURCES[source].study
    if not all((folder / name).is_file() for name in numbers.SOURCES[source].files):
        pytest.skip(f"{folder} not written: `make run` writes it (then `make docs` refreshes the snapshot)")
    assert numbers.differences(numbers.snapshot(source), numbers.SOURCES[source].compute()) == []


def test_differences_respects_the_tolerance():
    assert numbers.differences({"a": [1.0, "x"]}, {"a": [1.0 + 1e-9, "x"]}) == []
    assert numbers.differences({"a": [1.0, "x"]}, {"a": [1.001, "x"]}) == [".a[0]: 1.001, snapshot 1.0"]
    assert numbers.differences({"a": 1}, {"b": 1}) != []
