"""Deprecated path: moved to :mod:`booster_sym.studies.flight`.

``python -m booster_sym.flight`` runs :mod:`booster_sym.cli.flight`.
"""

from booster_sym._base.moved import forward

__getattr__, __dir__ = forward(__name__, "booster_sym.studies.flight")

if __name__ == "__main__":
    import runpy

    runpy.run_module("booster_sym.cli.flight", run_name="__main__", alter_sys=True)
