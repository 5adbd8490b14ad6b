"""The errata chapter: the numbers its Markdown quotes, the bench-file illustrations, and its sympy helpers.

The chapter checks each of the paper's errors with sympy in its own cells. What it pastes comes
from here: the derived masses and damping ratios with the paper's printed k and c, written as on
every page, whether one shock can carry 640 kg, and what the bench files of the build show for
errata 13 (one coefficient for both strokes) and 15 (the sign of the spring rate). Those two are
illustrations, not checks of the paper: they depend on the files.

Examples
--------
>>> from suspension import inputs
>>> r = results(inputs.current({}))
>>> r.c_asymmetry
'the rebound damping is the larger, 2.08 times the compression damping'
>>> r.k_sign, r.feasibility_640
('positive, as for any spring', 'impossible')
"""

import dataclasses
import math

import sympy as sp

from .. import measures, model, paper, quantities
from . import bench as _bench
from .damper_test import comparison
from .plausibility import VERDICTS as FEASIBILITY_WORDS

__all__ = [
    "Errata",
    "Maths",
    "asymmetry_phrase",
    "equation",
    "highest_first",
    "ivp_solution",
    "numeric",
    "results",
    "roots",
    "sign_phrase",
    "shown",
    "solution_lines",
    "textbook",
    "written",
]

#: The symbols and the paper's parameters of the chapter's checks, exact.
t = sp.symbols("t", nonnegative=True)
lam = sp.symbols("lambda")
x = sp.Function("x")
K, C, X0, V0 = sp.Integer(3065), sp.Integer(700), sp.Rational(1, 10), sp.Integer(0)

#: The phrase of a damper file without a compression stroke.
NO_COMPRESSION = "the file has no compression stroke, so the two cannot be compared"


@dataclasses.dataclass(frozen=True)
class Errata:  # numpydoc ignore=EX01
    """What the errata chapter pastes.

    Attributes
    ----------
    fits : dict of str to suspension.fit.LineFit
        The least-squares line of each stroke of the absorber file.
    bench_files, spring_csv, damper_csv : suspension.chapters.bench.Name
        The files read, shown literally.
    bench_status : str
        What they are (:func:`suspension.chapters.bench.status`).
    k_fit : float
        The slope of the applied load against the deflection (N/m).
    k_sign : str
        Its sign in words (:func:`sign_phrase`).
    c_asymmetry : str
        Which stroke damps more, and by how much (:func:`asymmetry_phrase`).
    m_critical_paper, m_fig5_paper : float
        c²/4k and the mass for a damping ratio of 0.25, the paper's k and c (kg).
    zeta_40_paper, zeta_640_paper : float
        The damping ratios at 40 and 640 kg, the paper's k and c.
    sag_640_paper, fn_640_paper : float
        The static sag (m) and the natural frequency (Hz) of 640 kg on the paper's spring.
    paper_tested_deflection : float
        The deflection of the paper's 300 N test at its k (m).
    shock_length : float
        The length of one shock (m), an assumption of the scenario.
    feasibility_640 : str
        Whether one shock can carry 640 kg, in the plausibility chapter's word: ``"tested"``,
        ``"extrapolated"`` or ``"impossible"`` (:func:`suspension.measures.feasibility`).
    """

    fits: dict
    bench_files: _bench.Name
    bench_status: str
    spring_csv: _bench.Name
    damper_csv: _bench.Name
    k_fit: float
    k_sign: str
    c_asymmetry: str
    m_critical_paper: float
    m_fig5_paper: float
    zeta_40_paper: float
    zeta_640_paper: float
    sag_640_paper: float
    fn_640_paper: float
    paper_tested_deflection: float
    shock_length: float
    feasibility_640: str


def asymmetry_phrase(fits):
    """Which stroke of an absorber file damps more, as a phrase (erratum 13's illustration).

    Parameters
    ----------
    fits : dict of str to suspension.fit.LineFit
        The line of each stroke (``"rebound"``, and ``"compression"`` when the file has it).

    Returns
    -------
    str
        As :func:`suspension.chapters.damper_test.comparison` says it, or
        :data:`NO_COMPRESSION` for a file without a compression stroke.

    Examples
    --------
    >>> from types import SimpleNamespace as Line
    >>> asymmetry_phrase({"rebound": Line(slope=697.8), "compression": Line(slope=336.2)})
    'the rebound damping is the larger, 2.08 times the compression damping'
    >>> asymmetry_phrase({"rebound": Line(slope=697.8)})
    'the file has no compression stroke, so the two cannot be compared'
    """
    if "compression" not in fits:
        return NO_COMPRESSION
    return comparison(float(fits["rebound"].slope), float(fits["compression"].slope))


def sign_phrase(slope):
    """The sign of a spring test's slope of applied load against deflection (erratum 15's illustration).

    Parameters
    ----------
    slope : float
        The fitted slope (N/m).

    Returns
    -------
    str
        ``"positive, as for any spring"`` or ``"not positive, so these data describe no spring"``.

    Examples
    --------
    >>> sign_phrase(3065.8)
    'positive, as for any spring'
    >>> sign_phrase(-12.0) == sign_phrase(0.0) == "not positive, so these data describe no spring"
    True
    """
    return "positive, as for any spring" if slope > 0 else "not positive, so these data describe no spring"


def roots(mass):
    """The exact characteristic roots at ``mass`` with the paper's c and k, the slow (or upper) root first.

    Parameters
    ----------
    mass : int or sympy.Expr
        The mass (kg), exact.

    Returns
    -------
    list of sympy.Expr
        The two roots of ``mass lambda^2 + 700 lambda + 3065``.

    Examples
    --------
    >>> roots(40)
    [-35/4 + I/4, -35/4 - I/4]
    """
    found = sp.solve(mass * lam**2 + C * lam + K, lam)
    return sorted(found, key=lambda z: (-sp.re(z), -sp.im(z)))


def ivp_solution(mass):
    """The exact solution of the paper's initial-value problem at ``mass``, x(0) = 0.1 m, x'(0) = 0.

    Parameters
    ----------
    mass : int or sympy.Expr
        The mass (kg), exact.

    Returns
    -------
    sympy.Expr
        The solution x(t), from :func:`sympy.dsolve`.

    Examples
    --------
    >>> ivp_solution(40).subs(t, 0)
    1/10
    """
    eq = sp.Eq(mass * x(t).diff(t, 2) + C * x(t).diff(t) + K * x(t), 0)
    return sp.dsolve(eq, x(t), ics={x(0): X0, x(t).diff(t).subs(t, 0): V0}).rhs


def written(value, key):
    """A number as the book writes the quantity ``key``, as a sympy number that prints so.

    A number that ``key``'s decimals hold exactly is written as it is (7, not 7.0000; 0.1, not
    0.10000); any other is rounded to them, its trailing zeros kept when printed with
    ``full_prec=True`` (2.1190, not 2.119).

    Parameters
    ----------
    value : sympy.Expr or float
        A real number.
    key : str
        The key of :mod:`suspension.quantities` that sets the decimals.

    Returns
    -------
    sympy.Integer or sympy.Float
        The number.

    Examples
    --------
    >>> [sp.latex(written(v, "root_paper"), full_prec=True) for v in (-7, sp.Rational(35, 4), 2.118998)]
    ['-7', '8.75', '2.119']
    """
    decimals = quantities.get(key).decimals
    number = float(value)
    if number == round(number) and abs(number) < 1e15:
        return sp.Integer(round(number))
    if abs(number - round(number, decimals)) <= 1e-12 * max(1.0, abs(number)):  # exact to the decimals
        text = repr(round(number, decimals))
    else:
        text = f"{number:.{decimals}f}"
    digits = len(text.lstrip("-").replace(".", "").lstrip("0"))
    return sp.Float(text, max(digits, 1))


def numeric(expr, rates="root_paper", others="constant_paper"):
    """Every number of an exact expression as the book writes it: a rate or frequency as a root is.

    The numbers of an exponent or of a cosine's or a sine's argument are written as ``rates``
    (the roots' parts, to 0.0001 1/s), the others as ``others`` (the solutions' constants, to
    0.01 mm), each by :func:`written`. Print the result with ``full_prec=True``.

    Parameters
    ----------
    expr : sympy.Expr
        The expression, exact.
    rates, others : str, optional
        The keys of :mod:`suspension.quantities` that write the two kinds of number.

    Returns
    -------
    sympy.Expr
        ``expr`` with its numbers written.

    Examples
    --------
    >>> numeric(sp.exp(-7 * t) * (sp.cos(sp.sqrt(12.3) * t) / 10 + sp.sin(t) / 3))
    (0.33333*sin(t) + 0.1*cos(3.507*t))*exp(-7*t)
    """

    def number(value, rate):  # a real or a complex number, its parts written apart
        key = rates if rate else others
        real, imag = (sp.N(part, 30) for part in sp.sympify(value).as_real_imag())
        return (written(real, key) if real else 0) + (written(imag, key) * sp.I if imag else 0)

    def rewrite(e, rate):
        if e.is_number:
            return number(e, rate)
        if isinstance(e, sp.exp | sp.sin | sp.cos):  # -5.8405 t, not -35/3 t + sqrt(...) t / 6
            argument = sp.expand(e.args[0])
            return e.func(rewrite(sp.collect(argument, sorted(argument.free_symbols, key=str)), True))
        if isinstance(e, sp.Add | sp.Mul):  # its numbers as one: 0.15012, not 1/30 and 4.5 + sqrt(...)
            constant = e.func(*(a for a in e.args if a.is_number))
            return e.func(number(constant, rate), *(rewrite(a, rate) for a in e.args if not a.is_number))
        if not e.args:
            return e
        return e.func(*(rewrite(a, rate) for a in e.args))

    return rewrite(sp.sympify(expr), False)


@dataclasses.dataclass(frozen=True)
class Maths:
    r"""A displayed equation, as LaTeX: Jupyter and the book show it typeset (its ``_repr_latex_``).

    Attributes
    ----------
    latex : str
        The equation, without the ``$`` delimiters.

    Examples
    --------
    >>> Maths("x = 1")._repr_latex_()
    '$\\displaystyle x = 1$'
    """

    latex: str

    def _repr_latex_(self):  # numpydoc ignore=RT01
        """The equation between ``$`` delimiters, in display style."""
        return f"$\\displaystyle {self.latex}$"


def highest_first(expr, *gens):
    r"""``expr`` as the sum of its terms in ``gens``, the highest power first, each coefficient before its power.

    sympy sorts the terms of a sum and the factors of a product its own way, and prints
    :math:`m\lambda^2 + c\lambda + k` as ``c λ + k + λ² m``; this sum is unevaluated, in the
    conventional order, and prints so with ``order="none"``. It equals ``expr``.

    Parameters
    ----------
    expr : sympy.Expr
        A polynomial in ``gens``.
    *gens : sympy.Expr
        The generators, the leading one first: ``lambda``, or ``x''(t), x'(t), x(t)``.

    Returns
    -------
    sympy.Expr
        An unevaluated sum of unevaluated products.

    Examples
    --------
    >>> m, c, k = sp.symbols("m c k")
    >>> sp.latex(highest_first(c * lam + k + m * lam**2, lam), order="none")
    'm \\lambda^{2} + c \\lambda + k'
    """
    terms = []
    for powers, coeff in sp.Poly(expr, *gens).terms():  # in lex order, the highest power first
        power = sp.Mul(*(g**n for g, n in zip(gens, powers, strict=True) if n))
        terms.append(coeff if power == 1 else power if coeff == 1 else sp.Mul(coeff, power, evaluate=False))
    return sp.Add(*terms, evaluate=False)


def equation(lhs, *gens, printer=sp.latex):
    r"""Write ``lhs = 0`` for display, its terms in ``gens`` the highest power first (:func:`highest_first`).

    Parameters
    ----------
    lhs : sympy.Expr
        The left-hand side, a polynomial in ``gens``.
    *gens : sympy.Expr
        The generators, the leading one first.
    printer : callable, optional
        The LaTeX printer: :func:`sympy.latex`, or ``sympy.physics.vector.vlatex`` for dots.

    Returns
    -------
    Maths
        The equation.

    Examples
    --------
    >>> m, c, k = sp.symbols("m c k")
    >>> equation(k + c * lam + m * lam**2, lam).latex
    'm \\lambda^{2} + c \\lambda + k = 0'
    """
    return Maths(printer(sp.Eq(highest_first(lhs, *gens), 0), order="none"))


#: The exponent of a square root, and of one over a square root.
_HALF = sp.Rational(1, 2)


def _degree(expr, gens, shorthands):
    """The total degree of ``expr`` in ``gens``, its shorthands written out; 0 if it is no polynomial in them."""
    if not gens:
        return 0
    written = sp.sympify(expr).subs(shorthands) if shorthands else expr
    try:
        return sp.Poly(written, *gens).total_degree()
    except sp.PolynomialError:
        return 0


def textbook(expr, *gens, shorthands=None, unknowns=()):
    r"""``expr`` for display in a textbook's order: it equals ``expr``, and prints so with ``order="none"``.

    sympy prints :math:`\sqrt{4km - c^2}/(2m)` as ``√(-c² + 4km)/(2m)``, :math:`2\sqrt{km}` as
    ``2√k√m`` and :math:`m_s s^2 X_s` as ``X_s m_s s²``. This rewrites every part of ``expr``,
    unevaluated: a sum the highest power of ``gens`` first, a cosine before a sine (terms of one
    power otherwise in sympy's order); a product its number first, then its exponential (as the
    paper writes :math:`e^{-ct/2m}(A_1 \cos \omega t + A_2 \sin \omega t)`), the factors free of
    ``gens``, the powers of ``gens`` (the lowest first), the sums that hold ``gens``, and last the
    factors that hold ``unknowns``;
    square roots of one product joined under one root (:math:`\sqrt{k}\sqrt{m}` as
    :math:`\sqrt{km}`, :math:`\sqrt{a}/\sqrt{b}` as :math:`\sqrt{a/b}`). An equation is rewritten
    side by side.

    Parameters
    ----------
    expr : sympy.Expr or sympy.Eq
        The expression, as sympy computed it.
    *gens : sympy.Symbol
        The variables whose powers order the sums: ``m`` in :math:`4km - c^2`, ``s`` in a
        transfer function.
    shorthands : dict, optional
        Symbols that stand for expressions in ``gens`` (``P`` for :math:`c_s s + k_s`): they are
        ordered by the degree of what they stand for.
    unknowns : tuple of sympy.Symbol, optional
        The unknowns of an equation, written after their coefficients (:math:`m_s s^2 X_s`).

    Returns
    -------
    sympy.Expr or sympy.Eq
        An unevaluated expression equal to ``expr``.

    Examples
    --------
    >>> c, k, m = sp.symbols("c k m", positive=True)
    >>> sp.latex(textbook(sp.sqrt(4 * k * m - c**2) / (2 * m), m), order="none")
    '\\frac{\\sqrt{4 k m - c^{2}}}{2 m}'
    >>> sp.latex(textbook(2 * sp.sqrt(k * m)), order="none")
    '2 \\sqrt{k m}'
    """
    shorthands = shorthands or {}
    unknowns = tuple(unknowns)

    def place(factor):
        if factor.is_Number:
            return (0, 0)
        if isinstance(factor, sp.exp):
            return (1, 0)
        if unknowns and factor.has(*unknowns):
            return (5, 0)
        degree = _degree(factor, gens, shorthands)
        if not degree:
            return (2, 0)
        return (4, 0) if isinstance(factor, sp.Add) else (3, degree)

    def rank(term):  # in a sum: the highest power first, a cosine before a sine
        sine = term.has(sp.sin, sp.sinh) and not term.has(sp.cos, sp.cosh)
        return (-_degree(term, gens, shorthands), sine)

    def rewrite(e):
        if isinstance(e, sp.Equality):
            return sp.Eq(rewrite(e.lhs), rewrite(e.rhs), evaluate=False)
        if e.is_Atom or not e.args:
            return e
        if isinstance(e, sp.Add):
            terms = sorted((rewrite(a) for a in e.args), key=rank)
            return sp.Add(*terms, evaluate=False)
        if isinstance(e, sp.Mul):
            roots = [f for f in e.args if f.is_Pow and f.exp in (_HALF, -_HALF)]
            factors = [rewrite(f) for f in e.args if len(roots) < 2 or f not in roots]
            if len(roots) > 1:  # one root of the product: above the line, or below it, or a quotient
                up = [rewrite(f.base) for f in roots if f.exp > 0]
                down = [rewrite(f.base) for f in roots if f.exp < 0]
                if up and down:
                    inside = sp.Mul(*up, sp.Pow(sp.Mul(*down, evaluate=False), -1, evaluate=False), evaluate=False)
                    factors.append(sp.Pow(inside, _HALF, evaluate=False))
                else:
                    root = sp.Pow(sp.Mul(*(up or down), evaluate=False), _HALF, evaluate=False)
                    factors.append(root if up else sp.Pow(root, -1, evaluate=False))
            return sp.Mul(*sorted(factors, key=place), evaluate=False)
        if isinstance(e, sp.Pow):
            return sp.Pow(rewrite(e.base), e.exp, evaluate=False)
        args = [rewrite(a) for a in e.args]
        try:
            return e.func(*args, evaluate=False)
        except TypeError:  # a class without the keyword (sympy.Limit)
            return e.func(*args)

    return rewrite(sp.sympify(expr))


def shown(expr, *gens, printer=sp.latex, shorthands=None, unknowns=()):
    r"""Display ``expr`` in a textbook's order (:func:`textbook`), typeset.

    Parameters
    ----------
    expr : sympy.Expr or sympy.Eq
        The expression, as sympy computed it.
    *gens : sympy.Symbol
        The variables whose powers order its sums.
    printer : callable, optional
        The LaTeX printer: :func:`sympy.latex`, or ``sympy.physics.vector.vlatex`` for dots.
    shorthands : dict, optional
        Symbols that stand for expressions in ``gens``.
    unknowns : tuple of sympy.Symbol, optional
        The unknowns of an equation, written after their coefficients.

    Returns
    -------
    Maths
        The expression, printed with ``order="none"``.

    Examples
    --------
    >>> s, c, k, m = sp.symbols("s c k m", positive=True)
    >>> shown(sp.Eq(sp.Symbol("H"), (c * s + k) / (m * s**2 + c * s + k)), s).latex
    'H = \\frac{c s + k}{m s^{2} + c s + k}'
    """
    ordered = textbook(expr, *gens, shorthands=shorthands, unknowns=unknowns)
    return Maths(printer(ordered, order="none", full_prec=True))  # a written number keeps its zeros


def _term_order(term):
    """The decay first (the term of the slow root, then the fast), the cosine before the sine."""
    rates = [e.args[0].coeff(t) for e in term.atoms(sp.exp)]
    return (term.has(sp.sin), -max(rates, default=0))


def solution_lines(lhs, rhs):
    r"""Write ``lhs = rhs`` on two lines or more, a term of the sum a line, so that it fits a phone.

    A sum is written a term a line, the slow root's term first; a product of an exponential and a
    sum, the exponential and the sum's first term on the first line, its other terms below, the
    cosine before the sine, as the paper writes its solutions.

    Parameters
    ----------
    lhs, rhs : sympy.Expr
        The two sides; ``rhs`` a sum, or a product with one sum among its factors.

    Returns
    -------
    Maths
        An ``aligned`` environment, aligned at the ``=`` and the ``+``.

    Raises
    ------
    ValueError
        If ``rhs`` has no sum to break.

    Examples
    --------
    >>> solution_lines(x(t), sp.exp(-t) * (sp.sin(t) + sp.cos(t))).latex.splitlines()[1]
    'x{\\left(t \\right)} &= e^{- t} \\bigl(\\cos{\\left(t \\right)} \\\\'
    """
    if isinstance(rhs, sp.Add):
        factor, total = sp.Integer(1), rhs
    else:
        sums = [f for f in sp.Mul.make_args(rhs) if isinstance(f, sp.Add)]
        if len(sums) != 1:
            raise ValueError(f"solution_lines: {rhs} is neither a sum nor a product with one sum among its factors")
        (total,) = sums
        factor = sp.Mul(*(f for f in sp.Mul.make_args(rhs) if f is not total))
    terms = sorted(sp.Add.make_args(total), key=_term_order)
    printed = [sp.latex(term, full_prec=True) for term in terms]  # 2.1190 keeps its zero (written)
    # "{}" before the sign: a binary operator, spaced as in the line above, not a unary sign
    rest = [f"{{}} - {w[1:].lstrip()}" if w.startswith("-") else f"{{}} + {w}" for w in printed[1:]]
    if factor == 1:
        head, tail, indent = printed[0], "", "&\\quad "
    else:
        head, tail, indent = f"{sp.latex(factor, full_prec=True)} \\bigl({printed[0]}", "\\bigr)", "&\\qquad "
    lines = [f"{sp.latex(lhs)} &= {head}"] + [indent + r for r in rest]
    lines[-1] += tail
    return Maths("\\begin{aligned}\n" + " \\\\\n".join(lines) + "\n\\end{aligned}")


def results(inp):  # numpydoc ignore=EX01
    """The errata chapter's numbers and the two bench-file illustrations, on the inputs in force.

    Parameters
    ----------
    inp : suspension.inputs.Inputs
        The inputs in force (:func:`suspension.inputs.current`).

    Returns
    -------
    Errata
        The chapter's results.
    """
    b = _bench.bench(inp)
    tested = paper.SPRING_TEST_MAX_LOAD / paper.K
    return Errata(
        fits=dict(b.c_fits),
        bench_files=b.files,
        bench_status=b.status,
        spring_csv=_bench.Name(b.spring_source.name),
        damper_csv=_bench.Name(b.damper_source.name),
        k_fit=b.k,
        k_sign=sign_phrase(b.k),
        c_asymmetry=asymmetry_phrase(b.c_fits),
        m_critical_paper=float(model.critical_mass(paper.C, paper.K)),
        m_fig5_paper=float(model.mass_for_damping_ratio(paper.FIG5_ZETA, paper.C, paper.K)),
        zeta_40_paper=float(model.damping_ratio(paper.CRITICAL_MASS, paper.C, paper.K)),
        zeta_640_paper=float(model.damping_ratio(paper.FIG5_MASS, paper.C, paper.K)),
        sag_640_paper=float(measures.static_sag(paper.FIG5_MASS, paper.K)),
        fn_640_paper=float(model.natural_frequency(paper.FIG5_MASS, paper.K)) / (2 * math.pi),
        paper_tested_deflection=tested,
        shock_length=float(inp.shock_length),
        feasibility_640=FEASIBILITY_WORDS[measures.feasibility(paper.FIG5_MASS, paper.K, tested, inp.shock_length)],
    )
