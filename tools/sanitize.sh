#!/usr/bin/env bash
# Builds the core, its tests and the Python module once more with AddressSanitizer and
# UndefinedBehaviorSanitizer, runs the C++ tests and the 0-degree paper scenario under them,
# and fails on the first report. Usage: tools/sanitize.sh [PYTHON] (default .venv/bin/python).
set -euo pipefail
cd "$(dirname "$0")/.."
PY=${1:-.venv/bin/python}
BUILD=${SANITIZE_BUILD:-build/sanitize}
flags="-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer"
# VOFLEET_REQUIRE_TEST_TOOLS: without GoogleTest the configure fails instead of leaving out the
# C++ tests this script exists to run. -O1 -g1 (what the sanitizers' documentation advises, with
# line tables for the reports' stacks): the binding's template-heavy files compile in about
# half the time of -O2 -g, which is most of this script's time.
cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS=$flags" \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -g1 -DNDEBUG" \
  -DVOFLEET_REQUIRE_TEST_TOOLS=ON \
  -DVOFLEET_BUILD_PYTHON=ON "-DPython_EXECUTABLE=$($PY -c 'import sys; print(sys.executable)')" \
  "-Dpybind11_DIR=$($PY -m pybind11 --cmakedir)" > "$BUILD.configure.log"
cmake --build "$BUILD" -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# The nested builds (installed package, Debian package, cross compiler) test packaging, not memory.
(cd "$BUILD" && ctest -j "$(nproc)" --output-on-failure -E "install_and_build_example|debian_package_control|cross_build_control")
pkg="$BUILD/pkg"
rm -rf "$pkg" && mkdir -p "$pkg" && cp -r python/vofleet "$pkg/" && cp "$BUILD"/python/src/_core*.so "$pkg/vofleet/"
preload="$(g++ -print-file-name=libasan.so):$(g++ -print-file-name=libubsan.so)"
LD_PRELOAD="$preload" PYTHONPATH="$pkg" "$PY" - <<'PYEOF'
from vofleet.scenario import load_scenario
result = load_scenario("scenarios/paper_0deg.yaml").run()
assert result.metrics.completed and result.metrics.collisions.total() == 0, result.to_dict()["collisions"]
print(result.table())
print("sanitizers: the C++ tests and paper_0deg ran clean under ASan and UBSan")
PYEOF
