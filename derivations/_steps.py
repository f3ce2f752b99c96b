"""What the runnable derivations share: checked claims, headings, arguments.

Each script (``summary_A2``, ``summary_1``) prints its steps and asserts every
claim through a :class:`Checks` object, so a wrong engine makes it exit
non-zero (the assertion is raised explicitly: ``python -O`` keeps it).
"""

from __future__ import annotations

import argparse
import importlib.util
import sys
from collections.abc import Sequence
from pathlib import Path

__all__ = ["Checks", "heading", "parse_modes", "random_values", "survey_main"]


class Checks:
    """The claims a derivation script has checked, in order.

    Parameters
    ----------
    script : str
        Name used in the failure message.
    """

    def __init__(self, script: str) -> None:
        self.script = script
        self.claims: list[str] = []

    def __call__(self, ok: bool, claim: str) -> None:
        """Assert ``claim`` (one readable line) and print it.

        Raises
        ------
        AssertionError
            If ``ok`` is false.
        """
        if not ok:
            raise AssertionError(f"{self.script}: check failed: {claim}")
        self.claims.append(claim)
        print(f"  [ok] {claim}")

    def __len__(self) -> int:
        return len(self.claims)


def heading(text: str) -> None:
    """Print a step heading."""
    print(f"\n{'=' * 78}\n{text}\n{'=' * 78}")


def parse_modes(prog: str, description: str, why: str,
                argv: Sequence[str] | None = None) -> argparse.Namespace:
    """Read ``--modes N`` (N >= 1); a notebook kernel's own arguments are ignored.

    Parameters
    ----------
    prog, description : str
        For the usage line.
    why : str
        Why N must be at least 1 (shown in the error).
    argv : sequence of str, optional
        Defaults to ``sys.argv[1:]``.
    """

    def at_least_one(text: str) -> int:
        n = int(text)
        if n < 1:
            raise argparse.ArgumentTypeError(f"must be >= 1 ({why})")
        return n

    parser = argparse.ArgumentParser(prog=prog, description=description)
    parser.add_argument("--modes", type=at_least_one, default=2, metavar="N",
                        help="number of bending modes (default 2)")
    args, unknown = parser.parse_known_args(argv)
    if unknown and "ipykernel" not in sys.modules:  # a kernel passes its own
        parser.error(f"unrecognized arguments: {' '.join(unknown)}")
    return args


def random_values():
    """``random_values`` of ``tests/helpers.py``: the tests' random plausible vehicles.

    Returns
    -------
    callable
        ``random_values(rng, n, aero=False) -> dict``.
    """
    path = Path(__file__).resolve().parents[1] / "tests" / "helpers.py"
    spec = importlib.util.spec_from_file_location("_test_helpers", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod.random_values


def survey_main(argv, description: str, report, vehicles: int, out: Path) -> int:
    """``--vehicles N --seed S --out FILE``: write ``report(N, S)`` and print it.

    The command line of the measuring derivations (``observations``,
    ``claims``).

    Parameters
    ----------
    argv : list of str or None
    description : str
    report : callable
        ``report(vehicles, seed) -> str`` (markdown).
    vehicles : int
        Default ``--vehicles``.
    out : Path
        Default ``--out``.

    Returns
    -------
    int
        0.
    """
    ap = argparse.ArgumentParser(description=description)
    ap.add_argument("--vehicles", type=int, default=vehicles)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--out", default=str(out))
    args = ap.parse_args(argv)
    text = report(args.vehicles, args.seed)
    Path(args.out).write_text(text)
    print(text)
    return 0
