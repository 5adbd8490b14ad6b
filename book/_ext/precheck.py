"""Check the book's inputs before a build, so that a bad one stops it with one message.

``make book`` runs ``python book/_ext/precheck.py`` before Jupyter Book. It refuses a
``SUSPENSION_*`` variable that is no setting (:func:`suspension.inputs.unknown`, which suggests the
closest name) and an input log that cannot be written (:func:`suspension.inputs.log_problem`),
resolves every input (:func:`suspension.inputs.current`, which refuses a number outside its range),
derives the sprung mass per shock from the scenario, loads and fits the two bench files
(:func:`suspension.chapters.bench.bench`), checks that the mass of Figure 5 that
``SUSPENSION_ZETA`` gives with the fitted k and c lies in the masses' range
(:func:`suspension.chapters.bench.fig5_mass`) and that the spring test's largest deflection is no
longer than the shock (``SUSPENSION_SHOCK_LENGTH``, which the sag chapter needs) and reads
``SOURCE_DATE_EPOCH`` as the build's footer does (``provenance.build_date``). An ``InputError``, a
``DataError`` or a bad build time is printed as its message alone, naming the setting or the file,
and the script exits with 1; the build would otherwise stop on it inside a notebook, under a page
of tracebacks from Sphinx, nbclient and the kernel. It exits with 0, printing nothing, when every
input is usable.
"""

import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))  # provenance.py, beside this file


def problem(environ=None):
    """The message of the first bad input, or None when every input is usable.

    Parameters
    ----------
    environ : mapping, optional
        The environment to read (default: this process's).

    Returns
    -------
    str or None
        The error's message.
    """
    import os

    import provenance

    environ = os.environ if environ is None else environ
    saved = os.environ.get("SOURCE_DATE_EPOCH")
    try:  # first: numpy reads SOURCE_DATE_EPOCH too, and fails on a bad one with a traceback
        if "SOURCE_DATE_EPOCH" in environ:
            os.environ["SOURCE_DATE_EPOCH"] = environ["SOURCE_DATE_EPOCH"]
        provenance.build_date()
    except ValueError as err:
        return str(err)
    finally:
        if saved is None:
            os.environ.pop("SOURCE_DATE_EPOCH", None)
        else:
            os.environ["SOURCE_DATE_EPOCH"] = saved

    from suspension import inputs

    for found in (inputs.unknown(environ), inputs.log_problem(environ)):  # a mistyped setting would be ignored
        if found is not None:
            return found
    try:  # before numpy, pandas and scipy are imported: a bad setting is named in a tenth of a second
        inp = inputs.current(environ)
        _ = inp.mass_per_shock  # derived from five settings, and read by the chapters of the scenario
    except inputs.InputError as err:
        return str(err)

    from suspension.chapters.bench import bench, fig5_mass
    from suspension.data import DataError

    try:
        fitted = bench(inp)
        fig5_mass(inp.zeta, fitted.k, fitted.c, files=(inp.spring_csv, inp.damper_csv))  # Figure 5 with the fits
    except (inputs.InputError, DataError) as err:
        return str(err)
    tested = fitted.tested_deflection
    if tested > inp.shock_length:  # the sag chapter grades sags against a shock longer than the test
        return (
            f"{inputs._shown_path(inp.spring_csv)}: the spring test deflects {tested * 1e3:.4g} mm, more than the "
            f"shock's length, {inp.shock_length * 1e3:.4g} mm (SUSPENSION_SHOCK_LENGTH): are millimetres written "
            "under a displacement_m header? Otherwise set SUSPENSION_SHOCK_LENGTH (in m) to the shock's length"
        )
    return None


if __name__ == "__main__":
    message = problem()
    if message is not None:
        print(f"make: the book cannot be built: {message}", file=sys.stderr)
        sys.exit(1)
