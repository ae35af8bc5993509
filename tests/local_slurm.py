"""A throw-away single-node SLURM on this machine, for testing the cluster profile for real.

Debian's packages (``slurmctld slurmd slurm-client munge``), started by hand (no systemd): munge
first, then ``slurmctld`` and ``slurmd`` with every state, spool, log and PID file in one work
directory.  No accounting database, so ``sacct`` cannot report and the profile asks ``squeue``.
``slurm.conf`` has to sit at ``/etc/slurm/slurm.conf``: with ``SLURM_CONF`` alone, ``srun`` inside
a job step did not find it.  Only what was started here is stopped, by the PID it wrote, and a
``slurm.conf`` that was not written here is never overwritten.

Usable from a test (``with LocalSlurm(workdir) as cluster: ...``) or by hand::

    python tests/local_slurm.py up /tmp/slurm     # install if needed, start; prints sinfo
    python tests/local_slurm.py down /tmp/slurm   # stop what `up` started
"""

from __future__ import annotations

import json
import os
import shutil
import socket
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

PACKAGES = ("slurmctld", "slurmd", "slurm-client", "munge")
SLURM_CONF = Path("/etc/slurm/slurm.conf")
MARK = "# written by tests/local_slurm.py"
MUNGE_DIRS = (Path("/run/munge"), Path("/var/log/munge"), Path("/var/lib/munge"))
MUNGE_PID = Path("/run/munge/munged.pid")
PARTITION = "debug"
CTLD_PORT = 6817
STARTED = "started.json"  # in the work directory: the daemons this module started, by PID file


class SlurmUnavailable(RuntimeError):
    """This machine cannot run a local SLURM (the message says why)."""


def unavailable_reason() -> str | None:
    """Why a local SLURM cannot be installed and started here, or None when it can."""
    if sys.platform != "linux":
        return f"a local SLURM needs Linux (this is {sys.platform})"
    if os.geteuid() != 0:
        return "starting slurmctld, slurmd and munged needs root (this is not root)"
    installed = all(shutil.which(tool) for tool in ("slurmctld", "slurmd", "sbatch", "munged"))
    if not installed and not shutil.which("apt-get"):
        return "SLURM is not installed and there is no apt-get to install it"
    if SLURM_CONF.exists() and MARK not in SLURM_CONF.read_text(errors="replace"):
        return f"{SLURM_CONF} exists and was not written by tests/local_slurm.py: not touching it"
    with socket.socket() as probe:
        if probe.connect_ex(("127.0.0.1", CTLD_PORT)) == 0:
            return f"something (a slurmctld?) already listens on port {CTLD_PORT} here"
    return None


def install(timeout_s: float = 600) -> None:
    """apt-get the Debian packages unless the daemons are already installed."""
    if all(shutil.which(tool) for tool in ("slurmctld", "slurmd", "sbatch", "munged")):
        return
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    for command in (["apt-get", "update", "-qq"],
                    ["apt-get", "install", "-y", "-qq", "--no-install-recommends", *PACKAGES]):
        result = subprocess.run(command, capture_output=True, text=True, env=env,
                                timeout=timeout_s)
        if result.returncode != 0:
            raise SlurmUnavailable(f"{' '.join(command)} failed: {result.stderr[-2000:]}")


def memory_mb() -> int:
    """Memory SLURM may hand out on this node: 80 % of MemTotal (MB)."""
    for line in Path("/proc/meminfo").read_text().splitlines():
        if line.startswith("MemTotal:"):
            return int(int(line.split()[1]) / 1024 * 0.8)
    raise SlurmUnavailable("no MemTotal in /proc/meminfo")


def slurm_conf(workdir: Path, node: str, cpus: int, memory: int) -> str:
    """A minimal slurm.conf: one node on 127.0.0.1, one default partition, no accounting."""
    return f"""{MARK} ({workdir}); removed by `python tests/local_slurm.py down`
ClusterName=intruders
SlurmctldHost={node}(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation={workdir}/state
SlurmdSpoolDir={workdir}/spool
SlurmctldPidFile={workdir}/slurmctld.pid
SlurmdPidFile={workdir}/slurmd.pid
SlurmctldLogFile={workdir}/slurmctld.log
SlurmdLogFile={workdir}/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=pmi2
ReturnToService=2
MinJobAge=600
FirstJobId={first_job_id()}
InactiveLimit=0
KillWait=10
SlurmctldTimeout=60
SlurmdTimeout=60
NodeName={node} NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={memory} State=UNKNOWN
PartitionName={PARTITION} Nodes={node} Default=YES MaxTime=INFINITE State=UP
"""


def first_job_id() -> int:
    """A first job id that differs at every start: job ids name MPI jobs' shared-memory segments
    (``/dev/shm/mpich_shm_<hash of jobid.step>``), and a fresh cluster starting again at 1 would
    meet the segments that processes without ``MPI_Finalize`` left behind."""
    return 1000 + int(time.time()) % 60_000_000


def _pid(path: Path) -> int | None:
    try:
        return int(path.read_text().split()[0])
    except (OSError, ValueError, IndexError):
        return None


def _alive(pid: int | None) -> bool:
    if pid is None:
        return False
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _wait_for(predicate, timeout_s: float, what: str) -> None:  # noqa: ANN001
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if predicate():
            return
        time.sleep(0.2)
    raise SlurmUnavailable(f"timed out after {timeout_s:g} s waiting for {what}")


def munge_works() -> bool:
    """True when ``munge -n | unmunge`` succeeds (a munged answers on the default socket)."""
    if not (shutil.which("munge") and shutil.which("unmunge")):
        return False
    cred = subprocess.run(["munge", "-n"], capture_output=True, timeout=10)
    if cred.returncode != 0:
        return False
    check = subprocess.run(["unmunge"], input=cred.stdout, capture_output=True, timeout=10)
    return check.returncode == 0


@dataclass
class LocalSlurm:
    """A single-node SLURM whose files live in ``workdir``; a context manager."""

    workdir: Path
    cpus: int = field(default_factory=lambda: os.cpu_count() or 1)
    memory_mb: int = field(default_factory=memory_mb)
    node: str = field(default_factory=lambda: socket.gethostname().split(".")[0])
    started: dict[str, str] = field(default_factory=dict)  # daemon -> its PID file

    def __post_init__(self) -> None:
        self.workdir = Path(self.workdir).resolve()

    # --- start -------------------------------------------------------------------------------
    def start(self, timeout_s: float = 60) -> LocalSlurm:
        reason = unavailable_reason()
        if reason:
            raise SlurmUnavailable(reason)
        install()
        for sub in ("state", "spool"):
            (self.workdir / sub).mkdir(parents=True, exist_ok=True)
        try:
            self._start_munge(timeout_s)
            SLURM_CONF.parent.mkdir(parents=True, exist_ok=True)
            SLURM_CONF.write_text(slurm_conf(self.workdir, self.node, self.cpus, self.memory_mb))
            self._daemon("slurmctld", ["slurmctld", "-c"], timeout_s)
            self._daemon("slurmd", ["slurmd"], timeout_s)
            _wait_for(self._node_idle, timeout_s, f"node {self.node} to be idle in sinfo")
        except BaseException:
            self.stop()
            raise
        return self

    def _record(self, name: str, pid_file: Path) -> None:
        self.started[name] = str(pid_file)
        (self.workdir / STARTED).write_text(json.dumps(self.started, indent=2) + "\n")

    def _start_munge(self, timeout_s: float) -> None:
        if munge_works():
            return  # somebody's munged is already running: use it, leave it alone
        for directory in MUNGE_DIRS:
            directory.mkdir(parents=True, exist_ok=True)
            shutil.chown(directory, "munge", "munge")
        subprocess.run(["runuser", "-u", "munge", "--", "/usr/sbin/munged",
                        f"--pid-file={MUNGE_PID}"], check=True, timeout=timeout_s)
        _wait_for(lambda: _alive(_pid(MUNGE_PID)), timeout_s, "munged's PID file")
        self._record("munged", MUNGE_PID)
        _wait_for(munge_works, timeout_s, "munge -n | unmunge to succeed")

    def _daemon(self, name: str, command: list[str], timeout_s: float) -> None:
        pid_file = self.workdir / f"{name}.pid"
        if _alive(_pid(pid_file)):
            raise SlurmUnavailable(f"{name} from an earlier start is still running "
                                   f"(PID {_pid(pid_file)}): run `down` first")
        result = subprocess.run(command, capture_output=True, text=True, timeout=timeout_s)
        if result.returncode != 0:
            raise SlurmUnavailable(f"{name} did not start: {result.stderr[-2000:]}")
        try:
            _wait_for(lambda: _alive(_pid(pid_file)), timeout_s, f"{name}'s PID file")
        finally:
            if pid_file.exists():
                self._record(name, pid_file)

    def _node_idle(self) -> bool:
        result = subprocess.run(["sinfo", "-h", "-N", "-o", "%T"], capture_output=True,
                                text=True, timeout=30)
        return result.returncode == 0 and result.stdout.strip() in ("idle", "mixed")

    # --- stop --------------------------------------------------------------------------------
    def stop(self, timeout_s: float = 30) -> None:
        """Stop the daemons this instance (or an earlier one in the same workdir) started."""
        record = self.workdir / STARTED
        if not self.started and record.exists():
            self.started = json.loads(record.read_text())
        if "slurmctld" in self.started:
            self._cancel_jobs(timeout_s)
        for name in ("slurmd", "slurmctld", "munged"):
            pid_file = self.started.get(name)
            if pid_file is None:
                continue
            pid = _pid(Path(pid_file))
            if _alive(pid):
                os.kill(pid, 15)
                try:
                    _wait_for(lambda pid=pid: not _alive(pid), timeout_s, f"{name} to stop")
                except SlurmUnavailable:
                    os.kill(pid, 9)
            del self.started[name]
        if SLURM_CONF.exists() and MARK in SLURM_CONF.read_text(errors="replace"):
            SLURM_CONF.unlink()
        record.unlink(missing_ok=True)

    def _cancel_jobs(self, timeout_s: float) -> None:
        """Cancel every job of this private cluster and wait until none is left running."""
        def jobs() -> list[str]:
            result = subprocess.run(["squeue", "-h", "-o", "%i", "-t", "PD,R,CG,S"],
                                    capture_output=True, text=True, timeout=30)
            return result.stdout.split() if result.returncode == 0 else []

        pending = jobs()
        if pending:
            subprocess.run(["scancel", *pending], capture_output=True, timeout=30)
            try:
                _wait_for(lambda: not jobs(), timeout_s, "cancelled jobs to end")
            except SlurmUnavailable:
                pass

    def __enter__(self) -> LocalSlurm:
        return self.start()

    def __exit__(self, *exc: object) -> None:
        self.stop()


def main(argv: list[str] | None = None) -> int:
    args = sys.argv[1:] if argv is None else argv
    if len(args) != 2 or args[0] not in ("up", "down"):
        print(__doc__)
        return 2
    cluster = LocalSlurm(Path(args[1]))
    if args[0] == "up":
        cluster.start()
        print(subprocess.run(["sinfo"], capture_output=True, text=True).stdout, end="")
    else:
        cluster.stop()
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
