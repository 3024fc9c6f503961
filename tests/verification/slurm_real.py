#!/usr/bin/python3
"""crackle sweep's job array on a real Slurm: a one-node cluster of this machine (its own munged,
slurmctld and slurmd, every file in WORK_DIR, ports no other Slurm uses) runs the sweep.slurm
that --emit slurm wrote, as sbatch submits it; every task of its --array range runs and
completes, each leaves its logs, and --collect gathers the same sweep.csv as the local sweep
(all but the wall time). Exits 77 (skipped) where Slurm or MUNGE is not installed, or not as
root. The daemons, and whatever the job started, are gone at the end, however it ends.

usage: slurm_real.py CRACKLE SWEEPS_DIR WORK_DIR"""
import csv
import ctypes
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time

crackle, sweeps, work = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3])
started = time.monotonic()
failures = 0

# The daemons live in sbin, which a user's PATH may leave out.
search = os.environ.get("PATH", "") + ":/usr/sbin:/sbin"
tools = {t: shutil.which(t, path=search) for t in
         ("munged", "slurmctld", "slurmd", "sbatch", "squeue", "scontrol", "scancel")}
missing = [t for t, path in tools.items() if path is None]
if missing:
    print(f"skipped: not installed: {' '.join(missing)} (Debian: apt-get install slurm-wlm munge)")
    sys.exit(77)
if os.geteuid() != 0:
    print("skipped: slurmd runs a job as its user, which needs root")
    sys.exit(77)


def check(ok, what):
    global failures
    print(("ok: " if ok else "FAILED: ") + what)
    failures += not ok


def rows(path):
    with open(path, newline="") as f:
        table = list(csv.reader(f))
    drop = table[0].index("wall_time_s")  # the only column a run's timing sets
    return [r[:drop] + r[drop + 1:] for r in table]


def logs(name):
    """The end of a daemon's log and of its stderr, for a failure's message."""
    text = ""
    for path in (os.path.join(work, name + ".log"), os.path.join(work, name + ".err")):
        if os.path.exists(path):
            text += f"--- {path}\n" + "".join(open(path, errors="replace").readlines()[-15:])
    return text


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


daemons = {}  # name: Popen, in the order started
libc = ctypes.CDLL(None)


def wait_for(what, ready, seconds):
    """Polls ready() until it holds; fails at once if a daemon died, else after seconds."""
    end = time.monotonic() + seconds
    while not ready():
        for name, p in daemons.items():
            if p.poll() is not None:
                raise RuntimeError(f"{name} exited ({p.returncode}) waiting for {what}\n" + logs(name))
        if time.monotonic() > end:
            raise RuntimeError(f"no {what} after {seconds} s\n" + logs("slurmctld") + logs("slurmd"))
        time.sleep(0.2)


def below():
    """Every process under this one, pid: (state, parent). slurmstepd, which runs a job's
    tasks, double-forks away from slurmd; it is among them, a child of this script, because
    this script is the subreaper of what it starts."""
    parent, state = {}, {}
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            fields = open(f"/proc/{pid}/stat").read().rsplit(")", 1)[1].split()
        except OSError:
            continue  # gone meanwhile
        state[int(pid)], parent[int(pid)] = fields[0], int(fields[1])
    found, unvisited = {}, [os.getpid()]
    while unvisited:
        p = unvisited.pop()
        for c in [c for c, pp in parent.items() if pp == p]:
            found[c] = state[c], p
            unvisited.append(c)
    return found


def reap():
    """Waits for the ended slurmstepds handed to this script (the daemons are Popen's to wait)."""
    for pid, (s, _) in below().items():
        if s == "Z" and pid not in {p.pid for p in daemons.values()}:
            try:
                os.waitpid(pid, os.WNOHANG)
            except ChildProcessError:
                pass  # a grandchild's, its parent reaps it


def stop(unfinished):
    """Cancels an unfinished job, lets its steps end, stops the daemons; kills and returns
    whatever was still running then."""
    if unfinished:
        try:
            subprocess.run([tools["scancel"], unfinished], env=env, capture_output=True, timeout=15)
        except subprocess.TimeoutExpired:
            check(False, f"scancel {unfinished} answers within 15 s")
    end = time.monotonic() + 20
    while time.monotonic() < end:  # a step ends shortly after slurmctld calls its job done
        reap()
        children = {pid for pid, (_, up) in below().items() if up == os.getpid()}
        if children <= {p.pid for p in daemons.values()}:
            break
        time.sleep(0.2)
    for name, p in reversed(list(daemons.items())):
        p.terminate()
        try:
            p.wait(timeout=10)
        except subprocess.TimeoutExpired:
            check(False, f"{name} stops within 10 s of SIGTERM (killed)")
            p.kill()
            p.wait()
    reap()
    left = sorted(pid for pid, (s, _) in below().items() if s != "Z")
    for pid in left:
        os.kill(pid, signal.SIGKILL)
    time.sleep(0.2)
    reap()
    return left


def earlier_runs():
    """The processes whose environment names this WORK_DIR's slurm.conf, as the daemons' and the
    job's do: an earlier run killed outright while its job ran leaves slurmstepds retrying,
    for many minutes, to tell its dead slurmctld that the job ended."""
    marker = f"SLURM_CONF={conf}\0".encode()
    found = []
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            if marker in open(f"/proc/{pid}/environ", "rb").read() and int(pid) != os.getpid():
                found.append(int(pid))
        except OSError:
            continue  # gone meanwhile, or not readable
    return found


def queue(job):
    """The job's array tasks as squeue lists them (every state, one task a line): task: state."""
    p = subprocess.run([tools["squeue"], "-h", "-r", "-t", "all", "-j", job, "-o", "%K %T"],
                       env=env, capture_output=True, text=True, timeout=15)
    return dict(line.split() for line in p.stdout.splitlines() if line.strip())


def terminated(*_):
    print("FAILED: terminated (SIGTERM); stopping this Slurm")
    sys.exit(143)


# A user's kill sends SIGTERM: the job is cancelled and the daemons stopped all the same.
signal.signal(signal.SIGTERM, terminated)
libc.prctl(36, 1, 0, 0, 0)  # PR_SET_CHILD_SUBREAPER

conf = os.path.join(work, "slurm.conf")
env = dict(os.environ, SLURM_CONF=conf)  # for the daemons, sbatch, squeue and the job's tasks
for pid in earlier_runs():
    print(f"note: killing {pid}, left by an earlier run in {work}")
    os.kill(pid, signal.SIGKILL)
shutil.rmtree(work, ignore_errors=True)
for d in ("state", "spool", "munge"):
    os.makedirs(os.path.join(work, d))
two = os.path.join(sweeps, "two_sizes.yaml")  # two variants of well under a second each
local, batch = os.path.join(work, "local"), os.path.join(work, "batch")

p = subprocess.run([crackle, "sweep", two, "--out", local, "--quiet", "--threads", "1"],
                   capture_output=True, text=True)
check(p.returncode == 0, f"the local sweep exits 0 (got {p.returncode}: {p.stderr[-300:]})")
p = subprocess.run([crackle, "sweep", two, "--emit", "slurm", "--out", batch, "--threads", "1", "--quiet"],
                   capture_output=True, text=True)
script = os.path.join(batch, "sweep.slurm")
array = re.search(r"^#SBATCH --array=(\d+)-(\d+)$", open(script).read(), re.M) if p.returncode == 0 else None
check(array is not None, f"--emit slurm writes a job array (exit {p.returncode}: {p.stderr[-300:]})")
if array is None:
    sys.exit(1)
tasks = {str(k) for k in range(int(array[1]), int(array[2]) + 1)}

# The cluster's shared secret: this test's own, 128 random bytes as mungekey makes it.
key = os.path.join(work, "munge", "munge.key")
with open(os.open(key, os.O_WRONLY | os.O_CREAT, 0o600), "wb") as f:
    f.write(os.urandom(128))
munge_socket = os.path.join(work, "munge", "socket")

# The node as slurmd finds it (CPUs, sockets, cores, memory): a node configured with more
# than it has would be drained, with less it would waste what it has.
hardware = subprocess.run([tools["slurmd"], "-C"], capture_output=True, text=True).stdout.splitlines()[0]
node = re.match(r"NodeName=(\S+)", hardware).group(1)
with open(conf, "w") as f:
    f.write(f"""\
ClusterName=crackle-test
SlurmctldHost={socket.gethostname().split('.')[0]}(127.0.0.1)
SlurmctldPort={free_port()}
SlurmdPort={free_port()}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket={munge_socket}
StateSaveLocation={work}/state
SlurmdSpoolDir={work}/spool
SlurmctldPidFile={work}/slurmctld.pid
SlurmdPidFile={work}/slurmd.pid
SlurmctldLogFile={work}/slurmctld.log
SlurmdLogFile={work}/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
MpiDefault=none
{hardware} NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes={node} Default=YES MaxTime=INFINITE State=UP
""")

unfinished = None  # the job while it may still run
try:
    # In the foreground (-F, -D), children of this script, so that it can stop them; killed by
    # the kernel if this script is killed outright (SIGKILL: ctest's timeout), PR_SET_PDEATHSIG.
    die_with_me = {"preexec_fn": lambda: libc.prctl(1, signal.SIGKILL, 0, 0, 0)}
    daemons["munged"] = subprocess.Popen(
        [tools["munged"], "-F", f"--key-file={key}", f"--socket={munge_socket}",
         f"--pid-file={work}/munge/munged.pid", f"--log-file={work}/munged.log",
         f"--seed-file={work}/munge/seed"],
        env=env, stdin=subprocess.DEVNULL, stdout=subprocess.DEVNULL,
        stderr=open(os.path.join(work, "munged.err"), "w"), **die_with_me)
    wait_for("munge socket", lambda: os.path.exists(munge_socket), 20)
    for name in ("slurmctld", "slurmd"):
        daemons[name] = subprocess.Popen(
            [tools[name], "-D", "-f", conf], env=env, stdin=subprocess.DEVNULL,
            stdout=subprocess.DEVNULL, stderr=open(os.path.join(work, name + ".err"), "w"), **die_with_me)

    def idle():
        p = subprocess.run([tools["scontrol"], "-o", "show", "node", node], env=env,
                           capture_output=True, text=True, timeout=15)
        return re.search(r"\bState=IDLE\b", p.stdout) is not None

    wait_for(f"node {node} idle", idle, 60)
    print(f"ok: a one-node Slurm ({node}) is up, {time.monotonic() - started:.1f} s in")

    p = subprocess.run([tools["sbatch"], "--parsable", script], env=env, cwd=work,
                       capture_output=True, text=True, timeout=15)
    check(p.returncode == 0, f"sbatch takes sweep.slurm (got {p.returncode}: {p.stderr.strip()})")
    if p.returncode == 0:
        job = unfinished = p.stdout.strip().split(";")[0]
        # squeue every 0.2 s, not sbatch --wait: that polls after 2 s, then 8, then 32.
        active = {"PENDING", "CONFIGURING", "RUNNING", "COMPLETING", "SUSPENDED", "REQUEUED"}

        def ended():
            states = queue(job)
            return states and not active & set(states.values())

        wait_for(f"end of job {job}", ended, 60)
        unfinished = None
        states = queue(job)
        check(set(states) == tasks, f"the array ran tasks {sorted(tasks)} (squeue lists {sorted(states)})")
        check(set(states.values()) == {"COMPLETED"}, f"every task completed: {states}")
        for k in sorted(tasks):
            for log in (f"slurm-{job}_{k}.out", f"variant_{k}.log"):
                check(os.path.exists(os.path.join(batch, "logs", log)), f"task {k} left logs/{log}")

    p = subprocess.run([crackle, "sweep", "--collect", batch, "--quiet"], capture_output=True, text=True)
    check(p.returncode == 0, f"--collect exits 0 when Slurm ran every variant (got {p.returncode}: {p.stderr[-300:]})")
    csv_file = os.path.join(batch, "sweep.csv")
    check(os.path.exists(csv_file) and rows(csv_file) == rows(os.path.join(local, "sweep.csv")),
          "--collect's sweep.csv is the local sweep's, but for the wall time")
except (RuntimeError, subprocess.TimeoutExpired) as e:
    check(False, str(e))
finally:
    left = stop(unfinished)
    check(not left, "no process of this Slurm is left" + (f" (killed {left})" if left else ""))

print(f"{failures} failure(s), {time.monotonic() - started:.1f} s")
sys.exit(1 if failures else 0)
