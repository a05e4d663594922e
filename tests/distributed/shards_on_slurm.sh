#!/usr/bin/env bash
# A study run as a 2-task Slurm job array on a single-node cluster started for
# the test (slurm_cluster.sh), then merged by a job that depends on the
# array, equals the unsharded study byte for byte. Skipped (77) when not root
# or without Slurm's packages.
set -euo pipefail
wb=$(realpath "$1")
out=$(realpath -m "$2")
here=$(cd "$(dirname "$0")" && pwd)
source "$here/study_shards.sh"
rm -rf "$out" && mkdir -p "$out"
cluster=$out/cluster
trap 'bash "$here/slurm_cluster.sh" stop "$cluster"' EXIT
environment=$(bash "$here/slurm_cluster.sh" start "$cluster") || exit $?
eval "$environment"
run_unsharded "$wb" "$out"

cat > "$out/shard.sbatch" <<SCRIPT
#!/bin/bash
#SBATCH --job-name=whiskerbench-shard
#SBATCH --output=$out/shard-%a.log
exec "$wb" ${grid[*]} --shard "\$SLURM_ARRAY_TASK_ID/\$SLURM_ARRAY_TASK_COUNT" -o "$out/slurm_study"
SCRIPT
array=$(sbatch --parsable --array=1-2 "$out/shard.sbatch")
sbatch --wait --quiet --dependency="afterok:$array" --job-name=whiskerbench-merge --output="$out/merge.log" \
  --wrap "\"$wb\" merge \"$out/merged\" \"$out/slurm_study\"" || { cat "$out"/*.log; exit 1; }
same_as_unsharded "$wb" "$out" "$out/merged"
echo "a 2-task Slurm job array and a dependent merge job give the unsharded study's bytes"
