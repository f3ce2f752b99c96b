"""Compiled models, loaded from the disk cache (sympy only to build a missing one).

:func:`fig2` and :func:`full` return the numeric functions that
:mod:`booster_sym.symbolic.derivation` generates. The source comes from
:mod:`booster_sym.numeric.cache`; only when an entry is missing, corrupt or stale is
the derivation run (and sympy imported). The generated code is plain
arithmetic, so every function accepts floats, numpy arrays (broadcast
together) or mpmath numbers.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from functools import cache

from booster_sym._base.levels import ALL_ASSUMPTIONS, FORMS, check_assumptions
from booster_sym.numeric import cache as _cache

__all__ = ["CompiledFig2", "CompiledFull", "fig2", "full", "ALL_ASSUMPTIONS",
           "FORMS", "check_assumptions"]



def _load(key: str, build: Callable[[], str]) -> dict:
    source, _ = _cache.load_source(key, build)
    namespace: dict = {"__builtins__": {}}
    try:
        exec(compile(source, f"<booster-sym cache {key}>", "exec"), namespace)
    except Exception:  # a valid checksum but unusable code: rebuild from scratch
        body = build()
        source = f"# key: {key}\n# engine: {_cache.engine_hash()}\n\n" + body
        _cache.store_source(_cache._path(key), source)
        namespace = {"__builtins__": {}}
        exec(compile(source, f"<booster-sym cache {key}>", "exec"), namespace)
    return namespace


@dataclass(frozen=True)
class CompiledFig2:
    """The compiled Fig. 2 model: the rigid body and one generic mode.

    Attributes
    ----------
    form : str
        ``"exact"`` or ``"approx"``.
    booster_arguments : tuple of str
        Argument names of :attr:`rigid` (and the first arguments of :attr:`mode`).
    mode_arguments : tuple of str
        Base names of the mode constants (``omega, zeta, phi_g, ...``).
    rigid_outputs, mode_outputs : tuple of str
        Names of the returned quantities, in order.
    rigid : callable
        ``rigid(*booster)`` returns the tuple of :attr:`rigid_outputs`: the
        rigid-body Fig. 2 parameters and path coefficients.
    mode : callable
        ``mode(*booster, *mode_constants)`` returns the tuple of
        :attr:`mode_outputs` of one mode; broadcast over arrays of the mode
        constants it serves every mode at once.
    """

    form: str
    booster_arguments: tuple[str, ...]
    mode_arguments: tuple[str, ...]
    rigid_outputs: tuple[str, ...]
    mode_outputs: tuple[str, ...]
    rigid: Callable = field(repr=False)
    mode: Callable = field(repr=False)


@cache
def fig2(form: str = "exact") -> CompiledFig2:
    """The compiled Fig. 2 model in ``form`` (cached in memory and on disk).

    Parameters
    ----------
    form : {"exact", "approx"}, default "exact"
        The Fig. 2 form: read off A-2, or the paper's approximate forms.

    Returns
    -------
    CompiledFig2
        The loaded model; the same object for the same ``form``.
    """
    if form not in FORMS:
        raise ValueError(f"form must be 'exact' or 'approx', got {form!r}")

    def build() -> str:
        from booster_sym.symbolic.derivation import fig2_source

        return fig2_source(form)

    ns = _load(f"fig2-{form}", build)
    return CompiledFig2(form, tuple(ns["BOOSTER_ARGUMENTS"]),
                        tuple(ns["MODE_ARGUMENTS"]), tuple(ns["RIGID_OUTPUTS"]),
                        tuple(ns["MODE_OUTPUTS"]), ns["rigid"], ns["mode"])


@dataclass(frozen=True)
class CompiledFull:
    """The compiled Rosenbrock matrices of the (partly) unsimplified A-1.

    Attributes
    ----------
    n_modes : int
        Number of bending modes.
    input, output : str
        The input (``"delta"`` or ``"delta_a"``) and output (``"delta_c2"``,
        ``"theta_dot_rg"`` or ``"theta_dot_ig"``) variables.
    assumptions : tuple of str
        Sorted names of the assumptions applied (empty: the full A-1).
    arguments : tuple of str
        Names of the arguments of :attr:`matrices` (glossary names).
    states : tuple of str
        Column order (before the input column).
    rows : tuple of str
        Equation labels (before the output row).
    size : int
        Matrix size ``len(rows) + 1``.
    matrices : callable
        ``matrices(*arguments)`` returns the ``3 * size * size`` matrix
        entries flat (row-major, the constant coefficient matrix first, then
        those of ``p`` and ``p^2``).
    """

    n_modes: int
    input: str
    output: str
    assumptions: tuple[str, ...]
    arguments: tuple[str, ...]
    states: tuple[str, ...]
    rows: tuple[str, ...]
    size: int
    matrices: Callable = field(repr=False)


@cache
def full(n: int, input: str = "delta", assumptions: Iterable[str] = (),
         output: str = "delta_c2") -> CompiledFull:
    """The compiled A-1 matrices for ``n`` modes (cached in memory and on disk).

    Parameters
    ----------
    n : int
        Number of bending modes.
    input : {"delta", "delta_a"}, default "delta"
        The input: the nozzle deflection, or the actuator output.
    assumptions : tuple of str, default ()
        Sorted assumption names applied (none: the unsimplified A-1).
    output : {"delta_c2", "theta_dot_rg", "theta_dot_ig"}, default "delta_c2"
        The output: the booster feedback ``delta_c''``, or one gyro's rate.

    Returns
    -------
    CompiledFull
        The loaded matrices; the same object for the same arguments.
    """
    names = check_assumptions(assumptions)

    def build() -> str:
        from booster_sym.symbolic.derivation import full_source

        return full_source(n, input, names, output)

    key = f"full-n{n}-{input}-{output}-" + ("+".join(names) or "none")
    ns = _load(key, build)
    return CompiledFull(n, input, output, names, tuple(ns["ARGUMENTS"]),
                        tuple(ns["STATES"]), tuple(ns["ROWS"]), int(ns["SIZE"]),
                        ns["matrices"])
