#!/usr/bin/env bash
# The ROS 1 tests (tests/ros) with a real roscore of their own.
#
# Builds the catkin package ros1/vofleet_ros in a workspace under build/ (ROS_WS) and installs
# it into its install space (ROS_WS/install), runs the package's rostest launch tests
# (`catkin_make run_tests`, each with a master of its own), starts a roscore on a free port of
# 127.0.0.1 (so that it meets no other master), runs pytest on tests/ros with the venv's python
# (it sees Debian's rospy and the pip-installed vofleet), and stops the roscore whatever happens. Exits non-zero if anything fails, and a test that would
# be skipped there fails (VOFLEET_REQUIRE_ROS=1); the last line is pytest's summary. Needs
# `make install` first (the Makefile's ros-test target does it).
#
#   tools/ros-test.sh [PYTEST ARGS...]   build, then test (e.g. -k leader_killed -s)
#   tools/ros-test.sh --build-only       build the workspace only (to run the launch files)
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
venv=$(realpath -m "${VENV:-.venv}")
ws=$(realpath -m "${ROS_WS:-build/ros1_ws}")

if [ ! -x "$venv/bin/python" ]; then
  echo "ros-test: no virtual environment at $venv (run make install)" >&2
  exit 2
fi
for tool in catkin_make roscore roslaunch; do
  if ! command -v "$tool" > /dev/null; then
    echo "ros-test: $tool not found: install the ROS packages of debian-packages.txt (make deps)" >&2
    exit 2
  fi
done

# 1. The catkin workspace: src/vofleet_ros is a link to the package, build and devel beside.
mkdir -p "$ws/src"
ln -sfn "$root/ros1/vofleet_ros" "$ws/src/vofleet_ros"
log="$ws/catkin_make.log"
# Debian's catkin with Debian's cmake and python (a cmake or python3 earlier on the PATH, from
# pyenv say, may be one catkin does not support).
if ! { PATH=/usr/bin:/bin catkin_make -C "$ws" -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON &&
         PATH=/usr/bin:/bin catkin_make -C "$ws" install; } > "$log" 2>&1; then
  tail -n 30 "$log" >&2
  echo "ros-test: catkin_make failed (all of it in $log)" >&2
  echo "0 passed, 1 failed"
  exit 1
fi

if [ "${1:-}" = "--build-only" ]; then
  echo "ros-test: built $ws; to run the nodes: source $venv/bin/activate && source $ws/devel/setup.bash"
  exit 0
fi

# 2. The environment of the nodes: the devel space, and the venv's python3 first on the PATH
# (the nodes' `#!/usr/bin/env python3`).
set +u
# shellcheck disable=SC1091
source "$ws/devel/setup.bash"
set -u
export PATH="$venv/bin:$PATH"
# 3. The launch tests of the package (add_rostest): rostest starts a master of its own for each.
# The nodes' python3 is the venv's; catkin's own tools stay Debian's.
if [ "${ROS_TEST_SKIP_ROSTEST:-}" != 1 ]; then
  rostest_log="$ws/run_tests.log"
  if ! PATH="$venv/bin:/usr/bin:/bin" catkin_make -C "$ws" run_tests > "$rostest_log" 2>&1 ||
     ! catkin_test_results --verbose "$ws/build/test_results" >> "$rostest_log" 2>&1; then
    tail -n 40 "$rostest_log" >&2
    echo "ros-test: the rostest launch tests failed (all of it in $rostest_log)" >&2
    echo "0 passed, 1 failed"
    exit 1
  fi
  echo "ros-test: rostest: $(catkin_test_results "$ws/build/test_results" | tail -n 1)"
fi
export VOFLEET_ROS_INSTALL="$ws/install"

port=$("$venv/bin/python" -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_IP=127.0.0.1
unset ROS_HOSTNAME
ROS_HOME=$(mktemp -d "${TMPDIR:-/tmp}/vofleet-ros-home.XXXXXX")
export ROS_HOME ROS_LOG_DIR="$ROS_HOME/log"

# 4. Our own roscore, stopped on the way out even when something fails.
roscore -p "$port" > "$ROS_HOME/roscore.log" 2>&1 &
roscore_pid=$!
stop_roscore() {
  if kill -0 "$roscore_pid" 2> /dev/null; then
    kill -INT "$roscore_pid" 2> /dev/null || true
    for _ in $(seq 50); do kill -0 "$roscore_pid" 2> /dev/null || break; sleep 0.1; done
    kill -KILL "$roscore_pid" 2> /dev/null || true
  fi
  wait "$roscore_pid" 2> /dev/null || true
  rm -rf "$ROS_HOME"
}
trap stop_roscore EXIT
for _ in $(seq 300); do
  if "$venv/bin/python" -c 'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)' 2> /dev/null; then
    break
  fi
  if ! kill -0 "$roscore_pid" 2> /dev/null; then
    cat "$ROS_HOME/roscore.log" >&2
    echo "ros-test: roscore did not start"
    echo "0 passed, 1 failed"
    exit 1
  fi
  sleep 0.1
done
if ! "$venv/bin/python" -c 'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)'; then
  echo "ros-test: roscore at $ROS_MASTER_URI did not answer within 30 s"
  echo "0 passed, 1 failed"
  exit 1
fi
echo "ros-test: roscore at $ROS_MASTER_URI (pid $roscore_pid)"

# 5. The tests. ROS is expected here (make test, CI): VOFLEET_REQUIRE_ROS=1 makes every test
# that would be skipped (no generated messages, no master) fail with its reason
# (tests/ros/conftest.py). The summary line stays the last line of the output.
export VOFLEET_REQUIRE_ROS=1
set +e
"$venv/bin/python" -m pytest tests/ros -q -p no:cacheprovider "$@"
status=$?
set -e
exit $status
