#!/bin/bash
# A wishbone design study as a Slurm job array: one task per shard.
# `wishbone sweep` reads its slice from SLURM_ARRAY_TASK_ID,
# SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT, so the array's size is the
# shard count; every task runs the same sweep arguments.
#
# Submit from the folder that holds `scenes/` (the repository, or a copy of
# it), with `wishbone` on the PATH: the array and the merge that runs once
# every task has succeeded, in one line:
#
#   jobid=$(sbatch --parsable deploy/slurm/sweep.sbatch) && sbatch --dependency=afterok:$jobid deploy/slurm/merge.sbatch
#
# Where things go (all relative to the submit folder, which exists before
# any task starts, so Slurm can open the logs):
#   wishbone-sweep-<job>_<task>.log    each task's log
#   $WISHBONE_PARTS/part-<task>.parquet each task's shard (default sweep-parts/)
#   sweep.parquet                      the merged study (deploy/slurm/merge.sbatch)
#
# The study's size and inputs without editing this file: environment
# variables, which sbatch passes to the tasks (its default --export=ALL):
#   WISHBONE_LHS    Latin-hypercube variants (default 100000)
#   WISHBONE_SEED   its seed (default 1)
#   WISHBONE_SCENE  the base scene (default scenes/thesis.toml)
#   WISHBONE_PARTS  the shard folder (default sweep-parts)
# The #SBATCH lines below are defaults: sbatch's own command-line options
# override them, e.g. a 4-task array of one CPU each:
#
#   WISHBONE_LHS=2000 sbatch --parsable --array=0-3 --cpus-per-task=1 deploy/slurm/sweep.sbatch
#
# Run without Slurm (`bash deploy/slurm/sweep.sbatch`) it computes the whole
# study in one process into sweep.parquet: the file the merged shards equal,
# byte for byte.
#
#SBATCH --job-name=wishbone-sweep
#SBATCH --array=0-7
#SBATCH --cpus-per-task=4
#SBATCH --mem=1G
#SBATCH --time=00:30:00
#SBATCH --output=wishbone-sweep-%A_%a.log

set -euo pipefail
parts="${WISHBONE_PARTS:-sweep-parts}"
if [ -n "${SLURM_ARRAY_TASK_ID:-}" ]; then
    mkdir -p "$parts"
    out="$parts/part-${SLURM_ARRAY_TASK_ID}.parquet"
else
    out=sweep.parquet
fi
wishbone sweep "${WISHBONE_SCENE:-scenes/thesis.toml}" \
    --vary quarter_car.spring_rate_n_per_m=1.5e5:6e5 \
    --vary damping.a1_per_s=0.5:8 \
    --vary quarter_car.body_mass_kg=600:900 \
    --lhs "${WISHBONE_LHS:-100000}" --seed "${WISHBONE_SEED:-1}" \
    --pareto comfort.rigid.80kmh.a_w_m_s2,comfort.rigid.80kmh.tire_load_rms_ratio \
    --threads "${SLURM_CPUS_PER_TASK:-$(nproc)}" \
    --out "$out"
