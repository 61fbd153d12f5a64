# make demo: the main job.   make test: every test (C++, Python, the installed package).
# Both install what is missing first: Debian packages with apt-get, Python packages in .venv.

SHELL := /bin/bash
# Debian's own interpreter, so that the same venv also sees ROS 1's Debian packages.
PYTHON ?= /usr/bin/python3
VENV ?= .venv
BUILD ?= build/cpp
PY_BUILD ?= build/py
OUT ?= out
JOBS ?= $(shell nproc)
VPY := $(VENV)/bin/python

.PHONY: demo test deps venv install cpp-build cpp-test py-test stubs clean deb wheel wheel-test

demo: install
	$(VENV)/bin/vofleet paper --out $(OUT)/paper

test: cpp-test py-test ros-test sanitize wheel-test

deps:
	@tools/install-debian-deps.sh

$(VPY): | deps
	$(PYTHON) -m venv --system-site-packages $(VENV)
	$(VPY) -m pip install --quiet --upgrade "pip>=23"

venv: $(VPY)

# Builds the extension in build/py-* (kept between runs, so a rebuild is incremental).
install: venv
	$(VPY) -m pip install --quiet "scikit-build-core>=1.2" "pybind11>=3.1"
	$(VPY) -m pip install --quiet --no-build-isolation --config-settings=build-dir=$(PY_BUILD) ".[test]"

# VOFLEET_REQUIRE_TEST_TOOLS: a missing GoogleTest fails the configure and a missing cross
# compiler its ctest test, instead of leaving them out: make test cannot pass without them.
cpp-build: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVOFLEET_WARNINGS_AS_ERRORS=ON -DVOFLEET_BUILD_BENCHMARKS=ON \
	  -DVOFLEET_REQUIRE_TEST_TOOLS=ON
	cmake --build $(BUILD) -j $(JOBS)

cpp-test: cpp-build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

py-test: install
	$(VPY) -m pytest tests/python -q

# python/vofleet/_core.pyi from the built module (tests/python/test_stubs.py checks it is current).
stubs: install
	$(VPY) tools/stubs.py

clean:
	rm -rf build $(OUT)

# A binary wheel in dist/ that installs without a compiler: built from the extension's build tree
# (build/py, shared with make install) and repaired with auditwheel, which copies libfcl, libccd
# and what they need into it (the manylinux policy this glibc allows).
wheel: install
	$(VPY) -m pip install --quiet "auditwheel>=6.8" "patchelf>=0.17"
	rm -rf build/wheel dist/vofleet-*.whl
	$(VPY) -m pip wheel . --quiet --no-deps --no-build-isolation -w build/wheel --config-settings=build-dir=$(PY_BUILD)
	PATH="$(abspath $(VENV))/bin:$$PATH" $(VPY) -m auditwheel repair build/wheel/vofleet-*.whl -w dist

# The wheel in a bare venv (tools/wheel-test.sh).
wheel-test: wheel
	tools/wheel-test.sh

# The Debian package of the control library for firmware (libvofleet-control-dev) in dist/.
deb: deps
	tools/build-deb.sh build/deb dist

# ROS 1: builds ros1/vofleet_ros with catkin in build/ros1_ws and runs tests/ros against a
# roscore of its own on a free port (tools/ros-test.sh).
.PHONY: ros-test
ros-test: install
	VENV=$(VENV) ROS_WS=build/ros1_ws tools/ros-test.sh

# The core, its tests and the Python module once more under AddressSanitizer and
# UndefinedBehaviorSanitizer: the C++ tests and the 0-degree paper scenario must run clean.
.PHONY: sanitize
sanitize: install
	SANITIZE_BUILD=build/sanitize tools/sanitize.sh $(VPY)
