"""SIGINT and SIGTERM held off while a sweep runs, so that a signal stops it between two of its steps.

A signal raised as :class:`KeyboardInterrupt` wherever the main thread happens to be lands inside Dask's
client or cluster code as readily as in ours: a cluster half started or half closed, then a traceback from
its clean-up, or a close that never ends.  Inside :func:`signals_held` a signal only records itself; the sweep
asks :meth:`Held.wait` between its steps, stops taking results, writes what it has, closes its cluster within
a bounded time and then raises :class:`~antiresonance.errors.Interrupted` itself.
"""

from __future__ import annotations

import signal
import threading
from contextlib import contextmanager

SIGNALS = (signal.SIGINT, signal.SIGTERM)


class Held:
    """The signal received inside :func:`signals_held` (``signum``, None while there is none)."""

    def __init__(self) -> None:
        self.signum: int | None = None
        self._event = threading.Event()

    def _receive(self, signum, frame) -> None:
        self.signum = self.signum or signum
        self._event.set()

    def wait(self, timeout: float) -> bool:
        """Sleep up to ``timeout`` s, waking at once on a signal; whether one was received."""
        return self._event.wait(timeout)

    @property
    def received(self) -> bool:
        return self._event.is_set()


@contextmanager
def signals_held():
    """A :class:`Held` recording SIGINT and SIGTERM instead of letting them raise (main thread only; in another
    thread, where Python delivers no signals, one that never receives any).  The previous handlers are back on
    exit."""
    held = Held()
    if threading.current_thread() is not threading.main_thread():
        yield held
        return
    previous = {signum: signal.signal(signum, held._receive) for signum in SIGNALS}
    try:
        yield held
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, handler if handler is not None else signal.SIG_DFL)
