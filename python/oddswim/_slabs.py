"""The range engine: a range of nu is cut into the core's initial slabs, each one task that the
core searches with its halvings, here or on dask.distributed, and the parts are joined in order
of nu.

A task is a pure function of its arguments (exact strings and integers), and the core joins the
parts in order of nu into the same text the one-process search writes. So the file does not
depend on where the tasks ran, in which order, or on how many workers and threads.
"""

from __future__ import annotations

import logging
import os
from fractions import Fraction
from typing import Callable, List, Optional, Sequence, Tuple

from . import _core

Cut = Tuple[str, str]


def search_cut(nu: str, nu_max: str, options: tuple) -> str:
    """One initial slab searched in this process: the text of its slab list (a dask task)."""
    return _core.certify_cut(nu, nu_max, *options)


def cores() -> int:
    """The cores this process may run on."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not on Linux
        return os.cpu_count() or 1


def _local_cluster(workers: int):
    from distributed import LocalCluster

    # One task per worker at a time; the core's own threads share the cores between workers,
    # so that n workers do not run n times the cores' threads.
    threads = max(1, cores() // workers)
    return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                        dashboard_address=None, silence_logs=logging.CRITICAL,
                        env={"RAYON_NUM_THREADS": str(threads)})


def run(cuts: Sequence[Cut], options: tuple, *, workers: Optional[int], scheduler: Optional[str],
        progress: bool, on_prefix: Callable[[List[str], int], None]) -> List[str]:
    """Search ``cuts`` and return their parts in order. ``on_prefix(parts, n)`` is called each
    time the first n cuts are all done (to rewrite the file); ``workers=0`` searches here, one
    cut after another, and otherwise the cuts are dask tasks, on ``scheduler`` or on a
    LocalCluster of ``workers`` processes (None: one per core)."""
    from tqdm import tqdm

    parts: List[str] = []
    early: dict = {}  # parts finished ahead of a cut not yet done, by index

    def finished(n: int, part: str) -> None:
        early[n] = part
        bar.update(1)
        if len(parts) in early:
            while len(parts) in early:
                parts.append(early.pop(len(parts)))
            on_prefix(list(parts), len(parts))

    with tqdm(total=len(cuts), desc="certify range (initial slabs done)", unit="slab",
              disable=progress is False) as bar:
        if workers == 0 and scheduler is None:
            for n, (a, b) in enumerate(cuts):
                finished(n, search_cut(a, b, options))
        elif cuts:  # a resumed run may have none left: no cluster for nothing
            _on_dask(cuts, options, workers, scheduler, finished)
    return parts


def _client(workers: Optional[int], scheduler: Optional[str], tasks: int):
    """A dask client, and the LocalCluster it owns (None on a running cluster)."""
    from distributed import Client

    if scheduler is not None:
        try:
            # Without a timeout, Client waits dask's own connect timeout (the config key
            # distributed.comm.timeouts.connect, 30 s unless set), which a user can change.
            return Client(scheduler), None
        except (OSError, ValueError, TypeError) as e:
            raise ValueError(f"cannot reach a dask scheduler at {scheduler!r}: {e}") from None
    try:
        cluster = _local_cluster(min(workers or cores(), tasks))
    except Exception as e:  # the nanny's error says only that a process failed
        raise RuntimeError(
            "the LocalCluster's worker processes did not start. A script that runs a range on "
            "dask must do it under `if __name__ == \"__main__\":`, since each worker process "
            "imports the script; workers=0 runs without dask") from e
    return Client(cluster), cluster


def _on_dask(cuts: Sequence[Cut], options: tuple, workers: Optional[int],
             scheduler: Optional[str], finished: Callable[[int, str], None]) -> None:
    from distributed import as_completed

    client, cluster = _client(workers, scheduler, len(cuts))
    futures = {}
    try:
        for n, (a, b) in enumerate(cuts):
            futures[client.submit(search_cut, a, b, options, pure=False)] = n
        for future in as_completed(futures):
            finished(futures[future], future.result())
    finally:
        # On Ctrl-C or a task's error: nothing is left running (closing the LocalCluster stops
        # its processes, and a slab being searched with them).
        client.cancel(list(futures))
        client.close()
        if cluster is not None:
            cluster.close()


def resume_point(path: str, head: dict, cuts: Sequence[Cut]) -> Tuple[List[str], int, float]:
    """The parts of a range file to resume from, how many of ``cuts`` it finished, and the
    seconds it took. It must be a file of this range (``head``: nu, requested_nu_max, k, ko,
    symmetry, frame) that ends where a cut ends."""
    d = _core.read_range_parts(str(path))
    for name in ("nu", "requested_nu_max", "k", "ko"):
        if Fraction(d[name]) != Fraction(head[name]):
            raise ValueError(f"cannot resume from {path}: its {name} is {d[name]}, this run's is "
                             f"{head[name]}")
    for name in ("symmetry", "frame"):
        if d[name] != head[name]:
            raise ValueError(f"cannot resume from {path}: its {name} is {d[name]}, this run's "
                             f"is {head[name]}")
    reached = Fraction(d["nu_max"])
    ends = [Fraction(b) for _, b in cuts]
    if reached not in ends:
        raise ValueError(f"cannot resume from {path}: it ends at nu = {reached}, which is not "
                         "the end of one of this range's slabs")
    return [d["slabs"]], ends.index(reached) + 1, float(d["seconds"])
