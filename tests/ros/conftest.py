"""Fixtures of the ROS 1 tests: a probe node in this process, launch files in subprocesses.

tools/ros-test.sh builds the catkin package, sources its devel space, starts a roscore of its
own on a free port and runs these tests with ``VOFLEET_REQUIRE_ROS=1``: there every test must
run, and a test that would be skipped (no generated messages, no master) fails, saying why.
Without the variable (plain ``pytest tests/ros``) the tests that need ROS are skipped and the
others (tests/ros/test_control.py, ...) still run.
"""

from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any, Callable, Optional

import pytest

ROOT = Path(__file__).resolve().parents[2]
PACKAGE = ROOT / "ros1" / "vofleet_ros"
SCENARIOS = ROOT / "scenarios"

#: Set by tools/ros-test.sh (and so make test and CI): ROS is expected, a skip is a failure.
REQUIRE_ROS = os.environ.get("VOFLEET_REQUIRE_ROS", "") == "1"

try:  # the devel space of the catkin workspace (messages and the Python package)
    import vofleet_ros.msg  # noqa: F401
    HAVE_DEVEL = True
    NO_DEVEL_BECAUSE = ""
except ImportError as error:  # the ROS-free modules still load from the source tree
    sys.path.insert(0, str(PACKAGE / "src"))
    HAVE_DEVEL = False
    NO_DEVEL_BECAUSE = (f"vofleet_ros.msg does not import ({error}): the catkin devel space is not sourced or "
                        "its messages were not generated (tools/ros-test.sh builds and sources it)")


def pytest_configure(config: pytest.Config) -> None:
    # rospy (Debian's 1.15) still calls Condition.notifyAll.
    config.addinivalue_line("filterwarnings", "ignore:notifyAll:DeprecationWarning")


def _no_master_because() -> str:
    """Why the tests cannot reach a master ('' when they can)."""
    if not HAVE_DEVEL:
        return NO_DEVEL_BECAUSE
    uri = os.environ.get("ROS_MASTER_URI")
    if not uri:
        return "ROS_MASTER_URI is not set (tools/ros-test.sh starts a roscore and sets it)"
    import rosgraph

    if not rosgraph.is_master_online():
        return f"no ROS master answers at ROS_MASTER_URI={uri}"
    return ""


NO_MASTER_BECAUSE = _no_master_because()
needs_devel = pytest.mark.skipif(not HAVE_DEVEL, reason=NO_DEVEL_BECAUSE)
needs_master = pytest.mark.skipif(bool(NO_MASTER_BECAUSE), reason=NO_MASTER_BECAUSE)


def pytest_report_header(config: pytest.Config) -> str:
    ros = "the devel space and a master" if not NO_MASTER_BECAUSE else NO_MASTER_BECAUSE
    return f"ROS: {ros}; VOFLEET_REQUIRE_ROS={'1: a skip fails' if REQUIRE_ROS else 'unset: tests may skip'}"


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item: pytest.Item, call: pytest.CallInfo) -> Any:
    """With VOFLEET_REQUIRE_ROS=1 a skipped test is reported as failed, with the skip's reason:
    a run that expects ROS must not pass with the ROS tests left out."""
    outcome = yield
    report = outcome.get_result()
    if REQUIRE_ROS and report.skipped and not hasattr(report, "wasxfail"):
        longrepr = report.longrepr
        reason = longrepr[2] if isinstance(longrepr, tuple) and len(longrepr) == 3 else str(longrepr)
        reason = reason.removeprefix("Skipped: ")
        report.outcome = "failed"
        report.longrepr = (f"VOFLEET_REQUIRE_ROS=1 (tools/ros-test.sh, make test): {item.nodeid} must run, "
                           f"but it would be skipped: {reason}")


@pytest.fixture(scope="session")
def probe_node() -> str:
    """This test process as a rospy node (once: rospy allows one node per process)."""
    import rospy

    rospy.init_node("vofleet_test_probe", anonymous=True, disable_signals=True)
    return rospy.get_name()


class Recorder:
    """Subscribes to topics and keeps every message with the world's latest /clock (s)."""

    def __init__(self) -> None:
        import rospy
        from rosgraph_msgs.msg import Clock

        self.lock = threading.Lock()
        self.clock = 0.0
        self.messages: dict[str, list[tuple[float, Any]]] = {}
        self.subs = [rospy.Subscriber("/clock", Clock, self._on_clock)]
        self.listeners: list[Callable[[float], None]] = []

    def _on_clock(self, msg: Any) -> None:
        with self.lock:
            self.clock = msg.clock.to_sec()
        for listener in list(self.listeners):
            listener(self.clock)

    def record(self, topic: str, msg_type: Any) -> None:
        import rospy

        self.messages[topic] = []

        def store(msg: Any) -> None:
            with self.lock:
                self.messages[topic].append((self.clock, msg))

        # queue_size None: keep every message (the test counts them).
        self.subs.append(rospy.Subscriber(topic, msg_type, store, queue_size=None))

    def get(self, topic: str) -> list[tuple[float, Any]]:
        with self.lock:
            return list(self.messages[topic])

    def wait_connected(self, timeout_s: float = 10.0) -> None:
        deadline = time.monotonic() + timeout_s
        while time.monotonic() < deadline and any(s.get_num_connections() == 0 for s in self.subs[1:]):
            time.sleep(0.05)

    def close(self) -> None:
        for s in self.subs:
            s.unregister()


@pytest.fixture
def recorder(probe_node: str):
    r = Recorder()
    yield r
    r.close()


class Launch:
    """``roslaunch vofleet_ros FILE args...`` in a subprocess, its output in a log file."""

    def __init__(self, log_dir: Path, launch_file: str, **args: Any):
        self.log = log_dir / f"{launch_file}.log"
        command = ["roslaunch", "--screen", "vofleet_ros", launch_file] + [f"{k}:={v}" for k, v in args.items()]
        self.handle = open(self.log, "w")
        self.process = subprocess.Popen(command, stdout=self.handle, stderr=subprocess.STDOUT, start_new_session=True)
        self.started = time.monotonic()

    def wait(self, timeout_s: float) -> int:
        try:
            return self.process.wait(timeout_s)
        except subprocess.TimeoutExpired:
            self.stop()
            pytest.fail(f"roslaunch did not end within {timeout_s:g} s; its output:\n{self.output()[-4000:]}")

    def stop(self) -> None:
        if self.process.poll() is None:
            os.killpg(self.process.pid, signal.SIGINT)
            try:
                self.process.wait(20)
            except subprocess.TimeoutExpired:
                os.killpg(self.process.pid, signal.SIGKILL)
                self.process.wait()
        self.handle.close()

    def output(self) -> str:
        if not self.handle.closed:  # also after stop()
            self.handle.flush()
        return self.log.read_text(errors="replace")

    def warnings(self) -> list[str]:
        """The lines every node of the launch logged at WARN or above (rospy writes them all to
        the screen: the launch files start the nodes with output="screen")."""
        return [line for line in self.output().splitlines() if line.lstrip().startswith(("[WARN]", "[ERROR]",
                                                                                          "[FATAL]"))]

    def lockstep_timeouts(self) -> list[str]:
        """The world's warnings that a controller did not answer a step in time."""
        return [line for line in self.warnings() if "lockstep timeout at t = " in line]


@pytest.fixture
def launch(tmp_path: Path):
    started: list[Launch] = []

    def start(launch_file: str, **args: Any) -> Launch:
        lf = Launch(tmp_path, launch_file, **args)
        started.append(lf)
        return lf

    yield start
    for lf in started:
        lf.stop()
    if started and not NO_MASTER_BECAUSE:
        wait_for_nodes_gone()


def wait_for_nodes_gone(timeout_s: float = 60.0) -> None:
    """Waits until the master lists no node but rosout and this process's probe, or only nodes
    that no longer answer: the next test's nodes must not meet this one's (they have the same
    names, and a late one could still answer a subscriber)."""
    import xmlrpc.client

    import rosgraph

    me = "/vofleet_test_conftest"
    master = rosgraph.Master(me)

    def alive_nodes() -> list[str]:
        publishers, subscribers, services = master.getSystemState()
        nodes = {n for _, ns in publishers + subscribers + services for n in ns}
        out = []
        for node in sorted(nodes - {"/rosout"}):
            if node.startswith("/vofleet_test_probe"):
                continue
            try:
                xmlrpc.client.ServerProxy(master.lookupNode(node)).getPid(me)
                out.append(node)
            except (rosgraph.MasterError, OSError):
                pass  # unregistered meanwhile, or registered but dead: gone
        return out

    wait_for(lambda: not alive_nodes(), timeout_s, "the nodes of the test to end")


def node_pid(node: str, probe: str) -> int:
    """The process id of a running ROS node, asked through its XML-RPC API."""
    import xmlrpc.client

    import rosgraph

    try:
        uri = rosgraph.Master(probe).lookupNode(node)
    except rosgraph.MasterError as error:
        raise LookupError(f"{node} is not registered: {error}") from None
    code, message, pid = xmlrpc.client.ServerProxy(uri).getPid(probe)
    if code != 1:
        raise LookupError(f"{node}: getPid: {message}")
    return int(pid)


def wait_for(condition: Callable[[], bool], timeout_s: float, what: str) -> None:
    deadline = time.monotonic() + timeout_s
    while not condition():
        if time.monotonic() > deadline:
            pytest.fail(f"timed out after {timeout_s:g} s waiting for {what}")
        time.sleep(0.02)


def finite(*values: float) -> bool:
    return all(math.isfinite(v) for v in values)


def run_node(node_type: str, *args: str, timeout_s: float = 120.0,
             env: Optional[dict] = None) -> subprocess.CompletedProcess:
    """Runs a node of the package like rosrun would, to its end."""
    return subprocess.run([str(PACKAGE / "scripts" / node_type), *args], capture_output=True, text=True,
                          timeout=timeout_s, env=env)
