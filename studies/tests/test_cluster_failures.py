"""The studies on a Dask cluster that fails as a user's does, with a real scheduler and real
workers as separate processes on loopback, the command run as a user runs it: no worker at
all, a worker lost while the FMU plugin registers, and the scheduler killed mid-study. Each
ends in a one-line message (no trace), and no finished chunk is lost: the same command run
again resumes and writes the files an uninterrupted run writes, byte for byte."""

import json
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path

from dtd.studies import broomstick, cli, envelope, loads
from dtd.studies.cluster import Checkpoint

DASK = Path(sys.executable).with_name("dask")
BROOMSTICK = ["--depths", "1500:2700:600", "--mu", "0.15,0.3"]
FAILING_FAST = ["--worker-wait", "1", "--worker-timeout", "4"]


class Processes:
    """Dask processes started by a test, each in its own process group (a worker's nanny
    and its worker are killed together), all stopped at the end."""

    def __init__(self, folder, repo):
        self.folder, self.started = folder, []
        self.env = dict(os.environ, PYTHONPATH=str(repo / "python"))

    def _start(self, *args):
        process = subprocess.Popen([str(DASK), *args, "--no-dashboard"], env=self.env, start_new_session=True,
                                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)  # fmt: skip
        self.started.append(process)
        return process

    def scheduler(self):
        """A scheduler on loopback: (process, address)."""
        file = self.folder / f"scheduler{len(self.started)}.json"
        process = self._start("scheduler", "--host", "127.0.0.1", "--port", "0", "--scheduler-file", str(file))
        deadline = time.monotonic() + 60
        while not file.exists() and time.monotonic() < deadline:
            time.sleep(0.1)
        return process, json.loads(file.read_text())["address"]

    def workers(self, address, n=1, *extra):
        """`n` single-threaded worker processes (each with its nanny) on `address`."""
        return self._start("worker", address, "--nworkers", str(n), "--nthreads", "1", "--host", "127.0.0.1", *extra)

    @staticmethod
    def kill(process):
        """SIGKILL to the process's group: nothing of it is left to shut down cleanly."""
        os.killpg(process.pid, signal.SIGKILL)
        process.wait(timeout=30)

    def stop(self):
        for process in reversed(self.started):
            if process.poll() is None:
                self.kill(process)


def command(args, **kwargs):
    """`dtd-studies ARGS` as a user runs it (`python -m dtd.studies`), in its own process."""
    return subprocess.Popen([sys.executable, "-m", "dtd.studies", *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kwargs)  # fmt: skip


def finished(process, timeout=300):
    out, err = process.communicate(timeout=timeout)
    return process.returncode, out, err


def one_line(err):
    """The command's last stderr line, after checking it wrote no trace."""
    assert "Traceback" not in err, err
    return err.strip().splitlines()[-1]


def test_no_worker_at_all_is_said_on_stderr_and_the_study_stops(tmp_path, repo, scenario_path, fmu_path):
    # Before: the command waited for a worker silently (60 s, then a raw TimeoutError).
    processes = Processes(tmp_path, repo)
    try:
        _, address = processes.scheduler()
        started = time.monotonic()
        code, _, err = finished(command(["broomstick", str(scenario_path), *BROOMSTICK, "--fmu", str(fmu_path),
                                         "--out", str(tmp_path / "out"), "--scheduler", address, *FAILING_FAST]))  # fmt: skip
        elapsed = time.monotonic() - started
    finally:
        processes.stop()
    assert code == 1
    assert f"dtd-studies: no Dask worker at {address} for 1 s; waiting (stopping after 4 s)" in err, err
    assert one_line(err).startswith(f"dtd-studies: no Dask worker at {address} for 4 s: stopped"), err
    assert elapsed < 60


PRELOAD = '''"""Kills this Dask worker the first time the FMU plugin sets up on the machine: a worker
lost while the plugin registers."""
import os
from pathlib import Path

from dtd.studies import cluster

MARKER = Path({marker!r})
setup = getattr(cluster.FmuPlugin, "undying_setup", cluster.FmuPlugin.setup)  # dask may run a preload twice
cluster.FmuPlugin.undying_setup = setup


def dying_setup(self, worker):
    if not MARKER.exists():
        MARKER.write_text("died")
        os._exit(1)
    setup(self, worker)


cluster.FmuPlugin.setup = dying_setup
'''


def test_a_worker_lost_while_the_plugin_registers_is_retried(tmp_path, repo, scenario_path, fmu_path, cluster, model,
                                                             scenario):  # fmt: skip
    # Before: distributed's CommClosedError as a trace, exit 1, nothing written.
    preload = tmp_path / "die_once.py"
    marker = tmp_path / "died"
    preload.write_text(PRELOAD.format(marker=str(marker)))
    processes = Processes(tmp_path, repo)
    try:
        _, address = processes.scheduler()
        processes.workers(address, 1, "--preload", str(preload))
        code, _, err = finished(command(["broomstick", str(scenario_path), *BROOMSTICK, "--fmu", str(fmu_path),
                                         "--out", str(tmp_path / "out"), "--scheduler", address]))  # fmt: skip
    finally:
        processes.stop()
    assert code == 0, err
    assert marker.exists(), "the worker died in the plugin's setup"
    assert "dtd-studies: a Dask worker was lost while the FMU plugin registered; registering again (1 of 2)" in err, err
    depths, mus = cli.depth_grid(BROOMSTICK[1]), cli.factor_list(BROOMSTICK[3])
    broomstick.run(cluster, model, scenario, depths, mus, tmp_path / "reference")
    assert (tmp_path / "out" / "broomstick.csv").read_bytes() == (tmp_path / "reference" / "broomstick.csv").read_bytes()
    assert not (tmp_path / "out" / cli.CHECKPOINT).exists(), "the finished study leaves no checkpoint"


def test_scheduler_killed_mid_study_then_the_same_command_resumes(tmp_path, repo, scenario_path, fmu_path, cluster,
                                                                  model, scenario):  # fmt: skip
    # Before: the study waited silently once its last worker was gone; the lost scheduler
    # was a trace, exit 1, nothing written, every finished case lost. Four bisections (two
    # depths, out and in) on one worker, so they finish one after the other: as soon as the
    # first is written the worker is killed, and once the command has said it has no
    # worker, the scheduler.
    pick_up = model.initial_hook_load(loads.static_case(model, scenario, 2700.0, "pick_up", {"mu_dynamic": 0.2}))
    search = envelope.Search(capacity=pick_up + 15e3, acceleration=scenario.acceleration(), speed_max=1.0,
                             tolerance=0.1, cruise=1.0, settle=1.0)  # fmt: skip
    study = ["trip-envelope", str(scenario_path), "--depths", "2100:2700:600", "--capacity", repr(search.capacity),
             "--speed-max", "1", "--tolerance", "0.1", "--cruise", "1", "--settle", "1", "--fmu", str(fmu_path)]  # fmt: skip
    out = tmp_path / "out"
    chunks = Checkpoint(out / cli.CHECKPOINT)
    processes = Processes(tmp_path, repo)
    try:
        scheduler, address = processes.scheduler()
        workers = processes.workers(address, 1)
        interrupted = command([*study, "--out", str(out), "--scheduler", address, "--worker-wait", "1"])
        said = []
        reader = threading.Thread(target=lambda: said.extend(iter(interrupted.stderr.readline, "")), daemon=True)
        reader.start()
        deadline = time.monotonic() + 240
        while chunks.count() == 0 and interrupted.poll() is None and time.monotonic() < deadline:
            time.sleep(0.02)
        processes.kill(workers)
        waiting = f"dtd-studies: no Dask worker at {address} for 1 s; waiting (stopping after 600 s); "
        while not any(waiting in line for line in said) and interrupted.poll() is None and time.monotonic() < deadline:
            time.sleep(0.1)
        processes.kill(scheduler)
        code = interrupted.wait(timeout=120)
        reader.join(timeout=30)
        err = "".join(said)
        assert code == 1, err
        kept = chunks.count()
        assert 1 <= kept < 4
        assert f"{waiting}{kept} finished chunks kept in {out / cli.CHECKPOINT}\n" in err, err
        assert one_line(err) == (
            f"dtd-studies: lost the Dask scheduler at {address} during the study; {kept} finished chunks kept in "
            f"{out / cli.CHECKPOINT}: run the same command again to resume"
        ), err
        assert not (out / "trip_envelope.csv").exists()

        _, address = processes.scheduler()
        processes.workers(address, 1)
        code, _, err = finished(command([*study, "--out", str(out), "--scheduler", address]))
        assert code == 0, err
        assert f"dtd-studies trip-envelope: resumed {kept} finished chunks from {out / cli.CHECKPOINT}" in err, err
    finally:
        processes.stop()
    # What the command writes in one go (envelope.run is what it runs).
    envelope.run(cluster, model, scenario, cli.depth_grid("2100:2700:600"), search, tmp_path / "uninterrupted")
    for name in ("trip_envelope.csv", "trip_envelope.png"):
        assert (out / name).read_bytes() == (tmp_path / "uninterrupted" / name).read_bytes(), name
    assert not (out / cli.CHECKPOINT).exists()
