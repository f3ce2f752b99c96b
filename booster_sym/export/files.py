"""Export files: JSON, MATLAB and standalone Python modules, and reading them back.

``json``
    One strict JSON document (no ``NaN``/``Infinity``): ``format``,
    ``version``, ``target``, ``vehicle``, ``form``, ``variable`` (``"p"``),
    ``units``, ``functions`` and ``warnings`` (the degenerate cases of the
    vehicle, ``"modes[2]: l_2 = 0, ..."``, and any function its zeros and
    poles reproduce only approximately); each function has ``input``,
    ``output``, ``units``, ``description``, ``zeros`` and ``poles`` as
    ``[re, im]`` pairs, ``gain`` and ``relative_degree``: every number
    finite.
``mat``
    A MATLAB 5 file (:func:`scipy.io.savemat`) with, per function ``NAME``,
    complex column vectors ``NAME_z`` and ``NAME_p`` and the scalar ``NAME_k``
    (``zpk(S.NAME_z, S.NAME_p, S.NAME_k)`` in MATLAB), plus the strings
    ``format``, ``vehicle``, ``form``, ``units`` and ``names`` (the function
    names, comma separated).
``control``, ``scipy``, ``sympy``
    A standalone Python module: the JSON document as the literal ``DATA``,
    followed by a few lines that rebuild the objects into ``SYSTEMS``
    (python-control ``TransferFunction`` by ``control.zpk``,
    ``scipy.signal.ZerosPolesGain`` or ``sympy.physics.control.TransferFunction``;
    only that library and numpy are needed, not booster-sym). Import or run it;
    :func:`load_export` reads ``DATA`` back with :func:`ast.literal_eval` and
    never executes the file.

Every file is written atomically (:func:`booster_sym._base.io.atomic_write`: a
temporary file in the same directory, then :func:`os.replace`), so an error
leaves no half-written file behind.
"""

from __future__ import annotations

import ast
import json
import math
import os
import textwrap
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import IO, Any

import numpy as np

from booster_sym._base.io import atomic_write
from booster_sym.export.convert import to_control, to_scipy, to_statespace
from booster_sym.export.functions import (
    FIG2_LEVELS,
    check_form,
    relating_models,
    signals,
)
from booster_sym.numeric.model import as_model
from booster_sym.numeric.zpk import ZPK

__all__ = ["FORMATS", "FORMAT_NAME", "ExportData", "export_document",
           "write_export", "load_export"]

FORMATS: tuple[str, ...] = ("control", "scipy", "sympy", "json", "mat")
"""File formats of :func:`write_export`."""

FORMAT_NAME = "booster-sym-export"
"""Value of the ``format`` field of every export file."""

_VERSION = 1
_UNITS = (
    "Laplace variable p in rad/s (s in MATLAB and python-control); angles "
    "theta_bar, delta, delta_a, delta_c'' in rad; bending coordinates q_i in m "
    "(mode shapes normalized to the total mass m)"
)


def export_document(model: Any, form: str | None = None, target: str = "json",
                    models: Mapping[str, ZPK] | None = None) -> dict[str, Any]:
    """The export as a JSON-ready dictionary (the ``json`` file's content).

    Parameters
    ----------
    model : BoosterModel or Vehicle
        One vehicle at the ``"simplified"`` or ``"approximate"`` level (a
        Vehicle is taken at the level of ``form``).
    form : {"exact", "approx"}, optional
        Only with a Vehicle (default ``"exact"``); with a model it must be
        omitted or equal ``model.form``.
    target : str, default "json"
        Recorded as ``target``: the kind of object the file is meant for.
    models : mapping of str to ZPK, optional
        Precomputed :func:`relating_models` (computed when omitted).

    Returns
    -------
    dict
        Only strings, finite floats, ints, lists and dicts: valid strict JSON
        and a valid Python literal.

    Raises
    ------
    ValueError
        If a given ``models`` entry has a non-finite root or gain.
    """
    if form is not None:
        check_form(form)
    model = as_model(model, form=form, what="export_document", single=True,
                     levels=FIG2_LEVELS, deprecated=("mapping",), stacklevel=4)
    notes: list[str] = []
    models = relating_models(model, notes=notes) if models is None else models
    functions: dict[str, Any] = {}
    for key, zpk in models.items():
        inp, outp, units, description = signals(key)
        functions[key] = {"input": inp, "output": outp, "units": units,
                          "description": description, **zpk.to_dict(),
                          "relative_degree": zpk.relative_degree}
    notes = list(model.fig2(warn=False).warnings) + notes
    for key, f in functions.items():
        bad = [x for pair in f["zeros"] + f["poles"] for x in pair
               if not math.isfinite(x)] + [f["gain"]] * (not math.isfinite(f["gain"]))
        if bad:  # a ZPK of the caller's with a non-finite root or gain
            raise ValueError(f"export_document: {key} has a non-finite root or "
                             "gain; a file cannot hold it")
    return {"format": FORMAT_NAME, "version": _VERSION, "target": target,
            "vehicle": str(model.name), "form": model.form, "variable": "p",
            "units": _UNITS, "functions": functions, "warnings": notes}


_PY_TEMPLATE = '''"""booster-sym export: Fig. 2 relating functions of vehicle {vehicle}.

{about}
"""

DATA = {data}

import numpy as np  # noqa: E402
{body}'''
_PY_ABOUT = (
    "Model form {form}; {target} objects in SYSTEMS (name -> object), built "
    "below from DATA (zeros and poles as [re, im] pairs, rad/s). Units: {units}. "
    "Needs only numpy and {library}; booster_sym.export.load_export(path) reads "
    "DATA back without running this file."
)

_PY_BODIES = {
    "control": '''import control  # noqa: E402


def _roots(pairs):
    return np.array([complex(re, im) for re, im in pairs], dtype=complex)


SYSTEMS = {
    name: control.zpk(_roots(f["zeros"]), _roots(f["poles"]), f["gain"],
                      inputs=f["input"], outputs=f["output"], name=name)
    for name, f in DATA["functions"].items()
}
''',
    "scipy": '''from scipy import signal  # noqa: E402


def _roots(pairs):
    return np.array([complex(re, im) for re, im in pairs], dtype=complex)


SYSTEMS = {
    name: signal.ZerosPolesGain(_roots(f["zeros"]), _roots(f["poles"]), f["gain"])
    for name, f in DATA["functions"].items()
}
''',
    "sympy": '''import sympy as sp  # noqa: E402
from sympy.physics.control import TransferFunction  # noqa: E402

p = sp.Symbol("p")


def _poly(pairs):
    factors = []
    for re, im in pairs:
        if im == 0:
            factors.append(p - sp.Float(re))
        elif im > 0:
            factors.append(p**2 - sp.Float(2 * re) * p + sp.Float(re**2 + im**2))
    return sp.Mul(*factors)


SYSTEMS = {
    name: TransferFunction(sp.Float(f["gain"]) * _poly(f["zeros"]),
                           _poly(f["poles"]), p)
    for name, f in DATA["functions"].items()
}
''',
}
_LIBRARIES = {"control": "python-control", "scipy": "scipy", "sympy": "sympy"}


def _python_module(doc: dict[str, Any]) -> str:
    target = doc["target"]
    data = json.dumps(doc, indent=1, allow_nan=False)

    def safe(text: str) -> str:  # for the docstring: ASCII, no quotes
        return repr(str(text).encode("unicode_escape").decode("ascii")
                    .replace('"', "'"))

    about = _PY_ABOUT.format(form=safe(doc["form"]), target=target,
                             units=doc["units"], library=_LIBRARIES[target])
    return _PY_TEMPLATE.format(vehicle=safe(doc["vehicle"]),
                               about=textwrap.fill(about, width=79), data=data,
                               body=_PY_BODIES[target])


def _mat_dict(doc: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {key: str(doc[key]) for key in
                           ("format", "vehicle", "form", "variable", "units")}
    out["version"] = float(doc["version"])
    out["names"] = ",".join(doc["functions"])
    for name, f in doc["functions"].items():
        for key, short in (("zeros", "z"), ("poles", "p")):
            arr = np.array([complex(re, im) for re, im in f[key]], dtype=complex)
            out[f"{name}_{short}"] = arr.reshape(-1, 1)
        out[f"{name}_k"] = float(f["gain"])
    return out


def _write_durably(path: Path, write: Callable[[IO[bytes]], None]) -> None:
    """:func:`atomic_write` through a binary handle, flushed to disk."""

    def to_tmp(tmp: str) -> None:
        with open(tmp, "wb") as handle:
            write(handle)
            handle.flush()
            os.fsync(handle.fileno())

    atomic_write(path, to_tmp)


def write_export(model: Any, fmt: str, path: str | os.PathLike[str],
                 form: str | None = None, controller: Any = None) -> Path:
    """Write the relating functions of a vehicle to a file.

    Parameters
    ----------
    model : BoosterModel or Vehicle
        One vehicle at the ``"simplified"`` or ``"approximate"`` level (its
        ``name`` is recorded); a Vehicle is taken at the level of ``form``.
    fmt : {"control", "scipy", "sympy", "json", "mat"}
        ``json``: a JSON document; ``mat``: a MATLAB 5 file of ``NAME_z``,
        ``NAME_p``, ``NAME_k``; ``control``/``scipy``/``sympy``: a standalone
        Python module that rebuilds the objects (see the module docstring).
    path : str or path-like
        The output file (replaced atomically if it exists).
    form : {"exact", "approx"}, optional
        Only with a Vehicle: the model form (default ``"exact"``); with a
        model it must be omitted or equal ``model.form``.
    controller : Controller, optional
        Also export the loop ``PF_bcs`` and the closed loop
        ``PF_bcs_theta_c_delta`` (:meth:`booster_sym.feedback.loop.Loop.zpk`), both
        proper: ``RF_delta_c2`` alone is improper by one (the rate gyro
        differentiates), the actuator in the loop makes it proper.

    Returns
    -------
    pathlib.Path
        The file written.

    Raises
    ------
    ValueError
        For an unknown format or form (one line, naming the allowed values).
    """
    if fmt not in FORMATS:
        raise ValueError(f"unknown export format {fmt!r}; choose one of: "
                         f"{', '.join(FORMATS)}")
    if form is not None:
        check_form(form)
    model = as_model(model, form=form, what="write_export", single=True,
                     levels=FIG2_LEVELS, deprecated=("mapping",), stacklevel=4)
    out = Path(os.fspath(path))
    models = None
    if controller is not None:
        from booster_sym.export.functions import relating_models
        from booster_sym.feedback.loop import Loop

        notes: list[str] = []
        models = dict(relating_models(model, notes=notes))
        loop = Loop(model, controller)
        models["PF_bcs"] = loop.zpk("loop")
        models["PF_bcs_theta_c_delta"] = loop.zpk("closed_loop")
    doc = export_document(model, target=fmt, models=models)
    if fmt == "json":
        payload = (json.dumps(doc, indent=2, allow_nan=False) + "\n").encode()
        _write_durably(out, lambda h: h.write(payload))
    elif fmt == "mat":
        from scipy.io import savemat

        mat = _mat_dict(doc)
        _write_durably(out, lambda h: savemat(h, mat, oned_as="column"))
    else:
        payload = _python_module(doc).encode()
        _write_durably(out, lambda h: h.write(payload))
    return out


def _to_sympy(zpk: ZPK) -> Any:
    from booster_sym.export.symbolic import to_sympy

    return to_sympy(zpk)


@dataclass(frozen=True)
class ExportData:
    """An export file read back by :func:`load_export`.

    Attributes
    ----------
    fmt : str
        The file's format (``"json"``, ``"mat"``, ``"control"``...).
    vehicle : str
        Vehicle name.
    form : str
        Model form.
    models : dict of str to ZPK
        The relating functions, in file order.
    """

    fmt: str
    vehicle: str
    form: str
    models: dict[str, ZPK]

    def objects(self, kind: str | None = None) -> dict[str, Any]:
        """Rebuild the models as objects of one library.

        Parameters
        ----------
        kind : {"zpk", "control", "statespace", "scipy", "sympy"}, optional
            Default: the file's own target (``"zpk"`` for json and mat).

        Returns
        -------
        dict of str to object
        """
        kind = kind or (self.fmt if self.fmt in ("control", "scipy", "sympy")
                        else "zpk")
        convert: dict[str, Callable[[ZPK], Any]] = {
            "zpk": lambda z: z, "control": to_control, "statespace": to_statespace,
            "scipy": to_scipy, "sympy": _to_sympy}
        if kind not in convert:
            raise ValueError(f"unknown kind {kind!r}; choose one of: "
                             f"{', '.join(convert)}")
        return {k: convert[kind](z) for k, z in self.models.items()}


def _from_document(doc: Mapping[str, Any], fmt: str) -> ExportData:
    if doc.get("format") != FORMAT_NAME:
        raise ValueError(f"not a {FORMAT_NAME} file")
    models = {}
    for name, f in doc["functions"].items():
        models[name] = ZPK([complex(re, im) for re, im in f["zeros"]],
                           [complex(re, im) for re, im in f["poles"]],
                           f["gain"], name)
    return ExportData(fmt, str(doc["vehicle"]), str(doc["form"]), models)


def _from_mat(path: Path) -> ExportData:
    from scipy.io import loadmat

    mat = loadmat(path, squeeze_me=True, chars_as_strings=True)

    def text(key: str) -> str:
        return str(np.asarray(mat[key]).item()) if np.size(mat[key]) else ""

    if text("format") != FORMAT_NAME:
        raise ValueError(f"{path}: not a {FORMAT_NAME} file")
    models = {}
    for name in filter(None, text("names").split(",")):
        z = np.atleast_1d(np.asarray(mat[f"{name}_z"], dtype=complex)).ravel()
        q = np.atleast_1d(np.asarray(mat[f"{name}_p"], dtype=complex)).ravel()
        models[name] = ZPK(z, q, float(np.asarray(mat[f"{name}_k"]).item()), name)
    return ExportData("mat", text("vehicle"), text("form"), models)


def load_export(path: str | os.PathLike[str]) -> ExportData:
    """Read any file written by :func:`write_export`.

    The format is recognized from the content: a MATLAB header (``mat``), a
    JSON document (``json``) or a Python module whose ``DATA = {...}``
    assignment is read with :func:`ast.literal_eval` (``control``, ``scipy``,
    ``sympy``); the module is never executed.

    Parameters
    ----------
    path : str or path-like

    Returns
    -------
    ExportData
        ``.models`` holds the :class:`ZPK` models; ``.objects()`` rebuilds the
        python-control, scipy or sympy objects.

    Raises
    ------
    ValueError
        If the file is not a booster-sym export.
    """
    file = Path(os.fspath(path))
    raw = file.read_bytes()
    if raw.startswith(b"MATLAB"):
        return _from_mat(file)
    text = raw.decode("utf-8")
    if text.lstrip().startswith("{"):
        return _from_document(json.loads(text), "json")
    tree = ast.parse(text, filename=str(file))
    for node in tree.body:
        if (isinstance(node, ast.Assign) and len(node.targets) == 1
                and isinstance(node.targets[0], ast.Name)
                and node.targets[0].id == "DATA"):
            doc = ast.literal_eval(node.value)
            return _from_document(doc, str(doc.get("target", "json")))
    raise ValueError(f"{file}: not a {FORMAT_NAME} file (no DATA literal)")
