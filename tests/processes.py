"""Helpers for the signal tests: a `drake-cpg train --workers 2` run signalled once its workers
exist, and which of its processes outlive it (Linux's /proc)."""

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

from drake_cpg.apps.cluster import alive, descendants

ROOT = Path(__file__).resolve().parents[1]


def command(pid: int) -> str:
    try:
        with open(f"/proc/{pid}/cmdline") as f:
            return f.read().replace("\0", " ")
    except OSError:
        return ""


def signal_a_training(out: Path, executor: str, signum: int) -> tuple[int, str, list[str]]:
    """(exit code, stderr, the command lines of the run's processes still alive 5 s after the
    signal) of `train --workers 2 --executor EXECUTOR` signalled once its two workers run:
    SIGTERM to the process alone (`kill -TERM PID`), SIGINT to its process group (Ctrl-C)."""
    args = [sys.executable, "-m", "drake_cpg.cli", "train", "--workers", "2", "--executor",
            executor, "--iterations", "3", "--rollouts-per-iteration", "4", "--episode-s", "3",
            "--curvatures", "0", "--out", str(out)]
    with open(out.parent / "stderr.txt", "w+") as stderr:
        run = subprocess.Popen(args, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=stderr,
                               start_new_session=True)
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and run.poll() is None:
            workers = [p for p in descendants(run.pid)
                       if executor == "local" or "ray::_Actor" in command(p)]
            if len(workers) >= 2:
                break
            time.sleep(0.2)
        time.sleep(3.0)  # building their diagrams, or walking
        processes = descendants(run.pid) | {run.pid}
        assert run.poll() is None and len(processes) >= 3, "the run did not start its workers"
        if signum == signal.SIGINT:
            os.killpg(run.pid, signum)
        else:
            os.kill(run.pid, signum)
        start = time.monotonic()
        run.wait(timeout=60)
        while any(alive(p) for p in processes) and time.monotonic() - start < 5.0:
            time.sleep(0.1)
        survivors = [p for p in processes if alive(p)]
        names = [command(p) for p in survivors]
        for p in survivors:  # not to leave them to the next test
            os.kill(p, signal.SIGKILL)
        stderr.seek(0)
        return run.returncode, stderr.read(), names
