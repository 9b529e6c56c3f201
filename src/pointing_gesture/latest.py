"""A one-slot mailbox between a message callback and a worker thread: the worker
always gets the newest item, and every item overwritten before it was taken is
counted, so a node that cannot keep up drops stale frames (and says how many)
instead of queueing them."""
from __future__ import annotations

import threading
from typing import Any, Callable, Optional


class LatestOnly:
    def __init__(self):
        self._cond = threading.Condition()
        self._item: Any = None
        self._full = False
        self._closed = False
        self.overwritten = 0   # items replaced before a worker took them

    def put(self, item: Any) -> bool:
        """Offers `item`; True if it replaced one nobody had taken yet."""
        with self._cond:
            replaced = self._full
            if replaced:
                self.overwritten += 1
            self._item, self._full = item, True
            self._cond.notify()
            return replaced

    def take(self, timeout: Optional[float] = None) -> Any:
        """The newest item, waiting up to `timeout` seconds; None if none came or
        the mailbox was closed."""
        with self._cond:
            if not self._full and not self._closed:
                self._cond.wait(timeout)
            if not self._full:
                return None
            item, self._item, self._full = self._item, None, False
            return item

    def close(self) -> None:
        """Wakes every waiting worker; later takes return what is left, then None."""
        with self._cond:
            self._closed = True
            self._cond.notify_all()

    @property
    def closed(self) -> bool:
        return self._closed


class LatestWorker:
    """A LatestOnly mailbox and the one thread that serves it: `offer` from any
    callback, `handle(item)` runs on the newest item in the worker thread (it must not
    raise), `on_replaced()` runs for each item replaced before its turn."""

    def __init__(self, handle: Callable[[Any], None], on_replaced: Callable[[], None],
                 name: str):
        self.mailbox = LatestOnly()
        self.handle, self.on_replaced = handle, on_replaced
        self.thread = threading.Thread(target=self._serve, name=name, daemon=True)
        self.thread.start()

    def offer(self, item: Any) -> None:
        if self.mailbox.put(item):
            self.on_replaced()

    def close(self) -> None:
        self.mailbox.close()

    def _serve(self) -> None:
        while not self.mailbox.closed:
            item = self.mailbox.take(0.2)
            if item is not None:
                self.handle(item)
