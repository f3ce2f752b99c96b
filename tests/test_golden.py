"""Every output on the shipped inputs is the one the code wrote before issue 18.

The files in ``tests/golden/outputs/`` were written by
``python -m tests.golden.make_golden`` with the flat layout, before the package
was cut into subpackages; every later layout must give the same outputs.
On the machine that recorded them the outputs are byte-identical; elsewhere a
different BLAS may move the last digits of a float, so numbers are held to
1e-9 relative and everything else to the letter.
"""

from __future__ import annotations

import re

import pytest

from tests.golden.make_golden import OUT, cases, produce

_NUMBER = re.compile(rb"[-+]?(?:\d+\.\d*|\.\d+|\d+)(?:[eE][-+]?\d+)?")


def _split(text: bytes) -> tuple[list[bytes], list[float]]:
    """The text with its numbers cut out, and the numbers."""
    numbers = [float(m) for m in _NUMBER.findall(text)]
    return _NUMBER.split(text), numbers


def _same(expected: bytes, got: bytes) -> str | None:
    """None where the outputs agree; else what first differs."""
    if expected == got:
        return None
    text_e, num_e = _split(expected)
    text_g, num_g = _split(got)
    if text_e != text_g or len(num_e) != len(num_g):
        for k, (a, b) in enumerate(zip(text_e, text_g, strict=False)):
            if a != b:
                return f"text differs at piece {k}: {a[:200]!r} != {b[:200]!r}"
        return "the outputs differ in length"
    for k, (a, b) in enumerate(zip(num_e, num_g, strict=True)):
        if abs(a - b) > 1e-9 * max(abs(a), abs(b)) + 1e-12:
            return f"number {k} differs: {a!r} != {b!r}"
    return None


def test_the_cases_are_all_recorded():
    names = {name for name, _, _ in cases()}
    on_disk = {p.name for p in OUT.iterdir()}
    assert names == on_disk


@pytest.mark.parametrize(("name", "args", "writes"), cases(),
                         ids=[c[0] for c in cases()])
def test_output_unchanged(name, args, writes):
    expected = (OUT / name).read_bytes()
    got = produce(name, args, writes)
    problem = _same(expected, got)
    assert problem is None, f"{name}: {problem}"


def test_the_comparison_can_fail():
    assert _same(b'{"a": 1.0}', b'{"a": 1.0}') is None
    assert _same(b'{"a": 1.0}', b'{"a": 1.0000000000001}') is None
    assert _same(b'{"a": 1.0}', b'{"a": 1.001}') is not None
    assert _same(b'{"a": 1.0}', b'{"b": 1.0}') is not None
    assert _same(b'[1, 2]', b'[1, 2, 3]') is not None
