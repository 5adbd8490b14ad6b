"""The strict book build of the Makefile fails on a warning (a broken reference, here)."""

import pathlib
import re
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parents[1]
JB = pathlib.Path(sys.executable).with_name("jupyter-book")


def _book_flags():
    recipe = re.search(r"jupyter-book build \. --path-output \S+ (.+)", (ROOT / "Makefile").read_text())
    assert recipe, "the Makefile's book target no longer calls jupyter-book build . --path-output"
    return recipe.group(1).split()


def _tiny_book(tmp_path, body):
    tmp_path.mkdir()
    (tmp_path / "_config.yml").write_text("title: t\nexecute:\n  execute_notebooks: 'off'\n")
    (tmp_path / "_toc.yml").write_text("format: jb-book\nroot: index\n")
    (tmp_path / "index.md").write_text(f"# Title\n\n{body}\n")
    return tmp_path


def test_the_makefile_build_is_strict():
    assert {"-W", "-n", "--keep-going"} <= set(_book_flags())


def test_a_warning_fails_the_build(tmp_path):
    good = subprocess.run([JB, "build", _tiny_book(tmp_path / "good", "Fine."), *_book_flags()], capture_output=True)
    assert good.returncode == 0, good.stdout[-1500:]
    bad = subprocess.run(
        [JB, "build", _tiny_book(tmp_path / "bad", "See {numref}`no-such-figure`."), *_book_flags()],
        capture_output=True,
        text=True,
    )
    assert bad.returncode != 0
    assert "no-such-figure" in bad.stdout + bad.stderr
