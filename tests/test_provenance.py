"""Provenance for readers: footer, citation, licences, downloadable data, bold computed numbers."""

import hashlib
import pathlib
import re
import subprocess
import tomllib

import pytest

from . import load_extension, reads_the_build

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
VERSION = tomllib.loads((ROOT / "pyproject.toml").read_text())["project"]["version"]

built = reads_the_build(HTML / "book" / "index.html")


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
    if head.returncode == 0:  # a git checkout
        assert provenance.commit().split("+")[0] == head.stdout.strip()
    else:  # the unpacked archive
        assert provenance.commit() == "not a git checkout"
    assert provenance.commit(tmp_path) == "not a git checkout"


def test_a_git_checkout_with_changes_is_marked_and_one_without_git_is_named(tmp_path):
    """Both paths of provenance.commit, in a repository made here (wherever the tests run)."""
    provenance = _provenance()
    run = {"cwd": tmp_path, "check": True, "capture_output": True}
    subprocess.run(["git", "init", "-q"], **run)
    (tmp_path / "a.txt").write_text("one\n")
    subprocess.run(["git", "add", "a.txt"], **run)
    subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "one"], **run)
    head = subprocess.run(["git", "rev-parse", "--short=12", "HEAD"], text=True, **run).stdout.strip()
    assert provenance.commit(tmp_path) == head
    (tmp_path / "a.txt").write_text("two\n")
    assert provenance.commit(tmp_path) == head + "+changes"
    (tmp_path / ".git").rename(tmp_path / "not-git")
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
def test_pasted_text_takes_the_weight_of_the_text_around_it():
    css = (HTML / "_static" / "provenance.css").read_text()
    assert re.search(r"span\.pasted-text\s*\{\s*font-weight:\s*inherit;\s*\}", css)
    assert "pasted-number" not in (HTML / "book" / "index.html").read_text()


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


def test_a_reference_holds_a_reference_and_no_commentary():
    """What a source says, or what the book makes of it, is said in the text that cites it: an
    entry's note is at most a locator ("Table 3.1")."""
    bib = (ROOT / "book" / "references.bib").read_text()
    notes = re.findall(r"^\s*note\s*=\s*\{(.*)\}\s*,?\s*$", bib, re.M)
    locator = re.compile(r"(Table|Section|Chapter|Figure|p\.|pp\.) [\w.–-]+")
    assert [note for note in notes if not locator.fullmatch(note)] == []


@built
def test_a_count_of_nothing_is_written_none():
    """The claims tally on the home page: "none differs", not "0 differ"."""
    pages = sorted(HTML.glob("book/*.html")) + sorted(HTML.glob("notebooks/*.html"))
    for page in pages:
        text = re.sub(r"<[^>]+>", "", page.read_text())
        found = re.findall(r"\b0 (?:differ|are|reproduce|lie)\b", text)
        assert not found, f"{page.name}: {found}"
    claims = re.sub(r"<[^>]+>", "", (HTML / "notebooks" / "claims.html").read_text())
    assert re.search(r"differs \(0\)", claims)  # the committed data: no row differs, counted as such


@built
def test_the_references_are_in_the_order_of_their_authors():
    """book/_ext/citations.py: "{Anonymous}" and "{ISO}" sort among the names, not after them."""
    text = re.sub(r"<[^>]+>", "", (HTML / "book" / "references.html").read_text())
    labels = re.findall(r"\[([A-Z][^\]]{1,40}) (?:\d{4}|n\.d\.)\]", text)
    assert len(labels) >= 7, labels
    assert labels == sorted(labels, key=str.lower), labels


@pytest.mark.parametrize("epoch", ["abc", "-5", "1e9", "", "99999999999999999999"])
def test_a_bad_source_date_epoch_is_refused_by_name(monkeypatch, epoch):
    monkeypatch.setenv("SOURCE_DATE_EPOCH", epoch)
    with pytest.raises(ValueError, match=rf"SOURCE_DATE_EPOCH={re.escape(repr(epoch))}: not a build time"):
        _provenance().build_date()


def test_a_long_source_date_epoch_is_quoted_cut_as_every_setting_is(monkeypatch):
    """The adversarial review's 1,000 characters were quoted whole, where a setting's value is cut to 60."""
    from suspension import inputs

    epoch = "1" * 999 + "x"
    monkeypatch.setenv("SOURCE_DATE_EPOCH", epoch)
    with pytest.raises(ValueError) as err:
        _provenance().build_date()
    assert str(err.value) == (
        f"SOURCE_DATE_EPOCH={'1' * inputs.SHOWN!r}... (1000 characters): not a build time (whole seconds since "
        "1970-01-01, such as 1700000000)"
    )


def _configured(provenance, commit, epoch, monkeypatch):
    from types import SimpleNamespace

    monkeypatch.setattr(provenance, "commit", lambda root=provenance.ROOT: commit)
    monkeypatch.setenv("SOURCE_DATE_EPOCH", epoch)
    config = SimpleNamespace(myst_substitutions={}, html_theme_options={}, html_static_path=[])
    app = SimpleNamespace()
    provenance._config_inited(app, config)
    return app, config


def test_a_new_commit_or_day_changes_no_setting_that_sphinx_reads_with_the_pages(monkeypatch):
    """Only the footer (an HTML theme option, which rewrites pages) and the role's placeholders follow them."""
    provenance = _provenance()
    first_app, first = _configured(provenance, "0123456789ab", "1700000000", monkeypatch)
    second_app, second = _configured(provenance, "ba9876543210+changes", "1800000000", monkeypatch)
    assert first.myst_substitutions == second.myst_substitutions == {"version": VERSION}
    assert first.html_theme_options != second.html_theme_options
    assert (first_app.provenance["commit"], second_app.provenance["build_date"]) == ("0123456789ab", "2027-01-15")


def test_the_provenance_role_is_filled_as_the_page_is_written(monkeypatch):
    from docutils import nodes

    provenance = _provenance()
    app, _ = _configured(provenance, "0123456789ab", "1700000000", monkeypatch)
    doctree = nodes.paragraph()
    for name in ("commit", "build_date", "citation"):
        doctree += nodes.inline(name, name, classes=["provenance"], provenance=name)
    provenance._fill_provenance(app, doctree, "book/index")
    text = doctree.astext()
    assert "0123456789ab" in text and "2023-11-14" in text and f"version {VERSION}." in text
    assert doctree.next_node(nodes.emphasis).astext() in (ROOT / "CITATION.cff").read_text()


@built
def test_the_home_page_cites_this_build():
    text = re.sub(r"<[^>]+>", "", (HTML / "book" / "index.html").read_text())
    assert re.search(r"Built from commit [0-9a-f]{12}(\+changes)? on \d{4}-\d\d-\d\d\.", text)
