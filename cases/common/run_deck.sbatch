#!/bin/bash
# One deck of liggghts-flexnet as a Slurm job: the script a plain sbatch and `flexnet sweep
# --slurm` both submit. From the repository root:
#
#   sbatch --ntasks=16 --time=02:00:00 --partition=NAME --account=NAME \
#       cases/common/run_deck.sbatch cases/full_scale/in.barrier -var seed_grains 1000033
#
# sbatch's options win over the defaults below (one task, 4 hours; the partition and the
# account are the cluster's: give them, or the cluster's defaults apply). srun starts the ranks
# (Open MPI through PMIx; FLEXNET_SRUN_MPI names another of `srun --mpi=list`), lmp_auto is
# this checkout's (.venv/bin/lmp_auto) unless FLEXNET_LMP_AUTO names another, and the job runs
# in the folder it was submitted from, the repository root, where the decks' paths start.
#SBATCH --job-name=flexnet
#SBATCH --ntasks=1
#SBATCH --time=04:00:00
#SBATCH --output=slurm-%j.out
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "run_deck.sbatch: give the deck and lmp_auto's arguments (sbatch cases/common/run_deck.sbatch DECK ...)" >&2
  exit 2
fi
exe="${FLEXNET_LMP_AUTO:-.venv/bin/lmp_auto}"
deck="$1"
shift
exec srun --mpi="${FLEXNET_SRUN_MPI:-pmix}" "$exe" -in "$deck" "$@"
