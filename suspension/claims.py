"""Every numeric statement of Rusianto (2023), recomputed, with a verdict.

In the manner of ReScience reproductions: one row per statement of the paper, with the
paper's values as printed, the reproduced values, their differences, the tolerance implied by
the printed precision and one verdict from :data:`VERDICTS`:

``reproduced``
    every reproduced value rounds to the printed one (see :func:`printed_tolerance` for the
    rounding convention, the same for every number);
``within the interval``
    a slope fitted to the bench data: the paper's value lies inside the fit's 95 %
    confidence interval (``differs`` when it lies outside);
``differs``
    a value does not round to the printed one, or the book's own check contradicts the statement
    (a claim of comfort that ISO 2631-1 contradicts);
``erratum``
    the statement is wrong whatever the rounding (see the errata chapter);
``unsupported``
    the paper asserts it and measures or computes nothing that would show it, and the book's
    check does not contradict it;
``not applicable``
    the statement concerns a case that cannot occur: a claim of comfort at a mass that one shock
    cannot carry (:func:`comfort_verdict`);
``not checked``
    the book has no source at hand to test the statement against, and no number it computes
    tests it.

Every derived value uses the paper's printed k and c, from which it derives its numbers. The
verdict of each row is computed from its values, and the tests check each against an independent
computation. Every number a row shows is written as :mod:`suspension.quantities` writes its key.
"""

from dataclasses import dataclass

import numpy as np
import pandas as pd

from . import comfort, measures, model, paper, quantities, scenario

__all__ = [
    "COMFORT_VERDICTS",
    "FORMS",
    "MARKS",
    "VERDICTS",
    "Claim",
    "claims",
    "claims_table",
    "comfort_verdict",
    "formatted",
    "printed_tolerance",
    "reading",
    "summary",
    "tally",
]

#: The verdicts, in the order the book lists them.
VERDICTS = (
    "reproduced",
    "within the interval",
    "differs",
    "erratum",
    "unsupported",
    "not applicable",
    "not checked",
)
#: A mark for each verdict, shown beside its word (never colour alone).
MARKS = {
    "reproduced": "✓",
    "within the interval": "∈",
    "differs": "≠",
    "erratum": "✗",
    "unsupported": "?",
    "not applicable": "⊘",
    "not checked": "○",
}
#: How a claim's printed text reads: its numbers (shown with the unit), a complex pair
#: ``a ± bi`` (shown with the unit, and this book's values as a pair), or a formula or words
#: (shown as printed).
FORMS = ("values", "pair", "text")


def printed_tolerance(text):
    """Half a unit in the last significant digit of a number as printed.

    The one rounding convention of the claims table: the digits after a decimal point are
    significant; the trailing zeros of a number without a decimal point are not. So "5.84" is
    printed to 0.01 and tolerates 0.005; "3065" tolerates 0.5; "40" and "640", like any number
    rounded to its tens, tolerate 5: 39.967 kg prints as 40 and 639.48 kg as 640 alike.

    Parameters
    ----------
    text : str
        A number as printed, such as ``"-17.49"`` or ``"640"``.

    Returns
    -------
    float
        Half a unit in its last significant digit.

    Examples
    --------
    >>> printed_tolerance("5.84"), printed_tolerance("3065"), printed_tolerance("-17.49")
    (0.005, 0.5, 0.005)
    >>> printed_tolerance("40"), printed_tolerance("640"), printed_tolerance("700")
    (5.0, 5.0, 50.0)
    """
    text = text.strip().lstrip("+-")
    if "." in text:
        return 0.5 * 10.0 ** -len(text.split(".")[1])
    digits = text.lstrip("0") or "0"
    return 0.5 * 10.0 ** (len(digits) - len(digits.rstrip("0")) if digits != "0" else 0)


@dataclass(frozen=True)
class Claim:  # numpydoc ignore=EX01
    """One statement of the paper and its check.

    Attributes
    ----------
    key, where, statement : str
        An identifier, where the paper makes the statement, and the statement.
    printed : str
        The statement's values as the paper prints them (text, for the table).
    values : tuple of str
        The numbers of ``printed`` that are checked, as printed; empty for a statement with
        no number to check.
    reproduced : tuple of float
        The reproduced value of each of ``values`` (or what the row shows instead), in SI units.
    unit, verdict, note : str
        The unit the values are shown in, one of :data:`VERDICTS`, and the reason for the verdict.
    fitted : bool
        A slope fitted to the bench data, judged by its confidence interval, not by the
        printed precision: its tolerance is not shown.
    quantity : str
        What ``reproduced`` holds when it is not the printed values themselves (a row
        without ``values``), for the reader: ``"zeta"``, ``"ẋ(0)"``.
    keys : tuple of str
        The key of :mod:`suspension.quantities` that writes each value of ``reproduced``, in
        its unit (empty: five significant digits, in ``unit``).
    erratum : int or None
        The item of the errata chapter that discusses the statement, if one does.
    form : str
        How ``printed`` reads, one of :data:`FORMS`.
    detail : str
        What the row shows below this book's values besides the differences and tolerances
        (a confidence interval, an illustration), already written.
    names : tuple of str
        What each value of ``reproduced`` is, as the row names it (``"a"``, ``"omega_d"``):
        for a row whose values are of two kinds, each in the unit of its kind (empty: unnamed).

    Raises
    ------
    ValueError
        If ``form`` is not one of :data:`FORMS`, ``keys`` does not give one key per value, or a
        checked value's key scales it (its difference from the printed value would be misread).
    """

    key: str
    where: str
    statement: str
    printed: str
    values: tuple
    reproduced: tuple
    unit: str
    verdict: str
    note: str
    fitted: bool = False
    quantity: str = ""
    keys: tuple = ()
    erratum: int | None = None
    form: str = "text"
    detail: str = ""
    names: tuple = ()

    def __post_init__(self):
        if self.form not in FORMS:
            raise ValueError(f"claim {self.key!r}: form {self.form!r} is not one of {FORMS}")
        if self.keys and len(self.keys) != len(self.reproduced):
            raise ValueError(f"claim {self.key!r}: {len(self.keys)} keys for {len(self.reproduced)} values")
        if self.names and len(self.names) != len(self.reproduced):
            raise ValueError(f"claim {self.key!r}: {len(self.names)} names for {len(self.reproduced)} values")
        for name in self.keys if self.values else ():
            if quantities.get(name).scale != 1:
                raise ValueError(f"claim {self.key!r}: a checked value's quantity {name!r} is scaled")

    @property
    def paper(self):  # numpydoc ignore=RT01,EX01
        """The printed values as numbers."""
        return tuple(float(v) for v in self.values)

    @property
    def tolerance(self):  # numpydoc ignore=RT01,EX01
        """The tolerance of each printed value (:func:`printed_tolerance`)."""
        return tuple(printed_tolerance(v) for v in self.values)

    @property
    def difference(self):  # numpydoc ignore=RT01,EX01
        """Reproduced minus printed, for each value."""
        return tuple(r - p for r, p in zip(self.reproduced, self.paper, strict=True))


def _rounding(
    key, where, statement, printed, values, reproduced, unit, note, keys, form="values", erratum=None, names=()
):
    """A statement whose numbers are checked against their printed precision."""
    reproduced = tuple(float(r) for r in reproduced)
    ok = all(abs(r - float(v)) <= printed_tolerance(v) for r, v in zip(reproduced, values, strict=True))
    verdict = "reproduced" if ok else "differs"
    return Claim(
        key, where, statement, printed, tuple(values), reproduced, unit, verdict, note,
        keys=tuple(keys), erratum=erratum, form=form, names=tuple(names),
    )  # fmt: skip


def _fitted(key, where, statement, printed, fit, unit, reconstruction=False):
    """A slope fitted to a bench file, judged by its interval; on the reconstruction, not checked.

    The committed reconstruction was written from the paper's slopes, so its interval holds the
    printed value by construction: recovering it checks the fitting, not the paper's bench.
    """
    lo, hi = (float(v) for v in fit.slope_ci)
    slack = 1e-9 * max(abs(lo), abs(hi), abs(float(printed)))  # an interval of zero width
    inside = lo - slack <= float(printed) <= hi + slack
    note = f"the printed value lies {'inside' if inside else 'outside'} the 95 % confidence interval"
    verdict = "within the interval" if inside else "differs"
    if reconstruction:
        verdict, note = "not checked", "no bench data published: the reconstruction was written from this slope"
    quantity_key = f"{key}_fit"
    return Claim(
        key, where, statement, printed, (printed,), (float(fit.slope),), unit,
        verdict, note, fitted=True, keys=(quantity_key,), form="values",
        detail=f"95 % CI {quantities.interval(quantity_key, lo, hi)}",
    )  # fmt: skip


def _roots(m, c, k):
    """The characteristic roots at mass m, lambda_1 first: the slow (or upper) root, as the paper orders them."""
    l1, l2 = model.characteristic_roots(m, c, k)
    return complex(l1), complex(l2)


#: The claims table's verdict for each grade of :func:`suspension.comfort.grade`.
COMFORT_VERDICTS = {
    "not applicable at this mass": "not applicable",
    "contradicted": "differs",
    "not contradicted": "unsupported",
}


def comfort_verdict(feasible, judgement):
    """The verdict of a claim that a mass on one shock rides comfortably, in the claims table's words.

    The rule is that of the ride-comfort chapter, :func:`suspension.comfort.grade`: a claim of
    comfort at a mass that one shock cannot carry concerns no ride that can happen and is
    ``"not applicable"``; otherwise ISO 2631-1 decides, ``"differs"`` where it contradicts the
    claim, else ``"unsupported"`` (the paper computes no comfort measure, and the check does not
    prove comfort either). :data:`COMFORT_VERDICTS` maps one set of words onto the other.

    Parameters
    ----------
    feasible : str
        Whether one shock's spring can carry the mass, one of
        :data:`suspension.measures.FEASIBILITY`.
    judgement : suspension.comfort.ComfortJudgement
        The ride's judgement by :func:`suspension.comfort.judge_comfort`.

    Returns
    -------
    str
        ``"not applicable"``, ``"differs"`` or ``"unsupported"``.

    Raises
    ------
    ValueError
        If ``feasible`` is not one of :data:`suspension.measures.FEASIBILITY`.

    Examples
    --------
    >>> from suspension.comfort import judge_comfort
    >>> from suspension.measures import FEASIBILITY
    >>> [comfort_verdict(f, judge_comfort({"A": 0.1})) for f in FEASIBILITY]
    ['unsupported', 'unsupported', 'not applicable']
    >>> comfort_verdict(FEASIBILITY[1], judge_comfort({"A": 0.1, "B": 0.4}))
    'differs'
    """
    return COMFORT_VERDICTS[comfort.grade(feasible, judgement)]


def claims(k_fit=None, c_fit=None, k=paper.K, c=paper.C, ride=None, shock_length=None, reconstruction=(False, False)):
    """The list of checked claims, one per statement of the paper, in the paper's order.

    Parameters
    ----------
    k_fit, c_fit : suspension.fit.LineFit, optional
        Fits of the spring test and of the rebound stroke; without them the
        claims on k and c are left out.
    k, c : float
        The paper's spring rate and damping coefficient, from which it derives
        every other number (default: as printed, 3065 N/m and 700 N s/m).
    ride : tuple of (suspension.comfort.ComfortJudgement, str), optional
        The judgement of the paper's Figure 5 mass with its printed k and c on each road
        (:func:`suspension.comfort.judge_comfort`) and how the ride was modelled, for the note;
        without it the claim of comfort is left out.
    shock_length : float, optional
        The length of one shock (m), the bound on its spring's compression, against which the
        claim of comfort is judged feasible (:func:`suspension.measures.feasibility`); default
        :data:`suspension.scenario.SHOCK_LENGTH`.
    reconstruction : tuple of bool, optional
        Whether the spring and the absorber files are the committed reconstruction, written from
        the paper's slopes: a fit of such a file is ``"not checked"``, since it cannot test the
        printed value.

    Returns
    -------
    list of Claim
        One per statement, with the printed and the reproduced values and a verdict.

    Examples
    --------
    >>> rows = claims()
    >>> len(rows), rows[0].key, rows[0].verdict
    (11, 'm_critical', 'reproduced')
    """
    out = []
    if k_fit is not None:
        out.append(
            _fitted(
                "k", "paper, Sec. 3, Fig. 2", "the spring rate k (spring test)", "3065", k_fit, "N/m", reconstruction[0]
            )
        )
    if c_fit is not None:
        out.append(
            _fitted(
                "c",
                "paper, Sec. 3, Fig. 3",
                "the damping coefficient c (rebound stroke)",
                "700",
                c_fit,
                "N s/m",
                reconstruction[1],
            )
        )
    m_crit = float(model.critical_mass(c, k))
    zeta40 = float(model.damping_ratio(40.0, c, k))
    out.append(
        _rounding(
            "m_critical",
            "paper, Sec. 3",
            "c = 2 sqrt(km) gives the critical mass",
            "40",
            ("40",),
            (m_crit,),
            "kg",
            f"c^2/4k rounds to 40 kg; at exactly 40 kg zeta = {quantities.number('zeta_40_paper', zeta40)}, "
            "just underdamped",
            ("m_critical_paper",),
            erratum=7,
        )
    )
    slow, fast = _roots(30.0, c, k)
    out.append(
        _rounding(
            "roots_30",
            "paper, Sec. 3",
            "the roots lambda_1, lambda_2 at 30 kg",
            "-5.84, -17.49",
            ("-5.84", "-17.49"),
            (slow.real, fast.real),
            "1/s",
            "the exact roots of m lambda^2 + c lambda + k",
            ("root_paper", "root_paper"),
        )
    )
    out.append(
        Claim(
            "x_30",
            "paper, Sec. 3",
            "the general solution at 30 kg",
            "x(t) = A(e^{-5.84t} + e^{-17.49t})",
            (),
            (_paper_30kg_mismatch(c, k),),
            "m/s",
            _x30_verdict(c, k),
            "one constant cannot meet both initial conditions; ẋ(0) for A = 0.05 m",
            quantity="ẋ(0)",
            keys=("x30_velocity_paper",),
            erratum=8,
        )
    )
    out.append(_regime("regime_30", 30.0, "over damping", "overdamped", c, k))
    upper, _ = _roots(50.0, c, k)
    out.append(
        _rounding(
            "roots_50",
            "paper, Sec. 3",
            "the roots lambda_1, lambda_2 at 50 kg",
            "-7 ± 3.51i",
            ("-7", "3.51"),
            (upper.real, upper.imag),
            "1/s",
            "real part −a, imaginary part omega_d",
            ("root_paper", "root_paper"),
            form="pair",
        )
    )
    out.append(
        _rounding(
            "x_50",
            "paper, Sec. 3",
            "the general solution at 50 kg",
            "x(t) = e^{-7t}(A_1 cos 3.5t + A_2 sin 3.5t)",
            ("-7", "3.5"),
            (upper.real, upper.imag),
            "1/s",
            "only the exponent and the frequency checked, as the paper gives no constants; 3.51 printed as 3.5",
            # the exponent's rate in 1/s, the damped frequency in rad/s, as at 640 kg and in Table 1
            ("root_paper", "wd_paper"),
            form="text",
            erratum=9,
            names=("\u2212a", "omega_d"),
        )
    )
    out.append(_regime("regime_50", 50.0, "under damping", "underdamped", c, k))
    m25 = float(model.mass_for_damping_ratio(paper.FIG5_ZETA, c, k))
    zeta640 = float(model.damping_ratio(paper.FIG5_MASS, c, k))
    out.append(
        _rounding(
            "m_zeta_025",
            "paper, abstract and Sec. 3",
            "the mass for zeta = 0.25",
            "640",
            ("640",),
            (m25,),
            "kg",
            f"c^2/(4k zeta^2) rounds to 640 kg at the tens, as printed, not at the unit; at 640 kg zeta = "
            f"{quantities.number('zeta_640_paper', zeta640)}",
            ("m_fig5_paper",),
            erratum=10,
        )
    )
    upper, _ = _roots(paper.FIG5_MASS, c, k)
    out.append(
        _rounding(
            "x_640",
            "paper, Sec. 3",
            "the solution at 640 kg",
            "x(t) = e^{-0.55t}(A_1 cos 2.12t + A_2 sin 2.12t)",
            ("0.55", "2.12"),
            (-upper.real, upper.imag),
            "1/s",
            "only the decay rate a and omega_d checked, as the paper gives no constants",
            ("decay_640_paper", "wd_640_paper"),
            form="text",
            erratum=10,
            names=("a", "omega_d"),
        )
    )
    if ride is not None:
        length = scenario.SHOCK_LENGTH if shock_length is None else shock_length
        out.append(_comfort(*ride, k, length))
    out.append(
        Claim(
            "zeta_metal",
            "paper, Sec. 1",
            "the damping ratio of a metal structure",
            "less than 0.05",
            (),
            (),
            "",
            "not checked",
            "no source at hand: the paper cites none for it",
        )
    )
    out.append(
        Claim(
            "zeta_automotive",
            "paper, Sec. 1 and 3",
            "the damping ratio of automotive suspensions",
            "0.2-0.3",
            (),
            (),
            "",
            "not checked",
            "no source at hand: the paper cites none for it",
        )
    )
    return out


def _regime(key, m, printed, expected, c, k):
    """A claim on the regime at mass m; reproduced is the damping ratio."""
    found = model.regime(m, c, k)
    zeta = float(model.damping_ratio(m, c, k))
    same = found == expected
    return Claim(
        key,
        "paper, Sec. 3, Fig. 4",
        f"the regime at {m:g} kg",
        printed,
        (),
        (zeta,),
        "",
        "reproduced" if same else "differs",
        f"{found}, as printed" if same else f"{found}, not {expected}",
        quantity="zeta",
        keys=(f"zeta_{m:g}_paper",),
    )


def _x30_verdict(c, k):
    """``erratum`` when the printed 30 kg solution misses x'(0) = 0 by more than its rounding allows.

    With A = x0/2 the printed form gives x'(0) = A (lambda_1 + lambda_2); the printed roots, each
    to 0.005, move that sum by at most 0.01, so x'(0) by at most A * 0.01.
    """
    allowed = paper.X0 / 2 * (printed_tolerance("-5.84") + printed_tolerance("-17.49"))
    return "erratum" if abs(_paper_30kg_mismatch(c, k)) > allowed else "reproduced"


def _comfort(judgement, how, k, shock_length):
    """The claim of comfort at Figure 5's mass on one shock of the paper's spring ``k``.

    Its feasibility (:func:`suspension.measures.feasibility`, from the static sag against the
    deflection of the paper's 300 N test and ``shock_length``) and ``judgement``, the ride's
    judgement by ISO 2631-1 on a ride ``how``, give the verdict (:func:`comfort_verdict`).
    """
    sag = float(measures.static_sag(paper.FIG5_MASS, k))
    feasible = measures.feasibility(paper.FIG5_MASS, k, paper.SPRING_TEST_MAX_LOAD / k, shock_length)
    verdict = comfort_verdict(feasible, judgement)
    largest = f"largest a_w {quantities.text('aw', judgement.largest)} (class {judgement.road})"
    if verdict == "not applicable":
        note = "at this mass: one shock cannot carry it; a_w only an illustration"
    else:
        found = (
            f"worse than not uncomfortable (Annex C) on {', '.join(judgement.worse)}, which contradicts it"
            if judgement.contradicted
            else "not uncomfortable (Annex C) on every road, which does not contradict it"
        )
        note = f"the paper computes no comfort measure; for {how}, a_w is {found}"
        if feasible != measures.FEASIBILITY[0]:
            note += f"; the sag is {feasible}"
    return Claim(
        "comfort_640",
        "paper, abstract, Sec. 3 and 4",
        "comfort at 640 kg and zeta = 0.25",
        "still gives comfortable",
        (),
        (sag,),
        "mm",
        verdict,
        note,
        quantity="static sag",
        keys=("sag_640_paper",),
        erratum=11,
        detail=largest,
    )


def _paper_30kg_mismatch(c, k):
    """x'(0) of the paper's 30 kg solution A (e^{l1 t} + e^{l2 t}) with A = x0 / 2."""
    l1, l2 = model.characteristic_roots(30.0, c, k)
    a = paper.X0 / 2
    return float(a * (l1.real + l2.real))


def claims_table(items):
    """The claims as a pandas DataFrame, one row each, in the paper's order.

    Numeric columns hold tuples, one entry per checked value of the row.

    Parameters
    ----------
    items : iterable of Claim
        As returned by :func:`claims`.

    Returns
    -------
    pandas.DataFrame
        Indexed by the claims' keys; columns ``claim``, ``where``, ``paper``, ``values``,
        ``reproduced``, ``difference``, ``tolerance``, ``unit``, ``verdict``, ``note``,
        ``quantity``, ``keys``, ``erratum``, ``form``, ``detail`` and ``names``.

    Raises
    ------
    TypeError
        If an item is not a :class:`Claim`.
    ValueError
        If a claim's verdict is not one of :data:`VERDICTS`; the message names the claim.

    Examples
    --------
    >>> table = claims_table(claims())
    >>> table.loc["roots_30", "paper"], table.loc["roots_30", "verdict"]
    ('-5.84, -17.49', 'reproduced')
    """
    items = list(items)
    rows = []
    for item in items:
        if not isinstance(item, Claim):
            raise TypeError(f"claims_table takes Claim items, got {type(item).__name__}")
        if item.verdict not in VERDICTS:
            raise ValueError(f"claim {item.key!r}: verdict {item.verdict!r} is not one of {VERDICTS}")
        rows.append(
            {
                "claim": item.statement,
                "where": item.where,
                "paper": item.printed,
                "values": item.values,
                "reproduced": item.reproduced,
                "difference": item.difference if item.values else (),
                "tolerance": () if item.fitted else item.tolerance,
                "unit": item.unit,
                "verdict": item.verdict,
                "note": item.note,
                "quantity": item.quantity,
                "keys": item.keys,
                "erratum": item.erratum,
                "form": item.form,
                "detail": item.detail,
                "names": item.names,
            }
        )
    return pd.DataFrame(rows, index=pd.Index([item.key for item in items], name="key"))


def tally(table):
    """The number of claims of each verdict, every verdict of :data:`VERDICTS` included.

    Parameters
    ----------
    table : pandas.DataFrame
        As returned by :func:`claims_table`.

    Returns
    -------
    dict of str to int
        The count of each verdict, in the order of :data:`VERDICTS`.

    Examples
    --------
    >>> tally(claims_table(claims()))["erratum"]
    1
    """
    counts = table["verdict"].value_counts()
    return {verdict: int(counts.get(verdict, 0)) for verdict in VERDICTS}


def _significant(x, digits):
    """``x`` to ``digits`` significant digits, in plain notation for the table (0 prints as "0")."""
    return np.format_float_positional(float(x), precision=digits, unique=True, fractional=False, trim="-")


def _units(row):
    """The unit of each value of a row: its key's, or the row's for a value without a key."""
    keys = tuple(row["keys"]) or (None,) * len(row["reproduced"])
    return [quantities.get(key).unit if key else row["unit"] for key in keys]


def _numbers(values, keys, units, digits=5, sign=""):
    """Finite ``values``, each as its key of :mod:`suspension.quantities` writes it, with its unit.

    One unit shared by every value is written once, after the last.
    """
    keys = tuple(keys) or (None,) * len(values)
    shown = [
        (sign + (quantities.number(key, x) if key else _significant(x, digits).replace("-", quantities.MINUS)), unit)
        for x, key, unit in zip(values, keys, units, strict=True)
        if np.isfinite(x)
    ]
    if not shown:
        return "–"
    if len({unit for _, unit in shown}) == 1:
        return quantities.with_unit(", ".join(text for text, _ in shown), shown[0][1])
    return ", ".join(quantities.with_unit(text, unit) for text, unit in shown)


def _found(row, digits=5):
    """This book's values of a row, as the table shows them."""
    units = _units(row)
    found = _numbers(row["reproduced"], row["keys"], units, digits)
    if len(row["names"]) and found != "–":  # values of two kinds, each named, in its kind's unit
        keys = tuple(row["keys"]) or (None,) * len(row["reproduced"])
        found = ", ".join(
            f"{name} = {_numbers([x], [key], [unit], digits)}"
            for name, x, key, unit in zip(row["names"], row["reproduced"], keys, units, strict=True)
        )
    if row["form"] == "pair" and len(row["reproduced"]) == 2 and found != "–":
        keys = tuple(row["keys"]) or (None, None)
        real, imaginary = (_numbers([x], [key], [""], digits) for x, key in zip(row["reproduced"], keys, strict=True))
        found = quantities.with_unit(f"{real} ± {imaginary}i", units[0])
    if row["quantity"] and found != "–":
        found = f"{row['quantity']} = {found}"
    return found


def formatted(table, digits=5):
    """The claims table for reading: numbers as text, units attached.

    Parameters
    ----------
    table : pandas.DataFrame
        As returned by :func:`claims_table`.
    digits : int, optional
        Significant digits of a value that has no key of :mod:`suspension.quantities`.

    Returns
    -------
    pandas.DataFrame
        Columns ``claim`` (with where it is in the paper), ``paper``,
        ``reproduced``, ``difference``, ``tolerance``, ``verdict`` and ``note``.

    Examples
    --------
    >>> formatted(claims_table(claims())).loc["m_critical", "reproduced"]
    '39.967\xa0kg'
    """
    out = pd.DataFrame(index=table.index)
    out["claim"] = [f"{c} ({w})" for c, w in zip(table["claim"], table["where"], strict=True)]
    out["paper"] = [_printed(row) for _, row in table.iterrows()]
    out["reproduced"] = [_numbers(row["reproduced"], row["keys"], _units(row), digits) for _, row in table.iterrows()]
    out["difference"] = [_difference(row) for _, row in table.iterrows()]
    out["tolerance"] = [_tolerance(row) for _, row in table.iterrows()]
    out["verdict"] = table["verdict"]
    out["note"] = table["note"]
    return out


def _printed(row):
    return quantities.with_unit(row["paper"], row["unit"]) if row["form"] in ("values", "pair") else row["paper"]


def _difference(row):
    values = row["difference"]
    return _numbers(values, ("claim_difference",) * len(values), _units(row)) if len(values) else ""


def _tolerance(row):
    values = row["tolerance"]
    return _numbers(values, ("claim_tolerance",) * len(values), _units(row), sign="±") if len(values) else ""


def _reason(row):
    reason = row["note"] or "every value rounds to the printed one"
    erratum = row["erratum"]
    return reason if erratum is None or pd.isna(erratum) else f"{reason} (erratum {int(erratum)})"


def reading(table, digits=5):
    """The claims table as the book shows it: one row per statement, the reason on every row.

    Columns, for :class:`suspension.report.Table`, each cell a text or a (main, detail)
    pair: the statement, with where the paper makes it; the paper's values as printed; this
    book's values as :mod:`suspension.quantities` writes them, with their differences and the
    printed tolerances; and the verdict as a mark and a word (:data:`MARKS`), with the reason
    for it and the erratum that discusses the statement.

    Parameters
    ----------
    table : pandas.DataFrame
        The claims, from :func:`claims_table`.
    digits : int, default 5
        Significant digits of a value that has no key of :mod:`suspension.quantities`.

    Returns
    -------
    pandas.DataFrame
        One row per claim, indexed by its key, with the four columns above.

    Examples
    --------
    >>> rows = reading(claims_table(claims()))
    >>> rows.loc["m_critical", "Recomputed"]
    ('39.967\xa0kg', 'difference −0.033\xa0kg; tolerance ±5\xa0kg')
    >>> rows.loc["x_30", "Recomputed"], rows.loc["x_30", "Verdict and reason"][0]
    ('ẋ(0) = −1.1667\xa0m/s', '✗ erratum')
    >>> rows.loc["roots_50", "Recomputed"][0]  # printed as a complex pair, shown as one
    '−7.000 ± 3.507i\xa01/s'
    """
    rows = []
    for _, row in table.iterrows():
        difference, tolerance = _difference(row), _tolerance(row)
        detail = "; ".join(
            part
            for part in (
                row["detail"],
                f"difference {difference}" if difference else "",
                f"tolerance {tolerance}" if tolerance else "",
            )
            if part
        )
        found = _found(row, digits)
        rows.append(
            {
                "Statement of the paper": (row["claim"], row["where"]),
                "Verdict and reason": (f"{MARKS[row['verdict']]} {row['verdict']}", _reason(row)),
                "The paper prints": _printed(row),
                "Recomputed": (found, detail) if detail else found,
            }
        )
    out = pd.DataFrame(rows, index=table.index)
    out.index.name = None  # the keys are for code, not for the reader
    return out


def summary(table, digits=5):
    """The claims in brief, for the home page: statement, verdict, printed values, this book's values.

    One line a cell but for the verdict, which names, below it, the erratum that discusses the
    statement (from :attr:`Claim.erratum`, not from the text of the reason).

    Parameters
    ----------
    table : pandas.DataFrame
        The claims, from :func:`claims_table`.
    digits : int, default 5
        Significant digits of a value that has no key of :mod:`suspension.quantities`.

    Returns
    -------
    pandas.DataFrame
        Columns ``Statement of the paper``, ``Verdict``, ``The paper prints`` and ``This book``.

    Examples
    --------
    >>> brief = summary(claims_table(claims()))
    >>> brief.loc["m_critical", "Verdict"], brief.loc["roots_30", "Verdict"]
    (('✓ reproduced', 'see erratum 7'), '✓ reproduced')
    """
    rows = []
    for _, row in table.iterrows():
        verdict = f"{MARKS[row['verdict']]} {row['verdict']}"
        erratum = row["erratum"]
        cited = erratum is not None and not pd.isna(erratum)
        rows.append(
            {
                "Statement of the paper": row["claim"],
                "Verdict": (verdict, f"see erratum {int(erratum)}") if cited else verdict,
                "The paper prints": _printed(row),
                "Recomputed": _found(row, digits),
            }
        )
    out = pd.DataFrame(rows, index=table.index)
    out.index.name = None
    return out
