"""The key numbers: each key quantity of the book, its value, and the chapter that computes it.

Every chapter's results are computed on the inputs in force; each quantity that a chapter
pastes on its own (not one of a family, such as the a_w of every mass and road, which the
chapters give as tables) is listed once, under the chapter that computes it
(:attr:`suspension.quantities.Quantity.chapter`), written as every page writes it.

Examples
--------
>>> from suspension import inputs
>>> r = results(inputs.current({}))
>>> row = r.table.set_index("quantity").loc["spring rate fitted to the spring test"]
>>> row["value"], row["chapter"]
('3065.8\xa0N/m', 'The spring load test')
>>> r.curvature_tests, quantities.text("curvature_familywise", r.curvature_familywise)
(3, '14\xa0%')
"""

import dataclasses
import importlib

import pandas as pd

from .. import quantities
from . import damper_test

__all__ = ["CHAPTERS", "KeyNumbers", "results"]

#: The chapters that compute key quantities, in the order of the book, with their titles.
CHAPTERS = {
    "spring_test": "The spring load test",
    "damper_test": "The absorber test",
    "free_response": "The free response",
    "scenario": "The scenario beyond the paper",
    "asymmetric_damper": "The asymmetric damper",
    "plausibility": "Static sag and decay measures",
    "forced_response": "Forced response: the resonance",
    "ride_comfort": "Ride comfort on a random road",
    "claims": "Claims table",
    "errata": "Errata",
    "explorer": "Explore the free response",
}


@dataclasses.dataclass(frozen=True)
class KeyNumbers:  # numpydoc ignore=EX01
    """The key numbers of the book.

    Attributes
    ----------
    table : pandas.DataFrame
        One row per key quantity: what it is, its symbol, its value as the book writes it, its
        95 % interval where the fits' uncertainty gives one, and the chapter that computes it.
    curvature_tests : int
        The curvature tests the book makes: one per line fitted (the spring, each stroke).
    curvature_familywise : float
        The chance, at :data:`suspension.fit.ALPHA` each, that at least one of them reports a
        bend in data that have none (:func:`suspension.chapters.damper_test.familywise`).
    """

    table: pd.DataFrame
    curvature_tests: int
    curvature_familywise: float


def _singles(results):
    """The key quantities a chapter pastes on its own: glue name -> (value, its 95 % interval or None)."""
    out = {}
    names = {field.name for field in dataclasses.fields(results)}
    for field in dataclasses.fields(results):
        value = getattr(results, field.name)
        if isinstance(value, bool) or not isinstance(value, int | float):
            continue
        try:
            quantity = quantities.get(field.name)
        except KeyError:
            continue
        if quantity.key == field.name:  # not a member of a family
            ci = getattr(results, f"{field.name}_ci") if f"{field.name}_ci" in names else None
            out[field.name] = (value, ci)
    return out


def results(inp):  # numpydoc ignore=EX01
    """Compute every chapter on the inputs in force and list its key quantities.

    Parameters
    ----------
    inp : suspension.inputs.Inputs
        The inputs in force.

    Returns
    -------
    KeyNumbers
        The table and the book's count of curvature tests.
    """
    computed = {}  # key -> (value, chapter that computes it)
    damper = None
    for name in CHAPTERS:
        chapter = importlib.import_module(f"suspension.chapters.{name}").results(inp)
        if name == "damper_test":
            damper = chapter
        for key, (value, ci) in _singles(chapter).items():
            home = quantities.get(key).chapter or name
            if key not in computed or home == name:
                computed[key] = (value, ci, name)
    rows = []
    for key, (value, ci, name) in computed.items():
        q = quantities.get(key)
        symbol = q.symbol.replace("\\", "")  # LaTeX names, which the table writes as letters
        rows.append(
            {
                "quantity": q.meaning,
                "symbol": symbol,
                "value": q.text(value),
                "95 % interval": "–" if ci is None else q.interval(*ci),
                "chapter": CHAPTERS[name],
            }
        )
    order = list(CHAPTERS.values())
    table = pd.DataFrame(rows).sort_values("chapter", key=lambda s: s.map(order.index), kind="stable")
    tests = 1 + (2 if damper.c_comp_n is not None else 1)
    return KeyNumbers(
        table=table.reset_index(drop=True),
        curvature_tests=tests,
        curvature_familywise=damper_test.familywise(tests),
    )
