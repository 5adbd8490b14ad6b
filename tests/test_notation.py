"""How the book writes what the paper names: its sections, its equations' terms, its roots.

- A section number is the paper's: the book has chapters, not numbered sections, so "Sec. 3" in a
  legend or a table reads as the book's unless it says "paper".
- A polynomial is printed the highest power first, as the paper and the textbooks write it
  (m λ² + c λ + k = 0), not in sympy's order (c λ + k + λ² m); so is every displayed result
  (ω_d = √(4km − c²)/(2m), not √(−c² + 4km)/2m; c_c = 2√(km), not 2√k√m; the quarter car's
  transfer functions in falling powers of s), and each equals the result derived here on its own.
- λ₁ and λ₂ are numbered as the paper numbers them (eq. 8 and its roots at 30 kg): λ₁ takes the +
  sign, the slow root when both are real and the one with the positive imaginary part when they
  are complex, in the package, the derivation, the errata, the claims and the glued tables.
"""

import json
import pathlib
import re

import numpy as np
import pytest
import sympy as sp

from suspension import claims as claims_module
from suspension import inputs, model, paper, quantities
from suspension.chapters import errata, free_response

ROOT = pathlib.Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("*.ipynb"))
SOURCES = sorted((ROOT / "suspension").rglob("*.py"))

#: A section number that does not say it is the paper's.
BARE_SECTION = re.compile(r"(?<!paper, )(?<!paper's )(?<!paper, abstract, )(?<!paper, abstract and )\bSec\. ?\d")


def _stored_text(path):
    """A notebook's sources and the text of its stored outputs, figures (SVG) included."""
    cells = json.loads(path.read_text())["cells"]
    parts = ["".join(c["source"]) for c in cells]
    for cell in cells:
        for output in cell.get("outputs", []):
            parts.append("".join(output.get("text", "")))
            for value in output.get("data", {}).values():
                parts.append(value if isinstance(value, str) else "".join(value) if isinstance(value, list) else "")
    return "\n".join(parts)


def test_the_bare_section_pattern_tells_the_papers_section_from_a_bare_one():
    bare = ["40 kg (critical, Sec. 3)", "the roots (Sec. 3)", "Abstract, Sec. 3, Sec. 4"]
    said = ["(paper, Sec. 3, Fig. 2)", "critical, paper's Sec. 3", "paper, abstract and Sec. 3", "paper, Sec. 1 and 3"]
    assert all(BARE_SECTION.search(text) for text in bare)
    assert not any(BARE_SECTION.search(text) for text in said)


@pytest.mark.parametrize("path", SOURCES + NOTEBOOKS, ids=lambda p: str(p.relative_to(ROOT)))
def test_a_section_number_says_it_is_the_papers(path):
    """Issue 23: figure legends said "40 kg (critical, Sec. 3)", the claims table "(Sec. 3)"."""
    text = _stored_text(path) if path.suffix == ".ipynb" else path.read_text()
    found = [text[max(0, m.start() - 40) : m.end() + 10] for m in BARE_SECTION.finditer(text)]
    assert found == []


def test_every_claim_says_where_in_the_paper_it_is():
    wheres = [claim.where for claim in claims_module.claims()]
    assert wheres and all(w.startswith("paper, ") for w in wheres), wheres


# --- the order of the terms ---------------------------------------------------------------------

lam = sp.Symbol("lambda")
m, c, k = sp.symbols("m c k", positive=True)


@pytest.mark.parametrize(
    ("expr", "gens", "printed"),
    [
        (c * lam + k + m * lam**2, (lam,), r"m \lambda^{2} + c \lambda + k"),
        (k + lam**3 - 2 * lam, (lam,), r"\lambda^{3} - 2 \lambda + k"),
        (lam**2 + 1, (lam,), r"\lambda^{2} + 1"),
    ],
)
def test_a_polynomial_is_printed_the_highest_power_first_and_equals_itself(expr, gens, printed):
    ordered = errata.highest_first(expr, *gens)
    assert sp.simplify(ordered - expr) == 0
    assert sp.latex(ordered, order="none") == printed
    assert errata.equation(expr, *gens).latex == printed + " = 0"


def _latex_outputs(name):
    cells = json.loads((ROOT / "notebooks" / f"{name}.ipynb").read_text())["cells"]
    return [
        "".join(o["data"]["text/latex"])
        for cell in cells
        for o in cell.get("outputs", [])
        if "text/latex" in o.get("data", {})
    ]


def test_the_equations_of_motion_and_the_characteristic_equation_read_the_highest_power_first():
    """Issue 23: the derivation printed "c λ + k + λ² m = 0" and "c ẋ + k x + m ẍ = 0"."""
    derivation = _latex_outputs("derivation")
    assert r"$\displaystyle m \ddot{x} + c \dot{x} + k x = 0$" in derivation
    assert r"$\displaystyle m \lambda^{2} + c \lambda + k = 0$" in derivation
    ode = r"m \frac{d^{2}}{d t^{2}} x{\left(t \right)} + c \frac{d}{d t} x{\left(t \right)} + k x{\left(t \right)} = 0"
    assert rf"$\displaystyle {ode}$" in _latex_outputs("errata")


# --- sympy's results as a textbook writes them -------------------------------------------------

#: How sympy orders what it prints, which no displayed result of the book may show: a root whose
#: radicand starts with a minus (√(−c² + 4km)), a product of roots (2√k√m), a quotient of roots.
_ROOT = r"\\sqrt\{(?:[^{}]|\{[^{}]*\})*\}"  # a square root, subscripts in its radicand
SYMPY_ORDER = re.compile(rf"\\sqrt\{{- |{_ROOT} \\sqrt\{{|\\frac\{{{_ROOT}\}}\{{\\sqrt\{{")

_Q = {name: sp.Symbol(name, positive=True) for name in "m c k zeta Omega m_s m_u k_s c_s k_t".split()}
_Q |= {name: sp.Symbol(name) for name in "s X_s X_u Y P M D H".split()}
_Q["F_sus"] = sp.Symbol(r"F_\mathrm{sus}")  # the suspension force's transform


def written(form):
    """A formula as the book must print it, from Python's notation, its order kept (evaluate=False)."""
    return sp.parse_expr(form, local_dict=_Q, evaluate=False)


def _quarter_car():
    """The quarter car's transfer functions, solved here from Newton's laws in the Laplace domain."""
    q = _Q
    s, X_s, X_u, Y, F_sus = q["s"], q["X_s"], q["X_u"], q["Y"], q["F_sus"]
    laws = [
        sp.Eq(q["m_s"] * s**2 * X_s, -F_sus),
        sp.Eq(q["m_u"] * s**2 * X_u, F_sus - q["k_t"] * (X_u - Y)),
        sp.Eq(F_sus, (q["c_s"] * s + q["k_s"]) * (X_s - X_u)),
    ]
    (solved,) = sp.solve(laws, [X_s, X_u, F_sus], dict=True)
    return laws, sp.together(solved[X_s] / Y), sp.together(solved[X_u] / Y)


def _independent():
    """Each displayed result (notebook, left-hand side, how it must read) and its value, derived here."""
    q = _Q
    m, c, k, s = q["m"], q["c"], q["k"], q["s"]
    laws, H_s, H_u = _quarter_car()
    short = {q["P"]: q["c_s"] * s + q["k_s"], q["M"]: q["m_s"] + q["m_u"]}
    D = sp.denom(H_s)
    one_mass = sp.solve(sp.Eq(q["m_s"] * s**2 * q["X_s"], (q["c_s"] * s + q["k_s"]) * (q["Y"] - q["X_s"])), q["X_s"])
    return [
        # underdamped roots -c/2m +- i omega_d, their product k/m = (c/2m)^2 + omega_d^2
        ("derivation", r"\omega_{d}", "sqrt(4*k*m - c**2)/(2*m)", sp.sqrt(k / m - (c / (2 * m)) ** 2)),
        ("errata", r"\omega_{d}", "sqrt(4*k*m - c**2)/(2*m)", sp.sqrt(k / m - (c / (2 * m)) ** 2)),
        ("derivation", "c_{c}", "2*sqrt(k*m)", sp.sqrt(4 * k * m)),  # c^2 = 4km
        ("derivation", r"\zeta", "c/(2*sqrt(k*m))", c / sp.sqrt(4 * k * m)),
        # the least of (k - m W^2)^2 + (c W)^2 over W^2
        ("errata", r"\Omega", "sqrt(4*k*m - 2*c**2)/(2*m)", sp.sqrt(k / m - c**2 / (2 * m**2))),
        *(("quarter_car", law.lhs, form, law.rhs) for law, form in zip(laws, _LAPLACE_RIGHT, strict=True)),
        ("quarter_car", "H_{s}", ("k_t*P/D", {q["D"]: D}, short), H_s),
        ("quarter_car", "H_{u}", ("k_t*(m_s*s**2 + P)/D", {q["D"]: D}, short), H_u),
        ("quarter_car", "D", ("m_s*m_u*s**4 + M*P*s**2 + k_t*(m_s*s**2 + P)", {}, short), D),
        ("quarter_car", "H", "(c_s*s + k_s)/(m_s*s**2 + c_s*s + k_s)", one_mass[0] / q["Y"]),
        # the wheel between a still body and a still road, undamped: m_u w^2 = k_s + k_t
        ("quarter_car", r"\omega_{hop}", "sqrt((k_s + k_t)/m_u)", sp.sqrt((q["k_s"] + q["k_t"]) / q["m_u"])),
        (
            "quarter_car",
            r"\lim_{m_{s} \to \infty}\left(\frac{D}{m_{s}}\right)",
            "s**2*(m_u*s**2 + k_s + k_t)",
            sp.limit(D.subs(q["c_s"], 0) / q["m_s"], q["m_s"], sp.oo),
        ),
    ]


#: The right-hand sides of the quarter car's laws in the Laplace domain, as they must read.
_LAPLACE_RIGHT = ["-F_sus", "F_sus - k_t*(X_u - Y)", "(c_s*s + k_s)*(X_s - X_u)"]
_LAPLACE_LEFT = {"m_s*s**2*X_s", "m_u*s**2*X_u", "F_sus"}


def _cases():
    for notebook, lhs, form, value in _independent():
        if not isinstance(lhs, str):  # a law of the quarter car: its left side as it must read too
            (lhs_form,) = [f for f in _LAPLACE_LEFT if sp.simplify(written(f) - lhs) == 0]
            value, lhs = sp.Eq(lhs, value), written(lhs_form)
        yield pytest.param(notebook, lhs, form, value, id=f"{notebook}: {lhs_form if value.is_Relational else lhs}")


@pytest.mark.parametrize(("notebook", "lhs", "form", "value"), list(_cases()))
def test_a_displayed_result_reads_as_a_textbook_writes_it_and_equals_the_result_derived_here(
    notebook, lhs, form, value
):
    """Issue 23: sympy's own order was left in ω_d = √(−c² + 4km)/2m, Ω, c_c = 2√k√m, the quarter car."""
    form, subs, short = (form, {}, {}) if isinstance(form, str) else form
    shown = written(form)
    expanded = shown.subs(subs).subs(short) if subs or short else shown
    if isinstance(value, sp.Equality):  # a law: both sides
        lhs_text = sp.latex(lhs, order="none")
        assert sp.simplify((lhs - expanded) - (value.lhs - value.rhs)) == 0
    else:
        lhs_text = lhs
        assert sp.simplify(expanded - value) == 0
    printed = f"$\\displaystyle {lhs_text} = {sp.latex(shown, order='none')}$"
    assert printed in _latex_outputs(notebook), printed


#: The notebooks that display sympy's results.
SYMBOLIC = [p.stem for p in NOTEBOOKS if '"text/latex"' in p.read_text()]


@pytest.mark.parametrize("name", SYMBOLIC)
def test_no_displayed_result_keeps_sympys_order_of_roots(name):
    assert {"derivation", "errata", "quarter_car"} <= set(SYMBOLIC)
    found = [text for text in _latex_outputs(name) if SYMPY_ORDER.search(text)]
    assert found == []


def test_the_sympy_order_pattern_finds_what_sympy_prints():
    c_c = sp.solve(sp.discriminant(_Q["m"] * lam**2 + _Q["c"] * lam + _Q["k"], lam), _Q["c"])[-1]
    omega_d = sp.sqrt(4 * _Q["k"] * _Q["m"] - _Q["c"] ** 2) / (2 * _Q["m"])
    hop = sp.sqrt(_Q["k_s"] + _Q["k_t"]) / sp.sqrt(_Q["m_u"])
    assert all(SYMPY_ORDER.search(sp.latex(e)) for e in (c_c, omega_d, hop))  # as sympy prints them
    assert not any(SYMPY_ORDER.search(sp.latex(errata.textbook(e, _Q["m"]), order="none")) for e in (c_c, omega_d, hop))


@pytest.mark.parametrize(
    ("expr", "gens", "kw", "printed"),
    [
        (sp.sqrt(-(c**2) + 4 * k * m) / (2 * m), (m,), {}, r"\frac{\sqrt{4 k m - c^{2}}}{2 m}"),
        (2 * sp.sqrt(k) * sp.sqrt(m), (), {}, r"2 \sqrt{k m}"),
        (c / (2 * sp.sqrt(k) * sp.sqrt(m)), (), {}, r"\frac{c}{2 \sqrt{k m}}"),
        (sp.sqrt(k + c) / sp.sqrt(m), (), {}, r"\sqrt{\frac{c + k}{m}}"),
        (k + c * lam + m * lam**2, (lam,), {}, r"m \lambda^{2} + c \lambda + k"),
        (_Q["X_s"] * m * lam**2, (lam,), {"unknowns": [_Q["X_s"]]}, r"m \lambda^{2} X_{s}"),
        (
            (_Q["X_s"] - _Q["Y"]) * (c * lam + k),
            (lam,),
            {"unknowns": [_Q["X_s"]]},
            r"\left(c \lambda + k\right) \left(X_{s} - Y\right)",
        ),
        (_Q["P"] * k / _Q["D"], (lam,), {"shorthands": {_Q["P"]: c * lam + k}}, r"\frac{k P}{D}"),
        (_Q["M"] * _Q["P"] * lam**2, (lam,), {"shorthands": {_Q["P"]: c * lam + k}}, r"M P \lambda^{2}"),
        (  # as the paper writes a solution: the exponential first, the cosine before the sine
            sp.exp(-_Q["s"] * lam) * (m * sp.sin(lam) + k * sp.cos(lam)),
            (lam,),
            {},
            r"e^{- s \lambda} \left(k \cos{\left(\lambda \right)} + m \sin{\left(\lambda \right)}\right)",
        ),
    ],
)
def test_textbook_order_equals_the_expression_and_prints_as_a_textbook(expr, gens, kw, printed):
    ordered = errata.textbook(expr, *gens, **kw)
    assert sp.simplify(ordered - expr) == 0
    assert sp.latex(ordered, order="none") == printed
    assert errata.shown(sp.Eq(sp.Symbol("y"), expr), *gens, **kw).latex == "y = " + printed


def test_the_errata_write_each_solutions_numbers_to_one_precision_each():
    """Issue 23: e^{-7.0t}, and 2.119 beside 3.5071 (five digits, a zero dropped) in the solutions.

    A rate or a frequency is written as the roots are (root_paper, to 0.001 1/s), a constant as
    the constants (to 0.01 mm), an exact number as it is; each is the paper's root at that mass.
    """
    stored = "\n".join(_latex_outputs("errata"))
    exponents = re.findall(r"e\^\{- ([\d.]+) t\}", stored)
    assert exponents and not [e for e in exponents if e.endswith(".0")], exponents
    for mass in (30, 50, 640):
        for root in errata.roots(mass):
            for part in (abs(float(sp.re(root))), abs(float(sp.im(root)))):
                if part:
                    assert f"{errata.written(part, 'root_paper')} t" in stored.replace(r" t \right)", " t"), (
                        mass,
                        part,
                    )
    assert re.search(r"e\^\{- 7 t\}", stored) and r"\cos{\left(2.119 t \right)}" in stored


# --- one symbol, one quantity -------------------------------------------------------------------

#: The symbols that two quantities of the book could claim, each with the one it stands for and
#: the pages that use that quantity: no other page writes it. The paper's own F_s and omega are
#: quoted as the paper's, in its equations (the introduction) and in the errata. A subscript o
#: is none of them: beside x_0 it reads as a zero.
ONE_MEANING = {
    "s": ("the Laplace variable", {"quarter_car"}),
    "r": ("the frequency ratio omega/omega_n", {"forced_response"}),
    "T": ("the transmissibility |X/Y|", {"forced_response"}),
    r"\delta": ("the logarithmic decrement", {"plausibility"}),
    "y": ("the road's height", {"forced_response", "quarter_car", "ride_comfort"}),
    "H": ("the one-mass transfer function X/Y", {"quarter_car"}),
    "n": ("a road's spatial frequency", {"ride_comfort"}),
    "x_u": ("the wheel's displacement", {"quarter_car"}),
    "F_s": ("the paper's spring force, quoted", {"introduction", "errata"}),
    r"\omega": (
        "the road's angular frequency; the paper's omega, quoted",
        {"forced_response", "introduction", "errata"},
    ),
}

_GREEK = "alpha|beta|gamma|delta|epsilon|zeta|eta|theta|kappa|lambda|mu|nu|xi|pi|rho|sigma|tau|phi|chi|psi|omega"
_GREEK += "|Gamma|Delta|Theta|Lambda|Xi|Pi|Sigma|Phi|Psi|Omega"
_SUB = r"_(?:\{(?:[^{}]|\{[^{}]*\})*\}|\\(?:mathrm|text)\{[^{}]*\}|\\[A-Za-z]+|[A-Za-z0-9])"
#: In LaTeX: a word set upright with its subscript, or a command (both skipped), or a Greek or
#: a Latin letter with its subscript.
_TOKEN = re.compile(
    rf"\\(?:mathrm|text|operatorname|begin|end)\{{[^{{}}]*\}}(?:{_SUB})?"
    rf"|\\(?P<greek>{_GREEK})(?![A-Za-z])(?P<gsub>{_SUB})?"
    rf"|\\[A-Za-z]+|(?P<letter>[A-Za-z])(?P<sub>{_SUB})?"
)
#: The mathematics of Markdown: $$...$$, $...$ (over one line break at most) and math directives.
_MATHS = re.compile(r"\$\$(.+?)\$\$|\$((?:[^$\n]|\n(?!\n))+?)\$|```\{math\}\n(?::[^\n]*\n)*(.*?)```", re.S)


def symbols(maths):
    r"""The symbols of a LaTeX formula, each letter with its subscript (x_\mathrm{u} and x_u alike)."""
    for match in _TOKEN.finditer(maths):
        name = "\\" + match["greek"] if match["greek"] else match["letter"]
        if name:
            sub = match["gsub"] if match["greek"] else match["sub"]
            sub = (
                re.sub(r"\\(?:mathrm|text)\{([^{}]*)\}", r"\1", sub[1:]).replace("{", "").replace("}", "")
                if sub
                else ""
            )
            yield name + ("_" + sub if sub else "")


def _pages():
    """Each page's mathematics: its Markdown's formulas and, for a notebook, its typeset results."""
    pages = {}
    for path in NOTEBOOKS:
        cells = json.loads(path.read_text())["cells"]
        markdown = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
        pages[path.stem] = [m for g in _MATHS.findall(markdown) for m in g if m] + _latex_outputs(path.stem)
    for path in sorted((ROOT / "book").glob("*.md")):
        pages[path.stem] = [m for g in _MATHS.findall(path.read_text()) for m in g if m]
    return pages


def test_symbols_are_read_letter_by_letter_with_their_subscripts():
    found = list(
        symbols(r"x_\mathrm{o} = e^{- a t} \left(x_{0} \cosh{\left(s t \right)} + B_\mathrm{o}\right), kx, \omega_n")
    )
    assert found == ["x_o", "e", "a", "t", "x_0", "s", "t", "B_o", "k", "x", r"\omega_n"]
    assert list(symbols(r"\begin{aligned} \mathrm{MSDV}_z = a_{w,f}\,T^{1/2}")) == ["a_w,f", "T"]
    found = _MATHS.findall("rebound, $\\dot x >\n0$, and $$T = 1$$ and\n```{math}\n:label: x\ny = 2\n```")
    assert [m for g in found for m in g if m] == ["\\dot x >\n0", "T = 1", "y = 2\n"]


def test_one_symbol_stands_for_one_quantity_through_the_book():
    """Issue 23: x_0 beside x_o and B_o; s both the derivation's root offset and the Laplace variable.

    Also found: r the frequency ratio and the motion ratio, T the transmissibility, an exposure and
    a half period, delta the decrement and a static deflection, y the road and a spring's length,
    H a transfer function and an acceleration gain, n a count and a spatial frequency, x_u the
    underdamped solution and the wheel, F_s the paper's spring force and the quarter car's force.
    """
    pages = _pages()
    assert {"derivation", "quarter_car", "introduction", "ride_comfort"} <= set(pages)
    found = []
    for page, formulas in pages.items():
        used = {symbol for formula in formulas for symbol in symbols(formula)}
        for symbol in sorted(used):
            meaning, where = ONE_MEANING.get(symbol, (None, None))
            if where is not None and page not in where:
                found.append(f"{page}: {symbol}, which is {meaning} ({', '.join(sorted(where))})")
            if re.fullmatch(r".+_o", symbol):
                found.append(f"{page}: {symbol}, whose subscript o reads as a zero")
    assert found == []
    for symbol, (_, where) in ONE_MEANING.items():  # each quantity is written where it is said to be
        assert any(symbol in {s for f in pages[page] for s in symbols(f)} for page in where), symbol


def test_the_key_quantities_symbols_are_those_of_their_chapters():
    """The key-numbers page lists each quantity's symbol: the motion ratio was r, the exposure T."""
    found = [
        (q.key, symbol)
        for q in quantities.QUANTITIES.values()
        for symbol in symbols(q.symbol)
        if symbol in ONE_MEANING and q.chapter not in ONE_MEANING[symbol][1]
    ]
    assert found == []


# --- lambda_1 and lambda_2 --------------------------------------------------------------------


@pytest.mark.parametrize("mass", [5.0, 30.0, 39.0, 49.0, 50.0, 640.0])
def test_the_package_numbers_the_roots_as_the_paper(mass):
    l1, l2 = (complex(r) for r in model.characteristic_roots(mass, paper.C, paper.K))
    if model.regime(mass, paper.C, paper.K) == "overdamped":
        assert l1.imag == l2.imag == 0 and l1.real > l2.real  # lambda_1 the slow one
    else:
        assert l1.imag > 0 > l2.imag and l1 == l2.conjugate()
    # the + sign of eq. (8), (-c + sqrt(c^2 - 4mk)) / 2m, in mpmath
    d = sp.sqrt(sp.Integer(700) ** 2 - 4 * sp.Rational(mass) * 3065)
    plus = complex(sp.N((-700 + d) / (2 * sp.Rational(mass)), 30))
    assert abs(l1 - plus) <= 1e-12 * abs(plus)


def test_the_package_numbers_an_array_of_masses_as_the_paper():
    masses = np.array([30.0, 50.0, 640.0])
    l1, l2 = model.characteristic_roots(masses, paper.C, paper.K)
    assert l1[0].real > l2[0].real and np.all(l1[1:].imag > 0)


@pytest.mark.parametrize("mass", [30, 40, 50, 640])
def test_the_errata_number_the_roots_as_the_package(mass):
    exact = [complex(sp.N(r)) for r in errata.roots(mass)]
    ours = [complex(r) for r in model.characteristic_roots(float(mass), paper.C, paper.K)]
    assert np.allclose(exact, ours, rtol=1e-12)


def test_the_derivation_and_the_errata_print_lambda_1_with_the_plus_sign():
    derivation = _latex_outputs("derivation")
    assert r"$\displaystyle \lambda_{1} = \frac{- c + \sqrt{c^{2} - 4 k m}}{2 m}$" in derivation
    assert r"$\displaystyle \lambda_{1} = \omega_{n} \left(- \zeta + \sqrt{\zeta^{2} - 1}\right)$" in derivation
    assert r"$\displaystyle \lambda_{1} = -8.75 + 0.25 i$" in _latex_outputs("errata")


def test_the_claims_compare_the_roots_in_the_papers_order():
    """The row "the roots lambda_1, lambda_2 at 30 kg": the paper's -5.84, -17.49 against lambda_1, lambda_2."""
    (row,) = [claim for claim in claims_module.claims() if claim.key == "roots_30"]
    l1, l2 = model.characteristic_roots(30.0, paper.C, paper.K)
    assert row.reproduced == (float(l1.real), float(l2.real))
    assert row.values == ("-5.84", "-17.49") and row.verdict == "reproduced"
    (row,) = [claim for claim in claims_module.claims() if claim.key == "roots_50"]
    l1, _ = model.characteristic_roots(50.0, paper.C, paper.K)
    assert row.reproduced == (float(l1.real), float(l1.imag))


def test_the_glued_table_of_roots_shows_lambda_1_first():
    """The free-response table's cell of two real roots: lambda_1 (the slow root) above, lambda_2 below."""
    table = free_response.results(inputs.current({})).table.set_index("m (kg)")
    l1, l2 = model.characteristic_roots(30.0, paper.C, paper.K)
    main, detail = table.loc["30", "λ, paper's (1/s)"]
    assert float(main.replace("−", "-")) == pytest.approx(float(l1.real), abs=5e-4)
    assert float(detail.removeprefix("and ").replace("−", "-")) == pytest.approx(float(l2.real), abs=5e-4)
    stored = _stored_text(ROOT / "notebooks" / "claims.ipynb")
    assert re.search(r"−5\.84\d*, −17\.49\d*", stored), "the claims notebook's stored table: lambda_1 first"


# --- a number and its unit ----------------------------------------------------------------------

#: A number, a breakable space and a unit: where a line of the HTML or the PDF may split them.
UNITS = sorted({q.unit for q in quantities.QUANTITIES.values() if q.unit}, key=len, reverse=True)
SPLIT = re.compile(r"[\d∞] (?:" + "|".join(re.escape(u.split(" ")[0]) for u in UNITS) + r")(?![\w/])")


@pytest.mark.parametrize("key", sorted(quantities.QUANTITIES))
def test_a_quantity_is_written_with_no_breakable_space_between_its_number_and_its_unit(key):
    """Issue 23: "3065" at the end of a line and "N/m" at the start of the next."""
    quantity = quantities.QUANTITIES[key]
    for value in (-2.5, 1e-9, 0.0123, 1.5, 697.77, 3065.8, 1e7, float("inf")):
        written = quantity.text(value)
        assert " " not in written, (key, written)  # none in "697.8 N s/m", "1.2 × 10⁻⁷", "< 0.001"
        if quantity.unit:
            assert written.endswith(quantities.NBSP + quantity.unit.replace(" ", quantities.NBSP)), written
    written = quantity.interval(1.5, 697.77)
    assert written.count(" ") == 2 and " to " in written, written  # the line may break around "to" only


def test_the_split_pattern_finds_a_number_split_from_its_unit():
    assert SPLIT.search("k = 3065 N/m") and SPLIT.search("697.8 N s/m") and SPLIT.search("12 %")
    assert not SPLIT.search("k = 3065\xa0N/m") and not SPLIT.search("at 30 kilometres") and not SPLIT.search("2 more")


#: A number typed in a chapter's words, not a quantity: the confidence level of "95 % confidence interval".
TYPED = ("95 %",)


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: p.stem)
def test_no_pasted_number_is_split_from_its_unit(path):
    """Every number and phrase a notebook pastes for {glue:text}, as stored: number and unit held together."""
    cells = json.loads(path.read_text())["cells"]
    pasted = [
        "".join(output["data"]["application/papermill.record/text/plain"])
        for cell in cells
        for output in cell.get("outputs", [])
        if output.get("metadata", {}).get("scrapbook")
        and set(output["data"]) == {"application/papermill.record/text/plain"}  # text, not a table or figure
    ]
    assert pasted or path.stem in ("derivation", "environment", "quarter_car")
    split = [
        text[max(0, m.start() - 30) : m.end() + 10]
        for text in pasted
        for m in SPLIT.finditer(text)
        if not any(text[max(0, m.start() - 1) :].startswith(typed) for typed in TYPED)
    ]
    assert split == []


# --- the notation table -------------------------------------------------------------------------

#: The pages whose symbols the notation table lists: the paper-length version's and the
#: derivation's (a chapter beyond the paper defines its own where it uses them).
TABLE_PAGES = {
    "introduction",
    "method",
    "spring_test",
    "damper_test",
    "free_response",
    "claims",
    "errata",
    "conclusion",
    "index",
    "derivation",
}
#: Letters that are not quantities: Euler's e, the imaginary unit, the d of a derivative, pi.
NOT_QUANTITIES = {"e", "i", "d", r"\pi"}
#: Symbols that one chapter of them defines where it uses them, and uses alone.
DEFINED_WHERE_USED = {
    "g": {"introduction", "errata"},  # F_g = m g, the paper's, and the errata's "gravitational acceleration"
    r"\delta_st": {"errata"},
    r"\Omega": {"errata"},
    r"\Delta": {"derivation"},
    "x_under": {"derivation"},
    "x_crit": {"derivation"},
    "x_over": {"derivation"},
}


def _notation_table():
    """The symbols in the first column of the notation table (book/introduction.md)."""
    text = (ROOT / "book" / "introduction.md").read_text()
    table = text.split("```{table}", 1)[1].split("```", 1)[0]
    rows = [line.split("|")[1] for line in table.splitlines() if line.startswith("| $")]
    return {s for cell in rows for maths in re.findall(r"\$([^$]+)\$", cell) for s in symbols(maths)}


def _markdown_maths(page):
    path = ROOT / "notebooks" / f"{page}.ipynb"
    if path.exists():
        cells = json.loads(path.read_text())["cells"]
        text = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    else:
        text = (ROOT / "book" / f"{page}.md").read_text()
    return [m for g in _MATHS.findall(text) for m in g if m]


def test_the_notation_table_lists_every_symbol_of_the_paper_s_chapters():
    """Issue 23: beta, a and m_zeta were used but not in the table (so were F_0, R^2, m_c, A_1 ...)."""
    listed = _notation_table()
    assert {"m", "k", "c", r"\zeta", "a", r"\beta", "m_\\zeta"} <= listed
    found = sorted(
        f"{page}: {symbol}"
        for page in TABLE_PAGES
        for symbol in {s for f in _markdown_maths(page) for s in symbols(f)}
        if symbol not in listed and symbol not in NOT_QUANTITIES and page not in DEFINED_WHERE_USED.get(symbol, ())
    )
    assert found == []


def _unquoted_markdown():
    """Every page's Markdown, the paper's words in quotation marks ("...") left out."""
    pages = {}
    for path in NOTEBOOKS:
        cells = json.loads(path.read_text())["cells"]
        pages[path.stem] = "\n".join("".join(c["source"]) for c in cells if c["cell_type"] == "markdown")
    for path in sorted((ROOT / "book").glob("*.md")):
        pages[path.stem] = path.read_text()
    return {page: re.sub(r'"[^"\n]*(?:\n[^"\n]*)?"', "", text) for page, text in pages.items()}


@pytest.mark.parametrize(
    ("written", "why"),
    [
        (r"\\sqrt\{mk\}|√\(?mk", "c_c is 2 sqrt(km), the order of the displayed results, on every page"),
        (r"c/2m\b|-ct/2m", "the decay rate c/(2m) is a, defined once"),
        (r"\bR\^2\b", "R^2 says which line: R_k^2 (the spring's) or R_c^2 (a stroke's)"),
        (r"\bC_[12]\b|\bB_\\mathrm", "the constants of a general solution are A_1 and A_2"),
    ],
)
def test_one_name_for_one_quantity_outside_the_paper_s_quoted_words(written, why):
    """Issue 23: 2 sqrt(mk) beside 2 sqrt(km), c/2m beside a, R^2 for both lines, A_1 / C_1 / B."""
    found = [
        f"{page}: {text[max(0, m.start() - 30) : m.end() + 10]!r}"
        for page, text in _unquoted_markdown().items()
        for m in re.finditer(written, text)
    ]
    assert found == [], why


def test_the_damper_s_intercept_is_not_the_spring_s():
    """Issue 23: F_0 stood for the spring's intercept and for each stroke's."""
    damper = " ".join(_markdown_maths("damper_test"))
    assert "F_{0,d}" in damper and not re.search(r"F_0(?!,)", damper.replace("F_{0,d}", "")), damper
    assert quantities.QUANTITIES["c_intercept"].symbol == "F_{0,d}"
    assert quantities.QUANTITIES["k_intercept"].symbol == "F_0"
    assert quantities.QUANTITIES["k_r2"].symbol == "R_k^2" and quantities.QUANTITIES["c_r2"].symbol == "R_c^2"
