"""The catkin package itself: one version, a launch file per paper scenario, valid launch XML."""

from __future__ import annotations

import re
import subprocess
import xml.etree.ElementTree as ET

import pytest

from conftest import PACKAGE, ROOT, SCENARIOS, needs_devel

PAPER = ["paper_0deg", "paper_m45deg", "paper_m90deg"]


def test_package_xml_version_is_the_cmake_project_version() -> None:
    project = re.search(r"^project\(vofleet VERSION ([0-9.]+)", (ROOT / "CMakeLists.txt").read_text(), re.M)
    assert project, "no project(vofleet VERSION ...) in CMakeLists.txt"
    package = ET.parse(PACKAGE / "package.xml").getroot()
    assert package.get("format") == "3"
    assert package.findtext("version") == project.group(1)
    maintainer = package.find("maintainer")
    assert maintainer is not None and re.fullmatch(r"[^@\s]+@[^@\s]+\.[a-z]+", maintainer.get("email", ""))


def test_every_launch_file_is_valid_xml() -> None:
    files = sorted((PACKAGE / "launch").glob("*.launch"))
    assert {f.stem for f in files} >= {"formation", "world", "robot", *PAPER}
    for f in files:
        assert ET.parse(f).getroot().tag == "launch", f


@pytest.mark.parametrize("name", PAPER)
def test_a_launch_file_per_paper_scenario(name: str) -> None:
    text = (PACKAGE / "launch" / f"{name}.launch").read_text()
    assert f"scenarios/{name}.yaml" in text
    assert "formation.launch" in text
    assert (PACKAGE / "scenarios" / f"{name}.yaml").resolve() == (SCENARIOS / f"{name}.yaml").resolve()


@needs_devel
def test_roslaunch_resolves_the_paper_launch() -> None:
    out = subprocess.run(["roslaunch", "--nodes", "vofleet_ros", "paper_0deg.launch"], capture_output=True,
                         text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    assert set(out.stdout.split()) == {"/world", "/fleet"}


#: Python modules of the standard library, of vofleet itself and of PyPI (pip's, not catkin's).
_NOT_ROS = {"vofleet", "vofleet_ros", "numpy", "__future__"} | set(__import__("sys").stdlib_module_names)


def test_package_xml_declares_every_ros_package_the_nodes_import() -> None:
    import ast

    imported = set()
    for path in [*(PACKAGE / "src").rglob("*.py"), *(PACKAGE / "scripts").iterdir()]:
        for node in ast.walk(ast.parse(path.read_text(), str(path))):
            if isinstance(node, ast.Import):
                imported |= {alias.name.split(".")[0] for alias in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0 and node.module:
                imported.add(node.module.split(".")[0])
    imported -= _NOT_ROS
    package = ET.parse(PACKAGE / "package.xml").getroot()
    declared = {e.text for e in package if e.tag in ("depend", "exec_depend")}
    assert {"rospy", "tf2_ros", "dynamic_reconfigure", "diagnostic_msgs"} <= imported
    assert imported <= declared, f"imported but not in package.xml: {sorted(imported - declared)}"
    assert package.findtext("build_export_depend") == "message_runtime"
    assert "rostest" in {e.text for e in package if e.tag == "test_depend"}
