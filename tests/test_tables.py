"""The book's tables: suspension.report.Table, typeset, and the claims table as the reader sees it."""

import re

import numpy as np
import pandas as pd
import pytest

from suspension import claims, report


def cells(html):
    """The text of every body cell of a Table's HTML, row by row."""
    body = html.split("<tbody>")[1]
    value = r'<td[^>]*><span class="label"[^>]*>.*?</span><span class="value">(.*?)</span></td>'
    return [re.findall(value, row) for row in body.split("</tr>") if "<td" in row]


def test_real_columns_share_their_decimals_so_the_points_line_up():
    t = report.Table(pd.DataFrame({"a_w (m/s^2)": [0.0312, 1.5, 12.25]}))
    column = [row[0] for row in cells(t._repr_html_())]
    assert column == ["0.0312", "1.5000", "12.2500"]
    assert {len(v.split(".")[1]) for v in column} == {4}


def test_whole_numbers_stay_whole():
    t = report.Table(pd.DataFrame({"row": [2, 14], "x": [0.5, 1.25]}))
    assert cells(t._repr_html_()) == [["2", "0.500"], ["14", "1.250"]]


def test_a_format_per_column_and_minus_signs():
    t = report.Table(pd.DataFrame({"x": [-1.25, 2.0]}), formats={"x": ".1f"})
    assert [row[0] for row in cells(t._repr_html_())] == ["−1.2", "2.0"]


def test_numbers_are_right_aligned_and_text_left():
    html = report.Table(pd.DataFrame({"mass": ["30 kg", "heavy"], "zeta": [1.15, 0.25]}))._repr_html_()
    first = re.findall(r"<td([^>]*)>", html)[:2]
    assert "number" not in first[0]  # 'heavy' is not a number: the column is text
    assert 'class="number nowrap"' in first[1]  # book/_static/layout.css right-aligns it


def test_every_cell_carries_its_column_name_for_the_cards_of_a_phone():
    html = report.Table(pd.DataFrame({"omega_d (1/s)": [1.0], 'a "b" <c>': ["x"], "z": ["y"]}))._repr_html_()
    labels = re.findall(r'<td[^>]*><span class="label" aria-hidden="true">(.*?)</span>', html)
    assert labels == ["ω<sub>d</sub> (1/s)", 'a "b" &lt;c&gt;', "z"]  # typeset (and escaped) as the header is
    assert re.findall(r"<th(?: [^>]*)?>(.*?)</th>", html) == labels
    assert 'class="table book-table cards"' in html and "--columns: 3" in html


def test_a_table_of_two_columns_stays_a_table_on_a_phone():
    html = report.Table(pd.DataFrame({"package": ["numpy"], "version": ["2"]}))._repr_html_()
    assert 'class="table book-table"' in html


def test_a_long_detail_is_folded_under_its_summary_and_a_short_one_is_not():
    reason = "one constant cannot meet both initial conditions"
    frame = pd.DataFrame({"verdict": [("ok", "see erratum 7"), ("ok", reason)]})
    short, long = (row[0] for row in cells(report.Table(frame, folded={"verdict": "the reason"})._repr_html_()))
    assert "<details" not in short and short.endswith('<small class="detail">see erratum 7</small>')
    assert long.startswith('ok<details class="detail"><summary>the reason</summary><small>one constant')
    assert "<details" not in report.Table(frame)._repr_html_()  # a column not named in folded
    with pytest.raises(ValueError, match=r"folded names columns the table does not have: \['why'\]"):
        report.Table(frame, folded={"why": "the reason"})


def test_booleans_read_yes_and_no():
    t = report.Table(pd.DataFrame({"within": [True, False]}))
    assert [row[0] for row in cells(t._repr_html_())] == ["yes", "no"]
    assert "True" not in repr(t)


def test_a_named_index_becomes_a_column_and_an_unnamed_one_is_dropped():
    named = report.Table(pd.DataFrame({"v": [1.0]}, index=pd.Index(["a"], name="mass")))
    assert named.columns == ["mass", "v"]
    unnamed = report.Table(pd.DataFrame({"v": [1.0]}, index=["a"]))
    assert unnamed.columns == ["v"]
    multi = report.Table(pd.DataFrame({"v": [1.0]}, index=pd.MultiIndex.from_tuples([("a", "B")], names=["m", "road"])))
    assert multi.columns == ["m", "road", "v"]


def test_the_table_scrolls_in_its_own_box():
    html = report.Table(pd.DataFrame({"a": [1.0]}))._repr_html_()
    assert html.startswith('<div class="pst-scrollable-table-container">')


def test_text_is_escaped_and_typeset():
    html = report.Table(pd.DataFrame({"omega_d (1/s)": ["<b>", "e^{-7t}"]}))._repr_html_()
    assert "<th>ω<sub>d</sub> (1/s)</th>" in html
    assert [row[0] for row in cells(html)] == ["&lt;b&gt;", "e<sup>−7t</sup>"]


def test_two_line_cells():
    t = report.Table(pd.DataFrame({"claim": [("m = 40 kg", "Sec. 3")]}))
    # number and unit held together, and the formula at its "="
    assert cells(t._repr_html_())[0][0].startswith("m\xa0=\xa040\xa0kg<br><small")
    assert "m = 40 kg (Sec. 3)" in repr(t)
    with pytest.raises(ValueError, match=r"a \(main, detail\) pair, got \('a', 'b', 'c'\)"):
        report.Table(pd.DataFrame({"claim": [("a", "b", "c")]}))


def test_unknown_format_columns_are_named():
    with pytest.raises(ValueError, match=r"columns the table does not have: \['y'\]"):
        report.Table(pd.DataFrame({"x": [1.0]}), formats={"y": ".1f"})


def test_missing_values_show_a_dash():
    t = report.Table(pd.DataFrame({"x": [1.0, np.nan], "s": ["a", None]}))
    assert cells(t._repr_html_())[1] == ["–", "–"]


@pytest.mark.parametrize(
    ("text", "expected"),
    [
        ("zeta = 0.25", "ζ = 0.25"),
        ("lambda_1 and lambda_2", "λ₁ and λ₂"),
        ("c = 2 sqrt(mk)", "c = 2 √(mk)"),
        ("x = -5.84", "x = −5.84"),
        ("a - b", "a − b"),
        ("m/s^2", "m/s²"),
        ("zeta >= 0.707", "ζ ≥ 0.707"),
        ("roots-30 and 2-3", "roots-30 and 2-3"),  # a hyphen inside a word or range stays
        ("zetas and lambdas", "zetas and lambdas"),  # only whole words
    ],
)
def test_typeset_plain(text, expected):
    assert report.typeset(text, html=False) == expected


# --- the claims table as the book shows it -----------------------------------------------------


@pytest.fixture(scope="module")
def reading():
    return claims.reading(claims.claims_table(claims.claims()))


def test_every_row_of_the_claims_table_gives_its_verdict_and_a_reason(reading):
    for verdict, reason in reading["Verdict and reason"]:
        mark, word = verdict.split(" ", 1)
        assert word in claims.VERDICTS
        assert mark == claims.MARKS[word]
        assert len(reason) > 20


def test_the_marks_tell_every_verdict_apart():
    assert len(set(claims.MARKS.values())) == len(claims.VERDICTS) == len(claims.MARKS)


def test_the_reading_table_keeps_the_verdicts_of_the_claims():
    table = claims.claims_table(claims.claims(k=3065 * 1.2))  # drifted k: some rows differ
    shown = claims.reading(table)
    assert [v.split(" ", 1)[1] for v, _ in shown["Verdict and reason"]] == list(table.verdict)
    assert "differs" in set(table.verdict)


def test_differences_and_tolerances_carry_units(reading):
    main, detail = reading.loc["m_critical", "Recomputed"]
    assert main == "39.967\xa0kg"
    assert detail == "difference −0.033\xa0kg; tolerance ±5\xa0kg"
    assert reading.loc["regime_30", "Recomputed"].startswith("zeta = 1.154")


def test_the_reading_table_has_no_index_for_the_reader(reading):
    assert report.Table(reading).columns == [  # the verdict beside its statement, as on the home page
        "Statement of the paper",
        "Verdict and reason",
        "The paper prints",
        "Recomputed",
    ]


def test_text_columns_of_numbers_are_right_aligned_by_their_first_line():
    """A column of numbers written as text (dashes for missing ones) or as two-line cells whose first
    line is a number is a number column; one word among them makes it text."""
    t = report.Table(
        pd.DataFrame(
            {
                "k (N/m)": [("3065", "fitted"), ("3100", "paper")],
                "x (m)": ["1.5", "–"],
                "note": ["1.5", "abc"],
                "blank": ["", ""],
            }
        )
    )
    assert t.numeric == [True, True, False, False]
    first = re.findall(r"<td([^>]*)>", t._repr_html_())[:4]
    assert ['class="number' in attributes for attributes in first] == [True, True, False, False]


def test_a_number_keeps_its_line_and_words_and_headers_may_wrap():
    t = report.Table(pd.DataFrame({"a_w (m/s^2)": [0.179, 0.05], "nearest edge": ["43 % below the edge", "7 %"]}))
    html = t._repr_html_()
    headers, cells = re.findall(r"<th ([^>]*)>", html), re.findall(r"<td ([^>]*)>", html)
    assert all('class="number"' in h and "nowrap" not in h for h in headers)
    assert "nowrap" in cells[0] and "nowrap" in cells[2]  # 0.179 and 0.050
    assert 'class="number"' in cells[1] and "nowrap" not in cells[1]  # a number, then words
    pair = report.Table(pd.DataFrame({"k (N/m)": [("3065", "fitted slope")]}))._repr_html_()
    assert "nowrap" in re.findall(r"<td ([^>]*)>", pair)[0]  # the number, over words in small type


def test_a_blank_cell_is_marked_so_that_a_phone_s_card_leaves_it_out():
    frame = pd.DataFrame({"quantity": ["k", "n"], "symbol": ["k", ""], "interval": ["1 to 2", "–"]})
    rows = report.Table(frame)._repr_html_().split("<tbody>")[1].split("</tr>")
    marks = [["blank" in c for c in re.findall(r"<td([^>]*)>", row)] for row in rows if "<td" in row]
    assert marks == [[False, False, False], [False, True, True]]


def test_a_head_s_prose_has_typographic_quotes_and_a_user_s_name_its_own():
    """ "ζ, paper’s" in a head and a cell; a file name the user gave keeps its straight quote."""
    from suspension.chapters.bench import Name

    frame = pd.DataFrame({"ζ, paper's": ["x'(0) of the paper's 'printed' form"], "file": [Name("rider's.csv")]})
    html = report.Table(frame)._repr_html_()
    assert "<th>ζ, paper’s</th>" in html
    assert cells(html) == [["x'(0) of the paper’s ‘printed’ form", '<span class="pasted-name">rider\'s.csv</span>']]
    assert "paper’s" in repr(report.Table(frame)) and "rider's.csv" in repr(report.Table(frame))


def test_a_formula_in_a_cell_keeps_its_line_at_its_relations_and_functions():
    """Issue 23: "ω_d =" at a line's end in the claims table, "2.1190 rad/s" on the next."""
    html = report.Table(pd.DataFrame({"x": ["c/2m = 0.547 1/s, omega_d = 2.119 rad/s, x = A cos 2.12t ± 1"]}))
    cell = cells(html._repr_html_())[0][0]
    assert "c/2m\xa0=\xa00.547\xa01/s, ω<sub>d</sub>\xa0=\xa02.119\xa0rad/s" in cell
    assert "cos\xa02.12t\xa0±\xa01" in cell
    assert "c/2m = 0.547 1/s" in repr(html)  # the plain text as typed
