#!/usr/bin/env python3
"""The type stub of the compiled module, python/vofleet/_core.pyi, generated from the module.

`make stubs` writes it; tests/python/test_stubs.py fails when the committed file differs from
what the built module generates. The stub is never edited by hand: its signatures and
docstrings are the binding's (python/src/), so a change there is a change of the binding.

Usage: tools/stubs.py [--check] (the module imported is `vofleet._core` of this Python).
"""

from __future__ import annotations

import argparse
import difflib
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
STUB = ROOT / "python" / "vofleet" / "_core.pyi"
#: pybind11-stubgen's options: the enums' reprs (<Reciprocity.vo: 0>) name classes of the
#: module itself; any expression it cannot turn into Python is an error, not a silent '...'.
OPTIONS = ["--enum-class-locations", ".*:vofleet._core", "--exit-code"]
HEADER = "# Generated from vofleet._core by tools/stubs.py (make stubs): do not edit.\n"


def generate() -> str:
    """The stub text that the importable vofleet._core gives."""
    with tempfile.TemporaryDirectory() as out:
        proc = subprocess.run([sys.executable, "-m", "pybind11_stubgen", *OPTIONS, "-o", out, "vofleet._core"],
                              capture_output=True, text=True, check=False)
        if proc.returncode != 0:
            raise RuntimeError(f"pybind11-stubgen failed:\n{proc.stdout}{proc.stderr}")
        return HEADER + (Path(out) / "vofleet" / "_core.pyi").read_text()


def difference(generated: str, committed: str) -> str:
    return "".join(difflib.unified_diff(committed.splitlines(True), generated.splitlines(True),
                                        "committed " + str(STUB.relative_to(ROOT)), "generated", n=1))


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--check", action="store_true", help="compare only; exit 1 when they differ")
    args = parser.parse_args()
    text = generate()
    if args.check:
        diff = difference(text, STUB.read_text() if STUB.exists() else "")
        sys.stdout.write(diff)
        return 1 if diff else 0
    STUB.write_text(text)
    print(f"wrote {STUB.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
