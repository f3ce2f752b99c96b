"""Every public function, class and method has a numpydoc docstring.

In the manner of python-control's ``control/tests/docstrings_test.py``: every
module of the ``booster_sym`` package is imported (found by walking the
package with :mod:`pkgutil`) and each public object *defined in that module*
(the names in the module's ``__all__``, or every name not starting with ``_``
when there is no ``__all__``) is parsed with :mod:`numpydoc.docscrape` and
checked against its signature:

* it has a docstring that parses cleanly and opens with a one-line summary;
* every parameter of the signature (but ``self``/``cls``) is documented in
  ``Parameters`` (or ``Other Parameters``); ``a, b : type`` lines document both
  names, and ``*args``/``**kwargs`` may be documented (as ``*args``, ``args``,
  ...) or left out;
* every documented parameter is in the signature;
* a function that returns something has a ``Returns`` (or ``Yields``)
  section: its return annotation is neither ``None`` nor ``NoReturn``, or,
  when it is not annotated, its body has a ``return <value>`` or a ``yield``.
  Properties need no ``Returns``;
* a class's ``__init__`` written in the class body is checked like a function,
  its parameters documented in the class docstring or in the ``__init__``
  docstring; for a dataclass's generated ``__init__`` the check is instead that
  every public field (and init-only parameter) is documented in ``Attributes``
  (or ``Parameters``), and that ``Parameters`` names only ``__init__``
  parameters (``Attributes`` may list more: properties, derived values);
* public methods, static and class methods, and properties of public classes
  (those defined in the class body) are checked like functions.

Only a module that cannot be imported without an optional dependency
(:data:`OPTIONAL`) is skipped. ``booster_sym.__main__`` runs the command line
when imported, so it is read with :mod:`ast` instead.

The test is parametrized by module, so a failure names the module and lists
``module: object: problem`` for every object found wanting.
"""

from __future__ import annotations

import ast
import dataclasses
import functools
import importlib
import importlib.util
import inspect
import pkgutil
import textwrap
import warnings
from pathlib import Path

import pytest
from numpydoc import docscrape

import booster_sym

PACKAGE = "booster_sym"

#: Modules that cannot be imported to be inspected: importing ``__main__``
#: runs the command line. They are read with :mod:`ast` instead (a module
#: docstring; every public top-level ``def``/``class`` would have to have one).
NOT_IMPORTABLE = {f"{PACKAGE}.__main__"}

#: Optional dependencies (the ``plot`` extra): a module that cannot be imported
#: without one of them is skipped, and nothing else is.
OPTIONAL = {"matplotlib"}

PARAM_SECTIONS = ("Parameters", "Other Parameters")
NO_RETURN = {"None", "NoReturn", "Never", "typing.NoReturn", "typing.Never"}


def _module_names() -> list[str]:
    names = [PACKAGE]
    for info in pkgutil.walk_packages(booster_sym.__path__, PACKAGE + "."):
        names.append(info.name)
    return sorted(names)


def _import(name: str):
    """Import ``name``, skipping only for a missing optional dependency."""
    try:
        return importlib.import_module(name)
    except ModuleNotFoundError as exc:
        if exc.name and exc.name.split(".")[0] in OPTIONAL:
            pytest.skip(f"{name} needs the optional dependency {exc.name}")
        raise


# -- parsing ------------------------------------------------------------------


def _parse(doc: str | None, where: str, problems: list[str]):
    """The :class:`NumpyDocString` of ``doc``, or None (and a problem)."""
    if doc is None or not doc.strip():
        problems.append(f"{where}: no docstring")
        return None
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            parsed = docscrape.NumpyDocString(inspect.cleandoc(doc))
        except Exception as exc:  # numpydoc raises ValueError and friends
            problems.append(f"{where}: docstring does not parse ({exc})")
            return None
    for w in caught:
        problems.append(f"{where}: numpydoc: {w.message}")
    summary = [line for line in parsed["Summary"] if line.strip()]
    if not summary:
        problems.append(f"{where}: no summary line")
    elif len(summary) > 1:
        problems.append(f"{where}: summary is not one line "
                        f"({' '.join(s.strip() for s in summary)[:60]!r}...)")
    return parsed


def _names(parsed, sections) -> list[str]:
    """Documented names in ``sections``; ``a, b : type`` gives ``a`` and ``b``."""
    out = []
    for section in sections:
        for param in parsed[section]:
            for name in param.name.split(","):
                name = name.strip()
                if name:
                    out.append(name)
    return out


# -- functions ----------------------------------------------------------------


def _unwrap(func):
    """The Python function behind a decorated (cache, numba, ...) callable."""
    func = getattr(func, "py_func", func)  # numba dispatchers
    return inspect.unwrap(func)


def _returns_value(func) -> bool:
    """Whether ``func`` returns something (by annotation, else by its source)."""
    ann = inspect.signature(func).return_annotation
    if ann is not inspect.Signature.empty:
        if ann is None or ann is type(None):
            return False
        text = ann if isinstance(ann, str) else getattr(ann, "__name__", repr(ann))
        return text.strip() not in NO_RETURN
    try:
        tree = ast.parse(textwrap.dedent(inspect.getsource(func)))
    except (OSError, TypeError, SyntaxError):
        return False
    top = tree.body[0]

    def walk(node):
        # the function's own statements, not those of nested defs/lambdas
        for child in ast.iter_child_nodes(node):
            if isinstance(child, (ast.FunctionDef, ast.AsyncFunctionDef,
                                  ast.Lambda, ast.ClassDef)):
                continue
            yield child
            yield from walk(child)

    for node in walk(top):
        if isinstance(node, (ast.Yield, ast.YieldFrom)):
            return True
        if isinstance(node, ast.Return) and node.value is not None and not (
                isinstance(node.value, ast.Constant) and node.value.value is None):
            return True
    return False


def _check_signature(func, parsed, where: str, problems: list[str], *,
                     skip_first: bool, extra_doc=None) -> None:
    """Parameters of ``func``'s signature against the documented ones."""
    try:
        sig = inspect.signature(func)
    except (TypeError, ValueError):
        return
    params = list(sig.parameters.values())
    if skip_first and params and params[0].kind in (
            inspect.Parameter.POSITIONAL_ONLY,
            inspect.Parameter.POSITIONAL_OR_KEYWORD):
        params = params[1:]
    params = [p for p in params if p.name not in ("self", "cls")]
    documented = _names(parsed, PARAM_SECTIONS) if parsed is not None else []
    if extra_doc is not None:
        documented += _names(extra_doc, PARAM_SECTIONS)
    bare = {d.lstrip("*") for d in documented}
    names = set()
    for p in params:
        names.add(p.name)
        if p.kind in (inspect.Parameter.VAR_POSITIONAL,
                      inspect.Parameter.VAR_KEYWORD):
            continue  # may be documented as *args/**kwargs, or omitted
        if p.name not in bare:
            problems.append(f"{where}: parameter {p.name!r} not documented")
    for d in documented:
        if d.lstrip("*") not in names:
            problems.append(f"{where}: documented parameter {d!r} "
                            "is not in the signature")


def _check_function(func, where: str, problems: list[str], *,
                    skip_first: bool = False, is_property: bool = False) -> None:
    doc = func.__doc__
    func = _unwrap(func)
    parsed = _parse(doc, where, problems)
    if parsed is None or is_property:
        return
    _check_signature(func, parsed, where, problems, skip_first=skip_first)
    if _returns_value(func) and not (parsed["Returns"] or parsed["Yields"]):
        problems.append(f"{where}: returns a value but has no Returns section")


# -- classes ------------------------------------------------------------------


def _generated_init(cls) -> bool:
    """Whether ``cls.__init__`` was written by :func:`dataclasses.dataclass`."""
    init = cls.__dict__.get("__init__")
    if init is None or not dataclasses.is_dataclass(cls):
        return False
    code = getattr(init, "__code__", None)
    try:
        return code is None or code.co_filename != inspect.getsourcefile(cls)
    except TypeError:
        return True


def _check_dataclass(cls, parsed, where: str, problems: list[str]) -> None:
    """Fields (and init-only parameters) against ``Attributes``/``Parameters``.

    Every public field and every public parameter of the generated
    ``__init__`` is documented in ``Attributes`` or ``Parameters``, and every
    name in ``Parameters`` is an ``__init__`` parameter. ``Attributes`` may
    list more (properties, derived attributes).
    """
    documented = {d.lstrip("*") for d in _names(
        parsed, ("Attributes", *PARAM_SECTIONS))}
    init = list(inspect.signature(cls).parameters)
    required = [f.name for f in dataclasses.fields(cls)]
    required += [n for n in init if n not in required]
    for name in required:
        if not name.startswith("_") and name not in documented:
            problems.append(f"{where}: field {name!r} not documented in "
                            "Attributes")
    for name in _names(parsed, PARAM_SECTIONS):
        if name.lstrip("*") not in init:
            problems.append(f"{where}: documented parameter {name!r} "
                            "is not in the signature")


def _check_class(cls, where: str, problems: list[str]) -> None:
    parsed = _parse(cls.__doc__, where, problems)
    if dataclasses.is_dataclass(cls) and (_generated_init(cls)
                                          or "__init__" not in cls.__dict__):
        if parsed is not None:
            _check_dataclass(cls, parsed, where, problems)
    elif "__init__" in cls.__dict__:
        init = cls.__dict__["__init__"]
        init_doc = None
        if init.__doc__:
            init_doc = _parse(init.__doc__, f"{where}.__init__", problems)
        _check_signature(_unwrap(init), parsed, f"{where}.__init__", problems,
                         skip_first=True, extra_doc=init_doc)
    for name, member in vars(cls).items():
        if name.startswith("_"):
            continue
        mwhere = f"{where}.{name}"
        if isinstance(member, staticmethod):
            _check_function(member.__func__, mwhere, problems)
        elif isinstance(member, classmethod):
            _check_function(member.__func__, mwhere, problems, skip_first=True)
        elif isinstance(member, (property, functools.cached_property)):
            _check_function(member, mwhere, problems, is_property=True)
        elif inspect.isfunction(member):
            _check_function(member, mwhere, problems, skip_first=True)


# -- modules ------------------------------------------------------------------


def _public(module):
    """``(name, object)`` for the public objects defined in ``module``."""
    names = getattr(module, "__all__", None)
    if names is None:
        names = [n for n in vars(module) if not n.startswith("_")]
    for name in names:
        obj = getattr(module, name, None)
        if not (inspect.isclass(obj) or callable(obj)):
            continue  # constants, type aliases
        home = getattr(obj, "__module__", None)
        if home != module.__name__:
            continue  # re-exported from elsewhere
        yield name, obj


def module_problems(module) -> list[str]:
    """Every docstring problem of ``module``'s public objects."""
    problems: list[str] = []
    mod = module.__name__
    if not (module.__doc__ or "").strip():
        problems.append(f"{mod}: no module docstring")
    for name, obj in _public(module):
        where = f"{mod}: {name}"
        if inspect.isclass(obj):
            _check_class(obj, where, problems)
        else:
            _check_function(obj, where, problems)
    return problems


def _source_problems(name: str) -> list[str]:
    """The :data:`NOT_IMPORTABLE` check: docstrings read from the source."""
    spec = importlib.util.find_spec(name)
    tree = ast.parse(Path(spec.origin).read_text(encoding="utf-8"))
    problems = []
    if not (ast.get_docstring(tree) or "").strip():
        problems.append(f"{name}: no module docstring")
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef,
                             ast.ClassDef)) and not node.name.startswith("_"):
            _parse(ast.get_docstring(node, clean=False), f"{name}: {node.name}",
                   problems)
    return problems


@pytest.mark.parametrize("module_name", _module_names())
def test_docstrings(module_name: str) -> None:
    if module_name in NOT_IMPORTABLE:
        problems = _source_problems(module_name)
    else:
        problems = module_problems(_import(module_name))
    assert not problems, (f"{len(problems)} docstring problem(s):\n"
                          + "\n".join(problems))


def test_walk_finds_the_package() -> None:
    names = _module_names()
    assert f"{PACKAGE}.numeric.roots" in names
    assert f"{PACKAGE}.paper.printed_forms" in names


def _sample(a: int, b: float, *args, c: str = "", **kwargs) -> int:
    """Add things.

    Parameters
    ----------
    a, b : number
        Two numbers.
    *args
        More.
    c : str
        A label.

    Returns
    -------
    int
    """
    return a


def test_checker_accepts_and_rejects() -> None:
    problems: list[str] = []
    _check_function(_sample, "sample", problems)
    assert problems == []

    def bad(x, y):
        """Two
        lines, no blank line.

        Parameters
        ----------
        x : int
        z : int
        """
        return x

    _check_function(bad, "bad", problems)
    text = "\n".join(problems)
    assert "summary is not one line" in text
    assert "'y' not documented" in text
    assert "'z' is not in the signature" in text
    assert "no Returns section" in text

    @dataclasses.dataclass
    class D:
        """A record.

        Attributes
        ----------
        u : int
        """

        u: int
        v: int = 0

    problems = []
    _check_class(D, "D", problems)
    assert problems == ["D: field 'v' not documented in Attributes"]

    @dataclasses.dataclass
    class E:
        """A record.

        Parameters
        ----------
        u, w : int
            Numbers.
        """

        u: int

    problems = []
    _check_class(E, "E", problems)
    assert problems == ["E: documented parameter 'w' is not in the signature"]
