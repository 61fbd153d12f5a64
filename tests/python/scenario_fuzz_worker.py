"""The process that test_scenario_fuzz.py hands its mutated scenario files to, one path a line.

For each file it runs ``vofleet validate FILE`` and, when that accepts it, ``vofleet run FILE --json
FILE.json --max-steps N``, both through the command line's own entry point (``vofleet.cli.main``),
and answers with one JSON line: each command's exit code and what it wrote on stderr, and whether
an exception escaped the command (a traceback). A signal or a hang ends or stalls this process,
which the test sees from outside; that is why the commands run here and not in the test itself.
"""

from __future__ import annotations

import contextlib
import io
import json
import sys
import traceback

from vofleet import cli


def command(argv: list[str]) -> dict:
    out, err = io.StringIO(), io.StringIO()
    escaped = None
    code = None
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        try:
            code = cli.main(argv)
        except SystemExit as stop:  # argparse
            code = stop.code if isinstance(stop.code, int) else 1
        except BaseException:  # noqa: BLE001 - reported, never swallowed: the test fails on it
            escaped = traceback.format_exc()
    return {"code": code, "stderr": err.getvalue(), "traceback": escaped}


def main() -> None:
    max_steps = sys.argv[1] if len(sys.argv) > 1 else "20"
    answer = sys.stdout
    for line in sys.stdin:
        path = line.rstrip("\n")
        reply = {"validate": command(["validate", path])}
        if reply["validate"]["code"] == 0:
            reply["run"] = command(["run", path, "--json", path + ".json", "--max-steps", max_steps])
        answer.write(json.dumps(reply) + "\n")
        answer.flush()


if __name__ == "__main__":
    main()
