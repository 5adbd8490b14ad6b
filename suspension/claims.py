"""Every numeric statement of Rusianto (2023), recomputed, with a verdict.

In the manner of ReScience reproductions: one row per statement of the paper, with the
paper's values as printed, the reproduced values, their differences, the tolerance implied by
the printed precision and one verdict from :data:`VERDICTS`:

``reproduced``
    every reproduced value rounds to the printed one (see :func:`printed_tolerance` for the
    rounding convention, the same for every number);
``differs``
    one of them does not, or the book's own check contradicts the statement (a claim of comfort
    that ISO 2631-1 contradicts);
``erratum``
    the statement is wrong whatever the rounding (see the errata chapter);
``unsupported``
    the paper asserts it, and measures or computes nothing that would show it (and, for the claim
    of comfort, the book's check does not contradict it);
``within the interval``
    a slope fitted to the bench data: the paper's value lies inside the fit's 95 %
    confidence interval (``differs`` when it lies outside).

Every derived value uses the paper's printed k and c, from which it derives its numbers. The
verdict of each row is computed from its values, and the tests check each against an independent
computation.
"""

import re
from dataclasses import dataclass

import numpy as np
import pandas as pd

from . import model, paper

__all__ = [
    "MARKS",
    "VERDICTS",
    "Claim",
    "claims",
    "claims_table",
    "formatted",
    "printed_tolerance",
    "reading",
    "tally",
]

#: The verdicts, in the order the book lists them.
VERDICTS = ("reproduced", "within the interval", "differs", "erratum", "unsupported")
#: A mark for each verdict, shown beside its word (never colour alone).
MARKS = {"reproduced": "✓", "within the interval": "∈", "differs": "≠", "erratum": "✗", "unsupported": "?"}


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
        The reproduced value of each of ``values`` (or what the row shows instead).
    unit, verdict, note : str
        The unit of the values, one of :data:`VERDICTS`, and the reason for the verdict.
    fitted : bool
        A slope fitted to the bench data, judged by its confidence interval, not by the
        printed precision: its tolerance is not shown.
    quantity : str
        What ``reproduced`` holds when it is not the printed values themselves (a row
        without ``values``), for the reader: ``"zeta"``, ``"x'(0)"``.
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


def _rounding(key, where, statement, printed, values, reproduced, unit, note):
    """A statement whose numbers are checked against their printed precision."""
    reproduced = tuple(float(r) for r in reproduced)
    ok = all(abs(r - float(v)) <= printed_tolerance(v) for r, v in zip(reproduced, values, strict=True))
    return Claim(
        key, where, statement, printed, tuple(values), reproduced, unit, "reproduced" if ok else "differs", note
    )


def _fitted(key, where, statement, printed, fit, unit, data, reconstruction):
    lo, hi = fit.slope_ci
    inside = lo <= float(printed) <= hi
    where_it_lies = "inside" if inside else "outside"
    note = f"fit to {data}: 95 % CI {lo:.1f} to {hi:.1f} {unit}; the printed value lies {where_it_lies} it"
    if reconstruction:
        note += "; the reconstruction was written from this value, so this checks the fitting, not the paper's bench"
    verdict = "within the interval" if inside else "differs"
    return Claim(key, where, statement, printed, (printed,), (fit.slope,), unit, verdict, note, fitted=True)


def _roots(m, c, k):
    """The characteristic roots at mass m: the slow (or upper) root first."""
    l1, l2 = model.characteristic_roots(m, c, k)
    return complex(l2), complex(l1)


def claims(k_fit=None, c_fit=None, k=paper.K, c=paper.C, data="the reconstructed data", reconstruction=True, ride=None):
    """The list of checked claims, one per statement of the paper, in the paper's order.

    Parameters
    ----------
    k_fit, c_fit : suspension.fit.LineFit, optional
        Fits of the spring test and of the rebound stroke; without them the
        claims on k and c are left out.
    k, c : float
        The paper's spring rate and damping coefficient, from which it derives
        every other number (default: as printed, 3065 N/m and 700 N s/m).
    data : str
        How the notes name the bench data of the fits.
    reconstruction : bool
        Whether those data are the committed reconstruction, which was written from the
        paper's slopes (the notes of the fitted rows then say so).
    ride : tuple of (suspension.comfort.ComfortJudgement, str), optional
        The judgement of the paper's Figure 5 mass with its printed k and c on each road
        (:func:`suspension.comfort.judge_comfort`) and how the ride was modelled, for the note;
        without it the claim of comfort is left out.

    Returns
    -------
    list of Claim
        One per statement, with the printed and the reproduced values and a verdict.

    Examples
    --------
    >>> rows = claims()
    >>> len(rows), rows[0].key, rows[0].verdict
    (10, 'm_critical', 'reproduced')
    """
    out = []
    if k_fit is not None:
        out.append(
            _fitted(
                "k",
                "Sec. 3, Fig. 2",
                "spring rate k from the spring load test",
                "3065",
                k_fit,
                "N/m",
                data,
                reconstruction,
            )
        )
    if c_fit is not None:
        out.append(
            _fitted(
                "c",
                "Sec. 3, Fig. 3",
                "damping coefficient c, rebound stroke",
                "700",
                c_fit,
                "N s/m",
                data,
                reconstruction,
            )
        )
    m_crit = float(model.critical_mass(c, k))
    zeta40 = float(model.damping_ratio(40.0, c, k))
    out.append(
        _rounding(
            "m_critical",
            "Sec. 3",
            "for zeta = 1, c = 2 sqrt(mk) gives m = 40 kg",
            "40",
            ("40",),
            (m_crit,),
            "kg",
            f"c^2/4k = {m_crit:.3f} kg rounds to 40 kg; at exactly 40 kg zeta = {zeta40:.5f}, slightly "
            "underdamped, so 40 kg is not itself critical (erratum 7)",
        )
    )
    slow, fast = _roots(30.0, c, k)
    out.append(
        _rounding(
            "roots_30",
            "Sec. 3",
            "m = 30 kg: lambda_1 and lambda_2 = -5.84 and -17.49",
            "-5.84, -17.49",
            ("-5.84", "-17.49"),
            (slow.real, fast.real),
            "1/s",
            "two real roots: the exact roots of m lambda^2 + c lambda + k",
        )
    )
    out.append(
        Claim(
            "x_30",
            "Sec. 3",
            "m = 30 kg: the general solution x(t) = A(e^{-5.84t} + e^{-17.49t})",
            "A(e^{-5.84t} + e^{-17.49t})",
            (),
            (_paper_30kg_mismatch(c, k),),
            "m/s",
            _x30_verdict(c, k),
            f"one constant cannot meet x(0) = 0.1 m and x'(0) = 0: with A = 0.05 m, x'(0) = "
            f"{_paper_30kg_mismatch(c, k):.4g} m/s; the solution is {_solution_30(c, k)}",
            quantity="x'(0)",
        )
    )
    out.append(_regime("regime_30", 30.0, "over damping", "overdamped", c, k))
    upper, _ = _roots(50.0, c, k)
    out.append(
        _rounding(
            "roots_50",
            "Sec. 3",
            "m = 50 kg: lambda_1 and lambda_2 = -7 ± 3.51i",
            "-7 ± 3.51i",
            ("-7", "3.51"),
            (upper.real, upper.imag),
            "1/s",
            "a complex pair: real part -c/2m, imaginary part omega_d",
        )
    )
    out.append(
        _rounding(
            "x_50",
            "Sec. 3",
            "m = 50 kg: the general solution x(t) = e^{-7t}(A_1 cos 3.5t + A_2 sin 3.5t)",
            "e^{-7t}, cos 3.5t",
            ("-7", "3.5"),
            (upper.real, upper.imag),
            "1/s",
            "the frequency of the roots, 3.51, is printed as 3.5 here; the constants are left undetermined "
            "(a general solution)",
        )
    )
    out.append(_regime("regime_50", 50.0, "under damping", "underdamped", c, k))
    m25 = float(model.mass_for_damping_ratio(paper.FIG5_ZETA, c, k))
    zeta640 = float(model.damping_ratio(paper.FIG5_MASS, c, k))
    out.append(
        _rounding(
            "m_zeta_025",
            "Abstract, Sec. 3",
            "zeta = 0.25 gives m = 640 kg",
            "640",
            ("640",),
            (m25,),
            "kg",
            f"c^2/(4 k zeta^2) = {m25:.2f} kg rounds to 640 kg; at 640 kg zeta = {zeta640:.5f}",
        )
    )
    upper, _ = _roots(paper.FIG5_MASS, c, k)
    out.append(
        _rounding(
            "x_640",
            "Sec. 3",
            "m = 640 kg: x(t) = e^{-0.55t}(A_1 cos 2.12t + A_2 sin 2.12t)",
            "e^{-0.55t}, cos 2.12t",
            ("0.55", "2.12"),
            (-upper.real, upper.imag),
            "1/s",
            "decay rate c/2m and damped frequency omega_d at 640 kg; the constants are left undetermined",
        )
    )
    if ride is not None:
        out.append(_comfort(*ride))
    m_lo = float(model.mass_for_damping_ratio(0.3, c, k))
    m_hi = float(model.mass_for_damping_ratio(0.2, c, k))
    out.append(
        Claim(
            "zeta_automotive",
            "Sec. 1, Sec. 3",
            "an automotive suspension has zeta = 0.2 to 0.3",
            "0.2-0.3",
            (),
            (m_lo, m_hi),
            "kg",
            "unsupported",
            f"asserted without a source or a measurement; with this c and k it would need {m_lo:.0f} to "
            f"{m_hi:.0f} kg on one damper",
            quantity="m (zeta 0.3, 0.2)",
        )
    )
    return out


def _regime(key, m, printed, expected, c, k):
    """A claim on the regime at mass m; reproduced is the damping ratio."""
    found = model.regime(m, c, k)
    zeta = float(model.damping_ratio(m, c, k))
    return Claim(
        key,
        "Sec. 3, Fig. 4",
        f"m = {m:g} kg shows {printed}",
        printed,
        (),
        (zeta,),
        "",
        "reproduced" if found == expected else "differs",
        f"zeta = {zeta:.5f}: {found}",
        quantity="zeta",
    )


def _x30_verdict(c, k):
    """``erratum`` when the printed 30 kg solution misses x'(0) = 0 by more than its rounding allows.

    With A = x0/2 the printed form gives x'(0) = A (lambda_1 + lambda_2); the printed roots, each
    to 0.005, move that sum by at most 0.01, so x'(0) by at most A * 0.01.
    """
    allowed = paper.X0 / 2 * (printed_tolerance("-5.84") + printed_tolerance("-17.49"))
    return "erratum" if abs(_paper_30kg_mismatch(c, k)) > allowed else "reproduced"


def _comfort(judgement, how):
    """The claim of comfort at Figure 5's mass, judged by ISO 2631-1 (``judgement``) on a ride ``how``."""
    roads = ", ".join(judgement.worse)
    found = (
        f"worse than 'not uncomfortable' (Annex C) on {roads}, which contradicts it"
        if judgement.contradicted
        else "'not uncomfortable' (Annex C) on every road, which does not contradict it"
    )
    return Claim(
        "comfort_640",
        "Abstract, Sec. 3, Sec. 4",
        "at 640 kg and zeta = 0.25 the suspension 'still gives comfortable'",
        "comfortable",
        (),
        (judgement.largest,),
        "m/s^2",
        "differs" if judgement.contradicted else "unsupported",
        f"the paper computes no comfort measure; with its k and c, {how}, the largest a_w is "
        f"{judgement.largest:.4g} m/s^2 (class {judgement.road}): {found}; whether one shock can carry "
        "the mass is a separate question (the ride-comfort chapter)",
        quantity="largest a_w (640 kg, the paper's k and c)",
    )


def _paper_30kg_mismatch(c, k):
    """x'(0) of the paper's 30 kg solution A (e^{l1 t} + e^{l2 t}) with A = x0 / 2."""
    l1, l2 = model.characteristic_roots(30.0, c, k)
    a = paper.X0 / 2
    return float(a * (l1.real + l2.real))


def _solution_30(c, k):
    """The 30 kg solution under the paper's initial conditions, as text."""
    l1, l2 = (r.real for r in model.characteristic_roots(30.0, c, k))
    # x = A1 e^{l2 t} + A2 e^{l1 t}, A1 + A2 = x0, A1 l2 + A2 l1 = v0
    a1 = (paper.V0 - l1 * paper.X0) / (l2 - l1)
    a2 = paper.X0 - a1
    return f"x(t) = {a1:.5g} e^{{{l2:.5g} t}} {'-' if a2 < 0 else '+'} {abs(a2):.5g} e^{{{l1:.5g} t}}"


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
        ``reproduced``, ``difference``, ``tolerance``, ``unit``, ``verdict`` and ``note``.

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


def formatted(table, digits=5):
    """The claims table for reading: numbers as text to ``digits`` significant digits, units attached.

    Parameters
    ----------
    table : pandas.DataFrame
        As returned by :func:`claims_table`.
    digits : int, optional
        Significant digits of the numbers.

    Returns
    -------
    pandas.DataFrame
        Columns ``claim`` (with where it is in the paper), ``paper``,
        ``reproduced``, ``difference``, ``tolerance``, ``verdict`` and ``note``.

    Examples
    --------
    >>> formatted(claims_table(claims())).loc["m_critical", "reproduced"]
    '39.967 kg'
    """

    def fmt(values, unit=""):
        return ", ".join(f"{x:.{digits}g}" for x in values if np.isfinite(x)) + (f" {unit}" if values and unit else "")

    out = pd.DataFrame(index=table.index)
    out["claim"] = [f"{c} ({w})" for c, w in zip(table["claim"], table["where"], strict=True)]
    out["paper"] = [
        f"{p} {u}".strip() if v else p for p, u, v in zip(table["paper"], table["unit"], table["values"], strict=True)
    ]
    out["reproduced"] = [fmt(x, u) for x, u in zip(table["reproduced"], table["unit"], strict=True)]
    out["difference"] = [fmt(x) for x in table["difference"]]
    out["tolerance"] = [fmt(x) for x in table["tolerance"]]
    out["verdict"] = table["verdict"]
    out["note"] = table["note"]
    return out


def _significant(x, digits):
    """``x`` to ``digits`` significant digits, in plain notation for the table (0 prints as "0")."""
    return np.format_float_positional(float(x), precision=digits, unique=True, fractional=False, trim="-")


def reading(table, digits=5):
    """The claims table as the book shows it: one row per statement, the reason on every row.

    Columns, for :class:`suspension.report.Table`, each cell a text or a (main, detail)
    pair: the statement, with where the paper makes it; the paper's values as printed; this
    book's values to ``digits`` significant digits, with their differences and the printed
    tolerances to two significant digits; and the verdict as a mark and a word
    (:data:`MARKS`), with the reason for it.

    Parameters
    ----------
    table : pandas.DataFrame
        The claims, from :func:`claims_table`.
    digits : int, default 5
        Significant digits of this book's values.

    Returns
    -------
    pandas.DataFrame
        One row per claim, indexed by its key, with the four columns above.

    Examples
    --------
    >>> rows = reading(claims_table(claims()))
    >>> rows.loc["m_critical", "This book"]
    ('39.967 kg', 'difference −0.033 kg; tolerance ±5 kg')
    >>> rows.loc["x_30", "This book"], rows.loc["x_30", "Verdict and reason"][0]
    ("x'(0) = −1.1667 m/s", '✗ erratum')
    >>> rows.loc["roots_50", "This book"][0]  # printed as a complex pair, shown as one
    '−7 ± 3.5071i 1/s'
    """
    import pandas as pd

    def numbers(values, unit, sig, sign=""):
        text = ", ".join(sign + _significant(x, sig) for x in values if np.isfinite(x))
        return f"{text} {unit}".strip().replace("-", "−") if text else "–"

    rows = []
    for _, row in table.iterrows():
        unit = row["unit"]
        checked = bool(row["values"])
        numeric = checked and re.fullmatch(r"[-+\d., ±i]+", row["paper"]) is not None
        found = numbers(row["reproduced"], unit, digits)
        if re.fullmatch(r"\S+ ± \S+i", row["paper"]) and len(row["reproduced"]) == 2:  # a complex pair
            real, imaginary = (numbers([x], "", digits) for x in row["reproduced"])
            found = f"{real} ± {imaginary}i {unit}"
        if row["quantity"] and found != "–":
            found = f"{row['quantity']} = {found}"
        difference = numbers(row["difference"], unit, 2) if checked else ""
        tolerance = numbers(row["tolerance"], unit, 2, sign="±") if len(row["tolerance"]) else ""
        detail = "; ".join(
            part
            for part in (
                f"difference {difference}" if difference else "",
                f"tolerance {tolerance}" if tolerance else "",
            )
            if part
        )
        rows.append(
            {
                "Statement of the paper": (row["claim"], row["where"]),
                "The paper prints": f"{row['paper']} {unit}".strip() if numeric else row["paper"],
                "This book": (found, detail) if detail else found,
                "Verdict and reason": (
                    f"{MARKS[row['verdict']]} {row['verdict']}",
                    row["note"] or "every value rounds to the printed one",
                ),
            }
        )
    out = pd.DataFrame(rows, index=table.index)
    out.index.name = None  # the keys are for code, not for the reader
    return out
