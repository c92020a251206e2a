"""cases/parametric/run_sweep.py --slurm against a real single-node Slurm (Debian's slurm-wlm,
started by this test with its own configuration, state and ports, as root): the tiny case 1-3
of test_run_sweep_runs.py goes in as one sbatch job, the runner follows it to the end and
collects the same summary as a run on this machine gives (P, contact time and the grains are
the same: one rank either way)."""
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pandas as pd
import pytest

ROOT = Path(__file__).resolve().parents[2]
TINY = [("width", "0.3"), ("net_h", "0.3"), ("mass", "8"), ("x_net", "2.2"),
        ("t_settle", "0.1"), ("t_flow", "0.6"), ("snap_every", "0")]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture
def slurm(tmp_path):
    if os.geteuid() != 0:
        pytest.skip("slurmd must run as root to start jobs")
    for tool in ("slurmctld", "slurmd", "sbatch", "munged"):
        assert shutil.which(tool), f"{tool} missing: apt-get install slurm-wlm munge"
    host = socket.gethostname()
    # slurmd's step sockets live in its spool and a Unix socket path has at most 108
    # characters: a short folder, not pytest's deep one
    base = Path(tempfile.mkdtemp(prefix="slurm", dir="/tmp"))
    for sub in ("state", "spool", "log"):
        (base / sub).mkdir(parents=True)
    conf = base / "slurm.conf"
    conf.write_text("\n".join([
        "ClusterName=flexnet-test", f"SlurmctldHost={host}", "SlurmUser=root", "SlurmdUser=root",
        "AuthType=auth/munge", f"StateSaveLocation={base / 'state'}",
        f"SlurmdSpoolDir={base / 'spool'}", f"SlurmctldPidFile={base / 'slurmctld.pid'}",
        f"SlurmdPidFile={base / 'slurmd.pid'}", f"SlurmctldLogFile={base / 'log/slurmctld.log'}",
        f"SlurmdLogFile={base / 'log/slurmd.log'}", f"SlurmctldPort={free_port()}",
        f"SlurmdPort={free_port()}", "ProctrackType=proctrack/linuxproc", "TaskPlugin=task/none",
        "SelectType=select/cons_tres", "SelectTypeParameters=CR_Core", "ReturnToService=2",
        "MpiDefault=none", "JobAcctGatherType=jobacct_gather/none",
        f"NodeName={host} CPUs={os.cpu_count()} State=UNKNOWN",
        "PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP OverSubscribe=YES", ""]))
    env = dict(os.environ, SLURM_CONF=str(conf))
    if subprocess.run("munge -n | unmunge", shell=True, capture_output=True).returncode != 0:
        for d in ("/run/munge", "/var/lib/munge", "/var/log/munge"):
            os.makedirs(d, exist_ok=True)
        subprocess.run(["munged", "--force"], check=True, capture_output=True)
    subprocess.run(["slurmctld", "-f", str(conf)], env=env, check=True)
    subprocess.run(["slurmd", "-f", str(conf)], env=env, check=True)
    try:
        deadline = time.time() + 60
        while time.time() < deadline:
            state = subprocess.run(["sinfo", "-h", "-o", "%T"], env=env, capture_output=True,
                                   text=True).stdout.strip()
            if state == "idle":
                break
            time.sleep(1)
        else:
            pytest.fail(f"Slurm did not come up: {(base / 'log/slurmctld.log').read_text()[-2000:]}")
        yield env
    finally:
        subprocess.run(["scancel", "--user", "root"], env=env, capture_output=True)
        for name in ("slurmd.pid", "slurmctld.pid"):
            pid = base / name
            if pid.exists():
                subprocess.run(["kill", pid.read_text().strip()], capture_output=True)
        time.sleep(1)
        shutil.rmtree(base, ignore_errors=True)


def test_sweep_through_slurm(slurm, tmp_path):
    out, summary = tmp_path / "1-3", tmp_path / "summary.csv"
    cmd = [sys.executable, str(ROOT / "cases/parametric/run_sweep.py"), "1-3", "--slurm",
           "--every", "2", "--exe", os.environ.get("LMP_AUTO", "lmp_auto"),
           "--summary", str(summary), "--var", "out", str(tmp_path) + "/${test}"]
    for key, value in TINY:
        cmd += ["--var", key, value]
    proc = subprocess.run(cmd, cwd=ROOT, env=slurm, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stdout[-3000:] + proc.stderr[-3000:]
    assert "submitted as Slurm job" in proc.stdout and "[ended] 1-3" in proc.stdout
    job_id = (out / "slurm_job_id").read_text().strip()
    assert job_id.isdigit() and "--ntasks=1" in (out / "job.sh").read_text()
    assert "cases/common/run_deck.sbatch" in (out / "job.sh").read_text()
    row = pd.read_csv(summary).iloc[0]
    assert bool(row["finished"]) and 0.1 < row["t_contact_s"] < 0.7
    # the same run on this machine (1 rank) gives the same numbers
    local = [c if c != str(tmp_path) + "/${test}" else str(tmp_path) + "/local_${test}"
             for c in cmd if c != "--slurm"]
    local[local.index("--summary") + 1] = str(tmp_path / "local.csv")
    subprocess.run(local, cwd=ROOT, capture_output=True, text=True, timeout=900, check=True)
    here = pd.read_csv(tmp_path / "local.csv").iloc[0]
    for key in ("t_contact_s", "P_final_percent", "d90_mm", "deposit_final_m"):
        assert row[key] == pytest.approx(here[key], rel=1e-9, abs=1e-12), key
    # submitted again: done, nothing new
    again = subprocess.run(cmd, cwd=ROOT, env=slurm, capture_output=True, text=True, timeout=300)
    assert "1-3: done before" in again.stdout


def test_plain_sbatch_runs_a_deck_on_two_ranks(slurm, tmp_path):
    # the job script as a user submits it by hand: two tasks, srun through PMIx, one MPI run
    out = tmp_path / "plain"
    cmd = ["sbatch", "--wait", "--ntasks=2", "--time=00:10:00", f"--output={tmp_path / 'slurm.out'}",
           f"--export=ALL,FLEXNET_LMP_AUTO={os.environ.get('LMP_AUTO', 'lmp_auto')}",
           "cases/common/run_deck.sbatch", "cases/parametric/in.1-3", "-var", "out", str(out)]
    for key, value in TINY:
        cmd += ["-var", key, value]
    proc = subprocess.run(cmd, cwd=ROOT, env=slurm, capture_output=True, text=True, timeout=600)
    assert proc.returncode == 0, proc.stderr + (tmp_path / "slurm.out").read_text()[-3000:]
    log = (out / "log.liggghts").read_text()
    assert "on 2 procs for" in log and (out / "restart.end").exists()
