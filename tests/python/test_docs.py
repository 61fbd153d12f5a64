"""Every fenced example of the documentation runs as written, or says why it does not.

The documents are README.md, ros1/README.md, docs/*.md and benchmarks/README.md. Python blocks run
as they stand; shell blocks run in bash, line by line as a user would paste them, each in a fresh
folder that holds a link to scenarios/. An HTML comment right above a block (invisible on the
rendered page) may change that, and must say why after ``--``:

- ``<!-- docs-test: skip -- REASON -->``: the block does not run here (a cluster, an hour, a window);
- ``<!-- docs-test: replace 'OLD' 'NEW' -- REASON -->``: run it with OLD replaced (a smaller size);
  NEW may name ``{dask_scheduler}``, a Dask scheduler the test starts on 127.0.0.1;
- ``<!-- docs-test: drop 'TEXT' -- REASON -->``: leave out the lines that hold TEXT.
"""

from __future__ import annotations

import os
import re
import shlex
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
DOCUMENTS = [ROOT / "README.md", ROOT / "ros1" / "README.md", *sorted((ROOT / "docs").glob("*.md")),
             ROOT / "benchmarks" / "README.md"]
MARKER = re.compile(r"^<!-- docs-test: (?P<body>.*?) -- (?P<reason>.+?) -->$")
FENCE = re.compile(r"^```(?P<lang>[\w+-]*)\s*$")
RUNNABLE = ("sh", "python")
#: One block's bound (s); the slowest, vofleet paper with its three GIFs, takes about 100 s.
BLOCK_TIMEOUT_S = 600


@dataclass
class Block:
    document: Path
    line: int  # of the opening fence, from 1
    lang: str
    text: str
    directives: list[tuple[str, list[str], str]] = field(default_factory=list)  # (verb, args, reason)

    @property
    def label(self) -> str:
        return f"{self.document.relative_to(ROOT)}:{self.line}"

    @property
    def skipped(self) -> bool:
        return any(verb == "skip" for verb, _, _ in self.directives)


def _blocks(document: Path) -> list[Block]:
    lines = document.read_text().splitlines()
    out: list[Block] = []
    i = 0
    while i < len(lines):
        opening = FENCE.match(lines[i])
        if not opening:
            i += 1
            continue
        end = next(k for k in range(i + 1, len(lines)) if lines[k].startswith("```"))
        block = Block(document, i + 1, opening["lang"], "\n".join(lines[i + 1:end]) + "\n")
        k = i - 1
        while k >= 0 and MARKER.match(lines[k]):
            m = MARKER.match(lines[k])
            words = shlex.split(m["body"])
            block.directives.insert(0, (words[0], words[1:], m["reason"].strip()))
            k -= 1
        out.append(block)
        i = end + 1
    return out


BLOCKS = [b for d in DOCUMENTS for b in _blocks(d)]


def test_the_documents_have_examples_and_every_one_runs_or_says_why() -> None:
    assert len(BLOCKS) >= 10, [b.label for b in BLOCKS]
    for block in BLOCKS:
        for verb, args, reason in block.directives:
            assert verb in ("skip", "replace", "drop"), f"{block.label}: unknown docs-test directive {verb!r}"
            assert reason, f"{block.label}: a docs-test directive must say why"
            assert len(args) == {"skip": 0, "replace": 2, "drop": 1}[verb], f"{block.label}: {verb} {args}"
            if verb in ("replace", "drop"):
                assert args[0] in block.text, f"{block.label}: {verb} {args[0]!r}: not in the block (stale?)"
        if block.lang not in RUNNABLE:
            assert block.skipped, f"{block.label}: a {block.lang or 'plain'} block can not run; mark it skip and why"


def _runnable() -> list:
    return [pytest.param(b, id=b.label) for b in BLOCKS if b.lang in RUNNABLE and not b.skipped]


@pytest.fixture(scope="module")
def dask_scheduler():
    """The address of a Dask scheduler with one worker process on this machine, started on demand."""
    started = {}

    def address() -> str:
        if "cluster" not in started:
            distributed = pytest.importorskip("distributed")
            started["cluster"] = distributed.LocalCluster(n_workers=1, threads_per_worker=1, processes=True,
                                                          host="127.0.0.1", scheduler_port=0, dashboard_address=None)
        return started["cluster"].scheduler_address

    yield address
    if "cluster" in started:
        started["cluster"].close()


def _as_run(block: Block, dask_scheduler) -> str:
    text = block.text
    for verb, args, _ in block.directives:
        if verb == "replace":
            new = args[1].replace("{dask_scheduler}", dask_scheduler()) if "{dask_scheduler}" in args[1] else args[1]
            text = text.replace(args[0], new)
        elif verb == "drop":
            text = "".join(line for line in text.splitlines(keepends=True) if args[0] not in line)
    return text


@pytest.mark.parametrize("block", _runnable())
def test_the_example_runs(block: Block, tmp_path: Path, dask_scheduler) -> None:
    (tmp_path / "scenarios").symlink_to(ROOT / "scenarios")
    env = dict(os.environ)
    # The `vofleet` command and `python` of the environment the tests run in.
    env["PATH"] = f"{Path(sys.executable).parent}{os.pathsep}{env.get('PATH', '')}"
    code = _as_run(block, dask_scheduler)
    if block.lang == "python":
        command = [sys.executable, "-c", code]
    else:
        # Each line as typed: a failing command stops the block (bash -e), a pipe fails as a whole.
        command = ["bash", "-e", "-o", "pipefail", "-c", code]
    out = subprocess.run(command, cwd=tmp_path, env=env, capture_output=True, text=True, timeout=BLOCK_TIMEOUT_S)
    assert out.returncode == 0, f"{block.label} failed ({out.returncode}):\n{code}\n{out.stdout[-3000:]}\n" \
                                f"{out.stderr[-3000:]}"
    assert "Traceback" not in out.stderr, out.stderr[-3000:]
