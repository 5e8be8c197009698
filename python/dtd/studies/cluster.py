"""The studies on Dask: a local cluster (one single-threaded worker process per core) or an
existing scheduler; on every worker one FMU instance, created by a worker plugin that
carries the FMU's bytes (so workers on other machines need no copy of the repository's
`target/`); cases in fixed chunks, results returned in the order of the cases whatever
the number of workers, with a progress bar."""

import hashlib
import logging
import os
from pathlib import Path

from distributed import Client, LocalCluster, as_completed, get_worker
from distributed.diagnostics.plugin import WorkerPlugin
from tqdm import tqdm

from .model import Model

#: Seconds to wait for the first worker of an external cluster.
WORKER_TIMEOUT_S = 60


class FmuPlugin(WorkerPlugin):
    """Gives each worker one `Model` of the FMU; named after the FMU's SHA-256, so
    clusters shared between studies keep one instance per FMU build."""

    def __init__(self, fmu_bytes):
        self.fmu_bytes = fmu_bytes
        self.name = "dtd-fmu-" + hashlib.sha256(fmu_bytes).hexdigest()[:16]
        self.model = None

    def setup(self, worker):
        self.model = Model(fmu_bytes=self.fmu_bytes)

    def teardown(self, worker):
        if self.model is not None:
            self.model.close()


def _run_chunk(plugin_name, evaluate, chunk):
    """On a worker: `evaluate(model, case)` for each case of the chunk, in order."""
    model = get_worker().plugins[plugin_name].model
    return [evaluate(model, case) for case in chunk]


class Cluster:
    """A Dask client with the FMU plugin registered; a context manager."""

    def __init__(self, fmu_path, scheduler=None, workers=None):
        self.local = None
        if scheduler:
            self.client = Client(scheduler, timeout=WORKER_TIMEOUT_S)
            self.client.wait_for_workers(1, timeout=WORKER_TIMEOUT_S)
        else:
            self.local = LocalCluster(
                n_workers=workers or os.cpu_count() or 1,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                silence_logs=logging.CRITICAL,  # a failed case is reported once, by the command
            )
            self.client = Client(self.local)
        self.plugin = FmuPlugin(Path(fmu_path).read_bytes())
        self.client.register_plugin(self.plugin)

    def workers(self):
        """Number of workers connected now."""
        return len(self.client.scheduler_info(n_workers=-1)["workers"])

    def map(self, evaluate, cases, chunk=1, label="cases"):
        """[evaluate(model, case) for case in cases], run on the workers in chunks of
        `chunk` cases (a task each), with a progress bar on stderr."""
        chunks = [cases[i : i + chunk] for i in range(0, len(cases), chunk)]
        futures = [self.client.submit(_run_chunk, self.plugin.name, evaluate, c, pure=False) for c in chunks]
        position = {f.key: i for i, f in enumerate(futures)}
        results = [None] * len(chunks)
        with tqdm(total=len(cases), desc=label, unit="case", leave=False) as bar:
            for future in as_completed(futures):
                i = position[future.key]
                results[i] = future.result()
                bar.update(len(chunks[i]))
        return [r for chunk_results in results for r in chunk_results]

    def close(self):
        """Closes the client and, if it started one, the local cluster."""
        self.client.close()
        if self.local is not None:
            self.local.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
