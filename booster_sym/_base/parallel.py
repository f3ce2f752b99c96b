"""Chunks of a batch as tasks: in this process, or on a Dask cluster when asked.

:func:`map_chunks` runs ``fn(task, chunk, size)`` for every chunk and returns
the results in chunk order. Without ``workers`` or ``scheduler`` it is a
plain loop in this process (Dask is not imported). With ``workers=K`` it
starts a local cluster of ``K`` single-threaded worker processes
(``dask.distributed.LocalCluster``) for the call and closes it after; with
``scheduler=ADDRESS`` it connects to a running cluster (started by the user:
``dask scheduler`` / ``dask worker ADDRESS`` on the machines, dask-jobqueue on
a batch system, dask-kubernetes on Kubernetes). The task object is sent to
the workers once (``Client.scatter``); each chunk is one task. Results do not
depend on where a chunk ran: every chunk draws from its own seed.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any

__all__ = ["map_chunks"]


def map_chunks(fn: Callable[[Any, int, int], Any], task: Any,
               chunks: Sequence[tuple[int, int]], workers: int | None = None,
               scheduler: str | None = None, progress: bool = False,
               label: str = "chunks") -> list[Any]:
    """``[fn(task, j, size) for (j, size) in chunks]``, here or on Dask.

    Parameters
    ----------
    fn : callable
        A module-level function (it is pickled by reference).
    task : object
        Picklable; sent once to every worker.
    chunks : sequence of (int, int)
        ``(index, size)`` of every chunk.
    workers : int, optional
        Start a local Dask cluster with this many worker processes.
    scheduler : str, optional
        Address of a running Dask scheduler (``tcp://host:8786``).
    progress : bool
        A progress bar on stderr (one step per chunk).
    label : str
        The bar's label.

    Returns
    -------
    list
        The results, in the order of ``chunks``.

    Raises
    ------
    ValueError
        Both ``workers`` and ``scheduler``, or ``workers < 1``.
    ImportError
        Dask asked for but not installed (``pip install "dask[distributed]"``).
    """
    from booster_sym._base.progress import NullProgress
    from booster_sym._base.progress import progress as bar_of

    if workers is not None and scheduler is not None:
        raise ValueError("give --workers or --scheduler, not both")
    if workers is not None and workers < 1:
        raise ValueError(f"workers must be >= 1, got {workers}")
    bar = bar_of(len(chunks), label) if progress else NullProgress()
    if workers is None and scheduler is None:
        out = []
        with bar:
            for j, size in chunks:
                out.append(fn(task, j, size))
                bar.update()
        return out
    try:
        from dask.distributed import Client, LocalCluster, as_completed
    except ImportError as exc:  # pragma: no cover - depends on the install
        raise ImportError("Dask is not installed: pip install 'dask[distributed]' "
                          f"({exc})") from None
    cluster = None
    if workers is not None:
        cluster = LocalCluster(n_workers=int(workers), threads_per_worker=1,
                               processes=True, dashboard_address=None)
    client = Client(cluster if cluster is not None else scheduler)
    try:
        remote = client.scatter(task, broadcast=True)
        futures = [client.submit(fn, remote, j, size, pure=False)
                   for j, size in chunks]
        with bar:
            for _ in as_completed(futures):
                bar.update()
        return client.gather(futures)
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
