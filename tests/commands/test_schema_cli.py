"""``antiresonance schema KIND`` prints the JSON Schema of a file kind, ``--markdown`` the reference of the files;
a bad kind is one line and exit 2 (issue 11)."""

from __future__ import annotations

import json
import subprocess
import sys

from antiresonance.commands.schema import KINDS
from antiresonance.io.json_schema import LAYOUTS, json_schema, markdown


def cli(*args):
    return subprocess.run([sys.executable, "-m", "antiresonance.cli", "schema", *args], capture_output=True,
                          text=True)


def test_the_command_knows_every_layout():
    assert KINDS == tuple(LAYOUTS)


def test_schema_prints_the_json_schema_of_each_kind():
    for kind in KINDS:
        process = cli(kind)
        assert process.returncode == 0, process.stderr
        assert json.loads(process.stdout) == json_schema(kind)


def test_markdown_writes_the_reference(tmp_path):
    out = tmp_path / "docs" / "model-files.md"
    process = cli("--markdown", "--out", str(out))
    assert process.returncode == 0 and process.stdout == "", process.stderr
    assert out.read_text(encoding="utf-8") == markdown()
    process = cli("bearing", "--markdown")
    assert process.returncode == 0 and process.stdout == markdown(("bearing",))
    assert "## `bearing`" in process.stdout and "## `jeffcott`" not in process.stdout


def test_a_bad_kind_is_one_line_and_exit_2():
    for args, fragment in ((["pump"], "invalid choice: 'pump'"), ([], "give a file kind")):
        process = cli(*args)
        assert process.returncode == 2 and process.stdout == ""
        lines = process.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("antiresonance: error: ") and fragment in lines[0], lines
