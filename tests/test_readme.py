"""The README's Python blocks run as written, with the module paths they name.

The restructuring into subpackages (issue 18) moved every module; the README
names the new paths, and each of its ``python`` blocks must run verbatim.
"""

from __future__ import annotations

import re
import warnings
from pathlib import Path

import pytest

README = Path(__file__).resolve().parents[1] / "README.md"
BLOCKS = re.findall(r"```python\n(.*?)```", README.read_text(encoding="utf-8"),
                    flags=re.S)


def test_the_readme_has_python_blocks() -> None:
    assert len(BLOCKS) >= 2


@pytest.mark.parametrize("k", range(len(BLOCKS)))
def test_readme_block_runs(k, tmp_path, monkeypatch) -> None:
    monkeypatch.chdir(tmp_path)
    with warnings.catch_warnings():
        warnings.simplefilter("error", DeprecationWarning)  # no old path named
        warnings.filterwarnings("ignore", category=DeprecationWarning,
                                module="(?!booster_sym)")
        exec(compile(BLOCKS[k], f"README.md block {k + 1}", "exec"), {})
