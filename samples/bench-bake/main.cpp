// hatch-bench-bake: bake time of the default spec and of a small spec on the device it runs
// on, the CPU reference's time for the same specs (GPU and CPU bakes interleaved, so a change
// in the machine's load hits both alike), whether both agree, queue submissions, and the
// tone-accuracy, uniformity and level-coherence summary. Prints a table. With --job-steps N it
// also runs the default spec as a scheduled job advanced N step slots per "frame" (one
// submission each), the way a viewer would, and reports frames and total time. A benchmark,
// not a test.
//
//   hatch-bench-bake [--device auto|lavapipe|gpu|NAME] [--repeat N] [--profile] [--no-cpu]
//                    [--job-steps N] [--case default|small] [--progress]
#include "hatch/bake/baker.hpp"
#include "hatch/bake/gpu_baker.hpp"
#include "hatch/bake/metrics.hpp"
#include "hatch/context.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

using namespace hatch::bake;

namespace {

struct Options {
    std::string device = "auto";
    uint32_t repeat = 3;
    bool profile = false;
    bool cpu = true;
    uint32_t jobSteps = 0; ///< 0: no scheduled-job run
    std::string only;      ///< run only the case whose name starts with this
    bool progress = false; ///< pass a progress callback to bake() (as hatch-bake does)
};

struct Case {
    const char* name;
    TamSpec spec;
};

std::vector<Case> cases() {
    TamSpec small;
    small.finestSize = 128;
    small.levelCount = 4;
    small.toneCount = 8;
    return {{"default (16 tones, 256..16, 1000 cand.)", TamSpec{}},
            {"small (8 tones, 128..16, 1000 cand.)", small}};
}

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--device" && i + 1 < argc)
            o.device = argv[++i];
        else if (a == "--repeat" && i + 1 < argc)
            o.repeat = uint32_t(std::max(1, std::atoi(argv[++i])));
        else if (a == "--profile")
            o.profile = true;
        else if (a == "--no-cpu")
            o.cpu = false;
        else if (a == "--progress")
            o.progress = true;
        else if (a == "--case" && i + 1 < argc)
            o.only = argv[++i];
        else if (a == "--job-steps" && i + 1 < argc)
            o.jobSteps = uint32_t(std::max(1, std::atoi(argv[++i])));
        else {
            std::fprintf(stderr, "usage: hatch-bench-bake [--device auto|lavapipe|gpu|NAME] "
                                 "[--repeat N] [--profile] [--no-cpu] [--job-steps N] [--case "
                                 "default|small] [--progress]\n");
            return false;
        }
    }
    return true;
}

/// Uniformity of the same spec baked with one candidate per step (random placement).
double randomPlacementCv(const TamSpec& spec, const StrokeProfile& profile) {
    TamSpec random = spec;
    random.candidates = random.candidatesDark = 1;
    auto tam = bakeCpu(random, profile);
    return tam ? measureQuality(*tam).meanUniformityCv : 0.0;
}

/// The default spec as a job advanced `steps` slots per frame: one submission per frame, the
/// CPU polling (never waiting) between frames, as a viewer's frame loop would.
bool runScheduledJob(GpuBaker& baker, uint32_t steps) {
    const TamSpec spec;
    auto profile = resolveProfile(spec);
    if (!profile)
        return false;
    const auto start = std::chrono::steady_clock::now();
    auto job = baker.begin(spec, *profile);
    if (!job) {
        std::fprintf(stderr, "hatch-bench-bake: error: %s\n", job.error().message.c_str());
        return false;
    }
    uint32_t frames = 0;
    while (!job->done()) {
        auto p = job->advance({steps});
        if (!p) {
            std::fprintf(stderr, "hatch-bench-bake: error: %s\n", p.error().message.c_str());
            return false;
        }
        ++frames;
        if (!job->done()) {
            if (auto w = job->wait(); !w) // stands in for the rest of a frame
                return false;
        }
    }
    auto tam = job->finish();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const BakeTimings t = job->timings();
    std::printf("\nscheduled job, default spec: %u step slots per frame, %u frames (advance "
                "calls), %u submissions, %u steps, %.3f s in all, %.2f ms per frame%s\n",
                steps, frames, t.submissions, t.steps, seconds, 1e3 * seconds / frames,
                tam ? "" : " (FAILED)");
    return tam.ok();
}

} // namespace

int main(int argc, char** argv) {
    Options options;
    if (!parse(argc, argv, options))
        return 2;
    hatch::ContextOptions co;
    co.device = options.device;
    auto ctx = hatch::HeadlessContext::create(co);
    if (!ctx) {
        std::fprintf(stderr, "hatch-bench-bake: error: %s\n", ctx.error().message.c_str());
        return 1;
    }
    auto baker = GpuBaker::create(ctx->handles());
    if (!baker) {
        std::fprintf(stderr, "hatch-bench-bake: error: %s\n", baker.error().message.c_str());
        return 1;
    }
    const char* threads = std::getenv("LP_NUM_THREADS");
    std::printf("device: %s%s%s\n", ctx->deviceName().c_str(),
                ctx->isCpuDevice() ? " (CPU: a lavapipe figure is a CPU figure)" : "",
                threads ? (std::string(", LP_NUM_THREADS=") + threads).c_str() : "");
    std::printf("GPU time: best of %u bakes, wall clock, including upload and readback\n\n",
                options.repeat);
    std::printf("%-40s %9s %9s %6s %8s %8s %8s %8s %8s %7s\n", "spec", "gpu s", "cpu s", "equal",
                "strokes", "maxErr64", "maxErr<64", "unifCV", "vsRandom", "coher.");
    for (const Case& c : cases()) {
        if (!std::string(c.name).starts_with(options.only))
            continue;
        auto profile = resolveProfile(c.spec);
        if (!profile) {
            std::fprintf(stderr, "hatch-bench-bake: error: %s\n", profile.error().message.c_str());
            return 1;
        }
        // GPU and CPU bakes alternate, so both see the same machine load.
        double best = 1e30, cpuSeconds = 1e30;
        Tam gpuTam, cpuTam;
        uint32_t progressReports = 0;
        for (uint32_t r = 0; r < options.repeat; ++r) {
            uint32_t reports = 0;
            ProgressCallback onProgress;
            if (options.progress)
                onProgress = [&](const BakeProgress&) { ++reports; };
            auto tam = baker->bake(c.spec, *profile, onProgress);
            progressReports = reports;
            if (!tam) {
                std::fprintf(stderr, "hatch-bench-bake: error: %s\n", tam.error().message.c_str());
                return 1;
            }
            best = std::min(best, tam->bakeSeconds);
            gpuTam = std::move(*tam);
            if (!options.cpu)
                continue;
            auto cpu = bakeCpu(c.spec, *profile);
            if (!cpu) {
                std::fprintf(stderr, "hatch-bench-bake: error: %s\n", cpu.error().message.c_str());
                return 1;
            }
            cpuSeconds = std::min(cpuSeconds, cpu->bakeSeconds);
            cpuTam = std::move(*cpu);
        }
        const BakeTimings counts = baker->lastTimings();
        const char* equal = "-";
        if (options.cpu)
            equal =
                cpuTam.texels == gpuTam.texels && cpuTam.strokes == gpuTam.strokes ? "yes" : "NO";
        else
            cpuSeconds = 0;
        const TamQuality q = measureQuality(gpuTam);
        const double randomCv = randomPlacementCv(c.spec, *profile);
        std::printf("%-40s %9.3f %9.3f %6s %8zu %8.4f %9.4f %8.3f %7.2fx %7.3f\n", c.name, best,
                    cpuSeconds, equal, gpuTam.strokes.size(), q.maxErrorLarge, q.maxErrorSmall,
                    q.meanUniformityCv, randomCv > 0 ? q.meanUniformityCv / randomCv : 0.0,
                    q.meanLevelCoherence);
        std::printf("%-40s mode: blocking bake() (GPU-driven job, own submissions); steps %u, "
                    "slots recorded %u, queue submissions %u; gpu/cpu %.2fx\n",
                    "", counts.steps, counts.slots, counts.submissions,
                    cpuSeconds > 0 ? best / cpuSeconds : 0.0);
        if (options.progress)
            std::printf("%-40s with a progress callback: %u progress reports\n", "",
                        progressReports);
        if (options.profile) {
            GpuBakeOptions bo;
            bo.profile = true;
            auto tam = baker->bake(c.spec, *profile, {}, bo);
            if (tam) {
                const BakeTimings& t = baker->lastTimings();
                std::printf("%-40s profiled run %.3f s: control %.3f, pyramid %.3f, score %.3f, "
                            "select %.3f, draw %.3f s (timestamps slow CPU drivers down)\n",
                            "", tam->bakeSeconds, t.controlSeconds, t.pyramidSeconds,
                            t.scoreSeconds, t.selectSeconds, t.drawSeconds);
            }
        }
    }
    if (options.jobSteps > 0 && !runScheduledJob(*baker, options.jobSteps))
        return 1;
    std::printf("\nmaxErr64 / maxErr<64: worst |measured - target| tone of cells >= 64 px / "
                "smaller cells\nunifCV: mean coefficient of variation of local darkness "
                "(sigma = size/16, cells >= 64 px lighter than 0.5)\nvsRandom: unifCV relative "
                "to the same spec baked with 1 candidate per step\ncoher.: mean correlation "
                "of each level with the next finer level box-filtered to its size\n");
    return 0;
}
