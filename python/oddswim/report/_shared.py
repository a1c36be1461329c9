"""Results that several rows (and the figures) use, computed once per run of the report.

The rows run side by side on threads: a result is computed by the first row that asks for it,
and the others wait for it rather than compute it again.
"""

from __future__ import annotations

import threading
from typing import Any, Callable, Dict, Hashable

_values: Dict[Hashable, Any] = {}
_locks: Dict[Hashable, threading.Lock] = {}
_guard = threading.Lock()


def shared(key: Hashable, compute: Callable[[], Any]) -> Any:
    """``compute()`` once for ``key``; later calls, from any thread, get the same object."""
    with _guard:
        lock = _locks.setdefault(key, threading.Lock())
    with lock:
        if key not in _values:
            _values[key] = compute()
        return _values[key]


def clear() -> None:
    """Forget every result (a new run of the report, or a test that changes the engine)."""
    with _guard:
        _values.clear()
        _locks.clear()
