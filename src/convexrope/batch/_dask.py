"""What needs Dask distributed: the warm-up plugin, the local cluster, the
client of a run.  Imported only when a run uses a cluster.

Dask's nannies start worker processes with the ``spawn`` method by default
(``distributed.worker.multiprocessing-method``), so no thread pool of the
client is inherited by a worker.
"""

from __future__ import annotations

import contextlib
import os
import warnings

from ..errors import require

distributed = require("distributed", "batch", "running a batch on Dask", package="dask")

__all__ = ["WarmUp", "open_client", "worker_count"]


class WarmUp(distributed.WorkerPlugin):
    """Compile (or load from numba's cache) the analysis kernels once per
    worker process, when it starts, before it takes tasks."""

    name = "convexrope-warm-up"

    def setup(self, worker):
        from ._work import warm_up

        worker.convexrope_warm_up_seconds = warm_up()


def worker_count() -> int:
    """The cores this process may run on (the size of the default local cluster)."""
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # pragma: no cover - not on Linux
        return max(1, os.cpu_count() or 1)


@contextlib.contextmanager
def open_client(scheduler: str | None, workers: int | None):
    """A client: of the scheduler at ``scheduler``, or of a new local cluster
    of ``workers`` single-threaded worker processes (default: one per core);
    the cluster is closed on exit.  The warm-up plugin is registered."""
    if scheduler:
        client = distributed.Client(scheduler)
        cluster = None
    else:
        with warnings.catch_warnings():  # another cluster on this machine has port 8787
            warnings.filterwarnings("ignore", message="Port .* is already in use")
            cluster = distributed.LocalCluster(
                n_workers=workers or worker_count(), threads_per_worker=1, processes=True,
                dashboard_address=None, silence_logs=40)
        client = distributed.Client(cluster)
    try:
        register(client)
        yield client
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def register(client) -> None:
    """Register :class:`WarmUp` on ``client``'s workers (idempotent)."""
    client.register_plugin(WarmUp(), name=WarmUp.name)


def nthreads(client) -> int:
    """Worker threads of the cluster (at least 1)."""
    return max(1, sum(client.nthreads().values()))
