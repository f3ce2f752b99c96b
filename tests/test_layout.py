"""The house in rooms (issue 18): subpackages by stage, imports running one way.

Read from the source, as text (no module is imported to find its imports):
every module-level import of a booster-sym module comes from the same
subpackage or one before it in the stage order, no two modules import each
other at module level (directly or round a circle), and the package's top
level holds only the facade and the forwarding shims of the old flat paths.
"""

from __future__ import annotations

import ast
import importlib
import subprocess
import sys
import warnings
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "booster_sym"

ORDER = ["_base", "symbolic", "paper", "inputs", "numeric", "feedback", "studies",
         "output", "export", "cli"]
"""The stages, each importing only those before it."""

SHIMS = ["c2design", "closedloop", "compare", "controller", "dispersion", "equations",
         "flight", "fullmodel", "greensite", "levels", "loop", "loopbatch", "model",
         "modeshape", "montecarlo", "parsing", "plots", "sensitivity", "vehicle",
         "verdicts"]
"""The flat module paths the README documented before the restructuring."""


def _modules() -> dict[str, Path]:
    out = {}
    for p in sorted(PACKAGE.rglob("*.py")):
        parts = p.relative_to(PACKAGE.parent).with_suffix("").parts
        name = ".".join(parts[:-1] if parts[-1] == "__init__" else parts)
        out[name] = p
    return out


def _top_level_imports(path: Path) -> list[tuple[str, int]]:
    """The booster-sym modules a file imports at module level (not in functions)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    found = []
    stack = list(tree.body)
    while stack:
        node = stack.pop()
        if isinstance(node, (ast.If, ast.Try)):
            if isinstance(node, ast.If) and "__main__" in ast.unparse(node.test):
                continue  # a script's entry point
            stack += node.body + node.orelse
            stack += [x for h in getattr(node, "handlers", []) for x in h.body]
        elif isinstance(node, ast.ImportFrom) and node.module and \
                node.module.startswith("booster_sym"):
            found.append((node.module, node.lineno))
            found += [(f"{node.module}.{a.name}", node.lineno) for a in node.names]
        elif isinstance(node, ast.Import):
            found += [(a.name, node.lineno) for a in node.names
                      if a.name.startswith("booster_sym")]
    mods = _modules()
    return [(m, ln) for m, ln in found if m in mods]


def _stage(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in ORDER else None


def test_at_least_five_subpackages_and_at_most_four_real_top_modules() -> None:
    subpackages = [p.name for p in PACKAGE.iterdir()
                   if p.is_dir() and (p / "__init__.py").exists()]
    assert set(ORDER) <= set(subpackages) and len(subpackages) >= 5
    real = []
    for p in PACKAGE.glob("*.py"):
        if p.name in ("__init__.py", "__main__.py"):
            continue
        text = p.read_text(encoding="utf-8")
        if "forward(__name__," not in text or len(text.splitlines()) > 15:
            real.append(p.name)
    assert len(real) <= 4, real
    assert sorted(p.stem for p in PACKAGE.glob("*.py")
                  if p.stem not in ("__init__", "__main__")) == sorted(SHIMS)


def test_imports_run_one_way() -> None:
    wrong = []
    for name, path in _modules().items():
        here = _stage(name)
        if here is None:
            continue
        for target, line in _top_level_imports(path):
            there = _stage(target)
            if there is None and target != "booster_sym":
                wrong.append(f"{name}:{line} imports {target} (not a stage)")
            elif there is not None and ORDER.index(there) > ORDER.index(here):
                wrong.append(f"{name}:{line} imports {target} ({there} after {here})")
    assert not wrong, "\n".join(wrong)


def test_no_import_cycle_at_module_level() -> None:
    graph = {name: {t for t, _ in _top_level_imports(path) if t != name}
             for name, path in _modules().items()}
    # a package's __init__ is imported with each of its modules: count the edge
    for name in list(graph):
        if "." in name:
            graph[name].add(name.rsplit(".", 1)[0])
    state: dict[str, int] = {}
    path: list[str] = []

    def visit(v: str) -> None:
        state[v] = 1
        path.append(v)
        for w in sorted(graph.get(v, ())):
            if state.get(w) == 1 and w != v and not v.startswith(w + "."):
                raise AssertionError("import cycle: " + " -> ".join(
                    path[path.index(w):] + [w]))
            if w not in state:
                visit(w)
        path.pop()
        state[v] = 2

    for v in sorted(graph):
        if v not in state:
            visit(v)


def test_the_layering_test_can_fail(tmp_path, monkeypatch) -> None:
    bad = tmp_path / "booster_sym"
    (bad / "numeric").mkdir(parents=True)
    (bad / "output").mkdir()
    for d in (bad, bad / "numeric", bad / "output"):
        (d / "__init__.py").write_text("")
    (bad / "numeric" / "x.py").write_text("from booster_sym.output import y\n")
    (bad / "output" / "y.py").write_text("from booster_sym.numeric import x\n")
    monkeypatch.setattr(sys.modules[__name__], "PACKAGE", bad)
    with pytest.raises(AssertionError, match="output after numeric"):
        test_imports_run_one_way()
    with pytest.raises(AssertionError, match="import cycle"):
        test_no_import_cycle_at_module_level()


@pytest.mark.parametrize("old", SHIMS)
def test_the_old_paths_forward_with_a_warning(old) -> None:
    shim = importlib.import_module(f"booster_sym.{old}")
    text = (PACKAGE / f"{old}.py").read_text(encoding="utf-8")
    new = text.split('forward(__name__, "')[1].split('"')[0]
    target = importlib.import_module(new)
    public = [n for n in getattr(target, "__all__", dir(target))
              if not n.startswith("_")]
    assert public
    name = public[0]
    with pytest.warns(DeprecationWarning, match=f"import it from {new}"):
        value = getattr(shim, name)
    assert value is getattr(target, name)
    assert name in dir(shim)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(AttributeError):
            shim.no_such_name  # noqa: B018


def test_from_import_of_an_old_path_works() -> None:
    with pytest.warns(DeprecationWarning):
        from booster_sym.vehicle import builtin_vehicle
    from booster_sym.inputs.vehicle import builtin_vehicle as new

    assert builtin_vehicle is new


def test_old_module_commands_still_run() -> None:
    for module in ("booster_sym.flight", "booster_sym.cli.flight"):
        out = subprocess.run([sys.executable, "-m", module, "--help"],
                             capture_output=True, text=True, check=True).stdout
        assert "--step" in out and "python -m booster_sym.flight" in out
