#!/usr/bin/env bash
# Runs every libFuzzer target of a fuzz build for a fixed time each, from seed corpora made of
# the shipped files, two targets at a time (CI: 2 cores).
#
#   tests/fuzz/run.sh FUZZ_BUILD HOST_BUILD SECONDS [WORK]
#
# FUZZ_BUILD: a build configured with `cmake -C cmake/presets/fuzz.cmake` (targets in fuzz/).
# HOST_BUILD: any build of the host (bin/mimic, its plugins, tests/fixtures), used to make the
#   seeds: the pipelines and robot descriptions of configs/, every plugin's parameter schema
#   (`mimic describe --schema`), the CSV files and a model of each encoder from `mimic run` on
#   the paper's Fig. 3 pipelines (configs/pipelines/fig3_<encoder>.toml), the smallest MAT-files of ../shared/data, a small fixture library.
# WORK (default build-fuzz-work): WORK/<target>/corpus grows across runs (kept: a longer run
#   starts where the last one stopped); findings land in WORK/<target>/ as crash-*, leak-*,
#   timeout-* or oom-* and fail the script. WORK/summary.tsv: target, seconds, executions,
#   corpus files.
set -euo pipefail
shopt -s nullglob
fuzz_build=$(realpath "$1")
host_build=$(realpath "$2")
seconds=$3
work=$(realpath -m "${4:-build-fuzz-work}")
source_dir=$(realpath "$(dirname "$0")/../..")
shared_data="${MIMIC_SHARED_DATA:-$source_dir/../shared/data}"
mimic="$host_build/bin/mimic"
mkdir -p "$work"

# ---- seeds ----
seeds="$work/seeds"
rm -rf "$seeds"
mkdir -p "$seeds"/{pipeline,param_schema,csv,mat,plugin_file,plugin_descriptor,robot_description}
cp "$source_dir"/configs/pipelines/*.toml "$seeds/pipeline/"
cp "$source_dir"/configs/robots/*.urdf "$seeds/robot_description/"
plugin_ids=$("$mimic" -q plugins | awk '$1 ~ /^(encoder|controller|robot)$/ {print $2}' | sort -u)
[ -n "$plugin_ids" ] || { echo "run.sh: $mimic lists no plugins"; exit 1; }
for id in $plugin_ids; do
  "$mimic" -q describe "$id" --schema > "$seeds/param_schema/$id.toml"
done
for section in data reproduction perturbation output; do
  "$mimic" -q describe "$section" --schema > "$seeds/param_schema/$section.toml"
done
runs="$work/seed-runs"
rm -rf "$runs"
mkdir -p "$runs"
for encoder in hmm tgmr dmp lwr lwpr; do
  mkdir -p "$seeds/model_$encoder"
  (cd "$runs" && "$mimic" -q run "$source_dir/configs/pipelines/fig3_$encoder.toml" \
     --out "$encoder" --set output.save_model=true > /dev/null)
  cp "$runs/$encoder/model.json" "$seeds/model_$encoder/"
done
# The CSV files cut to their first rows: small seeds keep the fuzzer fast.
head -n 40 "$runs/hmm/demos.csv" > "$seeds/csv/demos.csv"
head -n 40 "$runs/hmm/reproductions.csv" > "$seeds/csv/reproductions.csv"
# (None when ../shared/data is absent: the MAT target then starts from nothing.)
for f in "$shared_data"/letters/*.mat "$shared_data"/lasa/*.mat; do
  echo "$(stat -c %s "$f") $f"
done | sort -n | head -n 2 | while read -r _ f; do cp "$f" "$seeds/mat/"; done
cp "$host_build/tests/fixtures/mimic_controller_missing_function.so" "$seeds/plugin_file/" 2>/dev/null ||
  cp "$host_build"/lib/mimic/plugins/mimic_controller_velocity.so "$seeds/plugin_file/"
printf 'x' > "$seeds/plugin_descriptor/one_byte"

# ---- runs ----
run_one() {
  local target=$1 name=${1#fuzz_}
  local dir="$work/$target"
  mkdir -p "$dir/corpus"
  rm -f "$dir/summary.tsv"
  local start=$SECONDS
  # A leak inside urdfdom on a failed parse is upstream's (lsan.supp says which).
  export LSAN_OPTIONS="suppressions=$source_dir/tests/fuzz/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1"
  # -timeout: one input; -rss_limit_mb: the whole process; stdout closed (loggers), stderr kept.
  if ! (cd "$dir" && "$fuzz_build/fuzz/$target" "$dir/corpus" "$seeds/$name" \
          -max_total_time="$seconds" -timeout=30 -rss_limit_mb=4096 -close_fd_mask=1 \
          -print_final_stats=1 -artifact_prefix="$dir/" > "$dir/log" 2>&1); then
    echo "FAIL $target (findings and log in $dir):"
    grep -E "ERROR|SUMMARY|==[0-9]+==|Test unit written" "$dir/log" | head -20
    return 1
  fi
  local runs_done
  runs_done=$(awk '/stat::number_of_executed_units:/ {print $2}' "$dir/log" | tail -n 1)
  printf '%s\t%s\t%s\t%s\n' "$target" "$((SECONDS - start))" "${runs_done:-0}" \
    "$(find "$dir/corpus" -type f | wc -l)" > "$dir/summary.tsv"
  echo "ok   $target: ${runs_done:-0} executions in $((SECONDS - start)) s"
}

targets=()
for t in "$fuzz_build"/fuzz/fuzz_*; do targets+=("$(basename "$t")"); done
[ ${#targets[@]} -gt 0 ] || { echo "no fuzz targets in $fuzz_build/fuzz"; exit 1; }
failed=0
pids=()
for target in "${targets[@]}"; do
  run_one "$target" & pids+=($!)
  if [ ${#pids[@]} -ge 2 ]; then
    wait "${pids[0]}" || failed=1
    pids=("${pids[@]:1}")
  fi
done
for pid in "${pids[@]}"; do wait "$pid" || failed=1; done
printf 'target\tseconds\texecutions\tcorpus\n' > "$work/summary.tsv"
for f in "$work"/fuzz_*/summary.tsv; do cat "$f" >> "$work/summary.tsv"; done
awk -F'\t' '{printf "%-24s %8s %12s %8s\n", $1, $2, $3, $4}' "$work/summary.tsv"
exit $failed
