"""Every numeric statement of Rusianto (2023), recomputed, with a verdict.

In the manner of ReScience reproductions: for each claim the paper's value as
printed, the reproduced value, their difference, the tolerance implied by the
printed precision (half a unit in the last printed digit) and a verdict:

``reproduced``
    the reproduced value rounds to the printed one (|difference| <= tolerance);
``differs``
    it does not;
``erratum``
    the statement itself is wrong, whatever the rounding (see the errata chapter);
``within 95 % CI``
    a slope fitted to the bench data (the committed reconstruction, or the user's
    files): the paper's value lies inside the fitted 95 % confidence interval;
``cited``
    a value quoted from the literature, not a result of the paper; the
    reproduced column shows what it implies for this suspension.
"""

from dataclasses import dataclass

import numpy as np
import pandas as pd

from . import measures, model, paper

__all__ = ["Claim", "claims", "claims_table", "formatted", "printed_tolerance"]


def printed_tolerance(text):
    """Half a unit in the last printed digit of a number as printed.

    Examples
    --------
    >>> printed_tolerance("5.84"), printed_tolerance("3065"), printed_tolerance("-17.49")
    (0.005, 0.5, 0.005)
    """
    text = text.strip().lstrip("+-")
    decimals = len(text.split(".")[1]) if "." in text else 0
    return 0.5 * 10.0**-decimals


@dataclass(frozen=True)
class Claim:
    """One statement of the paper and its check."""

    key: str
    where: str
    statement: str
    printed: str
    reproduced: float
    unit: str
    verdict: str
    note: str = ""

    @property
    def paper(self):
        """The printed value as a number (NaN for a statement that is not a number)."""
        try:
            return float(self.printed)
        except ValueError:
            return np.nan

    @property
    def tolerance(self):
        return printed_tolerance(self.printed) if np.isfinite(self.paper) else np.nan

    @property
    def difference(self):
        return self.reproduced - self.paper


def _rounding(key, where, statement, printed, reproduced, unit, note=""):
    tol = printed_tolerance(printed)
    verdict = "reproduced" if abs(float(reproduced) - float(printed)) <= tol else "differs"
    return Claim(key, where, statement, printed, float(reproduced), unit, verdict, note)


def _fitted(key, where, statement, printed, fit, unit, data):
    lo, hi = fit.slope_ci
    inside = lo <= float(printed) <= hi
    verdict = "within 95 % CI" if inside else "differs"
    note = f"fit to {data}: 95 % CI {lo:.1f} to {hi:.1f} {unit}"
    return Claim(key, where, statement, printed, fit.slope, unit, verdict, note)


def claims(k_fit=None, c_fit=None, k=paper.K, c=paper.C, data="the reconstructed data"):
    """The list of checked claims.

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

    Returns
    -------
    list of Claim
    """
    out = []
    if k_fit is not None:
        out.append(
            _fitted("k", "Sec. 3, Fig. 2", "spring rate k from the spring load test", "3065", k_fit, "N/m", data)
        )
    if c_fit is not None:
        out.append(_fitted("c", "Sec. 3, Fig. 3", "damping coefficient c, rebound stroke", "700", c_fit, "N s/m", data))
    m_crit = float(model.critical_mass(c, k))
    out.append(_rounding("m_critical", "Sec. 3", "mass at which c = 2 sqrt(mk), m = c^2/4k", "40", m_crit, "kg"))
    zeta40 = float(model.damping_ratio(40.0, c, k))
    l1, l2 = model.characteristic_roots(40.0, c, k)
    out.append(
        Claim(
            "zeta_40",
            "Sec. 3",
            "at m = 40 kg the damping is critical, zeta = 1",
            "1",
            zeta40,
            "",
            "erratum" if model.regime(40.0, c, k) != "critical" else "reproduced",
            f"{model.regime(40.0, c, k)}: roots {l2.real:.4g} ± {l2.imag:.4g}i",
        )
    )
    l1, l2 = model.characteristic_roots(30.0, c, k)
    out.append(_rounding("l1_30", "Sec. 3", "m = 30 kg: root lambda_1", "-5.84", l2.real, "1/s"))
    out.append(_rounding("l2_30", "Sec. 3", "m = 30 kg: root lambda_2", "-17.49", l1.real, "1/s"))
    x30 = _paper_30kg_mismatch(c, k)
    out.append(
        Claim(
            "x_30",
            "Sec. 3",
            "m = 30 kg: the solution, with one constant A; reproduced: its x'(0) with A set by x(0) = 0.1 m",
            "A(e^{-5.84t} + e^{-17.49t})",
            x30,
            "m/s",
            "erratum",
            f"x'(0) must be 0; the solution is {_solution_30(c, k)}",
        )
    )
    out.append(_regime("regime_30", 30.0, "over damping", "overdamped", c, k))
    l1, l2 = model.characteristic_roots(50.0, c, k)
    out.append(_regime("regime_50", 50.0, "under damping", "underdamped", c, k))
    out.append(_rounding("re_50", "Sec. 3", "m = 50 kg: real part of the roots", "-7", l2.real, "1/s"))
    out.append(_rounding("im_50", "Sec. 3", "m = 50 kg: imaginary part of the roots", "3.51", l2.imag, "rad/s"))
    out.append(
        _rounding(
            "wd_50_solution",
            "Sec. 3",
            "m = 50 kg: frequency in the written solution",
            "3.5",
            l2.imag,
            "rad/s",
            "the paper prints 3.51 for the root, then 3.5 in x(t)",
        )
    )
    m25 = float(model.mass_for_damping_ratio(paper.FIG5_ZETA, c, k))
    out.append(
        _rounding(
            "m_zeta_025",
            "Sec. 3",
            "zeta = 0.25 gives m = 640 kg, m = c^2/(4 k zeta^2)",
            "640",
            m25,
            "kg",
            f"{m25:.2f} kg rounds to {m25:.0f} kg; 640 kg is a rounding up",
        )
    )
    l1, l2 = model.characteristic_roots(paper.FIG5_MASS, c, k)
    out.append(_rounding("decay_640", "Sec. 3", "m = 640 kg: decay rate c/2m in x(t)", "0.55", -l2.real, "1/s"))
    out.append(_rounding("wd_640", "Sec. 3", "m = 640 kg: damped frequency in x(t)", "2.12", l2.imag, "rad/s"))
    out.append(
        _rounding(
            "zeta_640",
            "Abstract",
            "m = 640 kg has zeta = 0.25",
            "0.25",
            model.damping_ratio(paper.FIG5_MASS, c, k),
            "",
        )
    )
    sag = float(measures.static_sag(paper.FIG5_MASS, k))
    tested = paper.SPRING_TEST_MAX_LOAD / k
    fn = float(model.natural_frequency(paper.FIG5_MASS, k)) / (2 * np.pi)
    out.append(
        Claim(
            "comfort_640",
            "Abstract, Sec. 4",
            "at 640 kg, zeta = 0.25 'still gives comfortable' (static sag m g / k, in m)",
            "comfortable",
            sag,
            "m",
            "erratum",
            f"not measured; sag {sag / tested:.0f} times the tested deflection range; natural frequency "
            f"{fn:.3f} Hz, in the band below 0.5 Hz associated with motion sickness",
        )
    )
    m_lo = float(model.mass_for_damping_ratio(0.3, c, k))
    m_hi = float(model.mass_for_damping_ratio(0.2, c, k))
    out.append(
        Claim(
            "zeta_automotive",
            "Sec. 1, Sec. 3",
            "an automotive suspension has zeta = 0.2 to 0.3 (cited); lower end of the implied mass range",
            "0.2-0.3",
            m_lo,
            "kg",
            "cited",
            f"with this c and k, zeta = 0.3 to 0.2 needs {m_lo:.0f} to {m_hi:.0f} kg on one damper",
        )
    )
    return out


def _regime(key, m, printed, expected, c, k):
    """A claim on the regime at mass m; reproduced is the damping ratio."""
    found = model.regime(m, c, k)
    return Claim(
        key,
        "Sec. 3, Fig. 4",
        f"m = {m:g} kg shows {printed}; reproduced: zeta",
        printed,
        float(model.damping_ratio(m, c, k)),
        "",
        "reproduced" if found == expected else "differs",
        found,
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
    """The claims as a pandas DataFrame, one row each, in the paper's order."""
    rows = []
    for item in items:
        if not isinstance(item, Claim):
            raise TypeError(f"claims_table takes Claim items, got {type(item).__name__}")
        rows.append(
            {
                "claim": item.statement,
                "where": item.where,
                "paper": item.printed,
                "reproduced": item.reproduced,
                "difference": item.difference,
                "tolerance": item.tolerance,
                "unit": item.unit,
                "verdict": item.verdict,
                "note": item.note,
            }
        )
    return pd.DataFrame(rows, index=pd.Index([item.key for item in items], name="key"))


def formatted(table, digits=5):
    """The claims table for reading: numbers as text to ``digits`` significant digits, units attached.

    Returns
    -------
    pandas.DataFrame
        Columns ``claim`` (with where it is in the paper), ``paper``,
        ``reproduced``, ``difference``, ``tolerance``, ``verdict`` and ``note``.
    """

    def fmt(x, unit=""):
        if not np.isfinite(x):
            return ""
        return f"{x:.{digits}g} {unit}".strip()

    out = pd.DataFrame(index=table.index)
    out["claim"] = [f"{c} ({w})" for c, w in zip(table["claim"], table["where"], strict=True)]
    out["paper"] = [
        f"{p} {u}".strip() if np.isfinite(v) else p
        for p, u, v in zip(table["paper"], table["unit"], pd.to_numeric(table["paper"], errors="coerce"), strict=True)
    ]
    out["reproduced"] = [fmt(x, u) for x, u in zip(table["reproduced"], table["unit"], strict=True)]
    out["difference"] = [fmt(x) for x in table["difference"]]
    out["tolerance"] = [fmt(x) for x in table["tolerance"]]
    out["verdict"] = table["verdict"]
    out["note"] = table["note"]
    return out
