"""Fuzzing the scenario format: what validates, runs; what does not, is refused with a message.

Every file of scenarios/ is mutated (Hypothesis, derandomised: the same cases every run): numbers
replaced by NaN, +-inf, +-1e12, 0, -1, a string, a list or any float; keys deleted; unknown keys
added; list items duplicated; YAML tags; anchors that expand a million-fold; binary and empty
files; deep nesting. Each case goes through the command line as a user would run it, in a worker
process (scenario_fuzz_worker.py) that the test watches from outside, so that a signal or a hang
is seen and named instead of taking the test run down:

- ``vofleet validate FILE`` exits with 0, or with 2 and one ``FILE: ...`` line per problem on
  stderr; never a traceback;
- a file it accepts runs (``vofleet run FILE --json OUT --max-steps 20``): exit 0, no traceback,
  no signal, within CASE_TIMEOUT_S, and OUT holds the whole metrics JSON.
"""

from __future__ import annotations

import copy
import json
import math
import os
import selectors
import subprocess
import sys
import time
from pathlib import Path
from typing import Any, Optional

import pytest
import yaml

hypothesis = pytest.importorskip("hypothesis")
from hypothesis import HealthCheck, example, given, seed, settings  # noqa: E402
from hypothesis import strategies as st  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
FILES = sorted((ROOT / "scenarios").glob("*.yaml"))
WORKER = Path(__file__).with_name("scenario_fuzz_worker.py")
MAX_STEPS = 20
#: The bound on one case (validate, then at most MAX_STEPS steps): far above the worst seen (about
#: 1 s), so that a busy machine does not fail it, and far below a hang.
CASE_TIMEOUT_S = 60.0
#: The number of cases and their seed: fixed in CI; set VOFLEET_FUZZ_EXAMPLES and VOFLEET_FUZZ_SEED for a longer
#: or another search (a failure prints the case).
EXAMPLES = int(os.environ.get("VOFLEET_FUZZ_EXAMPLES", "600"))
FUZZ_SEED = os.environ.get("VOFLEET_FUZZ_SEED")

#: What a number is replaced by: the values the issue names, then any float Hypothesis draws.
SPECIAL_VALUES = [math.nan, math.inf, -math.inf, 1e12, -1e12, 0, -1, "a string", [1, 2], None, True, {}]
TAGS = ['!!python/object/apply:os.system ["echo pwned"]', "!custom 3", "!!binary aGVsbG8=", "!!set {a, b}",
        "!!timestamp 2001-12-14", "!!float 1e400", "!!int 0x7fffffffffffffffffff"]
SENTINEL = "__fuzz_sentinel__"


def _paths(data: Any, prefix: tuple = ()) -> list[tuple]:
    """Every place in the data: (key or index, ...)."""
    out = [prefix] if prefix else []
    if isinstance(data, dict):
        for key, value in data.items():
            out.extend(_paths(value, prefix + (key,)))
    elif isinstance(data, list):
        for i, value in enumerate(data):
            out.extend(_paths(value, prefix + (i,)))
    return out


def _get(data: Any, path: tuple) -> Any:
    for key in path:
        data = data[key]
    return data


def _parent(data: Any, path: tuple) -> tuple[Any, Any]:
    return _get(data, path[:-1]), path[-1]


@st.composite
def mutated_data(draw, data: Any) -> Any:
    """1 to 3 mutations of the parsed file."""
    data = copy.deepcopy(data)
    for _ in range(draw(st.integers(1, 3))):
        paths = _paths(data)
        numbers = [p for p in paths if isinstance(_get(data, p), (int, float)) and not isinstance(_get(data, p), bool)]
        op = draw(st.sampled_from(["number", "number", "number", "delete", "add", "duplicate", "replace"]))
        if op == "number" and numbers:
            parent, key = _parent(data, draw(st.sampled_from(numbers)))
            # Plausible numbers too, so that many mutated files validate and run with odd settings.
            parent[key] = draw(st.one_of(st.sampled_from(SPECIAL_VALUES), st.floats(), st.integers(),
                                         st.floats(-20.0, 20.0), st.floats(0.0, 3.0), st.integers(0, 40)))
        elif op == "delete" and paths:
            parent, key = _parent(data, draw(st.sampled_from(paths)))
            del parent[key]
        elif op == "add":
            maps = [p for p in [()] + paths if isinstance(_get(data, p), dict)]
            target = _get(data, draw(st.sampled_from(maps)))
            target[draw(st.sampled_from(["unknown_key", "radius", "Name", "x_m"]))] = draw(
                st.sampled_from(SPECIAL_VALUES[3:]))
        elif op == "duplicate":
            lists = [p for p in paths if isinstance(_get(data, p), list) and _get(data, p)]
            if lists:
                items = _get(data, draw(st.sampled_from(lists)))
                items.append(copy.deepcopy(items[draw(st.integers(0, len(items) - 1))]))
        elif op == "replace" and paths:
            parent, key = _parent(data, draw(st.sampled_from(paths)))
            parent[key] = draw(st.sampled_from(SPECIAL_VALUES))
    return data


def _with_text_at(data: Any, path: tuple, text: str) -> str:
    """The data as YAML with `text` (a tag, a deep nest) in place of the value at `path`."""
    data = copy.deepcopy(data)
    parent, key = _parent(data, path)
    parent[key] = SENTINEL
    return yaml.safe_dump(data, sort_keys=False).replace(f"'{SENTINEL}'", text).replace(SENTINEL, text)


@st.composite
def cases(draw) -> tuple[str, bytes]:
    """(what was done, the file's bytes)."""
    source = draw(st.sampled_from(FILES))
    text = source.read_text()
    data = yaml.safe_load(text)
    kind = draw(st.sampled_from(["data"] * 6 + ["tag", "deep", "aliases", "binary", "empty"]))
    where = f"{source.name} ({kind})"
    if kind == "data":
        return where, yaml.safe_dump(draw(mutated_data(data)), sort_keys=False).encode()
    if kind in ("tag", "deep"):
        path = draw(st.sampled_from(_paths(data)))
        if kind == "tag":
            inserted = draw(st.sampled_from(TAGS))
        else:
            depth = draw(st.sampled_from([50, 900, 5000, 100_000]))
            inserted = "[" * depth + "]" * depth if draw(st.booleans()) else "{a: " * depth + "1" + "}" * depth
        return f"{where} at {path}", _with_text_at(data, path, inserted).encode()
    if kind == "aliases":
        # Levels of ten aliases each: with nine, a billion values if expanded, in 1 kB of text.
        levels = draw(st.sampled_from([1, 3, 9]))
        lines = ["l0: &l0 [[0.0, 0.0], [1.0, 1.0]]"]
        lines += [f"l{k}: &l{k} [{', '.join([f'*l{k - 1}'] * 10)}]" for k in range(1, levels + 1)]
        path = draw(st.sampled_from(_paths(data)))
        body = _with_text_at(data, path, f"*l{levels}")
        return f"{where} at {path}", ("\n".join(lines) + "\n" + body).encode()
    if kind == "binary":
        return where, draw(st.sampled_from([b"\x00\x01\x02", b"\xff\xfe name: x", text.encode()[:40] + b"\x00"]))
    return where, draw(st.sampled_from([b"", b"   \n\n", b"# only a comment\n", b"---\n", b"~\n"]))


class Worker:
    """scenario_fuzz_worker.py, restarted after a case that killed it."""

    def __init__(self, scratch: Path) -> None:
        self.scratch = scratch
        self.process: Optional[subprocess.Popen] = None

    def start(self) -> subprocess.Popen:
        if self.process is None or self.process.poll() is not None:
            self.log = open(self.scratch / "worker.stderr", "ab")
            self.process = subprocess.Popen([sys.executable, str(WORKER), str(MAX_STEPS)], stdin=subprocess.PIPE,
                                            stdout=subprocess.PIPE, stderr=self.log, cwd=self.scratch)
        return self.process

    def ask(self, path: Path) -> tuple[Optional[dict], str]:
        """The worker's reply for `path`, or None and what went wrong (a signal, a hang)."""
        process = self.start()
        assert process.stdin is not None and process.stdout is not None
        process.stdin.write(f"{path}\n".encode())
        process.stdin.flush()
        with selectors.DefaultSelector() as selector:
            selector.register(process.stdout, selectors.EVENT_READ)
            if not selector.select(timeout=CASE_TIMEOUT_S):
                process.kill()
                process.wait()
                return None, f"no answer within {CASE_TIMEOUT_S:.0f} s (a hang)"
        line = process.stdout.readline()
        if not line:
            code = process.wait()
            how = f"signal {-code}" if code < 0 else f"exit code {code}"
            return None, f"the worker died ({how})"
        return json.loads(line), ""

    def close(self) -> None:
        if self.process is not None and self.process.poll() is None:
            self.process.stdin.close()  # type: ignore[union-attr]
            self.process.wait(timeout=30)


@pytest.fixture(scope="module")
def worker(tmp_path_factory):
    w = Worker(tmp_path_factory.mktemp("fuzz"))
    yield w
    w.close()


COUNT = {"cases": 0, "accepted": 0, "seconds": 0.0}


def _check(worker: Worker, where: str, content: bytes) -> None:
    COUNT["cases"] += 1
    path = worker.scratch / f"case{COUNT['cases']}.yaml"
    path.write_bytes(content)
    started = time.perf_counter()
    reply, failure = worker.ask(path)
    COUNT["seconds"] += time.perf_counter() - started
    shown = content[:400].decode("utf-8", "replace")
    assert reply is not None, f"{where}: {failure}; the file began:\n{shown}"
    validate = reply["validate"]
    assert validate["traceback"] is None, f"{where}: validate raised:\n{validate['traceback']}\n{shown}"
    assert validate["code"] in (0, 2), f"{where}: validate exited with {validate['code']}:\n{validate['stderr']}"
    if validate["code"] == 2:
        lines = validate["stderr"].splitlines()
        assert lines and all(line.startswith(f"{path}: ") for line in lines), \
            f"{where}: every line must name the file:\n{validate['stderr']}"
        return
    COUNT["accepted"] += 1
    run = reply["run"]
    assert run["traceback"] is None, f"{where}: run raised:\n{run['traceback']}\n{shown}"
    assert run["code"] == 0, f"{where}: run exited with {run['code']}:\n{run['stderr']}\n{shown}"
    metrics = json.loads(Path(f"{path}.json").read_text())
    assert metrics["steps"] <= MAX_STEPS and len(metrics["robots"]) >= 1


def _replaced(name: str, path: tuple, value: Any) -> bytes:
    data = yaml.safe_load((ROOT / "scenarios" / name).read_text())
    parent, key = _parent(data, path)
    parent[key] = value
    return yaml.safe_dump(data, sort_keys=False).encode()


@settings(max_examples=EXAMPLES, deadline=None, database=None, print_blob=True,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large, HealthCheck.large_base_example])
@seed(int(FUZZ_SEED or 20261218))  # a fixed seed: the same cases in every checkout
@given(case=cases())
# The cases that ended in an abort (SIGABRT in FCL) and a hang before the plausible ranges.
@example(case=("paper_0deg: a 1e12 m box", _replaced("paper_0deg.yaml", ("obstacles", 0, "box", "length_m"), 1e12)))
@example(case=("paper_0deg: 1e12 m robots", _replaced("paper_0deg.yaml", ("defaults", "radius_m"), 1e12)))
def test_a_mutated_scenario_is_refused_with_a_message_or_runs(worker, case):
    where, content = case
    _check(worker, where, content)


def test_the_fuzzing_ran_enough_cases_of_both_outcomes():
    """Runs after the fuzz test (file order): the cases must have meant something."""
    if COUNT["cases"] == 0:
        pytest.skip("the fuzz test did not run in this session")
    print(f"fuzz: {COUNT['cases']} cases, {COUNT['accepted']} accepted and run, {COUNT['seconds']:.1f} s")
    assert COUNT["cases"] >= EXAMPLES
    assert COUNT["accepted"] >= 50, COUNT
    assert COUNT["cases"] - COUNT["accepted"] >= 100, COUNT

