"""A single-node SLURM cluster on this machine, for the SLURM test (test_slurm.py).

munged, slurmctld and slurmd (Debian's munge and slurm-wlm) run on 127.0.0.1 with everything in
one folder: the munge key, socket and log, a slurm.conf written here, slurmctld's state, slurmd's
spool, the pid and log files.  The ports are free ones of this machine, so clusters of tests
running side by side do not meet.  The node has 2 CPUs and half this machine's memory.

There is no accounting database (``AccountingStorageType=accounting_storage/none``): ``sacct``
answers "Slurm accounting storage is disabled", so job states come from slurmctld through
``squeue``/``scontrol``.  slurmctld keeps a finished job for ``MinJobAge`` (1 h here), long
enough for ``squeue --states=all`` to list every job of a test run afterwards.

slurmd starts jobs as their user and has to run as root; munged is started with ``--force``
because pytest's temporary folders are not world-searchable (its socket is only used by root).

The client commands find this cluster through ``SLURM_CONF`` (in :attr:`SlurmCluster.env`).  In a
job, the executor's jobstep plugin (snakemake-executor-plugin-slurm-jobstep) starts the rule with
``srun`` after dropping every ``SLURM_*`` variable but the job's identity, ``SLURM_CONF`` too, so
that srun would look for /etc/slurm/slurm.conf; ``bin/srun``, first on the jobs' PATH, sets
``SLURM_CONF`` again and runs the real srun.
"""
from __future__ import annotations

import os
import shlex
import shutil
import signal
import socket
import subprocess
import time
from pathlib import Path

DAEMONS = ("munged", "slurmctld", "slurmd")
COMMANDS = ("mungekey", "sbatch", "srun", "squeue", "scontrol", "scancel")
MIN_JOB_AGE_S = 3600
START_TIMEOUT_S = 30


class ClusterUnavailable(RuntimeError):
    """The cluster cannot run here (a program missing, not root, a daemon that did not start)."""


def find_program(name: str) -> str | None:
    """``name`` on PATH or in the sbin folders, where Debian puts the daemons."""
    return shutil.which(name) or shutil.which(name, path="/usr/sbin:/sbin:/usr/local/sbin")


def missing_programs() -> list[str]:
    return [p for p in DAEMONS + COMMANDS if find_program(p) is None]


def free_ports(n: int) -> list[int]:
    """``n`` distinct TCP ports that are free on this machine now."""
    socks = [socket.socket(socket.AF_INET, socket.SOCK_STREAM) for _ in range(n)]
    try:
        for s in socks:
            s.bind(("", 0))
        return [s.getsockname()[1] for s in socks]
    finally:
        for s in socks:
            s.close()


def memory_mb() -> int:
    """This machine's memory [MB] (MemTotal of /proc/meminfo)."""
    for line in Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemTotal:"):
            return int(line.split()[1]) // 1024
    raise ClusterUnavailable("no MemTotal in /proc/meminfo")


class SlurmCluster:
    """The daemons of one cluster in ``root``; :meth:`start`, then :meth:`stop` (always)."""

    def __init__(self, root: Path, cpus: int = 2, real_memory_mb: int | None = None):
        self.root = Path(root)
        self.cpus = cpus
        self.real_memory_mb = real_memory_mb if real_memory_mb is not None else memory_mb() // 2
        self.node = socket.gethostname().split(".")[0]
        self.partition = "test"
        self.conf = self.root / "slurm.conf"
        self.munge_socket = self.root / "munge" / "munge.socket"
        self.bin = self.root / "bin"
        self.env = {k: v for k, v in os.environ.items() if not k.startswith("SLURM_")}
        self.env["SLURM_CONF"] = str(self.conf)
        self.env["PATH"] = os.pathsep.join(filter(None, [str(self.bin), os.environ.get("PATH")]))
        self._pid_files = {d: self.root / f"{d}.pid" for d in DAEMONS}

    # -- start and stop ---------------------------------------------------------------------
    def start(self) -> None:
        """Starts munged, slurmctld and slurmd, and waits until the node takes jobs; raises
        ClusterUnavailable (with the daemons' log ends) when that cannot happen here."""
        missing = missing_programs()
        if missing:
            raise ClusterUnavailable(f"{', '.join(missing)} not found (Debian: apt-get install slurm-wlm munge)")
        if os.geteuid() != 0:
            raise ClusterUnavailable("slurmd runs jobs as their user and must be started as root")
        for d in ("munge", "state", "spool", "log"):
            (self.root / d).mkdir(parents=True, exist_ok=True)
        (self.root / "munge").chmod(0o700)
        key = self.root / "munge" / "munge.key"
        self._run([find_program("mungekey"), "--create", f"--keyfile={key}"])
        key.chmod(0o400)
        self._run([find_program("munged"), "--force", f"--socket={self.munge_socket}", f"--key-file={key}",
                   f"--pid-file={self._pid_files['munged']}", f"--log-file={self.root / 'log' / 'munged.log'}",
                   f"--seed-file={self.root / 'munge' / 'munged.seed'}"])
        self.conf.write_text(self.slurm_conf(*free_ports(2)))
        self.bin.mkdir(exist_ok=True)
        srun = self.bin / "srun"
        srun.write_text(f'#!/bin/sh\n# srun of this cluster (slurm_cluster.py)\n'
                        f'SLURM_CONF={shlex.quote(str(self.conf))} exec {shlex.quote(find_program("srun"))} "$@"\n')
        srun.chmod(0o755)
        self._run([find_program("slurmctld")])
        self._run([find_program("slurmd"), "-N", self.node])
        deadline = time.monotonic() + START_TIMEOUT_S
        while time.monotonic() < deadline:
            if self.node_state() == "IDLE":
                return
            time.sleep(0.5)
        raise ClusterUnavailable(f"node {self.node} not idle after {START_TIMEOUT_S} s (state "
                                 f"{self.node_state()!r})\n{self.log_tails()}")

    def slurm_conf(self, slurmctld_port: int, slurmd_port: int) -> str:
        r = self.root
        return f"""\
# single-node test cluster (tests/workflow/slurm_cluster.py)
ClusterName=scoursphtest
SlurmctldHost={self.node}(127.0.0.1)
SlurmctldPort={slurmctld_port}
SlurmdPort={slurmd_port}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={self.munge_socket}
SlurmUser=root
SlurmdUser=root
StateSaveLocation={r / 'state'}
SlurmdSpoolDir={r / 'spool'}
SlurmctldPidFile={self._pid_files['slurmctld']}
SlurmdPidFile={self._pid_files['slurmd']}
SlurmctldLogFile={r / 'log' / 'slurmctld.log'}
SlurmdLogFile={r / 'log' / 'slurmd.log'}
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MinJobAge={MIN_JOB_AGE_S}
NodeName={self.node} NodeAddr=127.0.0.1 CPUs={self.cpus} RealMemory={self.real_memory_mb} State=UNKNOWN
PartitionName={self.partition} Nodes={self.node} Default=YES MaxTime=INFINITE State=UP
"""

    def stop(self) -> None:
        """Cancels this cluster's jobs, then ends slurmd, slurmctld and munged (each by the pid
        it wrote), waiting for each to exit; safe to call when start() failed half-way."""
        if self._alive("slurmctld"):
            ids = [j["id"] for j in self.jobs() if j["state"] in ("PENDING", "RUNNING", "CONFIGURING", "COMPLETING")]
            if ids:
                subprocess.run([find_program("scancel"), *ids], env=self.env, capture_output=True, timeout=30)
                deadline = time.monotonic() + 20
                while time.monotonic() < deadline and any(
                        j["state"] in ("RUNNING", "COMPLETING") for j in self.jobs()):
                    time.sleep(0.5)
        for d in ("slurmd", "slurmctld", "munged"):
            self._terminate(d)

    # -- queries ------------------------------------------------------------------------------
    def node_state(self) -> str:
        r = subprocess.run([find_program("scontrol"), "show", "node", self.node, "-o"], env=self.env,
                           capture_output=True, text=True, timeout=30)
        for word in r.stdout.split():
            if word.startswith("State="):
                return word[len("State="):]
        return ""

    def jobs(self) -> list[dict]:
        """Every job slurmctld still holds: id, name, comment, state, partition, time limit
        [min], CPUs, memory (as squeue writes it, e.g. 4000M)."""
        fmt = "%i|%j|%k|%T|%P|%l|%C|%m"
        r = subprocess.run([find_program("squeue"), "--states=all", "--noheader", f"--format={fmt}"],
                           env=self.env, capture_output=True, text=True, timeout=30)
        if r.returncode != 0:
            return []
        keys = ("id", "name", "comment", "state", "partition", "time_limit", "cpus", "memory")
        jobs = [dict(zip(keys, line.split("|"))) for line in r.stdout.splitlines() if line.strip()]
        for j in jobs:
            j["time_limit"] = minutes(j["time_limit"])
        return jobs

    def log_tails(self, lines: int = 15) -> str:
        out = []
        for f in sorted((self.root / "log").glob("*.log")):
            out.append(f"--- {f.name}\n" + "\n".join(f.read_text(errors="replace").splitlines()[-lines:]))
        return "\n".join(out)

    # -- helpers ------------------------------------------------------------------------------
    def _run(self, cmd: list[str]) -> None:
        r = subprocess.run(cmd, env=self.env, capture_output=True, text=True, timeout=60, stdin=subprocess.DEVNULL)
        if r.returncode != 0:
            raise ClusterUnavailable(f"{' '.join(cmd)} exited {r.returncode}: {r.stderr.strip()}\n{self.log_tails()}")

    def _pid(self, daemon: str) -> int | None:
        try:
            return int(self._pid_files[daemon].read_text().split()[0])
        except (OSError, ValueError, IndexError):
            return None

    def _alive(self, daemon: str) -> bool:
        pid = self._pid(daemon)
        return pid is not None and _pid_alive(pid)

    def _terminate(self, daemon: str, timeout: float = 15) -> None:
        pid = self._pid(daemon)
        if pid is None or not _pid_alive(pid):
            return
        os.kill(pid, signal.SIGTERM)
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline and _pid_alive(pid):
            time.sleep(0.2)
        if _pid_alive(pid):
            os.kill(pid, signal.SIGKILL)


def minutes(limit: str) -> float | None:
    """A SLURM time limit ([D-]H:MM:SS or M:SS) in minutes; None for UNLIMITED."""
    days, _, hms = limit.rpartition("-")
    parts = [int(x) for x in hms.split(":")] if hms[:1].isdigit() else None
    if parts is None:
        return None
    h, m, sec = ([0] * (3 - len(parts)) + parts)[-3:]
    return (int(days or 0) * 24 + h) * 60 + m + sec / 60


def _pid_alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    return True
