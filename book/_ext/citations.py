"""One citation style in the text and in the list: author and year.

The text cites by author and year in round brackets, "Rusianto (2023)" and "(ISO, 1997)": the
``author_year_round`` reference style registered here is sphinxcontrib-bibtex's ``author_year``
with round brackets (its own are square) and references in one bracket separated by ";".
Its list would otherwise carry numbers ([1]) from pybtex's ``plain`` style; this registers a
pybtex label style that labels each entry by its first author's last name and year, and a
formatting style ``authoryear`` (``plain`` with those labels, sorted by author with the braces of
a corporate or anonymous author, ``{ISO}``, left out), which ``_config.yml`` selects as
``bibtex_default_style``.
"""

from dataclasses import dataclass, field

import pybtex.plugin
import sphinxcontrib.bibtex.plugin
from pybtex.style.formatting.plain import Style as Plain
from pybtex.style.labels import BaseLabelStyle
from pybtex.style.sorting.author_year_title import SortingStyle
from sphinxcontrib.bibtex.style.referencing import BracketStyle
from sphinxcontrib.bibtex.style.referencing.author_year import AuthorYearReferenceStyle


class AuthorYearLabels(BaseLabelStyle):
    """'Rusianto 2023', 'Gillespie 1992', 'ISO 1997': last names of up to two authors, and the year."""

    def format_labels(self, sorted_entries):
        for entry in sorted_entries:
            people = entry.persons.get("author") or entry.persons.get("editor") or []
            names = [" ".join(p.last_names) or " ".join(p.first_names) for p in people[:3]]
            if len(people) > 2:
                who = f"{names[0]} et al."
            else:
                who = " and ".join(names) or entry.fields.get("institution", "Anonymous")
            yield f"{who.strip('{}')} {entry.fields.get('year', 'n.d.')}"


class AuthorYearSorting(SortingStyle):
    """pybtex's author-year-title order, with "{ISO}" sorted as ISO: braces sort after every letter."""

    def person_key(self, person):
        return super().person_key(person).replace("{", "").replace("}", "")


class AuthorYear(Plain):
    default_label_style = "authoryear"
    default_sorting_style = "authoryear"


def _round():
    return BracketStyle(left="(", right=")", sep="; ")


@dataclass
class RoundAuthorYear(AuthorYearReferenceStyle):
    """sphinxcontrib-bibtex's author-year citations, in round brackets."""

    bracket_textual: BracketStyle = field(default_factory=_round)
    bracket_parenthetical: BracketStyle = field(default_factory=_round)
    bracket_author: BracketStyle = field(default_factory=_round)
    bracket_label: BracketStyle = field(default_factory=_round)
    bracket_year: BracketStyle = field(default_factory=_round)


sphinxcontrib.bibtex.plugin.register_plugin(
    "sphinxcontrib.bibtex.style.referencing", "author_year_round", RoundAuthorYear
)
pybtex.plugin.register_plugin("pybtex.style.labels", "authoryear", AuthorYearLabels)
pybtex.plugin.register_plugin("pybtex.style.sorting", "authoryear", AuthorYearSorting)
pybtex.plugin.register_plugin("pybtex.style.formatting", "authoryear", AuthorYear)


def setup(app):
    return {"parallel_read_safe": True, "parallel_write_safe": True}
