#!/usr/bin/python3
"""The cohort workflow through a real one-node SLURM cluster on this machine, with the repository's profile.

The test writes a private munge key and slurm.conf into a scratch folder, starts munged, slurmctld and slurmd
(free ports, nothing of the machine's own configuration used or changed), runs the workflow on one phantom and
one broken input with --profile workflow/profiles/slurm, and checks the results as the local test does, that
every study ran as a SLURM job with the resources its rule declares, and that a second run submits nothing.
Everything it started is stopped again, also when it fails or is stopped itself (the daemons die with it).

Exit status 77 (ctest: skipped), with the reason, where SLURM cannot be started: no slurm-wlm or munge, not
root (slurmd starts jobs as their users), or the daemons do not come up.

usage: test_cohort_slurm.py --program build/bin/dynamic-surface --phantom-program build/bin/dynamic-surface-phantom
"""
import argparse
import ctypes
import os
import pwd
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cohort_test_support as t  # noqa: E402

SKIP = 77
PROFILE = os.path.join(t.WORKFLOW, "profiles", "slurm")
DAEMONS = ("munged", "slurmctld", "slurmd")
CLIENTS = ("sbatch", "srun", "scontrol", "sinfo", "scancel", "sacct")


class Skip(Exception):
    pass


_libc = ctypes.CDLL("libc.so.6", use_errno=True)


def _die_with_parent():
    # PR_SET_PDEATHSIG: a daemon gets SIGTERM when the test's process ends, however it ends (a ctest timeout
    # kills the test with SIGKILL, and no finally block runs then).
    _libc.prctl(1, signal.SIGTERM)


def marked_processes(marker):
    """Every process whose environment holds `marker` (NAME=VALUE): the daemons, Snakemake, SLURM's job steps
    and the jobs' programs that this test started, and no other."""
    found, key = [], marker.encode()
    for entry in os.listdir("/proc"):
        if entry.isdigit() and int(entry) != os.getpid():
            try:
                with open(f"/proc/{entry}/environ", "rb") as f:
                    if key in f.read().split(b"\0"):
                        found.append(int(entry))
            except OSError:
                pass
    return found


def sweep(marker, grace=3.0):
    """SIGTERM to the marked processes, SIGKILL to those still there after `grace` seconds (slurmstepd ignores
    SIGTERM). Returns how many there were."""
    pids = marked_processes(marker)
    for sig in (signal.SIGTERM, signal.SIGKILL):
        for pid in pids:
            try:
                os.kill(pid, sig)
            except ProcessLookupError:
                pass
        deadline = time.monotonic() + grace
        while sig == signal.SIGTERM and time.monotonic() < deadline:
            pids = [p for p in pids if os.path.exists(f"/proc/{p}") and not _zombie(p)]
            if not pids:
                break
            time.sleep(0.2)
    return len(pids)


def _zombie(pid):
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] == "Z"
    except OSError:
        return True


def reap(test_pid, marker, scratch):
    """The watchdog (a process of its own session): once the test is gone, however it ended, what it started is
    stopped and its scratch folder removed."""
    while os.path.exists(f"/proc/{test_pid}") and not _zombie(test_pid):
        time.sleep(1)
    sweep(marker)
    shutil.rmtree(scratch, ignore_errors=True)


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def tail(path, lines=15):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:])
    except OSError:
        return "(no log)"


class Cluster:
    """munged, slurmctld and slurmd on this machine, configured in `folder`."""

    def __init__(self, folder):
        self.folder = folder
        self.daemons = []  # (name, Popen, log path)
        self.node = socket.gethostname().split(".")[0]
        # The mark in the environment of everything the test starts (SLURM passes it on to the jobs): what the
        # teardown and the watchdog stop.
        self.marker = f"DYNAMIC_SURFACE_SLURM_TEST={folder}"
        self.env = dict(os.environ, SLURM_CONF=os.path.join(folder, "slurm.conf"))
        self.env["DYNAMIC_SURFACE_SLURM_TEST"] = folder
        self.env.setdefault("USER", pwd.getpwuid(os.getuid()).pw_name)  # Snakemake's SLURM executor reads it

    def path(self, *names):
        return os.path.join(self.folder, *names)

    def write_configuration(self, cpus, memory_mb):
        # munged wants its socket's folders searchable by all, its key readable by itself only.
        os.chmod(self.folder, 0o711)
        for d in ("state", "spool"):
            os.makedirs(self.path(d))
        with open(self.path("munge.key"), "wb") as f:
            f.write(os.urandom(1024))
        os.chmod(self.path("munge.key"), 0o400)
        user = self.env["USER"]
        conf = f"""\
ClusterName=dynamicsurfacetest
SlurmctldHost={self.node}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={self.path('munge.socket')}
SlurmUser={user}
SlurmdUser=root
StateSaveLocation={self.path('state')}
SlurmdSpoolDir={self.path('spool')}
SlurmctldPidFile={self.path('slurmctld.pid')}
SlurmdPidFile={self.path('slurmd.pid')}
SlurmctldLogFile={self.path('slurmctld.log')}
SlurmdLogFile={self.path('slurmd.log')}
# No cgroups (a container may have none to give): processes tracked by their group, no binding, no accounting.
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
# Jobs start as soon as they are submitted or a job ends, not at the next scheduling cycle.
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
# Finished jobs stay visible to scontrol, which the test asks about them.
MinJobAge=3600
NodeName={self.node} NodeAddr=127.0.0.1 CPUs={cpus} RealMemory={memory_mb} State=UNKNOWN
PartitionName=test Nodes={self.node} Default=YES MaxTime=INFINITE State=UP
"""
        with open(self.path("slurm.conf"), "w") as f:
            f.write(conf)

    def _start(self, name, command):
        log = self.path(f"{name}.out")
        with open(log, "w") as out:
            p = subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                 env=self.env, preexec_fn=_die_with_parent)
        self.daemons.append((name, p, log))
        return p

    def _command(self, *command, timeout=20):
        return subprocess.run(command, env=self.env, capture_output=True, text=True, timeout=timeout)

    def start(self):
        conf = self.env["SLURM_CONF"]
        self._start("munged", ["munged", "--foreground", f"--socket={self.path('munge.socket')}",
                               f"--key-file={self.path('munge.key')}", f"--log-file={self.path('munged.log')}",
                               f"--pid-file={self.path('munged.pid')}", f"--seed-file={self.path('munged.seed')}"])
        self._wait(lambda: os.path.exists(self.path("munge.socket")), 10, "munged", "munged.out")
        self._start("slurmctld", ["slurmctld", "-D", "-i", "-f", conf])
        self._wait(lambda: "UP" in self._command("scontrol", "ping").stdout, 20, "slurmctld", "slurmctld.log")
        self._start("slurmd", ["slurmd", "-D", "-f", conf])
        self._wait(lambda: self._command("sinfo", "-h", "-N", "-o", "%t").stdout.strip() == "idle", 30, "slurmd",
                   "slurmd.log")

    def _wait(self, ready, seconds, name, log):
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            for n, p, out in self.daemons:
                if p.poll() is not None:
                    raise Skip(f"{n} ended (exit status {p.returncode}) while starting:\n{tail(out)}")
            try:
                if ready():
                    return
            except (subprocess.TimeoutExpired, OSError):
                pass
            time.sleep(0.3)
        raise Skip(f"{name} not ready within {seconds} s:\n{tail(self.path(log))}")

    def job(self, job_id):
        """scontrol's fields of one job."""
        out = self._command("scontrol", "show", "job", "-o", str(job_id)).stdout
        return dict(w.split("=", 1) for w in out.split() if "=" in w)

    def stop(self):
        if any(n == "slurmctld" and p.poll() is None for n, p, _ in self.daemons):
            try:
                self._command("scancel", "--user", self.env["USER"], timeout=10)
                time.sleep(1)
            except (subprocess.TimeoutExpired, OSError):
                pass
        # The node, then the controller, then munge: each stopped by its own id, killed if it does not end.
        for name, p, _ in reversed(self.daemons):
            if p.poll() is None:
                p.terminate()
                try:
                    p.wait(timeout=15)
                except subprocess.TimeoutExpired:
                    p.kill()
                    p.wait()
        self.daemons = []
        # What outlived them (a job step of a job cancelled too late).
        return sweep(self.marker)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--program", required=True)
    parser.add_argument("--phantom-program", required=True)
    parser.add_argument("--keep", action="store_true", help="keep the scratch folder")
    parser.add_argument("--reap", nargs=3, metavar=("PID", "MARKER", "FOLDER"), help=argparse.SUPPRESS)
    a = parser.parse_args()
    if a.reap:
        reap(int(a.reap[0]), a.reap[1], a.reap[2])
        return 0
    started = time.monotonic()
    # A stop from outside (ctest, Ctrl-C) still tears the cluster down; a SIGKILL leaves it to the watchdog.
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))

    missing = [c for c in DAEMONS + CLIENTS if shutil.which(c, path="/usr/sbin:/usr/bin:/sbin:/bin") is None]
    if t.SNAKEMAKE is None:
        missing.append("snakemake")
    if missing:
        print(f"SKIPPED: SLURM cannot be started here: {', '.join(missing)} not installed (Debian's slurm-wlm, "
              "munge and snakemake; scripts/ensure-packages.sh installs them)")
        return SKIP
    if os.getuid() != 0:
        print("SKIPPED: SLURM cannot be started here: slurmd must run as root to start jobs")
        return SKIP
    os.environ["PATH"] = "/usr/sbin:/usr/bin:/sbin:/bin:" + os.environ.get("PATH", "")

    scratch = tempfile.mkdtemp(prefix="cohort-slurm-")
    os.chmod(scratch, 0o711)  # munged: every folder above its socket searchable by all
    cluster = Cluster(os.path.join(scratch, "slurm"))
    os.makedirs(cluster.folder)
    watchdog = subprocess.Popen([sys.executable, os.path.abspath(__file__), "--program", a.program,
                                 "--phantom-program", a.phantom_program, "--reap", str(os.getpid()), cluster.marker,
                                 "" if a.keep else scratch], start_new_session=True, stdin=subprocess.DEVNULL)
    notes, ok, code = [], False, 1
    try:
        cpus = os.cpu_count() or 1
        with open("/proc/meminfo") as f:
            total_mb = int(f.readline().split()[1]) // 1024
        cluster.write_configuration(cpus, min(8000, total_mb // 2))
        try:
            cluster.start()
        except Skip as e:
            print(f"SKIPPED: SLURM cannot be started here: {e}")
            code = SKIP
            return code
        notes.append(f"SLURM up in {time.monotonic() - started:.1f} s (node {cluster.node}, {cpus} CPUs)")

        workdir = os.path.join(scratch, "run")
        cohort = os.path.join(scratch, "cohort.csv")
        t.write_broken(os.path.join(scratch, "broken.mha"))
        t.write_cohort(cohort, [{"study": "p1", "phantom": t.PHANTOM + " --frames 25 --seed 21"},
                                {"study": "broken", "input": "broken.mha"}])
        threads = min(2, cpus)
        config = [f"program={os.path.abspath(a.program)}", f"phantom_program={os.path.abspath(a.phantom_program)}",
                  f"threads={threads}", "mem_mb=1000", "runtime=10"]
        profile = ["--profile", PROFILE]

        code_run, output, seconds = t.run(workdir, cohort, profile, config, env=cluster.env, label="slurm")
        t.check(code_run == 0, f"the SLURM run: Snakemake exit status {code_run}:\n{output[-3000:]}")
        jobs = t.job_counts(output)
        t.check(jobs.get("study") == 2 and jobs.get("phantom") == 1, f"the SLURM run: jobs {jobs}")
        rows = t.read_cohort(workdir)
        t.check([r["study"] for r in rows] == ["p1", "broken"], f"cohort.csv studies {[r['study'] for r in rows]}")
        by = {r["study"]: r for r in rows}
        worst = t.check_phantom_study(workdir, by["p1"])
        t.check_failed_study(by["broken"], "cut short")
        t.check_summary(workdir, rows)
        notes.append(f"  p1: EF {by['p1']['ef_percent']}% (truth {by['p1']['reference_ef_percent']}%), worst frame "
                     f"{100 * worst:.1f}%, {by['p1']['run_time_s']} s; broken: {by['broken']['error'][:60]}...")

        # Each study was a SLURM job of this cluster, with the resources the rule declared.
        for r in rows:
            job_id = r["slurm_job_id"]
            t.check(job_id.isdigit(), f"{r['study']}: no SLURM job id in its record: it did not run under SLURM")
            job = cluster.job(job_id)
            t.check(job.get("JobState") == "COMPLETED", f"{r['study']}: SLURM job {job_id}: {job.get('JobState')}")
            t.check(job.get("TimeLimit") == "00:10:00", f"{r['study']}: time limit {job.get('TimeLimit')}")
            t.check(job.get("MinMemoryNode") == "1000M", f"{r['study']}: memory {job.get('MinMemoryNode')}")
            t.check(job.get("NumCPUs") == str(threads), f"{r['study']}: CPUs {job.get('NumCPUs')}")
            t.check(os.path.exists(os.path.join(workdir, ".snakemake", "slurm_logs", "rule_study", f"{job_id}.log")),
                    f"{r['study']}: no SLURM log of job {job_id}")
        notes.append(f"SLURM run: {seconds:.0f} s; jobs " + ", ".join(f"{r['study']} {r['slurm_job_id']}" for r in rows) +
                     f" completed with {threads} CPUs, 1000 MB, 10 min")

        before = t.mtimes(workdir, ["p1", "broken"])
        code_run, output, seconds = t.run(workdir, cohort, profile, config, env=cluster.env, label="slurm-again")
        t.check(code_run == 0 and "Nothing to be done" in output and "submitted" not in output,
                f"the second SLURM run did work (exit {code_run}):\n{output[-2000:]}")
        t.check(t.mtimes(workdir, ["p1", "broken"]) == before, "the second SLURM run touched a record")
        notes.append(f"second SLURM run: nothing submitted, {seconds:.1f} s")
        ok, code = True, 0
    except t.Failure as e:
        print(f"FAILED: {e}")
        for name in ("slurmctld.log", "slurmd.log"):
            print(f"--- {name}:\n{tail(cluster.path(name))}")
    finally:
        left = cluster.stop()
        watchdog.kill()
        watchdog.wait()
        if left:
            notes.append(f"teardown: {left} process(es) outlived the daemons and were killed")
        if code != SKIP:
            t.report(ok, "cohort workflow, SLURM", started, notes)
        if a.keep or code == 1:
            print(f"scratch folder kept: {scratch}")
        else:
            shutil.rmtree(scratch, ignore_errors=True)
    return code


if __name__ == "__main__":
    sys.exit(main())
