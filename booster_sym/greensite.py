"""Deprecated path: moved to :mod:`booster_sym.inputs.greensite`."""

from booster_sym._base.moved import forward

__getattr__, __dir__ = forward(__name__, "booster_sym.inputs.greensite")

if __name__ == "__main__":
    import runpy

    runpy.run_module("booster_sym.inputs.greensite", run_name="__main__",
                     alter_sys=True)
