"""Every output on the shipped inputs is the one the code wrote before issue 18.

The files in ``tests/golden/outputs/`` were written by
``python -m tests.golden.make_golden`` with the flat layout, before the package
was cut into subpackages; every later layout must give the same outputs.
On the machine that recorded them the outputs are byte-identical; elsewhere a
different BLAS may move the last digits of a float, so numbers are held to
1e-9 relative and everything else to the letter.
"""

from __future__ import annotations

import pytest
from helpers import text_difference as _same

from tests.golden.make_golden import OUT, cases, produce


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
