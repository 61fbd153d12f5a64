"""The compiled module's stub is what the module generates, and the examples type-check with it."""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def _stubs_tool():
    spec = importlib.util.spec_from_file_location("vofleet_stubs_tool", ROOT / "tools" / "stubs.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_committed_stub_is_the_generated_one():
    tool = _stubs_tool()
    diff = tool.difference(tool.generate(), tool.STUB.read_text())
    assert not diff, "python/vofleet/_core.pyi differs from the module: run `make stubs`\n" + diff[:4000]


def test_examples_pass_mypy_strict():
    examples = sorted(str(p) for p in (ROOT / "examples").glob("*.py"))
    assert examples
    proc = subprocess.run([sys.executable, "-m", "mypy", "--strict", "--no-incremental", *examples],
                          capture_output=True, text=True, cwd=ROOT, check=False)
    assert proc.returncode == 0, proc.stdout + proc.stderr
