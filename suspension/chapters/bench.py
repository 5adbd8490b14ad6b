"""The bench files in force, loaded and fitted once for every chapter that reads them.

Examples
--------
>>> from suspension import inputs
>>> b = bench(inputs.current({}))
>>> round(b.k, 1), round(b.c, 1), b.reconstruction
(3065.8, 697.8, True)
>>> b.files, b.status
('data/spring_test.csv and data/damper_test.csv', "a reconstruction, not the paper's measurements")
"""

import dataclasses
import math

import numpy as np
import pandas as pd

from .. import data, fit, inputs, model, paper, quantities

__all__ = [
    "SHOWN_ROWS",
    "Bench",
    "as_given",
    "Name",
    "bench",
    "fig5_mass",
    "mass_origin",
    "rows_note",
    "shown_rows",
    "status",
    "units_note",
    "zeta_range",
]


#: The most rows of a bench file a page lists: the first and the last half of them.
SHOWN_ROWS = 40


class Name(str):
    """A name the user supplies (a file name, a path), which the book shows literally, whatever it holds.

    Examples
    --------
    >>> Name("my `file` *.csv")
    'my `file` *.csv'
    """

    __slots__ = ()


@dataclasses.dataclass(frozen=True)
class Bench:  # numpydoc ignore=EX01
    """The two bench files, loaded and fitted.

    Attributes
    ----------
    spring_source, damper_source : suspension.inputs.Source
        The files, their checksums and whether each is the committed reconstruction.
    spring_test, damper_test : pandas.DataFrame
        As loaded by :func:`suspension.data.load_spring_test` and ``load_damper_test``.
    k_fit : suspension.fit.LineFit
        The spring rate's line.
    c_fits : dict of str to suspension.fit.LineFit
        One line per stroke of the absorber file (``"rebound"``, and ``"compression"`` when the
        file has that stroke).
    """

    spring_source: inputs.Source
    damper_source: inputs.Source
    spring_test: pd.DataFrame
    damper_test: pd.DataFrame
    k_fit: fit.LineFit
    c_fits: dict

    @property
    def k(self):  # numpydoc ignore=RT01,EX01
        """The fitted spring rate (N/m)."""
        return float(self.k_fit.slope)

    @property
    def c(self):  # numpydoc ignore=RT01,EX01
        """The rebound damping coefficient (N s/m), the paper's one coefficient."""
        return float(self.c_fits["rebound"].slope)

    @property
    def c_compression(self):  # numpydoc ignore=RT01,EX01
        """The compression damping coefficient (N s/m), or None when the file has no compression stroke."""
        line = self.c_fits.get("compression")
        return None if line is None else float(line.slope)

    @property
    def tested_deflection(self):  # numpydoc ignore=RT01,EX01
        """The largest deflection of the spring test (m): the spring rate is known up to it."""
        return float(self.spring_test["displacement_m"].max())

    @property
    def reconstruction(self):  # numpydoc ignore=RT01,EX01
        """True when both files are the committed reconstruction."""
        return self.spring_source.reconstruction and self.damper_source.reconstruction

    @property
    def files(self):  # numpydoc ignore=RT01,EX01
        """The two files' names, as the pages name them (plain text, shown literally)."""
        return Name(f"{self.spring_source.name} and {self.damper_source.name}")

    @property
    def status(self):  # numpydoc ignore=RT01,EX01
        """What the two files are, in a few words (:func:`status`)."""
        return status(self.spring_source, self.damper_source)


def status(spring, damper):
    """What the bench files are, as the banner of a page that reads them says it.

    Parameters
    ----------
    spring, damper : suspension.inputs.Source
        The two files.

    Returns
    -------
    str
        A phrase of at most twelve words: a reconstruction, the reader's own files, or which of
        the two is the reconstruction.

    Examples
    --------
    >>> from suspension import inputs
    >>> committed = inputs.describe(inputs.ROOT / "data" / "spring_test.csv")
    >>> status(committed, committed)
    "a reconstruction, not the paper's measurements"
    """
    if spring.reconstruction and damper.reconstruction:
        return "a reconstruction, not the paper's measurements"
    if not (spring.reconstruction or damper.reconstruction):
        return "files of your own, not the committed reconstruction"
    which = "spring test" if spring.reconstruction else "absorber test"
    return f"only the {which} is the committed reconstruction"


def bench(inp):  # numpydoc ignore=EX01
    """Load and fit the two bench files in force.

    Parameters
    ----------
    inp : suspension.inputs.Inputs
        The inputs in force (:func:`suspension.inputs.current`).

    Returns
    -------
    Bench
        The files, as loaded, and their least-squares lines.
    """
    spring_test = data.load_spring_test(inp.spring_csv)
    damper_test = data.load_damper_test(inp.damper_csv)
    return Bench(
        spring_source=inputs.describe(inp.spring_csv),
        damper_source=inputs.describe(inp.damper_csv),
        spring_test=spring_test,
        damper_test=damper_test,
        k_fit=fit.spring_rate(spring_test),
        c_fits=fit.damping_coefficients(damper_test),
    )


def _rounded(value, up):
    """``value`` to three significant digits, rounded up or down, so that the bound shown is inside."""
    scale = 10.0 ** (2 - math.floor(math.log10(value)))
    return (math.ceil if up else math.floor)(value * scale) / scale


def zeta_range(k, c):
    """The damping ratios whose Figure 5 mass, c²/(4kζ²), lies in :data:`suspension.inputs.MASS`.

    Parameters
    ----------
    k, c : float
        The fitted spring rate (N/m) and rebound damping coefficient (N s/m).

    Returns
    -------
    tuple of float or None
        The lowest and the highest ζ allowed, within the range of ``SUSPENSION_ZETA``, each rounded
        inwards to three significant digits (the values a message names are allowed); None when no
        ζ of that range gives such a mass.

    Examples
    --------
    >>> zeta_range(3065.8, 697.8)
    (0.2, 0.99)
    """
    allowed = inputs.RANGES["zeta"]
    low = max(allowed.low, float(model.damping_ratio(inputs.MASS.high, c, k)))
    high = min(allowed.high, float(model.damping_ratio(inputs.MASS.low, c, k)))
    low, high = _rounded(low, up=True), _rounded(high, up=False)
    return (low, high) if low <= high else None


def _beside(value, limit):
    """``value`` to 3 significant digits (its whole part at least), or to as many more as tell it from ``limit``.

    >>> _beside(0.974, 1.0), _beside(397061.8, 1000.0), _beside(1000.004, 1000.0), _beside(1.2e-7, 1.0)
    ('0.974', '397062', '1000.004', '1.2e-07')
    """
    for digits in range(3, 18):
        if 1e-3 <= abs(value) < 1e7:
            text = f"{value:.{max(0, digits - 1 - math.floor(math.log10(abs(value))))}f}"
        else:
            text = f"{value:.{digits}g}"
        if float(text) != limit:
            return text
    return repr(value)


def fig5_mass(zeta, k, c, files=None):
    """The mass of Figure 5, c²/(4kζ²), refused when it lies outside the masses' range.

    ``SUSPENSION_ZETA`` is checked against its own range when it is read; the mass it implies
    depends on the bench files too, so it is checked here, where the chapters and the build's
    precheck get it.

    Parameters
    ----------
    zeta : float
        The damping ratio of Figure 5 (``SUSPENSION_ZETA``).
    k, c : float
        The fitted spring rate (N/m) and rebound damping coefficient (N s/m).
    files : tuple of path-like, optional
        The spring and damper files that ``k`` and ``c`` were fitted to, named in the message.

    Returns
    -------
    float
        The mass (kg), in :data:`suspension.inputs.MASS`.

    Raises
    ------
    suspension.inputs.InputError
        If the mass is outside :data:`suspension.inputs.MASS`, naming ζ and ``SUSPENSION_ZETA``, the
        mass (with the digits that tell it from the limit), the fitted k and c and their files, and
        the damping ratios allowed with these k and c, or, if there are none, that the files give no
        Figure 5.

    Examples
    --------
    >>> round(fig5_mass(0.25, 3065.8, 697.8), 1)
    635.3
    >>> import textwrap
    >>> try:
    ...     fig5_mass(0.01, 3065.8, 697.8, files=("spring.csv", "damper.csv"))
    ... except inputs.InputError as err:
    ...     print(textwrap.fill(str(err), 100))
    The damping ratio ζ = 0.01 (SUSPENSION_ZETA) gives Figure 5 a mass c²/(4kζ²) of 397062 kg with the
    fitted k = 3065.8 N/m and c = 697.8 N s/m (from 'spring.csv' and 'damper.csv'), outside [1, 1000] kg
    (from 1 kg to more than a heavy motorcycle with two riders weighs): with these k and c, set
    SUSPENSION_ZETA in [0.2, 0.99]
    """
    m = float(model.mass_for_damping_ratio(zeta, c, k))
    mass = inputs.MASS
    if mass.low <= m <= mass.high:
        return m
    allowed = zeta_range(k, c)
    if allowed is None:
        fix = (
            f"no damping ratio in {inputs.RANGES['zeta']} gives such a mass with these k and c (their critical "
            f"mass, c²/4k, is {_beside(float(model.critical_mass(c, k)), mass.low)} kg): check the bench files"
        )
    else:
        fix = f"with these k and c, set SUSPENSION_ZETA in [{allowed[0]:g}, {allowed[1]:g}]"
    fitted = f"the fitted k = {quantities.text('k_fit', k)} and c = {quantities.text('c_fit', c)}"
    if files is not None:
        fitted += " (from " + " and ".join(inputs._shown_path(path) for path in files) + ")"
    raise inputs.InputError(
        f"The damping ratio ζ = {zeta:g} (SUSPENSION_ZETA) gives Figure 5 a mass c²/(4kζ²) of "
        f"{_beside(m, mass.low if m < mass.low else mass.high)} kg with {fitted}, outside {mass} ({mass.why}): {fix}"
    )


def units_note(conversions):
    """The columns a loader converted to SI units, as a short phrase.

    Parameters
    ----------
    conversions : iterable of tuple
        ``(original column, SI column, factor)``, as in a loaded frame's ``attrs["conversions"]``.

    Returns
    -------
    str
        ``"none, the columns are in SI units"``, or each conversion, such as
        ``"displacement_mm to displacement_m (× 0.001)"``.

    Examples
    --------
    >>> units_note([])
    'none, the columns are in SI units'
    >>> units_note([("displacement_mm", "displacement_m", 0.001)])
    'displacement_mm to displacement_m (× 0.001)'
    """
    parts = [f"{original} to {si} (× {factor:g})" for original, si, factor in conversions]
    return "; ".join(parts) if parts else "none, the columns are in SI units"


def mass_origin(m):
    """Where a mass of the free-response figures (an input, ``SUSPENSION_MASSES``) comes from.

    Parameters
    ----------
    m : float
        The mass (kg).

    Returns
    -------
    str
        ``"Figure 4"`` for the paper's 30 and 50 kg, ``"the paper's critical mass"`` for the 40 kg
        that the paper calls critical (its text, not its Figure 4), else ``"an input"``.

    Examples
    --------
    >>> [mass_origin(m) for m in (30.0, 40.0, 50.0, 42.5)]
    ['Figure 4', "the paper's critical mass", 'Figure 4', 'an input']
    """
    if m in paper.FIG4_MASSES:
        return "Figure 4"
    if m == paper.CRITICAL_MASS:
        return "the paper's critical mass"
    return "an input"


def shown_rows(frame, most=SHOWN_ROWS):
    """The rows of a bench file that its page lists: all, or the first and the last ``most // 2``.

    Parameters
    ----------
    frame : pandas.DataFrame
        The file as loaded.
    most : int, optional
        The most rows listed.

    Returns
    -------
    pandas.DataFrame
        ``frame`` itself, or its head and tail.

    Examples
    --------
    >>> import pandas as pd
    >>> len(shown_rows(pd.DataFrame({"x": range(1000)}))), len(shown_rows(pd.DataFrame({"x": range(7)})))
    (40, 7)
    """
    if len(frame) <= most:
        return frame
    return pd.concat([frame.head(most // 2), frame.tail(most // 2)])


#: The most decimals a bench file's numbers are read to: a column written with more (a computed
#: float) is shown as a table shows a computed column (:class:`suspension.report.Table`).
MOST_DECIMALS = 9


def _written_decimals(written):
    """The fewest decimals that write every number of ``written`` exactly, or None beyond :data:`MOST_DECIMALS`."""
    written = np.asarray(written, dtype=float)
    written = written[np.isfinite(written)]
    for decimals in range(MOST_DECIMALS + 1):
        scaled = written * 10.0**decimals
        if np.all(np.abs(scaled - np.round(scaled)) <= 1e-9 * np.maximum(1.0, np.abs(scaled))):
            return decimals
    return None


def as_given(frame, column, scale=1.0, rows=None):
    """A column of a bench file as its page lists it: to the precision the file gives, not beyond.

    The file's numbers are read as floats, so their decimals are those that write every number
    of the column in the file's own unit exactly (``26`` and ``300`` have none: a load recorded to
    1 N is listed as 26, not 26.0). A column converted to SI on reading (``displacement_mm``), or
    shown in another unit (metres shown in millimetres, ``scale=1e3``), is listed to the decimals
    of that step in the unit shown: 0.00001 m is 0.01 mm, two decimals.

    Parameters
    ----------
    frame : pandas.DataFrame
        The file as loaded (:mod:`suspension.data`), its ``attrs["conversions"]`` naming the
        columns converted to SI.
    column : str
        The SI column (``force_N``).
    scale : float, optional
        Shown value = SI value x ``scale``.
    rows : pandas.DataFrame, optional
        The rows listed (:func:`shown_rows`); all of ``frame`` by default.

    Returns
    -------
    list of str
        The numbers, negative ones with a minus sign (U+2212).

    Examples
    --------
    >>> import pandas as pd
    >>> f = pd.DataFrame({"force_N": [0.0, 26.0, 300.0], "displacement_m": [0.0, 0.00836, 0.0895]})
    >>> as_given(f, "force_N"), as_given(f, "displacement_m", scale=1e3)
    (['0', '26', '300'], ['0.00', '8.36', '89.50'])
    >>> inches = pd.DataFrame({"displacement_m": [0.0, 0.33 * 0.0254]})  # 0.01 in, 0.254 mm
    >>> inches.attrs["conversions"] = [("displacement_in", "displacement_m", 0.0254)]
    >>> as_given(inches, "displacement_m", scale=1e3)
    ['0.0', '8.4']
    """
    factor = {si: factor for _, si, factor in frame.attrs.get("conversions", ())}.get(column, 1.0)
    values = frame[column].to_numpy(dtype=float)
    decimals = _written_decimals(values / factor)
    shown = (frame if rows is None else rows)[column].to_numpy(dtype=float) * scale
    if decimals is None:  # more decimals than a bench reads to: three significant digits of the least
        finite = np.abs(values[np.isfinite(values) & (values != 0)] * scale)
        decimals = int(min(6, max(0, 2 - np.floor(np.log10(finite.min()))))) if finite.size else 0
    else:  # the file's step in the unit shown, to the decimals that write it
        step = 10.0**-decimals * factor * scale
        decimals = max(0, math.ceil(-math.log10(step) - 1e-9))
    return [quantities.fixed(value, decimals) if np.isfinite(value) else "–" for value in shown]


def rows_note(n, most=SHOWN_ROWS):
    """Which rows of a file of ``n`` rows its page lists, as a short phrase.

    Parameters
    ----------
    n : int
        The file's data rows.
    most : int, optional
        The most rows listed (:func:`shown_rows`).

    Returns
    -------
    str
        ``"all 13 rows"``, or ``"the first 20 and the last 20 of 1000000 rows"``.

    Examples
    --------
    >>> rows_note(13), rows_note(1_000_000)
    ('all 13 rows', 'the first 20 and the last 20 of 1000000 rows')
    """
    if n <= most:
        return f"all {n} rows"
    return f"the first {most // 2} and the last {most // 2} of {n} rows"
