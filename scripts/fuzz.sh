#!/usr/bin/env bash
# Builds the libFuzzer targets (preset fuzz: clang-14, ASan + UBSan), makes their seed corpora
# and runs each for HATCH_FUZZ_SECONDS (default 25) seconds. Fails on the first crash, leak,
# sanitizer report or timeout; the reproducer is left in build/fuzz/crashes/TARGET/. Prints
# each target's executions per second and coverage (libFuzzer's cov: and ft: counts).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${HATCH_FUZZ_SECONDS:-25}
targets=(fuzz_ktx2 fuzz_spec_text fuzz_stroke_image fuzz_scene_json fuzz_light_value
         fuzz_model_prescan)

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)" --target "${targets[@]}"
bash scripts/fuzz-corpus.sh build/fuzz/corpus >/dev/null

export ASAN_OPTIONS=detect_leaks=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export LSAN_OPTIONS="suppressions=$(pwd)/tests/lsan.supp"
for target in "${targets[@]}"; do
  work=build/fuzz/work/$target
  crashes=build/fuzz/crashes/$target
  rm -rf "$work" && mkdir -p "$work" "$crashes"
  log=build/fuzz/$target.log
  # -rss_limit_mb: the readers' own limits keep far below it; -timeout: one input, seconds.
  if ! "build/fuzz/fuzz/$target" "$work" "build/fuzz/corpus/$target" \
      -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2560 -max_len=65536 \
      -artifact_prefix="$crashes/" -print_final_stats=1 >"$log" 2>&1; then
    tail -n 60 "$log"
    echo "fuzz: $target failed; reproducer in $crashes/" >&2
    exit 1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  echo "fuzz: $target: ${runs:-?} runs in ${seconds} s (${rate:-?}/s), coverage ${cov:-?} edges, ${ft:-?} features"
done
