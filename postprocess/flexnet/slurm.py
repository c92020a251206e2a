"""Running a deck as a Slurm job: the sbatch script, submitting it, and the job's state."""
import shlex
import shutil
import subprocess


def job_script(name, nprocs, cmd, log, workdir):
    """An sbatch script that runs cmd (a command line, as a list) in workdir on nprocs tasks,
    its output in log; inside the allocation Open MPI's mpirun places its ranks on the job's
    nodes."""
    return "\n".join([
        "#!/bin/sh",
        f"#SBATCH --job-name={name}",
        f"#SBATCH --ntasks={nprocs}",
        f"#SBATCH --output={log}",
        f"cd {shlex.quote(str(workdir))}",
        shlex.join(cmd),
        ""])


def submit(script):
    """Submits an sbatch script; returns the job id, or raises with sbatch's message (OSError
    saying how to get Slurm where there is no sbatch)."""
    if shutil.which("sbatch") is None:
        raise OSError("no sbatch on PATH: this machine has no Slurm (on a cluster, load its module; here, "
                      "bash src_plugin/setup.sh --with cluster installs a one-node Slurm)")
    proc = subprocess.run(["sbatch", "--parsable", str(script)], capture_output=True, text=True)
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
