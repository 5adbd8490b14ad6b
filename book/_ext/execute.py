"""Execute notebooks in place, with their stream outputs merged as the book build merges them.

``make notebooks`` runs ``python book/_ext/execute.py notebooks/*.ipynb``, and the tests execute
notebooks with :func:`execute`. A kernel may send one printed line as two stream messages when
the machine is loaded (``print`` writes the text and its newline separately, and the kernel
flushes on a timer). Each cell's streams are stored merged by nbval's own ``coalesce_streams``,
the function nbval applies before it compares, so what is stored is what nbval compares; the
build merges them for display with ``nb_merge_streams``, which gives the same text for every
split at a line end. Two executions give identical notebooks.
"""

import os
import pathlib
import sys
import tempfile

import nbformat
from nbclient import NotebookClient
from nbval.plugin import coalesce_streams


def execute(path, timeout=300):
    """Execute the notebook at ``path`` in its own folder and return it, streams merged."""
    path = pathlib.Path(path)
    nb = nbformat.read(path, as_version=4)
    NotebookClient(
        nb, timeout=timeout, kernel_name="python3", record_timing=False, resources={"metadata": {"path": path.parent}}
    ).execute()
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs = coalesce_streams(cell.outputs)
    return nb


def write(nb, path):
    """Write ``nb`` to ``path`` atomically: a killed run leaves the old notebook, never half a new one."""
    path = pathlib.Path(path)
    fd, tmp = tempfile.mkstemp(dir=path.parent, suffix=".ipynb.tmp")
    os.close(fd)
    try:
        nbformat.write(nb, tmp)
        os.replace(tmp, path)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)


if __name__ == "__main__":
    for name in sys.argv[1:]:
        print(f"executing {name}", flush=True)
        write(execute(name), name)
