"""The book's key quantities, and the one way each is written.

Every number the book pastes into its prose, and the numbers its tables, captions and figure
legends share with the prose, are rendered here: one :class:`Quantity` per quantity names its
symbol, its unit and the digits it is shown with, so that the fitted damping coefficient reads
the same on every page, in every table and in every legend. The digits follow the paper's
precision where the paper prints the quantity, and otherwise the uncertainty of the fit it comes
from (a spring rate with a standard error of a few N/m is shown to 0.1 N/m).

A quantity is stored in SI units by the computation and shown in its unit here: a static sag
computed in metres is shown in millimetres (``scale = 1e3``).

A number and its unit are joined by a no-break space (:data:`NBSP`, U+00A0), as are the words of a
unit (``N s/m``) and the parts of a number (``1.2 × 10⁻⁷``, ``< 0.001``): a line of the HTML or the
PDF never ends between "3065.8" and "N/m". The doctests below show it as ``\xa0``.

Keys are the names under which the notebooks glue the quantities. A family of quantities (one
per mass, or per mass and road) has one entry whose key is the family's prefix: ``aw`` renders
``aw_shock_A`` and ``aw_fig5_B`` alike.

Examples
--------
>>> text("c_fit", 697.77123)
'697.8\xa0N\xa0s/m'
>>> text("sag_fig5", 2.0321)
'2032\xa0mm'
>>> number("zeta_40_paper", 0.999589)
'0.99959'
>>> interval("k_fit", 3059.31, 3072.28)
'3059.3 to 3072.3\xa0N/m'
"""

import dataclasses
import math
import numbers
import re

__all__ = [
    "NBSP",
    "QUANTITIES",
    "Quantity",
    "apostrophes",
    "fixed",
    "get",
    "hold_units",
    "interval",
    "number",
    "text",
    "with_unit",
]

MINUS = "\N{MINUS SIGN}"
#: Between a number and its unit, inside a unit and inside a number: a space no line ends at.
NBSP = "\N{NO-BREAK SPACE}"
_SUPERSCRIPTS = str.maketrans("0123456789-", "⁰¹²³⁴⁵⁶⁷⁸⁹⁻")


@dataclasses.dataclass(frozen=True)
class Quantity:  # numpydoc ignore=EX01
    """A key quantity of the book: what it is, and how it is written.

    Attributes
    ----------
    key : str
        The name it is glued under (or the prefix of a family of names).
    meaning : str
        What it is, in a few words, for the key-numbers page.
    unit : str
        The unit it is shown in (empty for a pure number).
    decimals : int or None
        Digits after the decimal point, when ``significant`` is not given. None for an input,
        which is written as it is given: the shortest decimal form of its value (42.5 kg stays
        42.5 kg, 30 kg stays 30 kg).
    significant : int or None
        Significant digits instead of fixed decimals, for a quantity whose size varies by
        orders of magnitude with the data.
    scale : float
        Shown value = computed (SI) value x ``scale``: 1e3 for metres shown in millimetres.
    symbol : str
        Its symbol in LaTeX, for the key-numbers page (empty when it has none).
    chapter : str
        The notebook that computes it (its file name without ``.ipynb``).
    floor : float or None
        A value above zero and below it (SI) is written ``< floor``: a quantity that the
        arithmetic leaves at 1e-16 of its scale is not shown to sixteen digits.
    """

    key: str
    meaning: str
    unit: str = ""
    decimals: int | None = 0
    significant: int | None = None
    scale: float = 1.0
    symbol: str = ""
    chapter: str = ""
    floor: float | None = None

    def number(self, value):
        """The value as the book writes it, without its unit.

        Parameters
        ----------
        value : float or int
            The value in SI units (before ``scale``).

        Returns
        -------
        str
            The number, with a minus sign (U+2212) for negative values.

        Raises
        ------
        TypeError
            If ``value`` is not a real number.

        Examples
        --------
        >>> get("c_intercept").number(-14.71), get("m_fig4").number(42.5)
        ('−14.7', '42.5')
        """
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise TypeError(f"{self.key}: a key quantity is a real number, got {value!r}")
        if self.floor is not None and 0 < abs(float(value)) < self.floor:  # the floor as it is: < 0.001
            return (
                "<" + NBSP + dataclasses.replace(self, floor=None, decimals=None, significant=None).number(self.floor)
            )
        shown = float(value) * self.scale
        if not math.isfinite(shown):
            return {math.inf: "∞", -math.inf: MINUS + "∞"}.get(shown, "not a number")
        if self.significant is not None:
            if shown and abs(shown) < 1e-3:  # a small p-value: 1.2 × 10⁻⁷
                mantissa, exponent = f"{shown:.{self.significant - 1}e}".split("e")
                power = str(int(exponent)).translate(_SUPERSCRIPTS)
                return f"{mantissa}{NBSP}×{NBSP}10{power}".replace("-", MINUS)
            digits = self.significant - 1 - math.floor(math.log10(abs(shown))) if shown else self.significant - 1
            decimals = max(0, digits)
        elif self.decimals is None:  # an input, as given
            out = repr(round(shown, 12)).removesuffix(".0") if abs(shown) < 1e15 else f"{shown:.0f}"
            return (out if float(out) != 0 else "0").replace("-", MINUS)
        else:
            decimals = self.decimals
        return fixed(shown, decimals)

    def text(self, value):
        """The value and its unit, as the book writes them in a sentence.

        Parameters
        ----------
        value : float or int
            The value in SI units (before ``scale``).

        Returns
        -------
        str
            Such as ``"697.8 N s/m"``, its spaces no-break spaces (:data:`NBSP`).

        Examples
        --------
        >>> get("sag_fig5").text(2.0321)
        '2032\xa0mm'
        """
        return with_unit(self.number(value), self.unit)

    def interval(self, low, high):
        """An interval, both ends written as the value is.

        Parameters
        ----------
        low, high : float
            The ends, in SI units.

        Returns
        -------
        str
            Such as ``"3059.3 to 3072.3 N/m"``, the space before the unit a no-break one.

        Examples
        --------
        >>> get("k_fit").interval(3059.31, 3072.28)
        '3059.3 to 3072.3\xa0N/m'
        """
        return with_unit(f"{self.number(low)} to {self.number(high)}", self.unit)


def with_unit(shown, unit):
    """A number as written and its unit, joined so that no line ends between them.

    Parameters
    ----------
    shown : str
        The number (or interval) as the book writes it.
    unit : str
        Its unit; empty for a pure number.

    Returns
    -------
    str
        ``shown``, a no-break space and ``unit`` with its spaces made no-break ones; ``shown``
        alone without a unit.

    Examples
    --------
    >>> with_unit("697.8", "N s/m"), with_unit("0.25", "")
    ('697.8\xa0N\xa0s/m', '0.25')
    """
    return f"{shown}{NBSP}{unit.replace(' ', NBSP)}" if unit else shown


#: The units a typed number is held to, each a whole word; and the space before one after a number,
#: which :func:`hold_units` joins.
UNITS = r"(?:N s/m|kN/m|N/m|kg|mm/s|mm|m/s²|m/s|km/h|Hz|rad/s|1/s|kN|MN|N|m|s|h|%)(?![\w/²])"
UNIT_SPACE = re.compile(rf"(?<=\d) (?={UNITS})")


def hold_units(text, after_number=False):
    """Typed text with each number held to its unit, as :func:`with_unit` holds a pasted one.

    Parameters
    ----------
    text : str
        Prose with numbers and units typed in it, such as a statement of the paper.
    after_number : bool, default False
        Whether ``text`` follows a number (a formula ``$k = 3065$`` before " N/m"): its first
        space, before a unit, is joined too.

    Returns
    -------
    str
        ``text`` with a no-break space between each number and its unit, and inside "N s/m".

    Examples
    --------
    >>> hold_units("comfort at 640 kg in 2 steps, c = 700 N s/m")
    'comfort at 640\xa0kg in 2 steps, c = 700\xa0N\xa0s/m'
    >>> hold_units(" N/m and", after_number=True)
    '\xa0N/m and'
    """
    if after_number and UNIT_SPACE.match("0" + text, 1):
        text = NBSP + text[1:]
    return UNIT_SPACE.sub(NBSP, text).replace("N s/m", f"N{NBSP}s/m")


# A straight quote in prose: an opening one before a word (not after one), else an apostrophe or
# a closing quote after a letter ("paper's", "shocks' travel"), but not a prime (x'(0), x''(t));
# outside maths ($...$, matplotlib's).
_OPENING = re.compile(r"(?<![\w'\u2019])'(?=\w)")
_CLOSING = re.compile(r"(?<=[^\W\d_])'(?!['(])|(?<=[.,!?])'(?=\s|$)")
_MATHS = re.compile(r"(?<!\\)\$.*?(?<!\\)\$")


def apostrophes(text):
    """Make the straight quotes of prose typographic: the apostrophe and closing quote ’, the opening ‘.

    Code and the names a user supplies keep their straight quotes: this is for the book's own
    words (a table's head, a figure's legend), and maths between ``$`` is left as it is (a prime).

    Parameters
    ----------
    text : str
        Prose.

    Returns
    -------
    str
        ``text`` with its quotes made typographic.

    Examples
    --------
    >>> apostrophes("the paper's k, the shocks' travel, 'no bend' and $x'$")
    "the paper’s k, the shocks’ travel, ‘no bend’ and $x'$"
    >>> apostrophes("x'(0) and x''(t) are derivatives")
    "x'(0) and x''(t) are derivatives"
    """
    parts = []
    end = 0
    for found in _MATHS.finditer(text):
        parts += [_CLOSING.sub("\u2019", _OPENING.sub("\u2018", text[end : found.start()])), found.group()]
        end = found.end()
    parts.append(_CLOSING.sub("\u2019", _OPENING.sub("\u2018", text[end:])))
    return "".join(parts)


def _q(key, meaning, unit="", decimals=0, chapter="", symbol="", **kw):
    return Quantity(key, meaning, unit, decimals, chapter=chapter, symbol=symbol, **kw)


# One entry per quantity, grouped by the chapter that computes it. The digits: the fitted
# slopes to 0.1 of their unit (standard errors of a few units); masses derived from them to
# 0.1 kg; ratios and damping ratios as the paper prints them or to four digits. A quantity that a
# table sets beside its fitted counterpart, computed with the paper's k and c (the "paper's"
# columns of the regimes and of Figure 5: zeta_paper, root_paper, decay_640_paper, wd_640_paper),
# has the fitted one's decimals, so that a row compares like with like; the values the paper
# prints are quoted as printed (the claims table's column "The paper prints").
_ENTRIES = [
    # --- the paper's printed values (suspension.paper), as printed ---
    _q("paper_k", "spring rate printed by the paper", "N/m", 0, "", "k"),
    _q("paper_c", "damping coefficient printed by the paper", "N s/m", 0, "", "c"),
    _q("paper_tested_deflection", "deflection of the paper's 300 N test at its k", "mm", 0, "plausibility", scale=1e3),
    # --- the scenario and the inputs (suspension.inputs) ---
    _q("zeta_fig5", "damping ratio of Figure 5 (an input)", "", None, "free_response", r"\zeta"),
    _q("mass_per_shock", "sprung mass carried by one rear shock (scenario)", "kg", 1, "scenario", "m_s"),
    _q("speed_kmh", "riding speed (scenario)", "km/h", 0, "scenario"),
    _q("machine_mass", "mass of the motorcycle (scenario)", "kg", None, "scenario"),
    _q("rider_mass", "mass of the rider (scenario)", "kg", None, "scenario"),
    _q("rear_share", "share of the weight on the rear wheel (scenario)", "", None, "scenario"),
    _q(
        "rear_unsprung_mass",
        "unsprung mass of the rear: wheel, tyre, brake, swing arm (scenario)",
        "kg",
        None,
        "scenario",
    ),
    _q("rear_shocks", "rear shocks sharing the load (scenario)", "", 0, "scenario"),
    _q("tyre_stiffness", "radial stiffness of the rear tyre (scenario)", "kN/m", None, "scenario", scale=1e-3),
    _q("seed", "seed of the random road profiles (scenario)", "", 0, "scenario"),
    # --- spring_test ---
    _q("k_fit", "spring rate fitted to the spring test", "N/m", 1, "spring_test", "k"),
    _q("k_se", "standard error of the fitted spring rate", "N/m", 1, "spring_test"),
    _q("k_intercept", "intercept of the spring-test line", "N", 2, "spring_test", "F_0"),
    _q("k_r2", "coefficient of determination of the spring-test line", "", 6, "spring_test", "R_k^2"),
    _q("k_n", "points of the spring test", "", 0, "spring_test"),
    _q("k_p_curvature", "p-value of the quadratic term of the spring test", "", significant=2, chapter="spring_test"),
    _q("k_residual_max", "largest residual of the spring-test line", "N", 2, "spring_test"),
    _q("tested_load", "largest load of the spring test", "N", 0, "spring_test"),
    _q("tested_deflection", "largest deflection of the spring test", "mm", 2, "spring_test", scale=1e3),
    # --- damper_test ---
    _q("c_fit", "rebound damping coefficient fitted to the absorber test", "N s/m", 1, "damper_test", "c"),
    _q("c_se", "standard error of the rebound damping coefficient", "N s/m", 1, "damper_test"),
    _q("c_intercept", "intercept of the rebound line", "N", 1, "damper_test", "F_{0,d}"),
    _q("c_r2", "coefficient of determination of the rebound line", "", 5, "damper_test", "R_c^2"),
    _q("c_n", "points of the rebound stroke", "", 0, "damper_test"),
    _q("c_max_speed", "largest piston speed of the absorber test", "m/s", 2, "damper_test"),
    _q(
        "c_comp_fit", "compression damping coefficient fitted to the absorber test", "N s/m", 1, "damper_test", "c_comp"
    ),
    _q("c_comp_intercept", "intercept of the compression line", "N", 1, "damper_test"),
    _q("c_ratio", "rebound over compression damping coefficient", "", 2, "damper_test", "c/c_comp"),
    _q("c_comp_ratio", "compression over rebound damping coefficient", "", 2, "damper_test", "c_comp/c"),
    _q("c_comp_se", "standard error of the compression damping coefficient", "N s/m", 1, "damper_test"),
    _q("c_comp_r2", "coefficient of determination of the compression line", "", 5, "damper_test", "R_c^2"),
    _q("c_comp_n", "points of the compression stroke", "", 0, "damper_test"),
    _q("c_p_curvature", "p-value of the quadratic term, rebound", significant=2, chapter="damper_test"),
    _q("c_comp_p_curvature", "p-value of the quadratic term, compression", significant=2, chapter="damper_test"),
    _q("c_familywise", "chance of a false bend on some stroke", "%", significant=2, chapter="damper_test", scale=100),
    _q("c_digressive_intercept", "intercept of a line fitted to F = c v^0.8, no friction", "N", 1, "damper_test"),
    # --- free_response: the masses the fitted and the printed k and c give ---
    _q("m_critical", "critical mass c^2/4k, fitted k and c", "kg", 1, "free_response", "m_c"),
    _q("m_critical_paper", "critical mass c^2/4k, the paper's k and c", "kg", 3, "free_response", "m_c"),
    _q(
        "m_fig5",
        "mass of Figure 5: the fitted k and c damp it at the damping ratio of Figure 5",
        "kg",
        1,
        "free_response",
    ),
    _q("m_fig5_paper", "mass the paper's k and c damp at the damping ratio of Figure 5", "kg", 2, "free_response"),
    _q("zeta_40_paper", "damping ratio at 40 kg, the paper's k and c", "", 5, "free_response", r"\zeta"),
    _q("sag_fig5", "static sag of the Figure 5 mass on the fitted spring", "mm", 0, "free_response", scale=1e3),
    _q("sag_640_paper", "static sag of 640 kg on the paper's spring", "mm", 0, "free_response", scale=1e3),
    _q("fn_fig5", "natural frequency of the Figure 5 mass, fitted k", "Hz", 3, "free_response", "f_n"),
    _q("fn_640_paper", "natural frequency of 640 kg, the paper's k", "Hz", 3, "free_response", "f_n"),
    # --- free_response (the chapter's other quantities) ---
    _q("x0", "initial displacement x(0) of the free response (an input)", "m", None, "free_response", "x_0"),
    _q("v0", "initial velocity of the free response (an input)", "m/s", None, "free_response", "v_0"),
    _q("m_fig4", "a mass of Figure 4 (an input; the family of the table and legend)", "kg", None, "free_response", "m"),
    _q("paper_m_fig5", "mass of Figure 5 printed by the paper", "kg", 0, "", "m"),
    _q("zeta_fit", "damping ratio at a mass of the table, fitted k and c", "", 3, "free_response", r"\zeta"),
    _q("zeta_paper", "damping ratio at a mass of the table, the paper's k and c", "", 3, "free_response", r"\zeta"),
    _q(
        "zeta_table",
        "damping ratio in a column of masses, fitted k and c and the paper's at 640 kg",
        "",
        3,
        "plausibility",
        r"\zeta",
    ),
    _q("zeta_30_paper", "damping ratio at 30 kg, the paper's k and c", "", 5, "free_response", r"\zeta"),
    _q("zeta_50_paper", "damping ratio at 50 kg, the paper's k and c", "", 5, "free_response", r"\zeta"),
    _q("zeta_640_paper", "damping ratio at 640 kg, the paper's k and c", "", 5, "free_response", r"\zeta"),
    _q("root_fit", "part of a characteristic root, fitted k and c", "1/s", 3, "free_response", r"\lambda"),
    _q("root_paper", "part of a characteristic root, the paper's k and c", "1/s", 3, "free_response", r"\lambda"),
    _q("wd_paper", "damped frequency at a mass of the claims, the paper's k and c", "rad/s", 3, "claims", r"\omega_d"),
    _q("decay_fig5", "decay rate c/(2m) of the Figure 5 mass, fitted k and c", "1/s", 3, "free_response", "a"),
    _q("wd_fig5", "damped frequency of the Figure 5 mass, fitted k and c", "rad/s", 3, "free_response", r"\omega_d"),
    _q("fd_fig5", "damped frequency of the Figure 5 mass in Hz, fitted k and c", "Hz", 3, "free_response", "f_d"),
    _q("period_fig5", "damped period of the Figure 5 mass, fitted k and c", "s", 3, "free_response", "T_d"),
    _q("periods_2pct_fig5", "damped periods until the Figure 5 envelope is below 2 % of x(0)", "", 2, "free_response"),
    _q("decay_640_paper", "decay rate c/(2m) of 640 kg, the paper's k and c", "1/s", 3, "free_response", "a"),
    _q("wd_640_paper", "damped frequency of 640 kg, the paper's k and c", "rad/s", 3, "free_response", r"\omega_d"),
    _q("fd_640_paper", "damped frequency of 640 kg in Hz, the paper's k and c", "Hz", 3, "free_response", "f_d"),
    _q("gap_fig4", "largest gap, fitted to printed curves, Fig. 4", "mm", 2, "free_response", scale=1e3, significant=2),
    _q("gap_fig5", "largest gap, fitted to printed curves, Fig. 5", "mm", 2, "free_response", scale=1e3, significant=2),
    # --- asymmetric_damper ---
    _q("friction_rebound", "rebound friction read from its intercept", "N", 1, "asymmetric_damper", "F_r"),
    _q("friction_compression", "compression friction read from its intercept", "N", 1, "asymmetric_damper", "F_c"),
    _q("response_span", "time span of the asymmetric-damper responses", "s", 0, "asymmetric_damper"),
    _q("overshoot_linear", "overshoot/x(0), one coefficient", "%", 0, "asymmetric_damper", significant=3, scale=100),
    _q("overshoot_bilinear", "overshoot/x(0), two coefficients", "%", 0, "asymmetric_damper", significant=3, scale=100),
    _q("overshoot_friction", "overshoot/x(0), with friction", "%", 0, "asymmetric_damper", significant=3, scale=100),
    _q("bilinear_difference", "largest gap, one- and two-coefficient motion", "mm", 2, "asymmetric_damper", scale=1e3),
    _q("reversals_friction", "reversals before the mass sticks, with friction", "", 0, "asymmetric_damper"),
    _q("friction_stuck_time", "time at which the mass sticks, with friction", "s", 2, "asymmetric_damper"),
    _q("friction_stuck_at", "where the mass sticks, from the equilibrium", "mm", 2, "asymmetric_damper", scale=1e3),
    _q("reversals_span_linear", "reversals in the span, one coefficient", "", 0, "asymmetric_damper"),
    _q("reversals_span_bilinear", "reversals in the span, two coefficients", "", 0, "asymmetric_damper"),
    # --- plausibility ---
    _q(
        "shock_length",
        "length of a rear shock, bound on its spring's compression (assumption)",
        "mm",
        0,
        "plausibility",
        scale=1e3,
    ),
    _q("tested_mass", "mass whose weight is the largest load of the spring test", "kg", 1, "plausibility"),
    _q("sag", "static sag m g / k of a mass (family: sag_shock, ...)", "mm", 1, "plausibility", scale=1e3),
    _q("fn", "natural frequency of a mass (family: fn_shock, ...)", "Hz", 3, "plausibility", "f_n"),
    _q("period", "damped period of a mass (family)", "s", 3, "plausibility", "T_d"),
    _q("decrement", "logarithmic decrement of a mass (family)", "", 3, "plausibility", r"\delta"),
    _q(
        "overshoot",
        "first overshoot from rest, of x0 (family)",
        "%",
        0,
        "plausibility",
        significant=3,
        scale=100,
        floor=1e-5,
    ),
    _q("settling", "2 % settling time of the free response (family)", "s", 2, "plausibility"),
    _q("settling_estimate_fig5", "envelope estimate of settling, Figure 5 mass", "s", 2, "plausibility"),
    # --- forced_response ---
    _q("resonance", "base-excitation resonance, the peak of T (family)", "Hz", 3, "forced_response", "f_p"),
    _q("t_peak", "peak transmissibility at the base-excitation resonance (family)", "", 3, "forced_response", "T_p"),
    _q("force_resonance", "force-excitation resonance, f_n sqrt(1 - 2 zeta^2) (family)", "Hz", 3, "forced_response"),
    _q("isolation", "isolation frequency sqrt(2) f_n, above which T < 1 (family)", "Hz", 3, "forced_response"),
    _q("accel_gain", "body acceleration per unit road displacement (family)", "(m/s²)/m", 1, "forced_response"),
    _q("gain_frequency", "frequency of the acceleration gain of the table", "Hz", 0, "forced_response"),
    # --- quarter_car ---
    _q(
        "qc_check_tolerance",
        "relative tolerance of the check of the package's quarter car against its transfer functions",
        "",
        significant=1,
        chapter="quarter_car",
    ),
    _q("qc_check_sets", "parameter sets of that check", "", 0, "quarter_car"),
    _q("qc_check_f", "an end of the frequency range of that check (family)", "Hz", 0, "quarter_car"),
    # --- ride_comfort ---
    _q("m_unsprung", "unsprung mass under one rear shock (scenario)", "kg", None, "ride_comfort", "m_u"),
    _q(
        "k_tyre",
        "radial tyre stiffness under one rear shock (scenario)",
        "kN/m",
        None,
        "ride_comfort",
        "k_t",
        scale=1e-3,
    ),
    _q("motion_ratio", "motion ratio, shock travel over wheel travel (scenario)", "", None, "ride_comfort", "q"),
    _q("ms_exposure", "exposure of the motion sickness dose", "h", 0, "ride_comfort", "T_e", scale=1 / 3600),
    _q("f_band_lo", "lowest frequency of the ISO 8608 road band at the speed", "Hz", 3, "ride_comfort"),
    _q("wk_lo", "lowest frequency where W_k is within 90 % of its peak", "Hz", 0, "ride_comfort"),
    _q("wk_hi", "highest frequency where W_k is within 90 % of its peak", "Hz", 0, "ride_comfort"),
    _q("wf_hi", "highest frequency where W_f is above half its peak", "Hz", 2, "ride_comfort"),
    _q("f_band_hi", "highest frequency of the ISO 8608 road band at the speed", "Hz", 1, "ride_comfort"),
    _q("f_band_top", "upper edges of the road band compared", "Hz", 1, "ride_comfort"),
    _q(
        "band_change",
        "change of a_w as the band's upper edge moves",
        "%",
        significant=2,
        chapter="ride_comfort",
        scale=100,
    ),
    _q("f_hop", "wheel hop, uncoupled undamped estimate sqrt((k + k_t)/m_u)/2 pi", "Hz", 1, "ride_comfort"),
    _q("f_wheel", "natural frequency of the quarter car's wheel mode", "Hz", 1, "ride_comfort"),
    _q("zeta_wheel", "damping ratio of the quarter car's wheel mode", "", 2, "ride_comfort", r"\zeta_u"),
    _q("fd_wheel", "damped frequency of the quarter car's wheel mode", "Hz", 1, "ride_comfort"),
    _q("f_body", "natural frequency of the quarter car's body mode", "Hz", 3, "ride_comfort"),
    _q("zeta_body", "damping ratio of the quarter car's body mode", "", 2, "ride_comfort", r"\zeta_s"),
    _q("fd_body", "damped frequency of the quarter car's body mode", "Hz", 3, "ride_comfort"),
    _q("gain_part", "relative difference at which the two models' gains part", "%", 0, "ride_comfort", scale=100),
    _q("f_part", "frequency where the two models' gains first part", "Hz", significant=2, chapter="ride_comfort"),
    _q(
        "gain_ratio", "quarter car's gain over the one-mass gain", "%", significant=2, chapter="ride_comfort", scale=100
    ),
    _q("f_ratio_max", "frequency of the largest quarter car over one-mass gain", "Hz", 1, "ride_comfort"),
    _q("f_plot_top", "highest frequency of the gain figure", "Hz", 0, "ride_comfort"),
    _q("aw", "W_k-weighted r.m.s. body acceleration", "m/s²", 3, "ride_comfort", "a_w"),
    _q("aw_edge", "an edge of the likely reactions of ISO 2631-1 Annex C", "m/s²", None, "ride_comfort"),
    _q("a_rms_ride", "unweighted r.m.s. body acceleration of the simulated ride", "m/s²", 3, "ride_comfort"),
    _q(
        "edge_margin",
        "distance of a_w to the nearest Annex C edge",
        "%",
        significant=2,
        chapter="ride_comfort",
        scale=100,
    ),
    _q("n_same_labels", "cases where both models give the same Annex C reactions", "", 0, "ride_comfort"),
    _q("n_ride_cases", "cases (mass and road) of the comfort table", "", 0, "ride_comfort"),
    _q("n_changed", "cases of the sensitivity study whose Annex C reactions change", "", 0, "ride_comfort"),
    _q("n_variant_cases", "cases (mass, road and change) of the sensitivity study", "", 0, "ride_comfort"),
    _q("awf", "W_f-weighted r.m.s. body acceleration", "m/s²", 4, chapter="ride_comfort", symbol="a_{w,f}"),
    _q("msdv", "motion sickness dose value", "m/s¹·⁵", 2, chapter="ride_comfort", symbol=r"\mathrm{MSDV}_z"),
    _q("vomit", "percentage of adults who may vomit (ISO 2631-1 Annex D)", "%", significant=2, chapter="ride_comfort"),
    _q("ride_duration", "duration of the simulated ride", "s", 0, "ride_comfort"),
    _q("ride_window", "time shown of the simulated ride", "s", 0, "ride_comfort"),
    _q(
        "ride_gap",
        "relative difference of the simulated and the spectral a_w",
        "%",
        significant=2,
        chapter="ride_comfort",
        scale=100,
    ),
    # --- claims ---
    _q(
        "claim_difference",
        "this book's value less the paper's printed one, in the claims table",
        "",
        significant=2,
        chapter="claims",
    ),
    _q(
        "claim_tolerance",
        "half a unit in the last printed digit of a value of the paper",
        "",
        significant=1,
        chapter="claims",
    ),
    _q(
        "x30_velocity_paper",
        "x'(0) of the paper's one-constant 30 kg solution, A = x0/2",
        "m/s",
        significant=5,
        chapter="claims",
    ),
    _q("n_claims", "statements of the paper checked in the claims table", "", 0, "claims"),
    _q("tally", "statements of the claims table with a given verdict", "", 0, "claims"),
    # --- errata ---
    _q("constant_paper", "a constant of the paper's exact solutions, fixed by x(0) and its velocity", "m", 5, "errata"),
    # --- explorer ---
    _q("time_shown", "time the explorer shows at first, fitting the slowest decay of its curves", "s", 0, "explorer"),
    # --- key_numbers ---
    _q("curvature_tests", "curvature tests made by the book, one per line fitted", "", 0, "key_numbers"),
    _q(
        "curvature_familywise",
        "chance that one of them reports a bend in straight-line data",
        "%",
        0,
        "key_numbers",
        scale=100,
    ),
]

#: Every key quantity, by key.
QUANTITIES = {}
for _entry in _ENTRIES:
    if _entry.key in QUANTITIES:
        raise ValueError(f"two key quantities named {_entry.key!r}")
    QUANTITIES[_entry.key] = _entry
del _entry


def get(key):
    """The quantity of a glue name: the entry of that key, or of the family it belongs to.

    Parameters
    ----------
    key : str
        A key of :data:`QUANTITIES`, or a family's key followed by ``_`` and a suffix.

    Returns
    -------
    Quantity
        The entry; for a family, the entry of the longest key that prefixes ``key``.

    Raises
    ------
    KeyError
        If no entry matches; the message names the key.

    Examples
    --------
    >>> get("k_fit").unit
    'N/m'
    """
    if key in QUANTITIES:
        return QUANTITIES[key]
    parts = key.split("_")
    for end in range(len(parts) - 1, 0, -1):
        family = QUANTITIES.get("_".join(parts[:end]))
        if family is not None:
            return family
    raise KeyError(f"{key!r} is not a key quantity of suspension.quantities")


def fixed(value, decimals):
    """``value`` to ``decimals`` places as the book writes a number: a minus sign, and no "−0.0".

    Parameters
    ----------
    value : float
        A finite number, in the unit shown.
    decimals : int
        Places after the point, >= 0.

    Returns
    -------
    str
        The number.

    Examples
    --------
    >>> fixed(-14.71, 1), fixed(-0.04, 1), fixed(26.0, 0)
    ('−14.7', '0.0', '26')
    """
    out = f"{value:.{decimals}f}"
    if float(out) == 0:  # no "-0.0"
        out = out.lstrip("-")
    return out.replace("-", MINUS)


def number(key, value):
    """``get(key).number(value)``: the number as the book writes it.

    Parameters
    ----------
    key : str
        The quantity's key.
    value : float
        Its value, in SI units.

    Returns
    -------
    str
        The number without its unit.

    Examples
    --------
    >>> number("k_fit", 3065.7971)
    '3065.8'
    """
    return get(key).number(value)


def text(key, value):
    """``get(key).text(value)``: the number and its unit.

    Parameters
    ----------
    key : str
        The quantity's key.
    value : float
        Its value, in SI units.

    Returns
    -------
    str
        The number and its unit.

    Examples
    --------
    >>> text("tested_deflection", 0.0979)
    '97.90\xa0mm'
    """
    return get(key).text(value)


def interval(key, low, high):
    """``get(key).interval(low, high)``: an interval written as its quantity is.

    Parameters
    ----------
    key : str
        The quantity's key.
    low, high : float
        The ends, in SI units.

    Returns
    -------
    str
        Such as ``"3059.3 to 3072.3 N/m"``.

    Examples
    --------
    >>> interval("c_fit", 690.04, 705.5)
    '690.0 to 705.5\xa0N\xa0s/m'
    """
    return get(key).interval(low, high)
