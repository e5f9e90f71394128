#!/bin/bash
# The merge of a wishbone sweep's shards (deploy/slurm/sweep.sbatch), run as
# a job that depends on the array: `afterok` starts it only when every task
# has succeeded; if one fails it stays pending (DependencyNeverSatisfied)
# until cancelled, and `wishbone merge` run by hand on the shards that exist
# names the variant ids that are missing.
#
#   jobid=$(sbatch --parsable deploy/slurm/sweep.sbatch) && sbatch --dependency=afterok:$jobid deploy/slurm/merge.sbatch
#
# WISHBONE_PARTS (default sweep-parts) must be what the array was given.
#
#SBATCH --job-name=wishbone-merge
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=00:10:00
#SBATCH --output=wishbone-merge-%j.log

set -euo pipefail
wishbone merge sweep.parquet "${WISHBONE_PARTS:-sweep-parts}"/part-*.parquet
