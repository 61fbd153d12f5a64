#!/usr/bin/env bash
# The binary wheel (make wheel) where nothing else is: a bare virtual environment (no system
# site packages, so neither Debian's FCL bindings nor the dev .venv's vofleet), the wheel
# installed with its Python dependencies from the package index, then
#  - `vofleet run scenarios/paper_0deg.yaml --json` and `python -m vofleet run ...` give the
#    result of the dev install, and
#  - ldd shows _core taking libfcl (and libccd, liboctomap) from inside the wheel (vofleet.libs).
# Exits non-zero when anything differs; the last line says what was checked.
#
#   tools/wheel-test.sh [WHEEL]     default: the one wheel in dist/
set -euo pipefail
cd "$(dirname "$0")/.."
root=$PWD
wheel=${1:-}
if [ -z "$wheel" ]; then
  shopt -s nullglob
  wheels=(dist/vofleet-*manylinux*.whl)
  if [ ${#wheels[@]} -ne 1 ]; then
    echo "wheel-test: expected one repaired wheel in dist/ (make wheel), found ${#wheels[@]}" >&2
    exit 2
  fi
  wheel=${wheels[0]}
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/vofleet-wheel-test.XXXXXX")
trap 'rm -rf "$work"' EXIT
/usr/bin/python3 -m venv "$work/venv"
"$work/venv/bin/python" -m pip install --quiet "$root/$wheel" 2>&1 | grep -v "^WARNING: Location" || true
"$work/venv/bin/python" -c "import vofleet, sys; assert vofleet.__file__.startswith('$work/venv/'), vofleet.__file__"

core=$("$work/venv/bin/python" -c "import vofleet._core as c; print(c.__file__)")
fcl=$(ldd "$core" | awk '/libfcl/ {print $3}')
fcl=$(realpath -m "${fcl:-nowhere}")
case "$fcl" in
  "$work"/venv/lib/python3*/site-packages/vofleet.libs/libfcl-*) echo "wheel-test: _core takes $fcl" ;;
  *) echo "wheel-test: _core takes libfcl from '${fcl:-nowhere}', not from the wheel:" >&2; ldd "$core" >&2; exit 1 ;;
esac
if ldd "$core" | grep -E "not found|/usr/lib/.*lib(fcl|ccd|octo)"; then
  echo "wheel-test: a library of the wheel's comes from the system or is missing" >&2
  exit 1
fi

cd "$work"
ln -s "$root/scenarios" scenarios
"$work/venv/bin/vofleet" run scenarios/paper_0deg.yaml --json wheel.json > wheel.txt
"$work/venv/bin/python" -m vofleet run scenarios/paper_0deg.yaml --json module.json > /dev/null
"$root/.venv/bin/vofleet" run scenarios/paper_0deg.yaml --json dev.json > /dev/null
"$work/venv/bin/python" - <<'PY'
import json
wheel, module, dev = (json.load(open(f"{name}.json")) for name in ("wheel", "module", "dev"))
for doc in (wheel, module, dev):
    doc.pop("version", None)
assert wheel["state"] == "completed" and wheel["collisions"]["total"] == 0, wheel["state"]
assert wheel == module, "python -m vofleet differs from the vofleet command"
assert wheel == dev, "the wheel's run differs from the dev install's"
PY
echo "wheel-test: $(basename "$wheel") in a bare venv: paper_0deg as the dev install, FCL from the wheel: ok"
