"""Write the golden outputs: the CLI's answers on the shipped inputs.

Run ``python -m tests.golden.make_golden`` to record them afresh. The files in
``tests/golden/outputs/`` were written by the code *before* the restructuring
into subpackages (issue 18), so ``tests/test_golden.py`` holds every later
layout to the outputs of the old one. Rewrite them only for a change that is
meant to change an output, and say so in the commit.
"""

from __future__ import annotations

import contextlib
import io
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
OUT = HERE / "outputs"

VEHICLES = ["example", "example_shapes", "greensite_t000", "greensite_t072",
            "greensite_t150", "paper_example", "rigid", "tail_wags_dog"]
LOOPS = [("example", "example"), ("greensite_t000", "greensite_t000"),
         ("greensite_t072", "greensite_t072"), ("greensite_t150", "greensite_t150")]


def cases() -> list[tuple[str, list[str], str | None]]:
    """Each case: its file name, the CLI arguments, and what it writes.

    ``{out}`` in the arguments stands for the path the case writes to: a file
    with the suffix after ``file`` (``"file.json"``), or a folder (``"dir"``,
    whose one ``.tex`` file counts); None: the case's output is its stdout.
    """
    found: list[tuple[str, list[str], str | None]] = []
    for v in VEHICLES:
        found.append((f"analyze_{v}.json", ["analyze", v, "--json"], None))
    for v in ["example", "greensite_t072"]:
        found.append((f"analyze_{v}_approximate.json",
                      ["analyze", v, "--level", "approximate", "--json"], None))
        found.append((f"analyze_{v}_full.json",
                      ["analyze", v, "--level", "full", "--json"], None))
    for v, c in LOOPS:
        found.append((f"loop_{v}_{c}.json",
                       ["loop", v, "--controller", c, "--json"], None))
        found.append((f"loop_{v}_{c}_full.json",
                       ["loop", v, "--controller", c, "--level", "full", "--json"],
                       None))
    found.append(("analyze_example_controller.json",
                  ["analyze", "example", "--controller", "example", "--json"], None))
    found.append(("sweep_greensite.json", ["sweep", "greensite", "--json"], None))
    found.append(("sweep_greensite_greensite.json",
                  ["sweep", "greensite", "--controller", "greensite", "--json"], None))
    found.append(("compare_example.json", ["compare", "example", "--json"], None))
    found.append(("sensitivity_example.json",
                  ["sensitivity", "example", "--controller", "example", "--json"],
                  None))
    for fmt, ext in [("json", "json"), ("control", "py"), ("scipy", "py"),
                     ("sympy", "py")]:
        found.append((f"export_example_{fmt}.{ext}.golden",
                      ["export", "example", "--format", fmt, "--out", "{out}"],
                      f"file.{ext}"))
    found.append(("export_example_controller.json.golden",
                  ["export", "example", "--controller", "example", "--format",
                   "json", "--out", "{out}"], "file.json"))
    for n in (1, 2, 3):
        found.append((f"latex_{n}.tex",
                      ["latex", "--modes", str(n), "--out", "{out}", "--no-pdf"],
                      "dir"))
    for n in (1, 3):
        found.append((f"derive_{n}.json", ["derive", "--modes", str(n), "--json"],
                      None))
    return found


def produce(name: str, args: list[str], writes: str | None) -> bytes:
    """The bytes a case produces, in this process: its stdout, or the file it writes."""
    from booster_sym.cli.app import main as cli_main

    with tempfile.TemporaryDirectory() as tmp:
        suffix = writes[4:] if writes and writes.startswith("file") else ""
        target = Path(tmp) / ("out" + suffix)
        argv = [a.replace("{out}", str(target)) for a in args]
        stdout, stderr = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
            code = cli_main(argv)
        if code not in (0, None):
            raise RuntimeError(f"{args}: exit {code}: {stderr.getvalue()[-2000:]}")
        if writes is None:
            return stdout.getvalue().encode()
        if writes.startswith("file"):
            return target.read_bytes()
        (tex,) = sorted(target.glob("*.tex"))
        return tex.read_bytes()


def main() -> None:
    """Record every case into ``outputs/``."""
    OUT.mkdir(exist_ok=True)
    import time

    for name, args, writes in cases():
        start = time.perf_counter()
        (OUT / name).write_bytes(produce(name, args, writes))
        print(f"{name} {time.perf_counter() - start:.2f} s", file=sys.stderr)


if __name__ == "__main__":
    main()
