#!/bin/sh
# A musco batch manifest as a Slurm job array, by hand (`musco batch MANIFEST --slurm` writes and
# submits the same script for you). One array task per shard: task I runs shard I of N.
#   N=8; sbatch --array=1-$N --export=ALL,MANIFEST=$PWD/batch.toml,SHARDS=$N musco-batch.sbatch
#   musco batch batch.toml --collect        # once every task has finished
# The results folder (the manifest's `results`) must be on a file system every node sees.
#SBATCH --job-name=musco-batch
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=musco-batch-%A_%a.log
: "${MANIFEST:?set MANIFEST to the manifest's absolute path}"
: "${SHARDS:?set SHARDS to the number of array tasks}"
exec "${MUSCO:-musco}" batch "$MANIFEST" --shard "$SLURM_ARRAY_TASK_ID/$SHARDS" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}"
