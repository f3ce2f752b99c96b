"""Fig. 4-style plots are written, complete and atomically."""

import numpy as np
import pytest

pytest.importorskip("matplotlib")

from booster_sym.cli.app import main  # noqa: E402
from booster_sym.inputs.vehicle import builtin_vehicle  # noqa: E402
from booster_sym.numeric.model import BoosterModel  # noqa: E402
from booster_sym.output.plots import write_bode_levels, write_locus_plots  # noqa: E402


def test_one_png_per_step(tmp_path):
    steps = BoosterModel(builtin_vehicle()).locus()
    files = write_locus_plots(steps, tmp_path)
    assert [f.name for f in files] == [f"locus_step_{k}.png" for k in (1, 2, 3)]
    for f in files:
        data = f.read_bytes()
        assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
    assert sorted(p.name for p in tmp_path.iterdir()) == [f.name for f in files]


def test_plot_shows_every_singularity(tmp_path):
    import matplotlib

    matplotlib.use("Agg")
    from booster_sym.output.plots import plot_locus_step

    st = BoosterModel(builtin_vehicle()).locus()[1]
    ax = plot_locus_step(st)
    xs = np.concatenate([line.get_xdata() for line in ax.get_lines()
                         if line.get_marker() == "x"])
    assert len(xs) == len(st.poles)
    assert "180" in ax.get_title() or "0°" in ax.get_title()


def test_cli_locus(tmp_path, capsys):
    assert main(["locus", "--out", str(tmp_path / "figs")]) == 0
    out = capsys.readouterr().out.split()
    assert len(out) == 3 and all(o.endswith(".png") for o in out)


def test_cli_locus_rigid_vehicle_is_an_input_error(tmp_path, capsys):
    from importlib import resources

    rigid = resources.files("booster_sym") / "data/vehicles/rigid.toml"
    assert main(["locus", str(rigid), "--out", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert "no bending modes" in err and len(err.strip().splitlines()) == 1


def _bode_curves(monkeypatch, *args, **kw):
    """Write a Bode plot and return its magnitude curves: label -> (w, dB)."""
    import matplotlib.pyplot as plt

    curves = {}
    close = plt.close

    def grab(fig=None):
        if fig is not None and not isinstance(fig, str):
            for line in fig.axes[0].get_lines():
                if not line.get_label().startswith("_"):
                    curves[line.get_label()] = (np.asarray(line.get_xdata()),
                                                np.asarray(line.get_ydata()))
        close(fig)

    monkeypatch.setattr(plt, "close", grab)
    path = write_bode_levels(*args, **kw)
    assert path.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return curves


def test_bode_of_models_against_a_direct_evaluation(tmp_path, monkeypatch):
    from booster_sym.numeric.fullmodel import full_model
    from booster_sym.numeric.roots import transfer

    v = builtin_vehicle()
    values = v.values()
    full = BoosterModel(v, "full")
    custom = full.with_level("full", assumptions=("aero", "thrust-coupling"))
    curves = _bode_curves(monkeypatch, full, tmp_path / "b.png",
                          [full, full.with_level("approximate"), custom])
    assert list(curves) == ["full", "approximate", "aero + thrust-coupling"]
    w, db = curves["full"]
    assert w.min() == pytest.approx(0.1)
    idx = np.linspace(0, len(w) - 1, 37).astype(int)
    fm = full_model(v.n_modes, "delta", ())
    ref = [20 * np.log10(abs(fm.transfer(values, 1j * x))) for x in w[idx]]
    np.testing.assert_allclose(db[idx], ref, rtol=1e-10, atol=1e-10)
    _, db = curves["approximate"]
    ref = [20 * np.log10(abs(transfer(values, 1j * x, "approx"))) for x in w[idx]]
    np.testing.assert_allclose(db[idx], ref, rtol=1e-10, atol=1e-10)
    _, db = curves["aero + thrust-coupling"]
    fm = full_model(v.n_modes, "delta", ("aero", "thrust-coupling"))
    ref = [20 * np.log10(abs(fm.transfer(values, 1j * x))) for x in w[idx]]
    np.testing.assert_allclose(db[idx], ref, rtol=1e-10, atol=1e-10)


def test_bode_takes_a_vehicle_a_model_or_for_now_a_values_dict(tmp_path,
                                                               monkeypatch):
    v = builtin_vehicle()
    by_vehicle = _bode_curves(monkeypatch, v, tmp_path / "v.png", title="t")
    assert list(by_vehicle) == ["full", "simplified", "approximate"]
    by_model = _bode_curves(monkeypatch, BoosterModel(v), tmp_path / "m.png")
    with pytest.warns(DeprecationWarning, match="values dict"):
        by_dict = _bode_curves(monkeypatch, v.values(), tmp_path / "d.png")
    for other in (by_model, by_dict):
        assert list(other) == list(by_vehicle)
        for k, (w, db) in by_vehicle.items():
            np.testing.assert_array_equal(other[k][0], w)
            np.testing.assert_array_equal(other[k][1], db)
    named = _bode_curves(monkeypatch, v, tmp_path / "n.png", ["full", "aero"])
    assert list(named) == ["full", "aero alone"]


def test_the_numeric_modules_do_not_import_matplotlib():
    import subprocess
    import sys

    code = ("import sys, booster_sym.output.plots, booster_sym.numeric.compare, "
            "booster_sym.studies.flight, "
            "booster_sym.output.html; assert 'matplotlib' not in sys.modules")
    subprocess.run([sys.executable, "-c", code], check=True)


# --------------------------------------------------------------------------
# the file format follows the suffix

_SIGNATURES = {"png": b"\x89PNG\r\n\x1a\n", "pdf": b"%PDF-"}


def _is(fmt: str, data: bytes) -> bool:
    if fmt == "svg":
        head = data[:400].decode("utf-8")
        return head.startswith("<?xml") and "<svg" in data.decode("utf-8")
    return data.startswith(_SIGNATURES[fmt])


@pytest.mark.parametrize("suffix", ["png", "pdf", "svg", "PDF"])
def test_bode_format_follows_the_suffix(tmp_path, suffix):
    path = write_bode_levels(builtin_vehicle(), tmp_path / f"cmp.{suffix}")
    assert path == tmp_path / f"cmp.{suffix}"
    assert _is(suffix.lower(), path.read_bytes())
    assert [p.name for p in tmp_path.iterdir()] == [path.name]


@pytest.mark.parametrize("name", ["cmp.xyz", "cmp", "cmp.png.bak"])
def test_an_unknown_suffix_is_refused_before_any_work(tmp_path, monkeypatch,
                                                      name):
    import booster_sym.output.plots as plots

    def no_work(*args, **kw):
        raise AssertionError("computed before checking the suffix")

    monkeypatch.setattr(plots, "_bode_models", no_work)
    with pytest.raises(ValueError) as info:
        write_bode_levels(builtin_vehicle(), tmp_path / name)
    msg = str(info.value)
    assert msg.startswith(f"{tmp_path / name}: ") and "\n" not in msg
    assert msg.endswith("use .png, .pdf, .svg")
    assert list(tmp_path.iterdir()) == []
    with pytest.raises(ValueError, match="xyz"):
        write_locus_plots([], tmp_path / "figs", fmt="xyz")
    assert list(tmp_path.iterdir()) == []


def test_locus_plots_in_each_format_without_time_stamps(tmp_path):
    steps = BoosterModel(builtin_vehicle()).locus()[:1]
    for fmt in ("png", "pdf", "svg"):
        (a,) = write_locus_plots(steps, tmp_path / "a", fmt=fmt)
        (b,) = write_locus_plots(steps, tmp_path / "b", fmt=fmt)
        assert a.name == f"locus_step_1.{fmt}" and _is(fmt, a.read_bytes())
        assert a.read_bytes() == b.read_bytes()  # same figure, same file


def test_titles_show_no_control_character_nor_missing_glyph(tmp_path,
                                                             monkeypatch):
    import warnings

    import matplotlib.pyplot as plt

    from booster_sym.output.plots import plot_locus_step

    step = BoosterModel(builtin_vehicle()).locus()[0]
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        ax = plot_locus_step(step, title="a\x07b 🚀 Фобос")
        ax.figure.savefig(tmp_path / "t.png")
    assert ax.get_title() == "a\\x07b [U+1F680] Фобос"
    plt.close(ax.figure)
    titles = []
    monkeypatch.setattr("matplotlib.axes.Axes.set_title",
                        lambda self, text, **kw: titles.append(text))
    write_bode_levels(builtin_vehicle(), tmp_path / "b.svg", title="x\x1b[2Jy")
    assert titles == ["x\\x1b[2Jy"]
