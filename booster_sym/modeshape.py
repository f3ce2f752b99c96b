"""Deprecated path: moved to :mod:`booster_sym.inputs.modeshape`."""

from booster_sym._base.moved import forward

__getattr__, __dir__ = forward(__name__, "booster_sym.inputs.modeshape")

if __name__ == "__main__":
    import runpy

    runpy.run_module("booster_sym.inputs.modeshape", run_name="__main__",
                     alter_sys=True)
