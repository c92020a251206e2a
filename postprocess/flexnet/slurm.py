"""Running a deck as a Slurm job through the project's job script (cases/common/run_deck.sbatch):
the sbatch command, submitting it, and the job's state."""
import shutil
import subprocess


JOB_SCRIPT = "cases/common/run_deck.sbatch"   # the job script, relative to the repository root


def sbatch_command(name, nprocs, deck_args, log, workdir, exe, time=None, partition=None, account=None):
    """The sbatch command line that runs one deck (deck_args: the deck, then lmp_auto's
    arguments) through the project's job script (JOB_SCRIPT, the one a plain sbatch uses) on
    nprocs tasks, in workdir (the repository root), its output in log, with this lmp_auto;
    time (Slurm's format, e.g. 02:00:00), partition and account when given."""
    cmd = ["sbatch", "--parsable", f"--job-name={name}", f"--ntasks={nprocs}", f"--output={log}",
           f"--chdir={workdir}", f"--export=ALL,FLEXNET_LMP_AUTO={exe}"]
    for option, value in (("time", time), ("partition", partition), ("account", account)):
        if value:
            cmd.append(f"--{option}={value}")
    return cmd + [JOB_SCRIPT] + [str(a) for a in deck_args]


def submit(cmd):
    """Runs an sbatch command (sbatch_command); returns the job id, or raises with sbatch's
    message (OSError saying how to get Slurm where there is no sbatch)."""
    if shutil.which("sbatch") is None:
        raise OSError("no sbatch on PATH: this machine has no Slurm (on a cluster, load its module; here, "
                      "bash src_plugin/setup.sh --with cluster installs a one-node Slurm)")
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise RuntimeError(f"sbatch failed: {proc.stderr.strip()}")
    return proc.stdout.strip().split(";")[0]


def state(job_id):
    """A Slurm job's state and reason as squeue gives them ("PENDING (Priority)"), or "" once
    it has left the queue."""
    proc = subprocess.run(["squeue", "-h", "-j", job_id, "-o", "%T (%r)"], capture_output=True, text=True)
    return proc.stdout.strip() if proc.returncode == 0 else ""


def active(job_id):
    """Whether a Slurm job is still pending or running."""
    return state(job_id) != ""
