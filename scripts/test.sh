#!/usr/bin/env bash
# Builds and runs every test: the ci preset (warnings are errors) on lavapipe under the
# validation layers, then the whole suite again under ASan + UBSan, then every libFuzzer
# target for a bounded time (scripts/fuzz.sh; HATCH_SKIP_FUZZ=1 skips it).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
export VK_ICD_FILENAMES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
jobs=$(nproc)

cmake --preset ci >/dev/null
cmake --build --preset ci -j "$jobs"
ctest --preset ci -j "$jobs"

if [ "${HATCH_SKIP_ASAN:-0}" != "1" ]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan -j "$jobs"
  # Every suite under ASan + UBSan. LeakSanitizer is off for this pass only: Mesa's lavapipe
  # (LLVM's JIT frame registration) and the Vulkan loader leak at exit from libraries the
  # loader has already unloaded, so their stacks cannot be symbolised or suppressed by name.
  ASAN_OPTIONS=detect_leaks=0 ctest --preset asan -j "$jobs"
  # Leak detection stays on for every suite that never loads the Vulkan driver (the only
  # suppression, tests/lsan.supp, names one leak inside OpenImageIO's PNG reader; full
  # unwinding so that suppressions see the library frames).
  ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0 LSAN_OPTIONS="suppressions=$(pwd)/tests/lsan.supp" ctest --preset asan -j "$jobs" \
    -R '^(SpecText|Ktx2|AtomicFile|Metrics|ContactSheet|Report(Json|Table)|StrokeProfileLoad|Uniformity|Assets|AssetsSkin|AssetsSkinConvert|SkinValidation|PipelineVariants|LightPacking|HostileSpec|HostileReaders|HostileKtx2|FileSet|MessageText|HostileModels|HostileTextures)\.'
fi

if [ "${HATCH_SKIP_FUZZ:-0}" != "1" ]; then
  bash scripts/fuzz.sh
fi
