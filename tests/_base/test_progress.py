"""Progress bars: silent off a terminal, on stderr only, after a delay."""

from __future__ import annotations

import io
import time

from booster_sym._base.progress import NullProgress, progress


class _Tty(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_silent_when_not_a_terminal():
    buf = io.StringIO()
    with progress(10, "work", delay=0.0, stream=buf) as bar:
        assert isinstance(bar, NullProgress)
        bar.update()
        bar.set_postfix_str("x")
    assert buf.getvalue() == ""


def test_drawn_on_a_terminal_after_the_delay():
    buf = _Tty()
    with progress(3, "locus steps", delay=0.0, stream=buf) as bar:
        for _ in range(3):
            time.sleep(0.01)
            bar.update()
    assert "locus steps" in buf.getvalue()


def test_short_work_prints_nothing_even_on_a_terminal():
    buf = _Tty()
    with progress(3, "quick", delay=30.0, stream=buf) as bar:
        bar.update(3)
    assert "quick" not in buf.getvalue()
