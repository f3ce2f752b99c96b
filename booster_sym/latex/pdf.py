"""Compiling a ``.tex`` file to PDF with an installed TeX engine (no sympy)."""

from __future__ import annotations

import os
import shutil
import subprocess
from pathlib import Path

__all__ = ["ENGINES", "compile_pdf"]


ENGINES: tuple[str, ...] = ("pdflatex", "lualatex")
"""TeX engines tried by :func:`compile_pdf`, in order."""


def compile_pdf(tex_path: str | os.PathLike[str], *, runs: int = 2,
                timeout: float = 300.0) -> Path | None:
    """Compile a ``.tex`` file with pdflatex (or lualatex) if one is installed.

    Runs the engine ``runs`` times with ``-interaction=nonstopmode
    -halt-on-error`` in the file's folder.

    Parameters
    ----------
    tex_path : path-like
        The ``.tex`` file.
    runs : int
        Number of passes (two resolve the footnote and tag references).
    timeout : float
        Seconds allowed for each pass.

    Returns
    -------
    pathlib.Path or None
        The PDF, or ``None`` when no TeX engine is on ``PATH``.

    Raises
    ------
    RuntimeError
        If a pass fails; the message holds the last lines of the log.
    """
    exe = next((w for w in map(shutil.which, ENGINES) if w), None)
    if exe is None:
        return None
    path = Path(tex_path).resolve()
    cmd = [exe, "-interaction=nonstopmode", "-halt-on-error", path.name]
    for _ in range(max(1, runs)):
        try:
            res = subprocess.run(cmd, cwd=path.parent, capture_output=True,
                                 text=True, errors="replace", timeout=timeout,
                                 stdin=subprocess.DEVNULL)
        except subprocess.TimeoutExpired as exc:
            raise RuntimeError(f"{Path(exe).name} timed out on {path}") from exc
        if res.returncode != 0:
            log = path.with_suffix(".log")
            text = (log.read_text("utf-8", errors="replace") if log.exists()
                    else res.stdout + res.stderr)
            tail = "\n".join(text.splitlines()[-30:])
            raise RuntimeError(f"{Path(exe).name} failed on {path} "
                               f"(exit {res.returncode}):\n{tail}")
    pdf = path.with_suffix(".pdf")
    if not pdf.exists():
        raise RuntimeError(f"{Path(exe).name} wrote no PDF for {path}")
    return pdf
