"""The runnable archive of the project (``book/_ext/archive.py``): what goes in, and that it runs.

The book puts ``suspension-reproduction.zip`` into its HTML build and links it from every page.
These tests make archives of this project and of made-up ones, unpack one into a temporary
folder and execute a notebook of it there, with this environment's Python (nothing is
installed): the notebook must import the archive's package and read the archive's data.
"""

import hashlib
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import zipfile

import nbformat
import pytest

from . import load_extension

ROOT = pathlib.Path(__file__).resolve().parents[1]
HTML = ROOT / "_build" / "html"
archive = load_extension("archive")

LIMIT = 5e6  # bytes: the archive's budget
NEEDED = [
    ".github/workflows/book.yml",
    ".pre-commit-config.yaml",
    "Makefile",
    "README.md",
    "_config.yml",
    "_toc.yml",
    "book/_ext/archive.py",
    "book/_ext/book_build.py",
    "book/index.md",
    "data/datapackage.json",
    "data/damper_test.csv",
    "data/spring_test.csv",
    "notebooks/explorer.ipynb",
    "notebooks/explorer.js",
    "notebooks/free_response.ipynb",
    "postBuild",
    "pyproject.toml",
    "requirements.txt",
    "runtime.txt",
    "suspension/__init__.py",
    "suspension/inputs.py",
]


@pytest.fixture(scope="module")
def made(tmp_path_factory):
    """An archive of this project, written afresh."""
    return archive.write(ROOT, tmp_path_factory.mktemp("archive") / archive.FILENAME)


def _names(path):
    with zipfile.ZipFile(path) as zipped:
        return zipped.namelist()


def test_holds_the_project_and_nothing_built(made):
    names = _names(made)
    prefix = archive.NAME + "/"
    assert all(name.startswith(prefix) for name in names)
    inside = [name.removeprefix(prefix) for name in names]
    assert inside == sorted(inside)
    assert set(NEEDED) <= set(inside), sorted(set(NEEDED) - set(inside))
    for part in (".venv/", "_build/", "__pycache__/", ".git/", ".pytest_cache/", ".egg-info/"):
        assert not any(part in f"/{name}" for name in inside), part
    assert made.stat().st_size < LIMIT, f"{made.stat().st_size / 1e6:.2f} MB"
    assert made.stat().st_mode & 0o777 == 0o644  # readable by whoever serves the book


def test_holds_no_path_of_this_machine(made):
    """A member that names this project's folder would read the builder's files, not its own."""
    with zipfile.ZipFile(made) as zipped:
        named = [n for n in zipped.namelist() if str(ROOT).encode() in zipped.read(n)]
    assert named == []


def test_reproducible(made, tmp_path):
    again = archive.write(ROOT, tmp_path / "again.zip")
    assert hashlib.sha256(again.read_bytes()).digest() == hashlib.sha256(made.read_bytes()).digest()
    with zipfile.ZipFile(made) as zipped:
        assert {info.date_time for info in zipped.infolist()} == {archive.EPOCH}
        modes = {info.filename.removeprefix(archive.NAME + "/"): info.external_attr >> 16 for info in zipped.infolist()}
    assert modes[".ci/run"] & 0o777 == 0o755 and modes["Makefile"] & 0o777 == 0o644


def _project(folder, git):
    """A made-up project: included files, an environment, a build and a cache beside them."""
    for name in ["README.md", "data/a.csv", "suspension/x.py", "notes/n.md", ".venv/lib/y.py", "_build/html/i.html"]:
        path = folder / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(name)
    (folder / "suspension" / "__pycache__").mkdir()
    (folder / "suspension" / "__pycache__" / "x.pyc").write_text("")
    (folder / ".gitignore").write_text(".venv/\n_build/\n__pycache__/\n")
    if git:
        subprocess.run(["git", "init", "-q", str(folder)], check=True)
        (folder / "data" / "untracked.csv").write_text("new")  # not ignored: it goes in
        subprocess.run(["git", "-C", str(folder), "add", "README.md", "data/a.csv"], check=True)


@pytest.mark.parametrize("git", [True, False], ids=["git work tree", "unpacked, no git"])
def test_members_leave_out_environments_builds_and_caches(tmp_path, git):
    if git and shutil.which("git") is None:
        pytest.skip("no git")
    _project(tmp_path, git)
    expected = [".gitignore", "README.md", "data/a.csv", "suspension/x.py"]
    if git:
        expected = sorted([*expected, "data/untracked.csv"])
    assert archive.members(tmp_path) == expected  # notes/ is not a part of the project's list


def test_unpacked_a_notebook_runs_on_its_own_data(made, tmp_path):
    """Unpacked elsewhere, a notebook executes from notebooks/ and reads only the archive's files."""
    with zipfile.ZipFile(made) as zipped:
        zipped.extractall(tmp_path)
    project = tmp_path / archive.NAME
    (project / "data" / "spring_test.csv").write_text(
        (project / "data" / "spring_test.csv").read_text().replace("\n150,", "\n151,")
    )  # an edit of the archive's copy must show in the result; the book's own data are untouched
    log = tmp_path / "inputs.jsonl"
    env = {
        **os.environ,
        "PYTHONPATH": str(project),  # as `pip install -r requirements.txt` there would (`-e .`)
        "SUSPENSION_INPUT_LOG": str(log),
        "MPLCONFIGDIR": str(tmp_path / "mpl"),
    }
    for variable in [v for v in env if v.startswith("SUSPENSION_") and v != "SUSPENSION_INPUT_LOG"]:
        del env[variable]
    result = subprocess.run(
        [sys.executable, "../book/_ext/execute.py", "spring_test.ipynb"],
        cwd=project / "notebooks",
        env=env,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert result.returncode == 0, result.stderr[-3000:]
    records = [json.loads(line) for line in log.read_text().splitlines()]
    files = [pathlib.Path(r["file"]) for r in records if "file" in r]
    assert files, "the notebook read no bench file"
    assert all(path.is_relative_to(project.resolve()) for path in files), files
    nb = nbformat.read(project / "notebooks" / "spring_test.ipynb", as_version=4)
    shown = json.dumps([cell.get("outputs", []) for cell in nb.cells])
    (table,) = [
        o["data"]["application/papermill.record/text/plain"]
        for cell in nb.cells
        for o in cell.get("outputs", [])
        if o.get("metadata", {}).get("scrapbook", {}).get("name") == "tbl-spring-data"
    ]
    assert re.search(r"(?<![\d.])151(?![\d.])", table)  # the edited load, read from the archive's copy
    assert '"output_type": "error"' not in shown


def test_the_built_book_offers_the_archive():
    """The HTML build holds the archive, the home page links it, and each notebook's download menu."""
    built = HTML / archive.FILENAME
    assert built.exists(), "build the book first: make book"
    assert built.stat().st_size < LIMIT
    index = (HTML / "book" / "index.html").read_text()
    assert f'href="../{archive.FILENAME}"' in index
    for page in sorted((HTML / "notebooks").glob("*.html")):
        html = page.read_text()
        assert f'href="../{archive.FILENAME}"' in html and "btn-download-archive-button" in html, page.name


class _Builder:
    def __init__(self, name, format):
        self.name, self.format = name, format


class _App:
    def __init__(self, name, format):
        self.builder = _Builder(name, format)


@pytest.mark.parametrize(
    ("builder", "docname", "expected"),
    [
        (("html", "html"), "book/index", f"../{archive.FILENAME}"),
        (("html", "html"), "index", archive.FILENAME),
        (("singlehtml", "html"), "book/index", archive.FILENAME),  # one page, at the root
        (("latex", "latex"), "book/index", None),  # a PDF names the archive, it cannot link it
    ],
)
def test_the_role_links_the_archive_from_where_the_page_is(builder, docname, expected):
    from docutils import nodes

    doctree = nodes.paragraph()
    doctree += archive.archive_role("archive", "", "the archive", 1, None)[0][0]
    archive._resolve_links(_App(*builder), doctree, docname)
    links = list(doctree.findall(nodes.reference))
    if expected is None:
        assert links == [] and doctree.astext() == "the archive (in the HTML book)"
    else:
        assert [link["refuri"] for link in links] == [expected] and doctree.astext() == "the archive"
