// hatch-bench-draw: the cost of many draw items with many materials and TAMs. One frame of
// 1,000 items (spheres, tori, knots) with 16 materials over 4 TAMs at 1280×720, against the same
// items with one material and one TAM, interleaved frame by frame: the CPU time draw() takes to
// record, and the GPU time from timestamps around it. The 16 materials differ in TAM, lookup
// source, combine, colours and tiling (one tone mode, so the GPU ratio is the cost of switching);
// a third case also mixes the four tone modes (each mode's own cost shows there). A benchmark,
// not a test.
//
//   hatch-bench-draw [--device auto|lavapipe|gpu|NAME] [--frames N] [--items N]
#include "many_items.hpp"

#include "hatch/bake/baker.hpp"
#include "hatch/context.hpp"
#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"
#include "hatch/samples/frame_timer.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

using namespace hatch;

namespace {

struct Options {
    std::string device = "auto";
    uint32_t frames = 15;
    uint32_t items = 1000;
};

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--device" && i + 1 < argc)
            o.device = argv[++i];
        else if (a == "--frames" && i + 1 < argc)
            o.frames = uint32_t(std::max(1, std::atoi(argv[++i])));
        else if (a == "--items" && i + 1 < argc)
            o.items = uint32_t(std::max(1, std::atoi(argv[++i])));
        else {
            std::fprintf(stderr, "usage: hatch-bench-draw [--device auto|lavapipe|gpu|NAME] "
                                 "[--frames N] [--items N]\n");
            return false;
        }
    }
    return true;
}

int fail(const std::string& message) {
    std::fprintf(stderr, "hatch-bench-draw: error: %s\n", message.c_str());
    return 1;
}

/// Four small TAMs of different styles (CPU reference bakes: quick, and the benchmark is about
/// drawing, not baking).
std::vector<bake::Tam> bakeTams() {
    const bake::HatchStyle styles[] = {bake::HatchStyle::Parallel, bake::HatchStyle::Cross90,
                                       bake::HatchStyle::Cross45, bake::HatchStyle::Cross25};
    std::vector<bake::Tam> tams;
    for (bake::HatchStyle style : styles) {
        bake::TamSpec spec;
        spec.style = style;
        spec.finestSize = 128;
        spec.levelCount = 4;
        spec.toneCount = 8;
        spec.candidates = spec.candidatesDark = 50;
        auto tam = bake::bakeCpu(spec, bake::builtinPenProfile());
        if (tam)
            tams.push_back(std::move(*tam));
    }
    return tams;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    Options options;
    if (!parse(argc, argv, options))
        return 2;
    ContextOptions co;
    co.device = options.device;
    auto ctx = HeadlessContext::create(co);
    if (!ctx)
        return fail(ctx.error().message);
    const DeviceHandles& h = ctx->handles();
    const std::vector<bake::Tam> baked = bakeTams();
    if (baked.size() != 4)
        return fail("could not bake the benchmark's TAMs");
    RendererDesc desc;
    auto renderer = Renderer::create(h, desc);
    if (!renderer)
        return fail(renderer.error().message);
    std::vector<TamId> tams;
    for (const bake::Tam& tam : baked) {
        auto id = renderer->createTam(bake::toTamTexture(tam));
        if (!id)
            return fail(id.error().message);
        tams.push_back(*id);
    }
    std::vector<MeshId> meshes;
    size_t triangles = 0;
    for (const MeshData& mesh :
         {makeSphere(24, 12), makeTorus(32, 16, 0.7f, 0.3f), makeTrefoilKnot(96, 8)}) {
        auto id = renderer->uploadMesh(mesh);
        if (!id)
            return fail(id.error().message);
        meshes.push_back(*id);
        triangles += mesh.indices.size() / 3;
    }
    constexpr uint32_t kMaterials = 16;
    const std::vector<Material> many = bench::manyMaterials(kMaterials, tams, false);
    const std::vector<Material> manyTones = bench::manyMaterials(kMaterials, tams, true);
    const std::vector<Material> one = {many[0]};
    const std::vector<DrawItem> manyItems = bench::manyItems(options.items, meshes, kMaterials);
    const std::vector<DrawItem> oneItems = bench::manyItems(options.items, meshes, 1);

    Light lights[2];
    lights[0].direction[0] = -0.5f;
    lights[0].direction[1] = -0.6f;
    lights[0].direction[2] = -0.6f;
    lights[1].type = LightType::Point;
    lights[1].position[2] = 6.0f;
    lights[1].range = 60.0f;
    lights[1].intensity = 0.5f;
    for (const auto* set : {&many, &manyTones, &one})
        if (auto r = renderer->prepare(*set, lights); !r)
            return fail(r.error().message);

    auto target = Offscreen::create(h, 1280, 720);
    if (!target)
        return fail(target.error().message);
    auto timer = samples::FrameTimer::create(h);
    if (!timer)
        return fail(timer.error().message);

    std::printf("device: %s%s\n", ctx->deviceName().c_str(),
                ctx->isCpuDevice() ? " (CPU: a lavapipe figure is a CPU figure)" : "");
    std::printf("scene: %u items (3 meshes, %zu triangles each on average), 2 lights, 1280x720, "
                "%u frames per case (median)\n\n",
                options.items, triangles / 3, options.frames);

    struct Case {
        const char* name;
        const std::vector<Material>* materials;
        const std::vector<DrawItem>* items;
        std::vector<double> record, gpu;
    };
    Case cases[] = {{"16 materials, 4 TAMs", &many, &manyItems, {}, {}},
                    {"1 material, 1 TAM", &one, &oneItems, {}, {}},
                    {"16 mat., 4 TAMs, 4 tones", &manyTones, &manyItems, {}, {}}};
    const Camera camera = bench::manyItemsCamera(options.items);
    uint64_t frameIndex = 0;
    for (uint32_t f = 0; f < options.frames + 1; ++f) { // frame 0 warms up
        for (Case& c : cases) {
            FrameParams frame;
            frame.camera = camera;
            frame.lights = lights;
            frame.ambientStrength = 0.1f;
            frame.materials = *c.materials;
            frame.frameIndex = frameIndex++;
            double recordMs = 0;
            Result<void> drawn;
            auto pixels = target->render([&](VkCommandBuffer cmd) {
                timer->begin(cmd);
                const auto start = std::chrono::steady_clock::now();
                drawn = renderer->draw(cmd, target->target(), frame, *c.items);
                recordMs = std::chrono::duration<double, std::milli>(
                               std::chrono::steady_clock::now() - start)
                               .count();
                timer->end(cmd);
            });
            if (!drawn)
                return fail(drawn.error().message);
            if (!pixels)
                return fail(pixels.error().message);
            const double gpuMs = timer->milliseconds();
            if (f == 0)
                continue;
            c.record.push_back(recordMs);
            c.gpu.push_back(gpuMs);
        }
    }
    std::printf("%-24s %12s %12s %10s\n", "case", "record ms", "gpu ms", "gpu ratio");
    const double baseGpu = median(cases[1].gpu);
    for (Case& c : cases)
        std::printf("%-24s %12.3f %12.2f %9.2fx\n", c.name, median(c.record), median(c.gpu),
                    median(c.gpu) / baseGpu);
    std::printf("\nrecord ms: CPU time of one draw() call recording every item (median); gpu "
                "ms: timestamps around it (median). Cases interleaved frame by frame.\n");
    return 0;
}
