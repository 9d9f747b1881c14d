#!/usr/bin/env python3
"""The Slurm array test (ctest batch.slurm_array): Debian's Slurm (slurm-wlm, munge; installed by
tools/install-deps.sh) set up as a one-node cluster on localhost, in a private folder: munged,
slurmctld and slurmd started here as root, on free ports, with a configuration written here
(proctrack/linuxproc and task/none: no cgroups or systemd needed). It submits a manifest over
the bundled trials as a job array (`musco batch --slurm -- --wait`), collects the shards'
summaries (`--collect`) and checks them against a local `musco batch --jobs 2` of the same
manifest: the same jobs with the same status and figures, and the same solution and
verification files bit for bit (the solution's solver_duration line excepted: a wall time).
The daemons are stopped at the end whatever happens; a watchdog process stops them too if this
script is killed (ctest's timeout), and every process still carrying this test's private
folder in its environment (a job step the daemons started) is ended by its id."""
import argparse
import csv
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time

# Short windows of the bundled inverse examples, each followed by its verification (on these
# windows both rajagopal80 verifications fail, IDAS's replay missing its threshold on one
# muscle: they must fail the same way on Slurm).
TRIALS = {
    "gait10dof18musc": (0.62, 0.82),
    "rajagopal18": (0.45, 0.6),
    "rajagopal80": (0.81, 0.91),
    "rajagopal80_fbp": (0.81, 0.91),
}
COMPARED = ("status", "exit_code", "objective", "iterations", "worst_residual",
            "largest_reserve", "verify")


def fail(message):
    print(f"FAIL: {message}", file=sys.stderr)
    sys.exit(1)


def free_ports(count):
    sockets = []
    for _ in range(count):
        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        sockets.append(s)
    ports = [s.getsockname()[1] for s in sockets]
    for s in sockets:
        s.close()
    return ports


def manifest_text(source, results):
    text = f'results = "{results}"\n'
    for trial, (t0, t1) in TRIALS.items():
        setup = os.path.join(source, "examples", f"{trial}_inverse.toml")
        common = f'setup = "{setup}"\nt0 = {t0}\nt1 = {t1}\n'
        text += (f'[[job]]\nname = "{trial}-inverse"\ncommand = "inverse"\n{common}\n'
                 f'[[job]]\nname = "{trial}-verify"\ncommand = "verify"\n{common}'
                 f'solution = "@{trial}-inverse/solution.sto"\n\n')
    return text


def slurm_conf(d, ctld_port, slurmd_port):
    return f"""# Written by tests/batch/slurm_array_test.py: a one-node cluster on localhost.
ClusterName=muscotest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort={ctld_port}
SlurmdPort={slurmd_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={d}/munge/munge.socket
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/slurmctld.pid
SlurmdPidFile={d}/slurmd.pid
SlurmctldLogFile={d}/log/slurmctld.log
SlurmdLogFile={d}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
MinJobAge=300
NodeName=muscotest NodeHostname=localhost NodeAddr=127.0.0.1 CPUs={os.cpu_count() or 1} State=UNKNOWN
PartitionName=test Nodes=muscotest Default=YES MaxTime=INFINITE State=UP
"""


WATCHDOG = r"""
import os, shutil, signal, sys, time
parent, mark, pids = int(sys.argv[1]), sys.argv[2], [int(p) for p in sys.argv[3:]]
while os.path.exists(f"/proc/{parent}"):
    time.sleep(0.5)
for p in pids:
    try: os.kill(p, signal.SIGKILL)
    except OSError: pass
for p in os.listdir("/proc"):
    try:
        if p.isdigit() and mark.encode() in open(f"/proc/{p}/environ", "rb").read():
            os.kill(int(p), signal.SIGKILL)
    except OSError: pass
time.sleep(1)
shutil.rmtree(mark, ignore_errors=True)
"""


class Cluster:
    """munged, slurmctld and slurmd in `folder`; stop() ends them and whatever they started."""

    def __init__(self, folder):
        self.d = folder
        self.procs = []
        self.watchdog = None
        self.env = dict(os.environ, SLURM_CONF=os.path.join(folder, "slurm.conf"),
                        MUSCO_SLURM_TEST=folder)

    def log(self, name):
        path = os.path.join(self.d, "log", name)
        return open(path).read()[-3000:] if os.path.exists(path) else "(no log)"

    def start(self):
        d = self.d
        for sub in ("munge", "state", "spool", "log"):
            os.makedirs(os.path.join(d, sub))
        os.chmod(os.path.join(d, "munge"), 0o700)
        key = os.path.join(d, "munge", "munge.key")
        subprocess.run(["mungekey", "--create", f"--keyfile={key}"], check=True)
        ctld_port, slurmd_port = free_ports(2)
        with open(self.env["SLURM_CONF"], "w") as f:
            f.write(slurm_conf(d, ctld_port, slurmd_port))
        self.spawn(["munged", "-F", "-f", f"--socket={d}/munge/munge.socket",
                    f"--key-file={key}", f"--log-file={d}/log/munged.log",
                    f"--pid-file={d}/munge/munged.pid", f"--seed-file={d}/munge/munged.seed"])
        self.wait_for(lambda: os.path.exists(f"{d}/munge/munge.socket"), 10, "munged's socket",
                      "munged.log")
        self.spawn(["slurmctld", "-D", "-i"])
        self.spawn(["slurmd", "-D", "-N", "muscotest"])
        self.watchdog = subprocess.Popen(
            [sys.executable, "-c", WATCHDOG, str(os.getpid()), d] +
            [str(p.pid) for p in self.procs], start_new_session=True,
            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)

        def idle():
            p = subprocess.run(["sinfo", "-h", "-N", "-o", "%t"], env=self.env,
                               capture_output=True, text=True)
            return p.returncode == 0 and p.stdout.strip() == "idle"
        self.wait_for(idle, 60, "the node to be idle", "slurmctld.log")

    def spawn(self, command):
        p = subprocess.Popen(command, env=self.env, stdout=subprocess.DEVNULL,
                             stderr=open(os.path.join(self.d, "log", command[0] + ".err"), "w"))
        self.procs.append(p)

    def wait_for(self, condition, seconds, what, log):
        end = time.time() + seconds
        while time.time() < end:
            if condition():
                return
            for p in self.procs:
                if p.poll() is not None:
                    fail(f"{p.args[0]} exited ({p.returncode}) while waiting for {what}:\n"
                         f"{self.log(p.args[0] + '.err')}\n{self.log(log)}")
            time.sleep(0.2)
        fail(f"timed out waiting for {what}:\n{self.log(log)}")

    def stop(self):
        subprocess.run(["scancel", "--full", "--user=root"], env=self.env,
                       capture_output=True, timeout=20)
        for p in reversed(self.procs):
            if p.poll() is None:
                p.terminate()
        for p in reversed(self.procs):
            try:
                p.wait(timeout=15)
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()
        # Job steps (slurmstepd and what it ran) carry our folder in their environment.
        for pid in os.listdir("/proc"):
            try:
                if pid.isdigit() and int(pid) != os.getpid() and \
                        self.d.encode() in open(f"/proc/{pid}/environ", "rb").read():
                    os.kill(int(pid), signal.SIGKILL)
            except OSError:
                pass
        if self.watchdog and self.watchdog.poll() is None:
            self.watchdog.kill()
            self.watchdog.wait()


def run(command, env, timeout):
    p = subprocess.run(command, env=env, capture_output=True, text=True, timeout=timeout)
    return p


def read_summary(path):
    with open(path, newline="") as f:
        return {row["job"]: row for row in csv.DictReader(f)}


def without_duration(path):
    with open(path, "rb") as f:
        return b"".join(l for l in f.readlines() if not l.startswith(b"solver_duration="))


def main():
    a = argparse.ArgumentParser()
    a.add_argument("--musco", required=True)
    a.add_argument("--source", required=True)
    a.add_argument("--timeout", type=float, default=240)
    args = a.parse_args()
    args.musco, args.source = os.path.abspath(args.musco), os.path.abspath(args.source)
    if os.geteuid() != 0:
        fail("the Slurm test starts munged, slurmctld and slurmd as root: run ctest as root")
    missing = [t for t in ("munged", "mungekey", "slurmctld", "slurmd", "sbatch", "sinfo",
                           "scancel") if shutil.which(t) is None]
    if missing:
        fail(f"{', '.join(missing)} not found: run tools/install-deps.sh (slurm-wlm, munge)")

    folder = tempfile.mkdtemp(prefix="musco-slurm-")
    os.chmod(folder, 0o755)
    cluster = Cluster(folder)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit("terminated"))
    try:
        cluster.start()
        local = os.path.join(folder, "local.toml")
        slurm = os.path.join(folder, "slurm.toml")
        with open(local, "w") as f:
            f.write(manifest_text(args.source, os.path.join(folder, "local")))
        with open(slurm, "w") as f:
            f.write(manifest_text(args.source, os.path.join(folder, "cluster")))

        p = run([args.musco, "batch", slurm, "--quiet", "--slurm", "--", "--wait",
                 "--time=10"], cluster.env, args.timeout)
        if p.returncode != 0:
            fail(f"musco batch --slurm exited {p.returncode}:\n{p.stdout}\n{p.stderr}\n"
                 f"{cluster.log('slurmctld.log')}")
        print(p.stdout, end="")
        tasks = len(TRIALS)  # one group (inverse, verify) per trial: one array task each
        logs = sorted(os.listdir(os.path.join(folder, "cluster", "slurm")))
        task_logs = [l for l in logs if l.endswith(".log")]
        if len(task_logs) != tasks:
            fail(f"expected {tasks} array task logs, found {logs}")
        collect = run([args.musco, "batch", slurm, "--collect"], cluster.env, 60)
        p = run([args.musco, "batch", local, "--quiet", "--jobs", "2"], cluster.env,
                args.timeout)
        # Both 1 when a verification fails (rajagopal80's), both 0 otherwise; 2 or 3 never.
        if collect.returncode != p.returncode or p.returncode not in (0, 1):
            fail(f"musco batch --collect exited {collect.returncode}, the local batch "
                 f"{p.returncode}:\n{collect.stdout}\n{collect.stderr}\n{p.stdout}\n{p.stderr}")

        ours = read_summary(os.path.join(folder, "cluster", "summary.csv"))
        theirs = read_summary(os.path.join(folder, "local", "summary.csv"))
        if list(ours) != list(theirs):
            fail(f"jobs differ: {list(ours)} against {list(theirs)}")
        for job, row in ours.items():
            if job.endswith("-inverse") and row["status"] != "done":
                fail(f"{job}: {row['status']} on Slurm ({row['message']})")
            for column in COMPARED:
                if row[column] != theirs[job][column]:
                    fail(f"{job}: {column} {row[column]!r} on Slurm, {theirs[job][column]!r} "
                         f"locally")
        compared = 0
        for job in ours:
            # A failed job's files are in <job>.failed/.
            where = job + (".failed" if ours[job]["status"] == "failed" else "")
            for name in ("solution.sto", "outputs.sto", "verify.json"):
                a = os.path.join(folder, "cluster", where, name)
                b = os.path.join(folder, "local", where, name)
                if not os.path.exists(b):
                    continue
                if without_duration(a) != without_duration(b):
                    fail(f"{job}/{name} differs between Slurm and the local batch")
                compared += 1
        if compared != 3 * len(TRIALS):
            fail(f"compared {compared} files, expected {3 * len(TRIALS)}")
        print(collect.stdout, end="")
        print(f"slurm array test: {len(ours)} jobs in {tasks} array tasks; summaries agree, "
              f"{compared} solution, outputs and verification files identical")
    finally:
        cluster.stop()
        shutil.rmtree(folder, ignore_errors=True)


if __name__ == "__main__":
    main()
