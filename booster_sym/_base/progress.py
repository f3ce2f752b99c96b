"""Progress of long runs on stderr: a bar only on a terminal, only when it is long.

:func:`progress` wraps :class:`tqdm.tqdm` (imported on first use) with the
project's rules: the bar goes to stderr, never to stdout (which may carry
JSON); it appears only when stderr is a terminal and the work has taken more
than ``delay`` seconds; otherwise nothing is printed at all.
"""

from __future__ import annotations

import sys
from typing import Any

__all__ = ["progress", "NullProgress"]


class NullProgress:
    """A progress object that shows nothing (the same interface as tqdm's)."""

    def update(self, n: int = 1) -> None:
        """Advance by ``n`` (ignored).

        Parameters
        ----------
        n : int
        """

    def set_postfix_str(self, text: str) -> None:
        """Set the trailing text (ignored).

        Parameters
        ----------
        text : str
        """

    def close(self) -> None:
        """Finish (nothing to do)."""

    def __enter__(self) -> NullProgress:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def progress(total: int, desc: str, delay: float = 1.0, stream: Any = None
             ) -> Any:
    """A progress bar for ``total`` items of work, or a silent stand-in.

    Parameters
    ----------
    total : int
        Number of items (e.g. locus steps).
    desc : str
        What is being done, shown before the bar.
    delay : float
        Seconds of work before the bar appears (short runs print nothing).
    stream : file-like, optional
        Where to draw (default ``sys.stderr``); nothing is drawn unless it is
        a terminal.

    Returns
    -------
    tqdm.tqdm or NullProgress
        Use as a context manager; call ``update()`` per item.
    """
    stream = sys.stderr if stream is None else stream
    isatty = getattr(stream, "isatty", None)
    if not (callable(isatty) and isatty()):
        return NullProgress()
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, file=stream, delay=delay, leave=False,
                mininterval=0.5, unit="step", dynamic_ncols=True)
