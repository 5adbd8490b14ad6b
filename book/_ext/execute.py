"""Execute notebooks, several at a time, with their stream outputs merged as the book build merges them.

``make notebooks`` runs ``python book/_ext/execute.py notebooks/*.ipynb`` (in place), the book's
build executes the notebooks it is about to read with :func:`execute_all` (``book_build.py``), and
the tests execute notebooks with :func:`execute`.

**Several at a time.** :func:`execute_all` runs one kernel per notebook, as many at once as
:func:`cores` (the cores this process may use), from one event loop (nbclient's
``async_execute``). Most of a notebook's time is its kernel starting and importing, in the
kernel's own process, so two kernels on two cores take about half the time of one after the
other. Each kernel is a fresh process started in the notebook's folder, with an environment of its
own (``env``): nothing passes between notebooks, and what one computes does not depend on which
others run beside it.

**Stopped by a signal.** nbclient answers a SIGINT or SIGTERM by shutting down one kernel and
letting the process go on: the build then executed the notebook again and finished, minutes after
it was told to stop. :func:`execute_all`'s event loop (:class:`_Loop`) declines nbclient's
handlers and sets its own: a SIGINT or SIGTERM cancels every execution, each kernel is killed as
its client leaves (a kernel busy in a cell does not answer a request to shut down), and the
process stops: ``KeyboardInterrupt``, or ``SystemExit`` with status 143 (128 + 15, a shell's
status for a process ended by SIGTERM).

**Merged streams.** A kernel may send one printed line as two stream messages when the machine is
loaded (``print`` writes the text and its newline separately, and the kernel flushes on a timer).
Each cell's streams are stored merged by nbval's own ``coalesce_streams``, the function nbval
applies before it compares, so what is stored is what nbval compares; the build merges them for
display with ``nb_merge_streams``, which gives the same text for every split at a line end. Two
executions give identical notebooks, whether run alone or beside others.

**Encrypted.** The kernels talk to this process over CurveZMQ (``transport_encryption``, which the
kernel's specification declares it supports): without it ipykernel prints "Kernel is running over
TCP without encryption" on the build's standard error for every notebook.
"""

import asyncio
import atexit
import dataclasses
import os
import pathlib
import signal
import sys
import tempfile
import time
import traceback

import nbformat
from jupyter_core.utils import ensure_async
from nbclient import NotebookClient
from nbval.plugin import coalesce_streams
from traitlets.config import Config

#: The kernel managers' settings: CurveZMQ where the kernel supports it ("auto"), else plain TCP.
KERNEL_CONFIG = Config({"KernelManager": {"transport_encryption": "auto"}})


def cores():
    """The number of cores this process may run on (its CPU affinity), at least 1."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # no sched_getaffinity (macOS)
        return max(1, os.cpu_count() or 1)


def _client(nb, path, timeout, kernel_name="python3", allow_errors=False):
    return NotebookClient(
        nb,
        timeout=timeout,
        kernel_name=kernel_name,
        allow_errors=allow_errors,
        record_timing=False,
        resources={"metadata": {"path": path.parent}},
        config=KERNEL_CONFIG,
    )


def _merged(nb):
    for cell in nb.cells:
        if cell.cell_type == "code":
            cell.outputs = coalesce_streams(cell.outputs)
    return nb


def execute(path, timeout=300, env=None):
    """Execute the notebook at ``path`` in its own folder and return it, streams merged.

    ``env``: the kernel's environment (default: this process's).
    """
    path = pathlib.Path(path)
    nb = nbformat.read(path, as_version=4)
    _client(nb, path, timeout).execute(**({} if env is None else {"env": env}))
    return _merged(nb)


@dataclasses.dataclass
class Execution:
    """One notebook's execution by :func:`execute_all`.

    Attributes
    ----------
    path : pathlib.Path
        The notebook.
    notebook : nbformat.NotebookNode or None
        The executed notebook, streams merged; None if the execution failed.
    runtime : float
        Seconds from reading the notebook to its kernel's shutdown.
    started, finished : float
        When it started and finished (``time.time()``).
    error : BaseException or None
        Why it failed (a cell's error, a timeout, a kernel that died), else None.
    traceback : str or None
        The formatted error.
    """

    path: pathlib.Path
    notebook: object = None
    runtime: float = 0.0
    started: float = 0.0
    finished: float = 0.0
    error: BaseException = None
    traceback: str = None


async def _one(path, slots, options, env, started, finished, clients):
    async with slots:
        result = Execution(path=path, started=time.time())
        if started is not None:
            started(path)
        clock = time.monotonic()
        try:
            nb = nbformat.read(path, as_version=4)
            client = _client(nb, path, **options)
            clients.add(client)
            try:
                await client.async_execute(**({} if env is None else {"env": env(path)}))
            finally:
                clients.discard(client)
                if client.km is not None and client.km.has_kernel:  # cancelled while its kernel started
                    await ensure_async(client.km.shutdown_kernel(now=True))
                atexit.unregister(client._cleanup_kernel)  # nbclient's, which would fail at exit
            result.notebook = _merged(nb)
        except Exception as err:  # a cell's error, a timeout, a kernel that could not start or died
            result.error, result.traceback = err, traceback.format_exc()
        result.runtime, result.finished = time.monotonic() - clock, time.time()
        if finished is not None:
            finished(result)
        return result


#: The signals that end an execution: nbclient's handlers for them are declined (module notes).
STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


class _Loop(asyncio.SelectorEventLoop):
    """An event loop that declines the handlers nbclient sets for SIGINT and SIGTERM (module notes)."""

    def add_signal_handler(self, sig, callback, *args):
        if sig not in STOP_SIGNALS:
            super().add_signal_handler(sig, callback, *args)

    def remove_signal_handler(self, sig):
        return False if sig in STOP_SIGNALS else super().remove_signal_handler(sig)


def execute_all(
    paths, jobs=None, timeout=300, env=None, started=None, finished=None, kernel_name="python3", allow_errors=False
):
    """Execute the notebooks ``paths``, ``jobs`` at a time (default :func:`cores`), each in a fresh kernel.

    Parameters
    ----------
    paths : iterable of path-like
        The notebooks, started in this order; each is executed in its own folder.
    jobs : int, optional
        How many kernels run at once.
    timeout : float
        Seconds a cell may run, as for one notebook.
    env : callable, optional
        ``env(path)`` gives the environment of the kernel of the notebook ``path`` (default:
        this process's).
    started, finished : callable, optional
        Called with each notebook's path as its execution starts, and with its
        :class:`Execution` as it ends.
    kernel_name : str
        The kernel; ``""``: the one the notebook's metadata names.
    allow_errors : bool
        Whether a cell's error is kept as its output (True) or ends the execution (False).

    Returns
    -------
    list of Execution
        One per notebook, in the order of ``paths``; a failed execution does not stop the others.
    """
    paths = [pathlib.Path(p) for p in paths]
    if not paths:
        return []
    options = {"timeout": timeout, "kernel_name": kernel_name, "allow_errors": allow_errors}

    stopped_by = []

    async def run():
        loop, task, clients = asyncio.get_running_loop(), asyncio.current_task(), set()

        def stop(signum):
            stopped_by.append(signum)
            for client in clients:  # killed, not asked to stop: a kernel in a cell's sleep does not answer
                client.shutdown_kernel = "immediate"
            task.cancel()

        for signum in STOP_SIGNALS:
            asyncio.SelectorEventLoop.add_signal_handler(loop, signum, stop, signum)  # past _Loop's filter
        try:
            slots = asyncio.Semaphore(max(1, jobs or cores()))
            return await asyncio.gather(
                *(_one(path, slots, options, env, started, finished, clients) for path in paths)
            )
        finally:
            for signum in STOP_SIGNALS:
                asyncio.SelectorEventLoop.remove_signal_handler(loop, signum)

    try:
        with asyncio.Runner(loop_factory=_Loop) as runner:
            return list(runner.run(run()))
    except asyncio.CancelledError:
        if stopped_by[:1] == [signal.SIGINT]:
            raise KeyboardInterrupt from None
        if stopped_by:
            raise SystemExit(128 + stopped_by[0]) from None
        raise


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


def main(names, jobs=None):
    """Execute the notebooks ``names`` in place, ``jobs`` (default: the cores) at a time; 1 if one failed.

    Each is written as soon as it is executed; one that fails is left as it was, with its error on
    standard error, and the others are still executed and written.
    """
    failed = []

    def finished(result):
        if result.error is None:
            write(result.notebook, result.path)
            print(f"executed {result.path} in {result.runtime:.1f} s", flush=True)
        else:
            failed.append(result.path)
            print(f"{result.path}: execution failed, the notebook is left as it was", file=sys.stderr)
            print(result.traceback, file=sys.stderr)

    execute_all(names, jobs=jobs, started=lambda path: print(f"executing {path}", flush=True), finished=finished)
    if failed:
        print(f"{len(failed)} of {len(names)} notebooks failed: {', '.join(map(str, failed))}", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
