"""Provenance for readers: footer, citation, licences, downloadable data, bold computed numbers."""

import hashlib
import pathlib
import re
import subprocess
import tomllib

import pytest

from . import load_extension

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
VERSION = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]

built = pytest.mark.skipif(not (HTML / "book" / "index.html").exists(), reason="the book is not built (make book)")


def _provenance():
    return load_extension("provenance")


def test_the_citation_file_names_this_version_and_the_books_title():
    text = (ROOT / "CITATION.cff").read_text()
    assert re.search(rf"^version: {re.escape(VERSION)}$", text, re.M)
    title = re.search(r'^title: "(.*)"$', (ROOT / "_config.yml").read_text(), re.M).group(1)
    assert f'title: "{title}"' in text
    assert "Rusianto" in text  # the original paper is among its references


def test_every_part_has_a_licence():
    assert "MIT License" in (ROOT / "LICENSE").read_text()
    assert "CC BY 4.0" in (ROOT / "book" / "LICENSE").read_text()
    assert "CC0 1.0" in (ROOT / "data" / "LICENSE").read_text()


def test_the_commit_is_gits_and_says_when_the_tree_differs(tmp_path):
    provenance = _provenance()
    head = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], cwd=ROOT, capture_output=True, text=True)
    assert provenance.commit().split("+")[0] == head.stdout.strip()
    assert provenance.commit(tmp_path) == "not a git checkout"


def test_the_build_date_follows_source_date_epoch(monkeypatch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", "1700000000")
    assert _provenance().build_date() == "2023-11-14"


@built
def test_every_page_has_the_footer_with_version_commit_and_licences():
    pages = sorted(HTML.glob("book/*.html")) + sorted(HTML.glob("notebooks/*.html"))
    assert pages
    for page in pages:
        text = page.read_text()
        assert f"Version {VERSION}, commit <code>" in text, page.name
        assert "Licences: code MIT, text and figures CC BY 4.0, data CC0 1.0" in text, page.name


@built
@pytest.mark.parametrize("name", ["spring_test.csv", "damper_test.csv", "datapackage.json"])
def test_the_data_page_offers_each_file_byte_for_byte(name):
    page = (HTML / "book" / "data.html").read_text()
    link = re.search(rf'href="(\.\./_downloads/[0-9a-f]+/{re.escape(name)})"', page)
    assert link, f"no download link to {name} on the data page"
    copy = (HTML / "book" / link.group(1)).resolve()
    digest = hashlib.sha256
    assert digest(copy.read_bytes()).hexdigest() == digest((ROOT / "data" / name).read_bytes()).hexdigest()


@built
def test_pasted_numbers_are_bold_and_pasted_sentences_are_not():
    page = (HTML / "book" / "index.html").read_text()
    numbers = re.findall(r'<span class="pasted-text pasted-number">([^<]*)</span>', page)
    assert numbers and all(re.fullmatch(r"[−\-\d.]+", n) for n in numbers), numbers
    sentences = re.findall(r'<span class="pasted-text">([^<]*)</span>', page)
    assert any("statements of the paper" in s for s in sentences)
    assert "span.pasted-number" in (HTML / "_static" / "provenance.css").read_text()


@built
def test_the_references_are_labelled_by_author_and_year():
    page = (HTML / "book" / "references.html").read_text()
    assert "Rusianto 2023" in page
    assert not re.search(r'<span class="label">\s*\[?\d+\]?\s*<', page)


@built
def test_the_text_cites_by_author_and_year_in_round_brackets():
    text = re.sub(r"<[^>]+>", "", (HTML / "book" / "index.html").read_text())
    assert "reproduction of Rusianto (2023)" in text
    ride = re.sub(r"<[^>]+>", "", (HTML / "notebooks" / "ride_comfort.html").read_text())
    assert "(ISO, 1997)" in ride and "[ISO, 1997]" not in ride


def test_every_reference_is_cited_and_every_citation_listed():
    keys = set(re.findall(r"^@\w+\{([\w-]+),", (ROOT / "book" / "references.bib").read_text(), re.M))
    sources = [p.read_text() for p in [*(ROOT / "book").glob("*.md"), *(ROOT / "notebooks").glob("*.ipynb")]]
    cited = {
        key for text in sources for group in re.findall(r"\{cite:[pt]\}`([^`]+)`", text) for key in group.split(",")
    }
    assert cited <= keys, f"cited but not listed: {sorted(cited - keys)}"
    assert keys <= cited, f"listed but never cited: {sorted(keys - cited)}"


@built
def test_a_count_of_nothing_is_written_none():
    """The claims tally on the home page: "none differs", not "0 differ"."""
    pages = sorted(HTML.glob("book/*.html")) + sorted(HTML.glob("notebooks/*.html"))
    for page in pages:
        text = re.sub(r"<[^>]+>", "", page.read_text())
        found = re.findall(r"\b0 (?:differ|are|reproduce|lie)\b", text)
        assert not found, f"{page.name}: {found}"
    assert "none differs" in (HTML / "book" / "index.html").read_text()  # the committed data: no row differs


@built
def test_the_references_are_in_the_order_of_their_authors():
    """book/_ext/citations.py: "{Anonymous}" and "{ISO}" sort among the names, not after them."""
    text = re.sub(r"<[^>]+>", "", (HTML / "book" / "references.html").read_text())
    labels = re.findall(r"\[([A-Z][^\]]{1,40}) (?:\d{4}|n\.d\.)\]", text)
    assert len(labels) >= 7, labels
    assert labels == sorted(labels, key=str.lower), labels
