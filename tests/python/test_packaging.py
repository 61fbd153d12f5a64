"""How vofleet is packaged: the licence and the metadata of the installed distribution, and
``python -m vofleet`` as the ``vofleet`` command."""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from importlib import metadata
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def test_the_licence_is_bsd_3_clause_everywhere() -> None:
    text = (ROOT / "LICENSE").read_text()
    assert text.startswith("BSD 3-Clause License")
    assert "Neither the name of the copyright holder nor the names of its" in text
    meta = metadata.metadata("vofleet")
    assert meta["License-Expression"] == "BSD-3-Clause"
    assert "LICENSE" in (meta.get_all("License-File") or [])
    assert meta["Author-email"] and "@" in meta["Author-email"]
    classifiers = meta.get_all("Classifier") or []
    assert "Programming Language :: Python :: 3" in classifiers and "Operating System :: POSIX :: Linux" in classifiers
    package_xml = (ROOT / "ros1" / "vofleet_ros" / "package.xml").read_text()
    assert "<license>BSD-3-Clause</license>" in package_xml


def _run(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run(list(args), capture_output=True, text=True, cwd=cwd, timeout=300)


def test_python_m_vofleet_is_the_vofleet_command(tmp_path: Path) -> None:
    command = shutil.which("vofleet", path=str(Path(sys.executable).parent))
    assert command, "the vofleet command is not installed beside this python"
    for args in (["--help"], ["run", "--help"], ["--version"]):
        module, script = _run(sys.executable, "-m", "vofleet", *args, cwd=tmp_path), _run(command, *args, cwd=tmp_path)
        assert (module.returncode, module.stdout, module.stderr) == (script.returncode, script.stdout, script.stderr)
        assert module.returncode == 0 and module.stdout.startswith(("usage: vofleet", "vofleet"))
    scenario = str(ROOT / "scenarios" / "paper_0deg.yaml")
    out = _run(sys.executable, "-m", "vofleet", "run", scenario, "--json", str(tmp_path / "a.json"), cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    out = _run(command, "run", scenario, "--json", str(tmp_path / "b.json"), cwd=tmp_path)
    assert out.returncode == 0, out.stderr
    assert json.loads((tmp_path / "a.json").read_text()) == json.loads((tmp_path / "b.json").read_text())
    bad = _run(sys.executable, "-m", "vofleet", "run", str(tmp_path / "missing.yaml"), cwd=tmp_path)
    assert bad.returncode == _run(command, "run", str(tmp_path / "missing.yaml"), cwd=tmp_path).returncode != 0
