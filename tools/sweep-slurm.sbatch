#!/usr/bin/env bash
# A Slurm job array for a study: one `nasdqn train` per task (agent x
# seed), all writing into one shared results directory. The study is set
# by environment variables (sbatch passes the submitting shell's
# environment to the tasks); the defaults are the paper's protocol:
#
#   AGENTS    comma list of agents               nas,random,small,medium,large
#   SEEDS     N (seeds 1..N) or a comma list      3
#   EPISODES  episodes per run                    2000
#   INTERVAL  episodes between architecture updates  200
#   SET       space-separated name=value library parameters (--set), e.g.
#             "transfer.mode=preserve dqn.gamma=0.98"   (none)
#   OUT       the shared results directory        results-slurm
#   NASDQN_BIN  the app                           build/run/apps/nasdqn
#
# The array must have one task per agent x seed: the default 0-14 fits the
# paper's 5 x 3; for another study ask the script for the range:
#
#   AGENTS=nas,nas-fp,medium SEEDS=10 bash tools/sweep-slurm.sbatch --array     # prints 0-29
#   AGENTS=nas,nas-fp,medium SEEDS=10 sbatch --array=0-29 tools/sweep-slurm.sbatch
#
# Submit from the repository root after building the app
# (cmake -S . -B build/run -DCMAKE_BUILD_TYPE=Release && cmake --build build/run).
# When every task has finished:  build/run/apps/nasdqn report results-slurm
#
# Every task runs with --resume, which starts a run that has not begun and
# continues one that was killed (time limit, preemption, node failure,
# kill -9) from its checkpoint, bit-identically; resubmitting the array
# after a partial failure redoes only what is missing. Tasks that start at
# once are safe: config.json is created by the first and checked by the
# others, and a run's lock keeps a duplicate task from writing its files.
#SBATCH --job-name=nasdqn
#SBATCH --array=0-14
#SBATCH --cpus-per-task=1
#SBATCH --mem=1G
#SBATCH --time=02:00:00
#SBATCH --output=slurm-nasdqn-%A_%a.out
set -euo pipefail
IFS=, read -r -a agents <<<"${AGENTS:-nas,random,small,medium,large}"
seeds_text=${SEEDS:-3}
if [[ $seeds_text =~ ^[0-9]+$ ]]; then
  seeds=($(seq 1 "$seeds_text"))
else
  IFS=, read -r -a seeds <<<"$seeds_text"
fi
tasks=$(( ${#agents[@]} * ${#seeds[@]} ))
if [ "${1:-}" = "--array" ]; then
  echo "0-$((tasks - 1))"
  exit 0
fi
task=${SLURM_ARRAY_TASK_ID:?run this under sbatch (or with --array to print the array range)}
if [ -n "${SLURM_ARRAY_TASK_MAX:-}" ] && [ "$SLURM_ARRAY_TASK_MAX" -ne $((tasks - 1)) ]; then
  echo "sweep-slurm: the array ends at $SLURM_ARRAY_TASK_MAX but ${#agents[@]} agents x ${#seeds[@]} seeds need 0-$((tasks - 1)) (sbatch --array=0-$((tasks - 1)))" >&2
  exit 2
fi
if [ "$task" -ge "$tasks" ]; then
  echo "sweep-slurm: task $task is outside 0-$((tasks - 1))" >&2
  exit 2
fi
agent=${agents[$((task / ${#seeds[@]}))]}
seed=${seeds[$((task % ${#seeds[@]}))]}
sets=()
for kv in ${SET:-}; do sets+=(--set "$kv"); done
exec "${NASDQN_BIN:-build/run/apps/nasdqn}" train --agent "$agent" --seed "$seed" --episodes "${EPISODES:-2000}" \
  --interval "${INTERVAL:-200}" "${sets[@]}" --out "${OUT:-results-slurm}" --resume
