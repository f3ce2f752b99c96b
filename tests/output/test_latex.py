"""LaTeX output: round trip against the engine, notation, tags, errata, PDF."""

from __future__ import annotations

import importlib.util
import random
import re
import shutil
import unicodedata
from functools import cache

import pytest
import sympy as sp
from sympy.core.function import AppliedUndef

from booster_sym.output import latex as L
from booster_sym.paper.check import load_errata
from booster_sym.symbolic.eliminate import equation_summary_A2
from booster_sym.symbolic.equations import booster_symbols, equation_summary_A1
from booster_sym.symbolic.relating import relating_functions
from booster_sym.symbolic.successive import in_primary_symbols, rf_delta_c2, successive
from booster_sym.symbolic.symbols import glossary, mode_glossary

# --------------------------------------------------------------------------
# the engine's expressions, built here independently of booster_sym.output.latex


@cache
def engine_items(n: int) -> dict[str, sp.Basic]:
    """Item label -> the engine's expression (or ``Eq`` with its sides)."""
    out: dict[str, sp.Basic] = {}
    for summary in (equation_summary_A1(n), equation_summary_A2(n)):
        out.update({e.label: e.as_eq() for e in summary.equations})
    I = booster_symbols()["I"]
    for form, sfx in (("exact", ""), ("approx", ".approx")):
        rf = relating_functions(n, form)
        for k, v in {**rf.parameters(), **rf.functions()}.items():
            out[f"fig2.{k}{sfx}"] = v
        out[f"fig2.PF_n_den{sfx}"] = 1 / rf.PF_n
        if form == "exact":
            out["fig2.S_theta_line"] = sp.Eq(rf.S_theta * I / rf.omega_z0_sq,
                                             -rf.I_E, evaluate=False)
    out["1-1"] = rf_delta_c2(n)
    for st in successive(n):
        eq, sfx = ("1-3", "") if not st.included else ("1-7", f"_{st.mode}")
        out.update({f"{eq}a{sfx}": st.A, f"{eq}b{sfx}": st.B,
                    f"{eq}c{sfx}": st.K, f"{eq}{sfx}": st.RF,
                    f"N_{st.mode}": st.N})
    for st in successive(n, comp=L.compensation_functions()):  # Appendix B
        eq, sfx = ("B1-1", "") if not st.included else ("B1-2", f"_{st.mode}")
        out.update({f"{eq}a{sfx}": st.A, f"{eq}b{sfx}": st.B,
                    f"{eq}c{sfx}": st.K, f"{eq}{sfx}": st.RF,
                    f"B1.Ntilde_{st.mode}": st.N})
    return out


def _atoms(expr: sp.Basic) -> set[sp.Basic]:
    return set(expr.free_symbols) | set(expr.atoms(AppliedUndef))


def _values_equal(a: sp.Basic, b: sp.Basic, points: int = 2) -> bool:
    """Exact equality of ``a`` and ``b`` at random rational points."""
    free = sorted(_atoms(a) | _atoms(b), key=str)
    rng = random.Random(" ".join(map(str, free)))
    tried = 0
    for _ in range(10 * points):
        pt = {s: sp.Rational(rng.randint(2, 997), rng.randint(2, 97)) for s in free}
        try:
            va, vb = sp.sympify(a).xreplace(pt), sp.sympify(b).xreplace(pt)
        except ZeroDivisionError:
            continue
        if not (va.is_finite and vb.is_finite):
            continue
        diff = sp.expand(va - vb)
        if diff != 0 and abs(complex(sp.N(diff, 40))) > 1e-25 * (
                1 + abs(complex(sp.N(va, 40)))):
            return False
        tried += 1
        if tried == points:
            return True
    raise AssertionError(f"no valid evaluation point for {a}")


def _sides(expr: sp.Basic) -> tuple[sp.Basic, ...]:
    return (expr.lhs, expr.rhs) if isinstance(expr, sp.Equality) else (expr,)


@pytest.fixture(scope="module", params=[1, 2])
def n(request) -> int:
    return request.param


# --------------------------------------------------------------------------
# round trip


def test_registry_matches_engine(n):
    """Each printed expression, stand-ins resolved, is the engine's."""
    items = L.emitted(n)
    labels = [e.label for e in items]
    assert len(labels) == len(set(labels)), "item labels must be unique"
    engine = engine_items(n)
    assert set(labels) <= set(engine), set(labels) - set(engine)
    for e in items:
        got, want = _sides(e.resolved()), _sides(engine[e.label])
        assert len(got) == len(want), e.label
        for g, w in zip(got, want, strict=True):
            assert _values_equal(g, w), f"{e.label}: {g} != {w}"


def test_every_item_is_in_the_document(n):
    doc = L.latex_document(n)
    for e in L.emitted(n):
        assert e.row in doc, e.label


def test_fig2_definitions_agree_with_summary1(n):
    """The Fig. 2 stand-ins are those of summary1.in_primary_symbols."""
    for e in L.emitted(n):
        if e.section.startswith("fig2.") and e.definitions and all(
                isinstance(s, sp.Symbol) for s in e.definitions):
            form = e.section.split(".")[1]
            primary = [in_primary_symbols(s, n, form) for s in _sides(e.expr)]
            for g, r in zip(primary, _sides(e.resolved()), strict=True):
                assert _values_equal(g, r), e.label


def test_equations_keep_the_engine_sides():
    for e in L.emitted(2):
        if e.section in ("A-1", "A-2"):
            assert e.is_equation
            assert e.expr == engine_items(2)[e.label], e.label


def _parser_or_skip():
    if importlib.util.find_spec("antlr4") is None:
        pytest.skip("sympy's LaTeX parser needs antlr4-python3-runtime "
                    "(not installed)")
    from sympy.parsing.latex import parse_latex
    try:
        parse_latex("x")
    except ImportError as exc:  # installed, but not the version sympy needs
        pytest.skip(f"sympy's LaTeX parser is unusable here: {exc}")
    return parse_latex


def _parse_item(parse_latex, e: L.Emitted, n: int) -> tuple[sp.Basic, ...]:
    """Parse an item's LaTeX back, every notation replaced by a placeholder."""
    names = L.symbol_names(n)
    table: dict[str, sp.Basic] = {}
    for atom in _atoms(e.expr):
        if isinstance(atom, sp.Symbol) and atom not in names:  # K_j
            table[L.tex(atom, n)] = atom
        elif isinstance(atom, sp.Symbol):
            table[names[atom]] = atom
            table[f"({names[atom]})"] = atom  # a product notation in a product
        else:
            table[L.tex(atom, n)] = atom
    ordered = sorted(table, key=len, reverse=True)
    pattern = re.compile(r"(?<![A-Za-z\\])(?:" + "|".join(map(re.escape, ordered))
                         + r")(?![A-Za-z])")
    back: dict[sp.Symbol, sp.Basic] = {}

    def placeholder(m: re.Match) -> str:
        k = ordered.index(m.group(0))
        back[sp.Symbol(f"x_{{{k}}}")] = table[m.group(0)]
        return f" {{x_{{{k}}}}} "  # braced: never read as a function name

    text = L.strip_layout(e.tex)
    if table:
        text = pattern.sub(placeholder, text)
    sides = text.split("=") if e.is_equation else [text]
    return tuple(parse_latex(s).xreplace(back) for s in sides)


def test_latex_parses_back(n):
    """sympy's LaTeX parser reads each emitted LaTeX back to its expression."""
    parse_latex = _parser_or_skip()
    for e in L.emitted(n):
        parsed = _parse_item(parse_latex, e, n)
        want = _sides(e.expr)
        assert len(parsed) == len(want), e.label
        for got, w in zip(parsed, want, strict=True):
            assert _values_equal(got, w), f"{e.label}: parsed {got} != {w}"


# --------------------------------------------------------------------------
# notation


def test_symbol_names_cover_glossary_and_fig2():
    names = L.symbol_names(3)
    for info in glossary(3).values():
        assert names[info.symbol] == info.latex
    by_name = {s.name: t for s, t in names.items()}
    assert by_name["S_theta"] == r"S_b[\delta; \ddot{\theta}]"
    assert by_name["omega_z0"] == r"\omega_{z_0}"
    assert by_name["a_bar_2"] == r"\bar{a}_{2}"
    assert by_name["omega_z_3"] == r"\omega_{z_{3}}"
    assert by_name["S_q_1"] == r"S_b[\delta; q_{1}]"
    assert by_name["I"] == "I"


def test_every_printed_symbol_is_named():
    names = L.symbol_names(3)
    for e in L.emitted(3):
        for s in e.expr.free_symbols:
            assert s in names or s in e.definitions, f"{e.label}: {s}"


def test_inertia_is_not_the_imaginary_unit():
    items = {e.label: e for e in L.emitted(3)}
    for e in items.values():
        assert not e.expr.has(sp.I), e.label
        assert r"\mathrm{I}" not in e.tex and r"\mathrm{i}" not in e.tex
        assert not re.search(r"(?<![A-Za-z\\])i(?![A-Za-z])", e.tex), e.label
    assert items["A1-5"].tex.startswith(r"\left[I\right] w &=")
    assert r"\left[I p^{2}\right] \theta" in items["A1-3"].tex


def test_modes_named_for_three_modes():
    doc = L.latex_document(3)
    for i in range(1, 4):
        for info in mode_glossary(i).values():
            assert info.latex in doc, info.name
    raw = [info.name for info in glossary(3).values()
           if "_" in info.name and info.name != info.latex]
    raw += ["S_theta", "omega_z0", "a_bar_1", "omega_z_3", "S_q_2"]
    for name in raw:
        assert not re.search(rf"(?<![A-Za-z\\]){re.escape(name)}(?![A-Za-z0-9])",
                             doc), name
    for s, notation in L.symbol_names(3).items():
        default = sp.latex(s)
        if default != notation:
            assert default not in doc, (s, default)
    assert r"\mathrm{I}" not in doc


# --------------------------------------------------------------------------
# tags and errata


def _tags(text: str) -> list[str]:
    """Printed labels of ``\\tag{A1-8, $i = 1$}`` and of a tag with a footnote
    mark, ``\\tag*{(A2-6)\\footnotemark}``."""
    plain = re.findall(r"\\tag\{([^{}$]*)", text)
    marked = re.findall(r"\\tag\*\{\(([^{}$)]*)", text)
    return [m.split(",")[0].strip() for m in plain + marked]


def test_tags_of_printed_labels():
    doc = L.latex_document(3)
    tags = _tags(doc)
    for k in list(range(1, 8)) + [9, 10]:
        assert tags.count(f"A1-{k}") == 1, k
    for k in (1, 2, 3, 5, 6):
        assert tags.count(f"A2-{k}") == 1, k
    assert tags.count("A1-8") == tags.count("A2-4") == 3
    for lab in ("1-1", "1-3", "1-3a", "1-3b", "1-3c"):
        assert tags.count(lab) == 1, lab
    for lab in ("1-7", "1-7a", "1-7b", "1-7c"):
        assert tags.count(lab) == 2, lab  # j = 2 and j = 3
    assert r"\tag{A1-8, $i = 2$}" in doc and r"1-7b, $j = 3$" in doc


def test_footnotes_for_known_errata():
    a2, ex, s1 = L.summary_A2(2), L.fig2(2, "exact"), L.summary1(2)
    assert r"\tag*{(A2-6)\footnotemark}" in a2
    assert r"\footnotetext{Printed: = theta\_dot - sum" in a2
    assert "(erratum A2-6-second-line)" in a2
    assert r"m\_n l\_n/(n l\_g)" in ex and r"(erratum fig2-S\_theta-n)" in ex
    assert r"\tag*{(1-1)\footnotemark}" in s1
    assert "(erratum eq1-1-sign-and-labels)" in s1
    assert "(erratum A1-10-rho)" in L.summary_A1(2)
    assert "(erratum approx-forms)" in L.fig2(2, "approx")


def test_footnote_marks_match_texts_and_cover_errata():
    doc = L.latex_document(3)
    for frag in (L.summary_A1(3), L.summary_A2(3), L.fig2(3, "exact"),
                 L.fig2(3, "approx"), L.summary1(3)):
        ids = re.findall(r"\(erratum ([^()]*)\)\.\}", frag)
        assert len(ids) == len(set(ids)), "one footnote per erratum per fragment"
        assert frag.count(r"\footnotemark") == frag.count(r"\footnotetext")
    keys = {k for e in L.emitted(3) for k in e.keys}
    for rec in load_errata():
        if rec.keys and any(rec.covers(k) for k in keys):
            assert f"(erratum {L.escape_text(rec.id)})" in doc, rec.id
    for rec_id in L.TEXT_ERRATA_ITEMS:  # the mapping names real records
        assert rec_id in {r.id for r in load_errata()}


def test_escape_text():
    assert L.escape_text(r"a_b^c & 50% #1 {x} \ ~ $ <>") == (
        r"a\_b\textasciicircum{}c \& 50\% \#1 \{x\} \textbackslash{} "
        r"\textasciitilde{} \$ \textless{}\textgreater{}")


# the same text, escaped for the PDF of a vehicle with any name
_NAMES = ["Фобос", "🚀 rocket", "a\x07b"]


def _controls(text: str) -> list[str]:
    return [c for c in text if c != "\n" and (ord(c) < 32 or 127 <= ord(c) < 160
                                             or c in "\u202e\u2066")]


def test_escape_text_of_names_is_ascii_without_control_characters():
    assert L.escape_text("Фобос") == "Fobos"
    assert L.escape_text("🚀 rocket") == "[U+1F680] rocket"
    assert L.escape_text("a\x07b") == r"a\textbackslash{}x07b"
    assert L.escape_text("line\none\ttab") == "line one tab"
    assert L.escape_text("Élan Straße, Łódź") == (
        r"\'{E}lan Stra\ss{}e, \L{}\'{o}d\'{z}")
    assert L.escape_text("e\u0301") == r"\'{e}"  # decomposed: the same letter
    assert L.escape_text("Δv ± 5°") == r"$\Delta$v $\pm$ 5$^\circ$"
    assert L.escape_text("Фобос", keep=frozenset("Фобс")) == "Фобос"
    assert L.lossy_chars("Фобос") == frozenset("Фобс")
    assert L.lossy_chars("🚀 rocket") == {"🚀"}
    assert L.lossy_chars("a\x07b") == L.lossy_chars("Élan Δv ±") == frozenset()
    every = [*map(chr, range(0x3000)), "🚀", "❤️", "\U0001f468\u200d\U0001f680"]
    for c in every:  # ASCII, no control character, no "?" standing in for one
        out = L.escape_text(c)
        assert out.isascii() and not _controls(out), repr(c)
        assert "?" not in out or "?" in unicodedata.normalize("NFKC", c), repr(c)


def test_printable_shows_control_characters():
    assert L.printable("plain Фобос 🚀") == "plain Фобос 🚀"
    assert L.printable("a\x07b\x1b[31m\u202ec\nd\te") == (
        r"a\x07b\x1b[31m\u202ec d e")
    assert not _controls(L.printable("".join(map(chr, range(0x2100)))))


def test_first_tex_error_takes_the_bang_line_and_its_context():
    log = ("(./report.tex\n! LaTeX Error: Unicode character Ф (U+0424)\n"
           "               not set up for use with LaTeX.\n\nSee the LaTeX "
           "manual or LaTeX Companion for explanation.\nType  H <return>  for "
           "immediate help.\n ...\n\nl.6 \\section*{booster-sym report: Фобос}\n"
           "\n! ==> Fatal error occurred, no output PDF file produced!\n")
    assert L.first_tex_error(log) == (
        "! LaTeX Error: Unicode character Ф (U+0424) not set up for use with "
        "LaTeX.", r"l.6 \section*{booster-sym report: Фобос}")
    wrapped = "! Font \\TU/lmr/m/n/10=[lmroman10-regular]:+tlig; at 10pt " \
              "not loadable: metric da\nta not found or bad.\n<to be read " \
              "again>\nl.112 ...\n"
    assert L.first_tex_error(wrapped)[0].endswith("metric data not found or bad.")
    assert L.first_tex_error("no error here\nlast line\n") == ("last line", "")


def test_text_plan_without_lualatex_spells_in_ascii(monkeypatch):
    from booster_sym.output.latex import pdf as latex_pdf

    assert L.text_plan(["plain", "Élan Δv"]) == L.TextPlan()
    real = latex_pdf.shutil.which
    monkeypatch.setattr(latex_pdf.shutil, "which",
                        lambda name: None if name == "lualatex" else real(name))
    plan = L.text_plan(_NAMES)
    assert plan.engines == L.ENGINES and plan.preamble == () and not plan.keep
    assert plan.lossy == frozenset("Фобс🚀")
    assert plan.escape("Фобос") == "Fobos"
    assert L.text_plan(_NAMES, unicode_engine=False) == plan


def test_text_plan_keeps_what_lualatex_sets(monkeypatch):
    from booster_sym.output.latex import pdf as latex_pdf

    pre = (r"\usepackage{fontspec}",)
    monkeypatch.setattr(latex_pdf.shutil, "which", lambda name: "/bin/" + name)
    monkeypatch.setattr(latex_pdf, "_lualatex_sets",
                        lambda chars, exe, timeout: (pre, frozenset("Фобс")))
    plan = L.text_plan(_NAMES)
    assert plan == L.TextPlan(("lualatex",), pre, frozenset("Фобс"),
                              frozenset("🚀"))
    assert plan.escape("🚀 Фобос\x07") == r"[U+1F680] Фобос\textbackslash{}x07"


def test_fallback_fonts_cover_the_characters(monkeypatch):
    import subprocess

    from booster_sym.output.latex import pdf as latex_pdf

    listing = ("/f/Serif.ttf|S Serif|20-7e 410-44f\n"
               "/f/SerifBold.ttf|S Serif|20-7e 400-4ff\n"
               "/f/Sans.ttf|S Sans|20-7e 400-4ff 3b1-3c9\n"
               "/f/ColorEmoji.ttf|Color Emoji|1f680\n"
               "/f/bitmap.pcf.gz|Fixed|20-7e 1f680\n")
    monkeypatch.setattr(latex_pdf.shutil, "which", lambda name: "/bin/" + name)
    monkeypatch.setattr(latex_pdf.subprocess, "run", lambda *a, **k:
                        subprocess.CompletedProcess(a, 0, listing, ""))
    assert latex_pdf._fonts_for(set("Фобос")) == ["/f/Serif.ttf"]
    assert latex_pdf._fonts_for(set("Фαѣ")) == ["/f/Sans.ttf"]
    assert latex_pdf._fonts_for(set("🚀")) == []


@pytest.mark.skipif(not (shutil.which("pdflatex") or shutil.which("lualatex")),
                    reason="no TeX engine on PATH")
def test_escaped_names_compile(tmp_path):
    """Every escape compiles, with the engine and preamble of its plan."""
    from booster_sym.output.latex.layout import _GREEK, _LETTERS, _TRANSLIT

    text = (" ".join(_NAMES) + " " + "".join(_LETTERS) + "".join(_GREEK)
            + "".join(_TRANSLIT) + "".join(map(chr, range(0xc0, 0x180)))
            + "".join(map(chr, range(0x400, 0x460))) + " ǖ ǻ ệ ﬁ Ａ \u2009x")
    plan = L.text_plan([text])
    body = plan.escape(text)
    assert not _controls(body)
    tex = tmp_path / "names.tex"
    tex.write_text("\n".join([r"\documentclass{article}", *plan.preamble,
                              r"\begin{document}", r"\tracinglostchars=2",
                              body, r"\section*{" + body + "}",
                              r"\end{document}", ""]), "utf-8")
    pdf = L.compile_pdf(tex, engines=plan.engines)
    assert pdf is not None and pdf.read_bytes().startswith(b"%PDF")
    log = tex.with_suffix(".log").read_text("utf-8", errors="replace")
    assert "Missing character" not in log


def test_equation_latex_and_fragments():
    eq = equation_summary_A1(1)["A1-3"]
    text = L.equation_latex(eq)
    assert text.startswith("\\begin{align}") and r"\tag{A1-3}" in text
    assert r"\tag{X}" in L.equation_latex(eq, "X")
    assert L.fig2(1, "approx").count(r"\approx") >= 4
    with pytest.raises(ValueError):
        L.fig2(1, "rough")


def test_document_structure():
    doc = L.latex_document(2)
    assert doc.startswith(r"\documentclass")
    for pkg in ("amsmath", "amssymb", "geometry"):
        assert pkg in doc
    assert r"\title{booster-sym: equation summaries for 2 bending modes}" in doc
    sections = re.findall(r"\\section\{([^}]*)\}", doc)
    assert sections == ["Equation Summary A-1", "Equation Summary A-2",
                        "Fig. 2, exact forms", "Fig. 2, approximate forms",
                        "Equation Summary 1",
                        "Equation Summary B-1 (Appendix B: compensation in the "
                        "gyro paths)"]
    assert doc.count(r"\begin{") == doc.count(r"\end{")
    assert doc.rstrip().endswith(r"\end{document}")
    L.latex_document(0)  # a rigid booster works too


# --------------------------------------------------------------------------
# files and PDF


def test_write_latex_is_atomic(tmp_path):
    path = L.write_latex(1, tmp_path / "out")
    assert path == tmp_path / "out" / "booster_sym_n1.tex"
    assert path.read_text("utf-8") == L.latex_document(1)
    path.write_text("old")
    assert L.write_latex(1, tmp_path / "out") == path
    assert path.read_text("utf-8") == L.latex_document(1)
    assert [p.name for p in path.parent.iterdir()] == [path.name]


def test_compile_pdf_without_engine(tmp_path, monkeypatch):
    from booster_sym.output.latex import pdf as latex_pdf

    monkeypatch.setattr(latex_pdf.shutil, "which", lambda name: None)
    assert L.compile_pdf(tmp_path / "x.tex") is None


# --------------------------------------------------------------------------
# the package layout


_PUBLIC = {
    "typeset": ("symbol_names", "tex"),
    "layout": ("BUDGET", "strip_layout", "escape_text", "printable", "lossy_chars"),
    "items": ("Emitted", "errata_for", "footnote_text", "TEXT_ERRATA_ITEMS"),
    "summaries": ("equation_latex", "summary_A1", "summary_A2", "fig2",
                  "summary1", "compensation_functions", "emitted"),
    "document": ("latex_document", "write_latex"),
    "pdf": ("ENGINES", "compile_pdf", "first_tex_error", "TexError", "TextPlan",
            "text_plan"),
}


def test_public_names_are_reexported():
    """Every public name of booster_sym.output.latex is its module's object."""
    import importlib

    for module, names in _PUBLIC.items():
        mod = importlib.import_module(f"booster_sym.output.latex.{module}")
        for name in names:
            assert getattr(L, name) is getattr(mod, name), (module, name)
    assert set(L.__all__) <= {n for names in _PUBLIC.values() for n in names}
    assert set(L.__all__) <= set(dir(L))
    with pytest.raises(AttributeError):
        L.no_such_name  # noqa: B018


def test_pdf_and_text_escapes_need_no_sympy():
    """compile_pdf and escape_text (the report's imports) load without sympy."""
    import subprocess
    import sys

    code = ("import sys\n"
            "from booster_sym.output.latex import compile_pdf, escape_text\n"
            "from booster_sym.output.latex import strip_layout\n"
            "from booster_sym.output.latex import printable, text_plan\n"
            "assert 'sympy' not in sys.modules, 'sympy imported'\n"
            "assert escape_text('a_b') == 'a\\\\_b'\n")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True,
                         text=True)
    assert res.returncode == 0, res.stderr


_NO_PDFLATEX = "pdflatex not on PATH (Debian: texlive-latex-base, " \
               "texlive-latex-recommended)"


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason=_NO_PDFLATEX)
def test_document_compiles(tmp_path):
    pdf = L.compile_pdf(L.write_latex(2, tmp_path))
    assert pdf is not None and pdf.read_bytes().startswith(b"%PDF")
    log = pdf.with_suffix(".log").read_text("utf-8", errors="replace")
    assert "Output written" in log


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason=_NO_PDFLATEX)
def test_compile_failure_reports_log(tmp_path):
    bad = tmp_path / "bad.tex"
    bad.write_text("\\documentclass{article}\\begin{document}\\nosuchmacro"
                   "\\end{document}\n")
    with pytest.raises(RuntimeError, match="Undefined control sequence") as info:
        L.compile_pdf(bad)
    err = info.value
    assert isinstance(err, L.TexError) and err.returncode == 1
    assert str(err) == (
        "pdflatex failed (exit 1): ! Undefined control sequence. at "
        r"l.1 \documentclass{article}\begin{document}\nosuchmacro"
        f" (log: {tmp_path / 'bad.log'})")
    assert err.log == tmp_path / "bad.log" and err.log.exists()


def test_compile_failure_without_log(tmp_path, monkeypatch):
    """No log (the engine died early): the last line of its output."""
    import subprocess

    from booster_sym.output.latex import pdf as latex_pdf

    monkeypatch.setattr(latex_pdf.shutil, "which", lambda name: "/bin/" + name)
    monkeypatch.setattr(latex_pdf.subprocess, "run", lambda *a, **k:
                        subprocess.CompletedProcess(a, 3, "", "fatal: no fmt\n"))
    with pytest.raises(L.TexError) as info:
        L.compile_pdf(tmp_path / "x.tex")
    assert str(info.value) == "pdflatex failed (exit 3): fatal: no fmt"


# --------------------------------------------------------------------------
# many modes: Summary 1 in product notation, every row within the page


WIDE = 5
"""Modes at which the explicit mode factors of Summary 1 no longer fit a row."""


def _summary1_rows(n: int) -> list[str]:
    """Every printed row of Summary 1 (rows of its ``align`` items), tag removed."""
    rows = []
    for e in L.emitted(n) if n <= WIDE else _summary1_items(n):
        if e.section != "1":
            continue
        for row in e.row.split("\\\\"):
            rows.append(L.strip_layout(row.split(r"\tag")[0]))
    return rows


@cache
def _summary1_items(n: int) -> list[L.Emitted]:
    from booster_sym.output.latex.items import _items
    from booster_sym.output.latex.summaries import _blocks_summary1

    return _items(_blocks_summary1(n))


def test_products_round_trip():
    r"""Where Summary 1 writes ``\prod_{k=1}^{j} D_k(p)``, the item resolved is
    still the engine's expression, exactly (rational evaluation)."""
    items = [e for e in L.emitted(WIDE) if e.section == "1"]
    engine = engine_items(WIDE)
    prods = {e.label for e in items if r"\prod_{k=1}^{" in e.tex}
    assert {f"1-7b_{WIDE}", f"1-7_{WIDE}", f"1-7_{WIDE - 1}"} <= prods, prods
    for e in items:
        for g, w in zip(_sides(e.resolved()), _sides(engine[e.label]), strict=True):
            assert _values_equal(g, w), f"{e.label}: {g} != {w}"
        if e.label in prods:
            assert not re.search(r"(?<![A-Za-z\\])i(?![A-Za-z])", e.tex), e.label
            assert any(isinstance(s, sp.Product) for s in e.definitions), e.label


def test_mode_product_stand_in():
    from booster_sym.output.latex.summaries import mode_product
    from booster_sym.symbolic.successive import mode_denominator

    prod, value = mode_product([1, 2, 3], 3)
    assert L.tex(prod, 3) == r"\prod_{k=1}^{3} D_{k}{\left(p \right)}"
    assert value == sp.Mul(*(mode_denominator(i, 3) for i in (1, 2, 3)))
    with pytest.raises(ValueError):
        mode_product([2, 3], 3)


def test_small_summaries_keep_the_explicit_factors():
    """Up to two modes nothing changes: every factor of 1-3 and 1-7 explicit."""
    assert r"\prod" not in L.summary1(2)
    assert r"\prod_{k=1}^{3}" in L.summary1(3)   # 1-7, j = 3, in one row


LATEX_MAX_MODES = 60
"""The largest ``booster-sym latex --modes`` (booster_sym._base.levels.MAX_MODES)."""


def test_latex_mode_limit_is_the_one_tested_here():
    from booster_sym._base.levels import MAX_MODES

    assert MAX_MODES == LATEX_MAX_MODES


@pytest.mark.slow
def test_summary1_rows_fit_at_the_mode_limit():
    r"""No row of Summary 1 at ``--modes 60`` is wider than :data:`BUDGET`
    (the estimated width of a text line, checked against pdflatex by
    :func:`test_summary1_pdf_has_no_overfull_line_at_the_mode_limit`), and
    the widest row does not grow with the number of modes: the mode factors
    are ``\prod_{k=1}^{j} D_k(p)``, Eq. 1-1 is broken between its paths."""
    from booster_sym.output.latex.layout import _width

    widths = [_width(r) for r in _summary1_rows(LATEX_MAX_MODES)]
    assert max(widths) <= L.BUDGET
    at_ten = max(_width(r) for r in _summary1_rows(10))
    assert max(widths) <= at_ten + 2.0


def _overfull(log: str) -> list[str]:
    return [line for line in log.splitlines() if line.startswith("Overfull \\hbox")]


@pytest.mark.skipif(shutil.which("pdflatex") is None, reason=_NO_PDFLATEX)
def test_document_has_no_overfull_line_above_four_modes(tmp_path):
    """The whole document at 5 modes (where Eq. 1-7 overflowed before)."""
    tex = tmp_path / "n5.tex"
    tex.write_text(L.latex_document(WIDE), "utf-8")
    pdf = L.compile_pdf(tex)
    assert pdf is not None
    assert _overfull(pdf.with_suffix(".log").read_text("utf-8", "replace")) == []


@pytest.mark.slow
@pytest.mark.skipif(shutil.which("pdflatex") is None, reason=_NO_PDFLATEX)
def test_summary1_pdf_has_no_overfull_line_at_the_mode_limit(tmp_path):
    """Equation Summary 1 at ``--modes 60``, typeset by pdflatex: no line
    wider than the text (``Overfull \\hbox`` in the log)."""
    tex = tmp_path / "n60.tex"
    tex.write_text(L.latex_document(LATEX_MAX_MODES, sections=("1",)), "utf-8")
    pdf = L.compile_pdf(tex)
    assert pdf is not None
    log = pdf.with_suffix(".log").read_text("utf-8", "replace")
    assert "Output written" in log
    assert _overfull(log) == []


def test_document_sections():
    doc = L.latex_document(1, sections=("1",))
    assert re.findall(r"\\section\{([^}]*)\}", doc) == ["Equation Summary 1"]
    with pytest.raises(ValueError, match="unknown sections"):
        L.latex_document(1, sections=("A-3",))
