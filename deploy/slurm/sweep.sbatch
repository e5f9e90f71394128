#!/bin/bash
# A wishbone design study as a Slurm job array: 8 tasks, each computing one
# shard. `wishbone sweep` reads its slice from SLURM_ARRAY_TASK_ID,
# SLURM_ARRAY_TASK_MIN and SLURM_ARRAY_TASK_COUNT, so the array size is the
# shard count; every task must run the same sweep arguments.
#
#   jobid=$(sbatch --parsable deploy/slurm/sweep.sbatch)
#   sbatch --dependency=afterok:$jobid --wrap \
#       'wishbone merge sweep.parquet sweep-parts/part-*.parquet'
#
#SBATCH --job-name=wishbone-sweep
#SBATCH --array=0-7
#SBATCH --cpus-per-task=4
#SBATCH --mem=1G
#SBATCH --time=00:30:00
#SBATCH --output=sweep-parts/slurm-%A_%a.log

set -euo pipefail
mkdir -p sweep-parts
wishbone sweep scenes/thesis.toml \
    --vary quarter_car.spring_rate_n_per_m=1.5e5:6e5 \
    --vary damping.a1_per_s=0.5:8 \
    --vary quarter_car.body_mass_kg=600:900 \
    --lhs 100000 --seed 1 \
    --pareto comfort.rigid.80kmh.a_w_m_s2,comfort.rigid.80kmh.tire_load_rms_ratio \
    --threads "${SLURM_CPUS_PER_TASK:-1}" \
    --out "sweep-parts/part-${SLURM_ARRAY_TASK_ID}.parquet"
