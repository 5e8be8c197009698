"""The studies on Dask: a local cluster (one single-threaded worker process per core) or an
existing scheduler; on every worker one FMU instance, created by a worker plugin that
carries the FMU's bytes (so workers on other machines need no copy of the repository's
`target/`), its registration retried when a worker is lost meanwhile; cases in fixed
chunks, results returned in the order of the cases whatever the number of workers, with a
progress bar. Each finished chunk is written to a checkpoint folder as it finishes, so a
study stopped by a lost scheduler or by a cluster left without workers loses no finished
work: the same command run again takes those chunks from the folder and computes the rest."""

import hashlib
import json
import logging
import os
import sys
import time
from concurrent.futures import CancelledError
from pathlib import Path

from distributed import Client, LocalCluster, get_worker, wait
from distributed.diagnostics.plugin import WorkerPlugin
from tqdm import tqdm

from .model import Model

#: Seconds to wait for the scheduler of an external cluster to answer.
CONNECT_TIMEOUT_S = 60
#: Default seconds without any worker before the study says so on stderr (and again
#: after each as many).
NO_WORKER_WARNING_S = 120.0
#: Default seconds without any worker after which the study stops.
NO_WORKER_LIMIT_S = 600.0
#: Attempts at registering the FMU plugin; a worker lost while it registers fails one.
PLUGIN_ATTEMPTS = 3
#: Seconds between looks at the cluster while chunks run.
POLL_S = 0.5


class ClusterError(RuntimeError):
    """The cluster cannot finish the study (scheduler lost or unreachable, no worker for
    too long); the message says so and what was kept."""


class FmuPlugin(WorkerPlugin):
    """Gives each worker one `Model` of the FMU; named after the FMU's SHA-256, so
    clusters shared between studies keep one instance per FMU build."""

    def __init__(self, fmu_bytes):
        self.fmu_bytes = fmu_bytes
        self.sha256 = hashlib.sha256(fmu_bytes).hexdigest()
        self.name = "dtd-fmu-" + self.sha256[:16]
        self.model = None

    def setup(self, worker):
        self.model = Model(fmu_bytes=self.fmu_bytes)

    def teardown(self, worker):
        if self.model is not None:
            self.model.close()


def _run_chunk(plugin_name, evaluate, chunk):
    """On a worker: `evaluate(model, case)` for each case of the chunk, in order (the
    plugin set up here if its setup failed when it registered: its error is then the
    task's)."""
    worker = get_worker()
    plugin = worker.plugins[plugin_name]
    if plugin.model is None:
        plugin.setup(worker)
    return [evaluate(plugin.model, case) for case in chunk]


class Checkpoint:
    """Finished chunks in a folder, one JSON file each, named by the SHA-256 of what made
    it (the evaluating function, the FMU's SHA-256 and the chunk's cases): written when the
    chunk finishes (to a temporary name, then renamed, so a file is whole or absent), found
    again by a rerun of the same study. JSON keeps every float exactly (shortest repr)."""

    def __init__(self, folder):
        self.folder = Path(folder)

    def key(self, evaluate, fmu_sha256, chunk):
        """The file name of `chunk` evaluated by `evaluate` on the FMU `fmu_sha256`."""
        made = {"evaluate": f"{evaluate.__module__}.{evaluate.__qualname__}", "fmu": fmu_sha256, "cases": chunk}
        text = json.dumps(made, sort_keys=True, default=repr)
        return hashlib.sha256(text.encode()).hexdigest() + ".json"

    def load(self, key):
        """The chunk's results, or None if it has not finished."""
        try:
            return json.loads((self.folder / key).read_text())
        except (OSError, ValueError):
            return None

    def save(self, key, results):
        """Writes a finished chunk's results."""
        self.folder.mkdir(parents=True, exist_ok=True)
        part = self.folder / (key + ".part")
        part.write_text(json.dumps(results))
        os.replace(part, self.folder / key)

    def count(self):
        """Finished chunks in the folder."""
        return len(list(self.folder.glob("*.json"))) if self.folder.is_dir() else 0

    def remove(self):
        """Removes the folder (the study has written its results)."""
        if self.folder.is_dir():
            for path in self.folder.iterdir():
                path.unlink()
            self.folder.rmdir()


class Cluster:
    """A Dask client with the FMU plugin registered; a context manager. `checkpoint`: the
    folder finished chunks go to (None: kept in memory only); `no_worker_warning` and
    `no_worker_limit` [s]: how long without any worker before saying so on stderr and
    before stopping."""

    def __init__(self, fmu_path, scheduler=None, workers=None, checkpoint=None,
                 no_worker_warning=NO_WORKER_WARNING_S, no_worker_limit=NO_WORKER_LIMIT_S):  # fmt: skip
        self.local = None
        self.address = scheduler or "the local cluster"
        self.checkpoint = Checkpoint(checkpoint) if checkpoint is not None else None
        self.no_worker_warning, self.no_worker_limit = no_worker_warning, no_worker_limit
        self.no_worker_since, self.warned = None, 0
        self.resumed = 0
        if scheduler:
            try:
                self.client = Client(scheduler, timeout=CONNECT_TIMEOUT_S)
            except (OSError, TimeoutError) as e:
                raise ClusterError(f"cannot reach the Dask scheduler at {scheduler}: {e}") from None
        else:
            self.local = LocalCluster(
                n_workers=workers or os.cpu_count() or 1,
                threads_per_worker=1,
                processes=True,
                dashboard_address=None,
                silence_logs=logging.CRITICAL,  # a failed case is reported once, by the command
            )
            self.client = Client(self.local)
        while self.workers("while the study started") == 0:
            self._watch("while the study started")
            time.sleep(POLL_S)
        self.plugin = FmuPlugin(Path(fmu_path).read_bytes())
        self._register()

    def _register(self):
        """Registers the FMU plugin, again if a worker is lost while it registers."""
        for attempt in range(1, PLUGIN_ATTEMPTS + 1):
            try:
                self.client.register_plugin(self.plugin)
                return
            except OSError as e:  # distributed's CommClosedError: a worker or the scheduler went away
                if self.client.status != "running":
                    raise self._lost("while the FMU plugin registered") from None
                if attempt == PLUGIN_ATTEMPTS:
                    raise ClusterError(f"the FMU plugin did not register on the Dask workers in {attempt} attempts: {e}") from None
                say(f"a Dask worker was lost while the FMU plugin registered; registering again ({attempt} of {PLUGIN_ATTEMPTS - 1})")
                time.sleep(POLL_S)
                while self.workers("while the FMU plugin registered") == 0:  # a nanny restarts its worker
                    self._watch("while the FMU plugin registered")
                    time.sleep(POLL_S)

    def _kept(self):
        """What the checkpoint holds, for a message: "" or "; N finished chunks kept in DIR"."""
        count = self.checkpoint.count() if self.checkpoint is not None else 0
        return f"; {count} finished chunks kept in {self.checkpoint.folder}" if count else ""

    def _lost(self, when):
        """ClusterError: the scheduler is gone, with what was kept."""
        kept = self._kept()
        return ClusterError(f"lost the Dask scheduler at {self.address} {when}{kept}"
                            + (": run the same command again to resume" if kept else ""))  # fmt: skip

    def workers(self, when="during the study"):
        """Number of workers connected now (ClusterError if the scheduler is gone)."""
        try:
            if self.client.status == "running":
                return len(self.client.scheduler_info(n_workers=-1)["workers"])
        except (OSError, TimeoutError, KeyError):  # KeyError: distributed's answer once it gave up reconnecting
            pass
        raise self._lost(when)

    def _watch(self, when="during the study"):
        """Looks at the cluster: says so on stderr after `no_worker_warning` s without any
        worker (and after each as many), stops after `no_worker_limit` s."""
        if self.workers(when) > 0:
            self.no_worker_since, self.warned = None, 0
            return
        now = time.monotonic()
        if self.no_worker_since is None:
            self.no_worker_since = now
        idle, kept = now - self.no_worker_since, self._kept()
        if idle >= self.no_worker_limit:
            raise ClusterError(f"no Dask worker at {self.address} for {self.no_worker_limit:g} s: stopped{kept}"
                               + (": start workers and run the same command again to resume" if kept else ""))  # fmt: skip
        if idle >= (self.warned + 1) * self.no_worker_warning:
            self.warned += 1
            waited = self.warned * self.no_worker_warning
            say(f"no Dask worker at {self.address} for {waited:g} s; waiting (stopping after {self.no_worker_limit:g} s){kept}")

    def map(self, evaluate, cases, chunk=1, label="cases"):
        """[evaluate(model, case) for case in cases], run on the workers in chunks of
        `chunk` cases (a task each), with a progress bar on stderr; chunks found in the
        checkpoint folder are taken from it, each new one written to it as it finishes."""
        chunks = [cases[i : i + chunk] for i in range(0, len(cases), chunk)]
        results = [None] * len(chunks)
        keys = [None] * len(chunks)
        if self.checkpoint is not None:
            for i, c in enumerate(chunks):
                keys[i] = self.checkpoint.key(evaluate, self.plugin.sha256, c)
                results[i] = self.checkpoint.load(keys[i])
        todo = [i for i, r in enumerate(results) if r is None]
        self.resumed += len(chunks) - len(todo)
        futures = {self.client.submit(_run_chunk, self.plugin.name, evaluate, chunks[i], pure=False): i for i in todo}
        done_cases = len(cases) - sum(len(chunks[i]) for i in todo)
        with tqdm(total=len(cases), initial=done_cases, desc=label, unit="case", leave=False) as bar:
            pending = set(futures)
            while pending:
                try:
                    wait(list(pending), timeout=POLL_S, return_when="FIRST_COMPLETED")
                except (TimeoutError, CancelledError):  # cancelled: seen below
                    pass
                for future in [f for f in pending if f.done()]:
                    pending.discard(future)
                    i = futures[future]
                    try:
                        results[i] = future.result()  # a case's own error is raised here
                    except CancelledError:  # the client cancels every future when it loses the scheduler
                        raise self._lost("during the study") from None
                    if self.checkpoint is not None:
                        self.checkpoint.save(keys[i], results[i])
                    bar.update(len(chunks[i]))
                if pending:
                    self._watch()
        return [r for chunk_results in results for r in chunk_results]

    def close(self):
        """Closes the client and, if it started one, the local cluster."""
        self.client.close(timeout=5)
        if self.local is not None:
            self.local.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()


def say(message):
    """One line on stderr, as the command's messages are."""
    print(f"dtd-studies: {message}", file=sys.stderr, flush=True)
