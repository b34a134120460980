#!/bin/bash
# egress sweep as a Slurm job array: one shard of examples/plan.ron per task (README, "Commands").
# Submit from the repository root after `cargo build --release`:  sbatch examples/sweep.slurm
# then join the shards:  target/release/egress merge study/shard-* --out study/merged
#SBATCH --array=1-4 --cpus-per-task=2
target/release/egress sweep --plan examples/plan.ron --jobs 2 --shard "${SLURM_ARRAY_TASK_ID}/4" --out "study/shard-${SLURM_ARRAY_TASK_ID}"
