"""The inputs of the book, resolved in one place: the environment over the configuration.

Every notebook takes its inputs from :func:`current`: the two bench files, the masses of
Figure 4, the damping ratio of Figure 5, the initial conditions and the scenario of the
chapters beyond the paper. Each has a configured value (the paper's, from
:mod:`suspension.paper`, or the scenario's, from :mod:`suspension.scenario`) and an
environment variable that overrides it:

- ``SUSPENSION_SPRING_CSV``: the spring load test (Figure 2), configured ``data/spring_test.csv``;
- ``SUSPENSION_DAMPER_CSV``: the absorber test (Figure 3), configured ``data/damper_test.csv``;
- ``SUSPENSION_MASSES``: the masses of Figure 4 in kg, comma-separated, configured ``30,40,50``:
  the paper's 30 and 50 kg and, added by this book, its critical mass of 40 kg;
- ``SUSPENSION_ZETA``: the damping ratio of Figure 5, configured ``0.25``;
- ``SUSPENSION_X0``, ``SUSPENSION_V0``: the initial displacement (m) and velocity (m/s),
  configured ``0.1`` and ``0``;
- the scenario (:mod:`suspension.scenario`): ``SUSPENSION_MACHINE_MASS`` and
  ``SUSPENSION_RIDER_MASS`` (kg), ``SUSPENSION_REAR_SHARE`` (the share of the weight on the rear
  wheel), ``SUSPENSION_UNSPRUNG_MASS`` (kg), ``SUSPENSION_REAR_SHOCKS``,
  ``SUSPENSION_TYRE_STIFFNESS`` (N/m, the rear tyre's radial stiffness),
  ``SUSPENSION_MOTION_RATIO`` (shock travel over wheel travel), ``SUSPENSION_SHOCK_LENGTH`` (m, a
  rear shock's length, the bound on its spring's compression),
  ``SUSPENSION_SPEED_KMH``, ``SUSPENSION_ROADS`` (ISO 8608 classes, such as ``A,B,C``) and
  ``SUSPENSION_SEED`` (the seed of the random roads).

A relative path is taken from the project folder (the folder of the ``Makefile``, where
``make`` runs), in the book build and in every kernel alike, whatever the working directory.
An empty variable, a missing file or a bad value raises :class:`InputError` naming the
variable and the value. Each numeric setting has a :class:`Range` (:data:`RANGES`, the
README's table of the settings): a value outside it, the physics of no motorcycle, is refused
with the range and why, and so are settings each in range that no motorcycle has together: a
scenario that leaves a rear shock a sprung mass outside :data:`MASS` or lighter than the unsprung
mass it rides on, an initial displacement longer than the shock, a mass or a road class given twice.

When the environment variable ``SUSPENSION_INPUT_LOG`` names a file, every input a kernel
uses is appended to it, one JSON record a line: each setting read (``{"setting": name,
"value": ...}``) and each bench file loaded, with the SHA-256 of the bytes read (``{"file":
path, "sha256": ...}``). The book's Sphinx extension (``book/_ext/book_build.py``) sets it
for each notebook it executes, and re-executes a notebook when one of its records no
longer holds (:func:`changed`).
"""

import dataclasses
import hashlib
import json
import math
import os
import pathlib
import re

from . import paper, scenario

__all__ = [
    "LOG_VARIABLE",
    "ROOT",
    "SETTINGS",
    "InputError",
    "Inputs",
    "MASS",
    "MOST_MASSES",
    "NAME_KEYS",
    "RANGES",
    "Range",
    "Setting",
    "Source",
    "bench_files",
    "changed",
    "current",
    "describe",
    "log_problem",
    "record_file",
    "resolve",
    "sha256",
    "unknown",
    "warn",
]

#: The endings of the glue keys under which the book pastes names the user supplies (file names,
#: paths): :mod:`suspension.report` pastes them without a word limit, and the build shows them
#: literally, without smart quotes (``book/_ext/book_build.py``).
NAME_KEYS = ("_csv", "_files", "_name")
#: The project folder: relative paths of inputs are taken from here.
ROOT = pathlib.Path(__file__).resolve().parents[1]
#: The environment variable naming the file that records the inputs a kernel uses.
LOG_VARIABLE = "SUSPENSION_INPUT_LOG"
#: The descriptor whose checksums identify the committed (reconstructed) bench files.
DATAPACKAGE = ROOT / "data" / "datapackage.json"

#: The ISO 8608 road classes, those of :mod:`suspension.comfort` (``tests/test_inputs.py`` checks),
#: named here so that reading the inputs does not import comfort and its scipy.
ROAD_CLASSES = tuple("ABCDEFGH")


class UnusableInput(ValueError):  # numpydoc ignore=EX01
    """Something a user supplied (a setting or a bench-data file) is unusable.

    The base of :class:`InputError` and :class:`suspension.data.DataError`: ``except
    UnusableInput`` catches both. Its message is read in a terminal: the no-break spaces that hold
    a number to its unit on the book's pages (:data:`suspension.quantities.NBSP`) are plain spaces
    in it.

    Parameters
    ----------
    message : str
        What is wrong, naming the input and its value.
    *args
        Further arguments, as for :class:`ValueError`.
    """

    def __init__(self, message, *args):
        super().__init__(str(message).replace("\N{NO-BREAK SPACE}", " "), *args)


class InputError(UnusableInput):  # numpydoc ignore=EX01,PR01
    """An input of the book (an environment variable or its configured value) is unusable."""


def _path(text, variable):
    # the path is quoted as a value is (_shown_path): a control character (a trailing newline) is shown escaped,
    # and a long path is cut, so that the message stays one short line
    try:
        path = pathlib.Path(text).expanduser()
        path = (ROOT / path if not path.is_absolute() else path).resolve()
        regular, directory, present = path.is_file(), path.is_dir(), path.exists()
    except (OSError, RuntimeError, ValueError) as err:  # a folder it cannot enter, a symlink loop, an unknown ~user
        reason = err.strerror if isinstance(err, OSError) and err.strerror else _shown(err)
        raise InputError(f"{variable}={_shown_path(text)}: not a usable path: {reason}") from None
    if not regular:
        if directory:
            what = "is a directory, not a file"
        elif present:
            what = "not a regular file (a device, pipe or socket), not a CSV file"
        else:
            what = "no such file"
        where = "" if str(path) == text else f"{_shown_path(path)}; "
        raise InputError(f"{variable}={_shown_path(text)}: {what} ({where}a relative path is taken from {ROOT})")
    return path


#: The most characters of a value that a message quotes: a longer one is cut, and its length given.
SHOWN = 60


def _shown(text):
    """``text`` quoted for a message, cut to :data:`SHOWN` characters (a setting may be megabytes long)."""
    text = str(text)
    if len(text) <= SHOWN:
        return repr(text)
    return f"{text[:SHOWN]!r}... ({len(text)} characters)"


def _shown_path(text):
    """A path quoted for a message as :func:`_shown` quotes a value, but cut in its middle: its end names the file.

    Examples
    --------
    >>> print(_shown_path("data/spring_test.csv\\n"), _shown_path("/" + "a" * 100 + "/spring.csv"))
    'data/spring_test.csv\\n' '/aaaaaaaaaaaaaaaaaaa'...'aaaaaaaaaaaaaaaaaaaaaaaaaaaaa/spring.csv' (112 characters)
    """
    text = str(text)
    if len(text) <= SHOWN:
        return repr(text)
    head = SHOWN // 3
    return f"{text[:head]!r}...{text[head - SHOWN :]!r} ({len(text)} characters)"


def _g(value):
    """A bound as a message and the README write it: ``400``, ``0.05``, ``1e-6``, ``1e4``."""
    return re.sub(r"e([+-])0*(\d)", lambda m: "e" + m[1].replace("+", "") + m[2], f"{value:.4g}")


@dataclasses.dataclass(frozen=True)
class Range:
    """The values a numeric setting may take, both ends included, and why: the physics of a motorcycle.

    Outside these ranges a value describes no motorcycle, and some chapters would stop with a
    traceback, or compute for hours, on it (a riding speed of 1e-300 km/h, a subnormal x0). Each
    range is generous: the paper's and the scenario's values lie well inside
    (``tests/test_inputs.py`` checks it; ``tests/test_range_ends.py``, that the chapters finish at the
    range ends).

    Attributes
    ----------
    low, high : float
        The smallest and the largest value allowed.
    unit : str
        The unit of the value, such as ``"km/h"``; empty for a ratio or a count.
    why : str
        Why these bounds, in a few words: the message of a value outside says it.
    integer : bool
        True for a whole number (the bounds are written in full).
    magnitude : bool
        True when the bounds hold for the value's magnitude, of either sign (``SUSPENSION_X0``).

    Examples
    --------
    >>> print(Range(1, 400, "km/h", "a speed"), Range(1e-6, 1, "m", "a displacement", magnitude=True))
    [1, 400] km/h [-1, -1e-6] or [1e-6, 1] m
    """

    low: float
    high: float
    unit: str
    why: str
    integer: bool = False
    magnitude: bool = False

    def __str__(self):
        low, high = (str(int(v)) for v in (self.low, self.high)) if self.integer else (_g(self.low), _g(self.high))
        span = f"[-{high}, -{low}] or [{low}, {high}]" if self.magnitude else f"[{low}, {high}]"
        return f"{span} {self.unit}" if self.unit else span

    def check(self, value, variable, text):  # numpydoc ignore=EX01
        """Return ``value`` if it lies in the range, else raise :class:`InputError` naming the variable.

        Parameters
        ----------
        value : float or int
            The parsed value.
        variable : str
            The setting's name in the message, such as ``"SUSPENSION_SPEED_KMH"``.
        text : str
            The value as given, quoted by the message.

        Returns
        -------
        float or int
            ``value``.

        Raises
        ------
        InputError
            If ``value`` (its magnitude, for a ``magnitude`` range) is outside ``[low, high]``.
        """
        size = abs(value) if self.magnitude else value
        if not self.low <= size <= self.high:
            raise InputError(f"{variable}={_shown(text)}: must be in {self}: {self.why}")
        return value


#: A number as the settings and the bench files write it: ASCII digits, an optional sign, point and exponent.
DECIMAL = re.compile(r"[+-]?([0-9]+(\.[0-9]*)?|\.[0-9]+)([eE][+-]?[0-9]+)?")
#: A whole number as the settings write it: ASCII digits and an optional sign.
WHOLE = re.compile(r"[+-]?[0-9]+")


def _number(text, variable, allowed=None, integer=False):
    kind = "a whole number" if integer else "a number"
    try:
        value = int(text) if integer else float(text)
    except (TypeError, ValueError):
        raise InputError(f"{variable}={_shown(text)}: not {kind}") from None
    if not math.isfinite(value):
        raise InputError(f"{variable}={_shown(text)}: not a finite number")
    # Python reads other scripts' digits ('٢', full-width '０.５') and underscores ('5_0' is 50); the CSV
    # loader does not, and neither does a setting
    if not (WHOLE if integer else DECIMAL).fullmatch(str(text).strip()):
        example = "2" if integer else "0.25 or 1e4"
        raise InputError(
            f"{variable}={_shown(text)}: not {kind} in ASCII decimal notation (digits 0 to 9, such as {example}; "
            "no '_', no other script's digits)"
        )
    return value if allowed is None else allowed.check(value, variable, text)


def _nonzero(value, variable, text):
    if value == 0:
        raise InputError(
            f"{variable}={_shown(text)}: must not be 0: the free response starts from a displacement, and "
            "the decay measures are relative to it"
        )
    return value


def _masses(text, variable):
    items = [item.strip() for item in str(text).split(",")]
    if not all(items):
        raise InputError(f"{variable}={_shown(text)}: give masses in kg separated by commas, such as '30,40,50'")
    if len(items) > MOST_MASSES:
        raise InputError(
            f"{variable}={_shown(text)}: {len(items)} masses, at most {MOST_MASSES} allowed: Figure 4 draws, and "
            "its tables list, one curve and one row per mass"
        )
    masses = tuple(_number(item, f"{variable} (item {i + 1})", MASS) for i, item in enumerate(items))
    _once(masses, text, variable, lambda mass: f"the mass {mass:g} kg", "each mass is one curve of Figure 4")
    return masses


def _once(values, text, variable, name, why):
    """Refuse a value given twice in a list, naming it and the items that give it."""
    for i, value in enumerate(values):
        if value in values[:i]:
            first = values.index(value)
            raise InputError(
                f"{variable}={_shown(text)}: {name(value)} is given twice (items {first + 1} and {i + 1}): {why}, "
                "so give it once"
            )


def _roads(text, variable):
    items = [item.strip().upper() for item in str(text).split(",")]
    bad = [item for item in items if item not in ROAD_CLASSES]
    if bad or not items:
        raise InputError(f"{variable}={_shown(text)}: road classes are ISO 8608 letters A to H, such as 'A,B,C'")
    if len(items) > len(ROAD_CLASSES):
        raise InputError(
            f"{variable}={_shown(text)}: {len(items)} classes, at most {len(ROAD_CLASSES)} allowed, one per ISO 8608 "
            "class A to H"
        )
    _once(items, text, variable, lambda road: f"road class {road}", "each class is one road of the ride chapter")
    return tuple(items)


# The ranges of the numeric settings (see Range). The masses of Figure 4 and the sprung mass per
# shock that the scenario derives share one: the mass one suspension carries.
#: Figure 4's masses and the scenario's sprung mass per shock (kg).
MASS = Range(1.0, 1000.0, "kg", "from 1 kg to more than a heavy motorcycle with two riders weighs")
#: The most masses of ``SUSPENSION_MASSES``: Figure 4 draws one curve per mass, and its tables list one row each.
MOST_MASSES = 10
#: Each numeric setting's range, and why (the README's table of the settings repeats them; a test compares).
RANGES = {
    "masses": MASS,
    # ln(50) / (2 pi zeta) cycles to decay to 2 %: 62 at 0.01
    "zeta": Range(0.01, 0.99, "", "Figure 5 is an underdamped decay: 0.99 is near critical, 0.01 rings some 60 cycles"),
    "x0": Range(1e-6, 1.0, "m", "from a micrometre to more than any motorcycle suspension travels", magnitude=True),
    # suspension.data.MAX_PISTON_SPEED, which inputs cannot import (data imports inputs); a test compares
    "v0": Range(-10.0, 10.0, "m/s", "no faster than the piston speeds the bench checks accept"),
    "machine_mass": Range(20.0, 1000.0, "kg", "from a child's motorcycle to more than the heaviest tourers weigh"),
    "rider_mass": Range(0.0, 300.0, "kg", "from no rider to two heavy riders with luggage"),
    "rear_share": Range(0.1, 1.0, "", "from a tenth of the weight on the rear wheel to all of it (a wheelie)"),
    "unsprung_mass": Range(1.0, 100.0, "kg", "from a light wheel to more than a wheel, brake and swing arm weigh"),
    # a generous 4, so that the scenario's twin shocks lie inside, not at the end
    "rear_shocks": Range(1, 4, "", "a monoshock or twin shocks, with room for a three-wheeler's", integer=True),
    "tyre_stiffness": Range(1e4, 1e7, "N/m", "from a nearly flat tyre to a nearly rigid wheel"),
    "motion_ratio": Range(
        0.1, 2.0, "", "from a linkage that moves the shock a tenth of the wheel's travel to twice it"
    ),
    # 3 m is no motorcycle's shock: it leaves room for the book's question of the paper's Figure 5
    # mass, 640 kg, whose static sag on the paper's spring is 2.05 m (tests grade it with a 2.5 and a 3 m shock)
    "shock_length": Range(
        0.05, 3.0, "m", "from 5 cm to more than any shock, so that the paper's 640 kg (2.05 m of sag) can be judged"
    ),
    "speed_kmh": Range(1.0, 400.0, "km/h", "from walking pace to beyond any motorcycle's top speed"),
    "seed": Range(
        0, 2**32 - 1, "", "a 32-bit whole number, which every random generator accepts as a seed", integer=True
    ),
}


def _between(allowed, integer=False):
    return lambda text, variable: _number(text, variable, allowed, integer=integer)


@dataclasses.dataclass(frozen=True)
class Setting:  # numpydoc ignore=EX01
    """One input: its name, its environment variable, its configured value and its parser.

    A numeric setting's parser refuses a value outside its :class:`Range` (:attr:`allowed`).
    """

    name: str
    variable: str
    configured: object
    parse: object
    doc: str

    @property
    def allowed(self):  # numpydoc ignore=RT01,EX01
        """The :class:`Range` of a numeric setting (of each mass, for ``masses``), else None."""
        return RANGES.get(self.name)

    def resolve(self, environ=None):  # numpydoc ignore=EX01
        """The value in force: the environment variable if it is set, else the configured value.

        Parameters
        ----------
        environ : mapping, optional
            The environment to read (default :data:`os.environ`).

        Returns
        -------
        object
            The parsed value.

        Raises
        ------
        InputError
            If the variable is set but empty or holds a bad value.
        """
        environ = os.environ if environ is None else environ
        text = environ.get(self.variable)
        if text is None:
            text, variable = self.configured, f"{self.variable} (not set; configured value)"
        elif not text.strip():
            allowed = f", in {self.allowed}" if self.allowed else ""
            raise InputError(
                f"{self.variable} is set but empty: unset it to use the configured value "
                f"{self.configured!r}, or give {self.doc}{allowed}"
            )
        else:
            variable = self.variable
        return self.parse(text if isinstance(text, str) else _text(text), variable)


def _text(value):
    return ",".join(f"{v:g}" if isinstance(v, float) else str(v) for v in value) if isinstance(value, tuple) else value


def _x0(text, variable):
    return RANGES["x0"].check(_nonzero(_number(text, variable), variable, text), variable, text)


#: Every input, in the order of the table above.
SETTINGS = (
    Setting("spring_csv", "SUSPENSION_SPRING_CSV", "data/spring_test.csv", _path, "a path to a spring test CSV"),
    Setting("damper_csv", "SUSPENSION_DAMPER_CSV", "data/damper_test.csv", _path, "a path to a damper test CSV"),
    # the masses of the paper's Figure 4 and, between them, its critical mass: this book's choice
    Setting(
        "masses",
        "SUSPENSION_MASSES",
        tuple(sorted((*paper.FIG4_MASSES, paper.CRITICAL_MASS))),
        _masses,
        "masses in kg, such as '30,40,50'",
    ),
    Setting("zeta", "SUSPENSION_ZETA", paper.FIG5_ZETA, _between(RANGES["zeta"]), "a damping ratio, such as 0.25"),
    Setting("x0", "SUSPENSION_X0", paper.X0, _x0, "a displacement in m"),
    Setting("v0", "SUSPENSION_V0", paper.V0, _between(RANGES["v0"]), "an initial velocity in m/s"),
    Setting(
        "machine_mass",
        "SUSPENSION_MACHINE_MASS",
        scenario.MACHINE_MASS,
        _between(RANGES["machine_mass"]),
        "a mass in kg",
    ),
    Setting("rider_mass", "SUSPENSION_RIDER_MASS", scenario.RIDER_MASS, _between(RANGES["rider_mass"]), "a mass in kg"),
    Setting("rear_share", "SUSPENSION_REAR_SHARE", scenario.REAR_SHARE, _between(RANGES["rear_share"]), "a share"),
    Setting(
        "unsprung_mass",
        "SUSPENSION_UNSPRUNG_MASS",
        scenario.REAR_UNSPRUNG_MASS,
        _between(RANGES["unsprung_mass"]),
        "a mass in kg",
    ),
    Setting(
        "rear_shocks",
        "SUSPENSION_REAR_SHOCKS",
        scenario.REAR_SHOCKS,
        _between(RANGES["rear_shocks"], integer=True),
        "a whole number of shocks, such as 2",
    ),
    Setting(
        "tyre_stiffness",
        "SUSPENSION_TYRE_STIFFNESS",
        scenario.TYRE_STIFFNESS,
        _between(RANGES["tyre_stiffness"]),
        "a radial tyre stiffness in N/m",
    ),
    Setting(
        "motion_ratio",
        "SUSPENSION_MOTION_RATIO",
        scenario.MOTION_RATIO,
        _between(RANGES["motion_ratio"]),
        "a ratio, such as 0.8",
    ),
    Setting(
        "shock_length",
        "SUSPENSION_SHOCK_LENGTH",
        scenario.SHOCK_LENGTH,
        _between(RANGES["shock_length"]),
        "a length in m",
    ),
    Setting("speed_kmh", "SUSPENSION_SPEED_KMH", scenario.SPEED_KMH, _between(RANGES["speed_kmh"]), "a speed in km/h"),
    Setting("roads", "SUSPENSION_ROADS", scenario.ROAD_CLASSES, _roads, "ISO 8608 classes, such as 'A,B,C'"),
    Setting("seed", "SUSPENSION_SEED", scenario.SEED, _between(RANGES["seed"], integer=True), "a whole number"),
)
_BY_NAME = {setting.name: setting for setting in SETTINGS}


def _jsonable(value):
    if isinstance(value, pathlib.Path):
        return str(value)
    if isinstance(value, tuple):
        return [_jsonable(v) for v in value]
    return value


def log_problem(environ=None):
    """Why ``SUSPENSION_INPUT_LOG`` names no file the inputs can be appended to, or None when it does (or is unset).

    The build sets it (see the module notes); set by hand to a missing folder or to a directory, it
    would stop a notebook with a raw ``FileNotFoundError`` or ``IsADirectoryError``.

    Parameters
    ----------
    environ : mapping, optional
        The environment to read (default :data:`os.environ`).

    Returns
    -------
    str or None
        A one-line message naming the variable and the value, or None.

    Examples
    --------
    >>> log_problem({}), log_problem({"SUSPENSION_INPUT_LOG": "/no/such/folder/inputs.jsonl"})
    (None, "SUSPENSION_INPUT_LOG='/no/such/folder/inputs.jsonl': its folder does not exist (a file of the \
inputs a kernel reads, which the build sets; unset it)")
    """
    environ = os.environ if environ is None else environ
    target = environ.get(LOG_VARIABLE)
    if not target:
        return None
    try:
        path = pathlib.Path(target)
        if path.is_dir():
            what = "is a directory, not a file"
        elif not path.parent.is_dir():
            what = "its folder does not exist"
        elif path.exists() and not path.is_file():
            what = "not a regular file"
        else:
            return None
    except (OSError, ValueError) as err:  # a folder it cannot enter, a NUL byte
        what = f"not a usable path ({err})"
    why = "a file of the inputs a kernel reads, which the build sets; unset it"
    return f"{LOG_VARIABLE}={_shown_path(target)}: {what} ({why})"


def _log(record):
    target = os.environ.get(LOG_VARIABLE)
    if target:
        problem = log_problem()
        if problem is not None:
            raise InputError(problem)
        try:
            with open(target, "a", encoding="utf-8") as log:
                log.write(json.dumps(record, sort_keys=True) + "\n")
        except OSError as err:  # no permission, a full disk
            raise InputError(f"{LOG_VARIABLE}={_shown_path(target)}: cannot be written: {err.strerror}") from None


def record_file(path, digest):  # numpydoc ignore=EX01
    """Record that a bench file was read, with the SHA-256 of its bytes (see the module notes).

    Parameters
    ----------
    path : str or pathlib.Path
        The file read.
    digest : str
        The SHA-256 of its bytes, as hex.
    """
    _log({"file": str(pathlib.Path(path).resolve()), "sha256": digest})


def warn(message):  # numpydoc ignore=EX01
    """Record a warning about the data, for the build log; the notebook shows it in the book too.

    Parameters
    ----------
    message : str
        The warning.

    Returns
    -------
    str
        ``message``, so that a notebook can show what it records.
    """
    _log({"warning": str(message)})
    return str(message)


def sha256(path):
    """The SHA-256 of a file's bytes, as hex.

    Parameters
    ----------
    path : str or pathlib.Path
        The file.

    Returns
    -------
    str
        64 hexadecimal digits.

    Examples
    --------
    >>> len(sha256(ROOT / "data" / "spring_test.csv"))
    64
    """
    return hashlib.sha256(pathlib.Path(path).read_bytes()).hexdigest()


#: The settings that make the scenario's sprung mass, which a message on it names.
_SPRUNG = "SUSPENSION_MACHINE_MASS, SUSPENSION_RIDER_MASS, SUSPENSION_REAR_SHARE and SUSPENSION_UNSPRUNG_MASS"


class Inputs:  # numpydoc ignore=EX01
    """The inputs in force, read as attributes (``inputs.current().spring_csv``).

    Each attribute read is recorded (see the module notes), so that the book knows which
    notebook uses which input. ``mass_per_shock`` and ``speed`` are derived from the scenario.

    Parameters
    ----------
    values : mapping
        Each input's name and its value in force.
    """

    def __init__(self, values):
        self._values = dict(values)

    def __getattr__(self, name):
        try:
            value = self.__dict__["_values"][name]
        except KeyError:
            raise AttributeError(f"no input named {name!r}; the inputs are {', '.join(_BY_NAME)}") from None
        _log({"setting": name, "value": _jsonable(value)})
        return value

    def __repr__(self):
        return "Inputs(" + ", ".join(f"{k}={v!r}" for k, v in self._values.items()) + ")"

    @property
    def speed(self):  # numpydoc ignore=RT01,EX01
        """The riding speed in m/s."""
        return self.speed_kmh / 3.6

    @property
    def unsprung_mass_per_shock(self):  # numpydoc ignore=RT01,EX01
        """The unsprung mass that one rear shock's quarter car carries (kg): the rear unsprung mass, shared."""
        return self.unsprung_mass / self.rear_shocks

    @property
    def tyre_stiffness_per_shock(self):  # numpydoc ignore=RT01,EX01
        """The share of the rear tyre's radial stiffness under one shock (N/m)."""
        return self.tyre_stiffness / self.rear_shocks

    @property
    def mass_per_shock(self):  # numpydoc ignore=RT01,EX01
        """Sprung mass carried by one rear shock (kg): the rear weight less the unsprung mass, shared.

        It must lie in :data:`MASS`, the range of the masses of Figure 4, as a mass one suspension carries.
        """
        total = (self.machine_mass + self.rider_mass) * self.rear_share - self.unsprung_mass
        formula = f"({self.machine_mass:g} + {self.rider_mass:g}) kg x {self.rear_share:g} - {self.unsprung_mass:g} kg"
        if not total > 0:
            raise InputError(
                f"the scenario leaves no sprung mass on the rear shocks: {formula} = {total:g} kg (set by "
                f"{_SPRUNG}: raise the first three or lower the unsprung mass)"
            )
        per_shock = total / self.rear_shocks
        if not MASS.low <= per_shock <= MASS.high:
            raise InputError(
                f"the scenario's sprung mass per rear shock, ({formula}) / {self.rear_shocks} = {per_shock:.4g} kg, "
                f"must be in {MASS}: {MASS.why} (set by {_SPRUNG} and SUSPENSION_REAR_SHOCKS)"
            )
        unsprung = self.unsprung_mass_per_shock
        if per_shock < unsprung:
            raise InputError(
                f"the scenario's sprung mass per rear shock, ({formula}) / {self.rear_shocks} = {per_shock:.4g} kg, "
                f"is less than the unsprung mass it rides on, {self.unsprung_mass:g} kg / {self.rear_shocks} = "
                f"{unsprung:.4g} kg: no motorcycle's wheel outweighs what its suspension carries (set by {_SPRUNG}: "
                "raise the first three or lower the unsprung mass)"
            )
        return per_shock


def resolve(name, environ=None):
    """The value in force of one input (see the table of the module notes).

    Parameters
    ----------
    name : str
        The input's name, such as ``"spring_csv"``.
    environ : mapping, optional
        The environment to read (default :data:`os.environ`).

    Returns
    -------
    object
        The parsed value.

    Examples
    --------
    >>> resolve("masses", {})
    (30.0, 40.0, 50.0)
    """
    return _BY_NAME[name].resolve(environ)


def current(environ=None):
    """Every input in force, the environment over the configuration.

    Parameters
    ----------
    environ : mapping, optional
        The environment to read (default :data:`os.environ`).

    Returns
    -------
    Inputs
        The inputs, read as attributes.

    Raises
    ------
    InputError
        If a variable is set but empty, names no file, or holds a bad value.

    Examples
    --------
    >>> inputs = current({})
    >>> inputs.spring_csv.relative_to(ROOT).as_posix(), inputs.masses, inputs.mass_per_shock
    ('data/spring_test.csv', (30.0, 40.0, 50.0), 43.5)
    >>> try:
    ...     current({"SUSPENSION_SPEED_KMH": "1e-300"})
    ... except InputError as err:
    ...     print(err)
    SUSPENSION_SPEED_KMH='1e-300': must be in [1, 400] km/h: from walking pace to beyond any motorcycle's top speed
    """
    values = {setting.name: setting.resolve(environ) for setting in SETTINGS}
    x0, length = values["x0"], values["shock_length"]
    if abs(x0) > length:
        environ = os.environ if environ is None else environ
        given = {
            name: environ.get(_BY_NAME[name].variable, _text(_BY_NAME[name].configured))
            for name in ("x0", "shock_length")
        }
        raise InputError(
            f"SUSPENSION_X0={_shown(given['x0'])}: the initial displacement, {abs(x0):g} m, is more than the shock "
            f"can travel, its length {length:g} m (SUSPENSION_SHOCK_LENGTH={_shown(given['shock_length'])}): set a "
            "smaller SUSPENSION_X0 or a longer SUSPENSION_SHOCK_LENGTH"
        )
    return Inputs(values)


def unknown(environ=None):
    """The first ``SUSPENSION_*`` variable of the environment that is no setting, with the closest name, or None.

    A mistyped setting (``SUSPENSION_ZETTA=0.5``) would be ignored, and the book built with the
    configured value; the build's precheck refuses it. The case of the prefix is ignored, so that
    ``suspension_zeta`` is caught too.

    Parameters
    ----------
    environ : mapping, optional
        The environment to read (default :data:`os.environ`).

    Returns
    -------
    str or None
        A one-line message naming the variable and suggesting the known name closest to it.

    Examples
    --------
    >>> unknown({"SUSPENSION_ZETA": "0.3"}) is None
    True
    >>> unknown({"SUSPENSION_ZETTA": "0.5"})
    'SUSPENSION_ZETTA is no setting of the book: did you mean SUSPENSION_ZETA? (the settings are in the README)'
    """
    import difflib

    environ = os.environ if environ is None else environ
    known = [setting.variable for setting in SETTINGS] + [LOG_VARIABLE]
    for name in sorted(environ):
        if name.upper().startswith("SUSPENSION_") and name not in known:
            closest = difflib.get_close_matches(name.upper(), known, n=1, cutoff=0.0)[0]
            shown = name if name.isascii() and name.isprintable() and len(name) <= SHOWN else _shown(name)
            return f"{shown} is no setting of the book: did you mean {closest}? (the settings are in the README)"
    return None


def changed(records, environ=None):
    """The records of an input log that no longer hold: a setting with another value, a file edited.

    Parameters
    ----------
    records : iterable of dict
        Records as written to the log (see the module notes).
    environ : mapping, optional
        The environment to read (default :data:`os.environ`).

    Returns
    -------
    list of str
        One reason per record that no longer holds; empty if every input is as recorded.

    Examples
    --------
    >>> changed([], {})
    []
    """
    reasons = []
    for record in records:
        if "setting" in record:
            try:
                now = _jsonable(resolve(record["setting"], environ))
            except InputError as err:
                now = f"unusable ({err})"
            if now != record["value"]:
                reasons.append(f"{_BY_NAME[record['setting']].variable}: {record['value']!r} -> {now!r}")
        elif "file" in record:
            path = pathlib.Path(record["file"])
            now = sha256(path) if path.is_file() else None
            if now != record["sha256"]:
                reasons.append(f"{_shown_path(path)}: {'edited' if now else 'removed'}")  # the build log prints it
    return reasons


@dataclasses.dataclass(frozen=True)
class Source:  # numpydoc ignore=EX01
    """Where a bench file comes from: the committed reconstruction, or other data.

    Attributes
    ----------
    path : pathlib.Path
    sha256 : str
    reconstruction : bool
        True when the file's SHA-256 is that of a file of ``data/datapackage.json``.
    name : str
        How the book names the file: its path relative to the project folder when inside it,
        else its full path.
    """

    path: pathlib.Path
    sha256: str
    reconstruction: bool
    name: str

    @property
    def label(self):  # numpydoc ignore=RT01,EX01
        """A phrase naming the file for captions and legends (Markdown)."""
        if self.reconstruction:
            return f"`{self.name}`, a reconstruction, not the paper's measurements"
        return f"`{self.name}`"


def describe(path):
    """Describe a bench file: its name, its checksum and whether it is the committed reconstruction.

    The decision is by checksum: a file is the reconstruction when its SHA-256 equals the hash
    that ``data/datapackage.json`` records for one of its resources, wherever the file lies.

    Parameters
    ----------
    path : str or pathlib.Path
        The bench file.

    Returns
    -------
    Source
        Its path, SHA-256, whether it is the reconstruction, and its name relative to the project.

    Raises
    ------
    suspension.data.DataError
        If the file cannot be read (missing, unreadable, not a regular file), naming it.

    Examples
    --------
    >>> describe(ROOT / "data" / "spring_test.csv").reconstruction
    True
    """
    from .data import _read_bytes  # here: suspension.data imports this module

    path = pathlib.Path(path).resolve()
    digest = hashlib.sha256(_read_bytes(path)).hexdigest()  # a file that cannot be read: a DataError naming it
    hashes = {r.get("hash", "") for r in json.loads(DATAPACKAGE.read_text())["resources"]}
    try:
        name = path.relative_to(ROOT).as_posix()
    except ValueError:
        name = str(path)
    return Source(path, digest, f"sha256:{digest}" in hashes, name)


def bench_files(spring, damper):
    """How the book names the two bench files of a result: a phrase and a sentence (Markdown).

    Parameters
    ----------
    spring, damper : Source
        From :func:`describe`.

    Returns
    -------
    phrase : str
        Names the files, for captions.
    sentence : str
        Says where the data come from, and calls them a reconstruction only when both files are
        the committed ones.

    Examples
    --------
    >>> phrase, _ = bench_files(describe(ROOT / "data/spring_test.csv"), describe(ROOT / "data/damper_test.csv"))
    >>> phrase
    "`data/spring_test.csv` and `data/damper_test.csv`, a reconstruction, not the paper's measurements"
    """
    if spring.reconstruction and damper.reconstruction:
        files = f"`{spring.name}` and `{damper.name}`"
        return (
            f"{files}, a reconstruction, not the paper's measurements",
            f"The bench files, {files}, are a **reconstruction**, not the paper's measurements "
            "(see {doc}`../book/data`).",
        )
    return (
        f"spring test {spring.label}; absorber test {damper.label}",
        f"The spring test is read from {spring.label}; the absorber test from {damper.label}.",
    )
