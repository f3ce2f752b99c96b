"""The command line: ``booster-sym`` (one module per command group).

- :mod:`~booster_sym.cli.app` — the parser and the commands it runs itself.
- :mod:`~booster_sym.cli.loop`, :mod:`~booster_sym.cli.sweep`,
  :mod:`~booster_sym.cli.montecarlo`, :mod:`~booster_sym.cli.sensitivity`,
  :mod:`~booster_sym.cli.placement` — one command each.
"""

from __future__ import annotations

from collections.abc import Sequence

__all__ = ["main"]


def main(argv: Sequence[str] | None = None) -> int:
    """Run the command line (:func:`booster_sym.cli.app.main`).

    Parameters
    ----------
    argv : sequence of str, optional
        The arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit code: 0 success, 1 a failed check or tool, 2 bad input.
    """
    from booster_sym.cli.app import main as _main

    return _main(argv)
