"""``python -m booster_sym.flight``: the model levels along Greensite's flight.

The command writes what :mod:`booster_sym.studies.flight` computes: a CSV of
every row, the errors versus time (:func:`booster_sym.output.plots.
write_flight_errors`) and the findings note
(:func:`booster_sym.studies.flight.findings_markdown`).
"""

from __future__ import annotations

import argparse
import csv
import os
import sys
from collections.abc import Sequence
from dataclasses import asdict
from pathlib import Path

import numpy as np

from booster_sym._base.io import atomic_write_text
from booster_sym.output.plots import write_flight_errors
from booster_sym.studies import flight as study
from booster_sym.studies.flight import FlightRow

__all__ = ["write_outputs", "main"]


def write_outputs(rows: Sequence[FlightRow], out_dir: Path,
                  note: Path | None = None) -> list[Path]:
    """CSV, plot (if matplotlib is present) and the findings note.

    Parameters
    ----------
    rows : sequence of FlightRow
        The sweep (:func:`booster_sym.studies.flight.sweep`), at least one row.
    out_dir : Path
        Directory of ``flight_sweep.csv`` and ``flight_errors.png``.
    note : Path, optional
        The findings note (default ``out_dir / "findings_simplifications.md"``).

    Returns
    -------
    list of Path
        The files written.
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    csv_path = out_dir / "flight_sweep.csv"
    fields = list(asdict(rows[0]))
    lines: list[str] = []

    class _Sink:
        def write(self, s):
            lines.append(s)

    wr = csv.DictWriter(_Sink(), fieldnames=fields, lineterminator="\n")
    wr.writeheader()
    for r in rows:
        wr.writerow({k: f"{v:.6g}" for k, v in asdict(r).items()})
    atomic_write_text(csv_path, "".join(lines))
    written.append(csv_path)
    png = write_flight_errors(rows, out_dir / "flight_errors.png")
    if png is not None:
        written.append(png)
    note = note or out_dir / "findings_simplifications.md"
    text = study.findings_markdown(rows)
    neglected = note.parent / "neglected_terms.md"
    if neglected.exists():
        # the measured terms beyond A-1 (python -m derivations.neglected_terms)
        text = study.include_neglected(text, neglected.read_text(encoding="utf-8"))
    atomic_write_text(note, text)
    written.append(note)
    return written


def main(argv: Sequence[str] | None = None) -> int:
    """``python -m booster_sym.flight [--out DIR] [--step S]``.

    Parameters
    ----------
    argv : sequence of str, optional
        Arguments (default ``sys.argv[1:]``).

    Returns
    -------
    int
        Exit code: 0, or 2 for a bad ``--step`` or an ``--out`` that cannot
        be written (one line on stderr naming the path and the cause; checked
        before the sweep as far as possible).
    """
    ap = argparse.ArgumentParser(prog="python -m booster_sym.flight",
                                 description=study.__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=Path("derivations"),
                    help="directory for the CSV, the plot and the note")
    ap.add_argument("--step", type=float, default=1.0,
                    help="time step in s (default 1)")
    args = ap.parse_args(argv)
    prog = "python -m booster_sym.flight"
    if not 0 < args.step <= 150:
        print(f"{prog}: error: --step must be in (0, 150]", file=sys.stderr)
        return 2
    try:
        args.out.mkdir(parents=True, exist_ok=True)
        if not os.access(args.out, os.W_OK | os.X_OK):
            raise PermissionError(13, "Permission denied", os.fspath(args.out))
        times = list(np.arange(0.0, 150.0 + 1e-9, args.step))
        rows = study.sweep(times, progress=True)
        written = write_outputs(rows, args.out)
    except OSError as err:
        where = err.filename if err.filename is not None else args.out
        print(f"{prog}: error: {os.fspath(where)}: {err.strerror or err}",
              file=sys.stderr)
        return 2
    for p in written:
        print(p)
    return 0


if __name__ == "__main__":
    sys.exit(main())
