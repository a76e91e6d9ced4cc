#!/usr/bin/env bash
# A Slurm job array for the paper's protocol: one `nasdqn train` per task,
# 5 agents x 3 seeds = 15 tasks, all writing into one shared results
# directory. Submit from the repository root after building the app
# (cmake -S . -B build/run -DCMAKE_BUILD_TYPE=Release && cmake --build build/run):
#
#   sbatch tools/sweep-slurm.sbatch                 # results in results-slurm/
#   OUT=/scratch/me/nasdqn sbatch tools/sweep-slurm.sbatch
#
# When every task has finished:  build/run/apps/nasdqn report results-slurm
# A task that was killed (time limit, preemption) resumes from its
# checkpoint when resubmitted: the script passes --resume when the run's
# checkpoint exists.
#SBATCH --job-name=nasdqn
#SBATCH --array=0-14
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=02:00:00
#SBATCH --output=slurm-nasdqn-%A_%a.out
set -euo pipefail
agents=(nas random small medium large)
seeds=(1 2 3)
task=${SLURM_ARRAY_TASK_ID:?run this under sbatch}
agent=${agents[$((task / ${#seeds[@]}))]}
seed=${seeds[$((task % ${#seeds[@]}))]}
out=${OUT:-results-slurm}
bin=${NASDQN_BIN:-build/run/apps/nasdqn}
resume=()
[ -f "$out/checkpoints/$agent-seed$seed.ckpt" ] && resume=(--resume)
exec "$bin" train --agent "$agent" --seed "$seed" --episodes 2000 --interval 200 --out "$out" "${resume[@]}"
