// hatch-bench-render: frame time of the sample scene (a trefoil knot of >= 50k triangles lit
// by 3 lights) at 1280×720, in each tone-evaluation mode and in plain Phong, in the same run,
// on the device it runs on: GPU time from timestamps around draw(), and wall time per frame
// (record + submit + wait). A benchmark, not a test.
//
//   hatch-bench-render [--device auto|lavapipe|gpu|NAME] [--frames N] [--size WxH]
//                      [--segments N]   (knot tessellation; 1024 → 65,536 triangles)
#include "hatch/bake/baker.hpp"
#include "hatch/context.hpp"
#include "hatch/mesh.hpp"
#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"
#include "hatch/vk/dispatch.hpp"
#include "hatch/vk/unique.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>
#include <vector>

using namespace hatch;

namespace {

struct Options {
    std::string device = "auto";
    uint32_t frames = 20;
    uint32_t width = 1280, height = 720;
    uint32_t segments = 1024; ///< knot segments along the curve (× 32 around × 2 triangles)
};

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--device" && i + 1 < argc) {
            o.device = argv[++i];
        } else if (a == "--frames" && i + 1 < argc) {
            o.frames = uint32_t(std::max(1, std::atoi(argv[++i])));
        } else if (a == "--segments" && i + 1 < argc) {
            o.segments = uint32_t(std::max(3, std::atoi(argv[++i])));
        } else if (a == "--size" && i + 1 < argc &&
                   std::sscanf(argv[++i], "%ux%u", &o.width, &o.height) == 2 && o.width > 0 &&
                   o.height > 0) {
        } else {
            std::fprintf(stderr, "usage: hatch-bench-render [--device auto|lavapipe|gpu|NAME] "
                                 "[--frames N] [--size WxH] [--segments N]\n");
            return false;
        }
    }
    return true;
}

int fail(const std::string& message) {
    std::fprintf(stderr, "hatch-bench-render: error: %s\n", message.c_str());
    return 1;
}

std::vector<Light> sceneLights() {
    Light key;
    key.direction[0] = -0.5f;
    key.direction[1] = -0.7f;
    key.direction[2] = -0.5f;
    key.intensity = 0.9f;
    Light fill;
    fill.type = LightType::Point;
    fill.position[0] = 2.0f;
    fill.position[1] = 0.5f;
    fill.position[2] = 2.0f;
    fill.intensity = 0.5f;
    fill.attenuationStart = 1.0f;
    fill.range = 6.0f;
    Light rim;
    rim.type = LightType::Point;
    rim.position[0] = -2.0f;
    rim.position[1] = 1.5f;
    rim.position[2] = -1.5f;
    rim.intensity = 0.4f;
    rim.attenuationStart = 1.0f;
    rim.range = 6.0f;
    return {key, fill, rim};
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
    auto renderer = Renderer::create(h);
    if (!renderer)
        return fail(renderer.error().message);
    bake::TamSpec spec; // the default TAM, baked on the CPU so the benchmark starts anywhere
    spec.toneCount = 8;
    spec.candidates = spec.candidatesDark = 100;
    auto tam = bake::bakeCpu(spec, bake::builtinPenProfile());
    if (!tam)
        return fail(tam.error().message);
    if (auto r = renderer->setTam({tam->finestSize, tam->toneCount, tam->mipCount, tam->texels});
        !r)
        return fail(r.error().message);
    const MeshData knot = makeTrefoilKnot(options.segments, 32);
    auto mesh = renderer->uploadMesh(knot);
    if (!mesh)
        return fail(mesh.error().message);
    auto target = Offscreen::create(h, options.width, options.height);
    if (!target)
        return fail(target.error().message);

    auto fn = vk::loadDispatch(h);
    if (!fn)
        return fail(fn.error().message);
    VkPhysicalDeviceProperties props{};
    fn->vkGetPhysicalDeviceProperties(h.physicalDevice, &props);
    const vk::DeviceRef device{h.device, &*fn, nullptr};
    VkQueryPoolCreateInfo queryInfo{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    queryInfo.queryType = VK_QUERY_TYPE_TIMESTAMP;
    queryInfo.queryCount = 2;
    VkQueryPool rawPool = VK_NULL_HANDLE;
    if (fn->vkCreateQueryPool(h.device, &queryInfo, nullptr, &rawPool) != VK_SUCCESS)
        return fail("vkCreateQueryPool failed");
    const vk::Unique<VkQueryPool> pool(device, rawPool);

    std::printf("device: %s%s\n", ctx->deviceName().c_str(),
                ctx->isCpuDevice() ? " (CPU: a lavapipe figure is a CPU figure)" : "");
    std::printf("scene: trefoil knot, %zu triangles, 3 lights (1 directional, 2 point), %ux%u, "
                "%u frames per mode (median)\n\n",
                triangleCount(knot), options.width, options.height, options.frames);
    std::printf("%-28s %10s %10s %10s %10s\n", "mode", "gpu ms", "gpu min", "wall ms", "vs phong");

    struct Mode {
        const char* name;
        bool phong;
        ToneEvaluation tone;
        TextureMapping mapping = TextureMapping::Auto;
        float outlineWidth = 0;
        bool depthPrepass = false;
    };
    const Mode modes[] = {
        {"plain Phong", true, ToneEvaluation::PerFragment},
        {"hatch per-vertex", false, ToneEvaluation::PerVertex},
        {"hatch per-fragment", false, ToneEvaluation::PerFragment},
        {"hatch filtered (ours)", false, ToneEvaluation::Filtered},
        {"filtered + 2 px outline", false, ToneEvaluation::Filtered, TextureMapping::Auto, 2},
        {"filtered, triplanar", false, ToneEvaluation::Filtered, TextureMapping::Triplanar},
        {"per-fragment, depth prepass", false, ToneEvaluation::PerFragment, TextureMapping::Auto, 0,
         true},
        {"filtered, depth prepass", false, ToneEvaluation::Filtered, TextureMapping::Auto, 0, true},
    };
    constexpr size_t modeCount = std::size(modes);
    const std::vector<Light> lights = sceneLights();
    auto shadingOf = [](const Mode& mode) {
        Shading s;
        s.plainPhong = mode.phong;
        s.tone = mode.tone;
        s.mapping = mode.mapping;
        s.outlineWidth = mode.outlineWidth;
        s.depthPrepass = mode.depthPrepass;
        s.tiling = 6;
        s.ambientStrength = 0.05f;
        s.specularStrength = 0.3f;
        s.lookup = LookupSource::DiffuseAndSpecular;
        return s;
    };
    for (const Mode& mode : modes) // compile every variant before timing
        if (auto r = renderer->prepare(shadingOf(mode)); !r)
            return fail(r.error().message);

    // Modes are interleaved frame by frame, so a change in the machine's load (CPU devices
    // share the host) affects every mode alike.
    std::vector<std::vector<double>> gpu(modeCount), wall(modeCount);
    for (uint32_t f = 0; f < options.frames + 1; ++f) { // frame 0 warms up
        for (size_t m = 0; m < modeCount; ++m) {
            FrameParams frame;
            const float azimuth = 0.3f + 0.05f * float(f);
            frame.camera = cameraAt({2.6f * std::sin(azimuth), 0.8f, 2.6f * std::cos(azimuth)},
                                    float(options.width) / float(options.height));
            frame.shading = shadingOf(modes[m]);
            frame.lights = lights;
            frame.frameIndex = f;
            DrawItem item;
            item.mesh = *mesh;
            const auto start = std::chrono::steady_clock::now();
            auto pixels = target->render([&](VkCommandBuffer cmd) {
                fn->vkCmdResetQueryPool(cmd, pool.get(), 0, 2);
                fn->vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_TOP_OF_PIPE_BIT, pool.get(), 0);
                if (auto r = renderer->draw(cmd, target->target(), frame, std::span(&item, 1)); !r)
                    std::fprintf(stderr, "hatch-bench-render: %s\n", r.error().message.c_str());
                fn->vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_BOTTOM_OF_PIPE_BIT, pool.get(),
                                         1);
            });
            const double ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
            if (!pixels)
                return fail(pixels.error().message);
            uint64_t stamps[2] = {0, 0};
            fn->vkGetQueryPoolResults(h.device, pool.get(), 0, 2, sizeof stamps, stamps,
                                      sizeof(uint64_t),
                                      VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT);
            if (f == 0)
                continue;
            gpu[m].push_back(double(stamps[1] - stamps[0]) * props.limits.timestampPeriod * 1e-6);
            wall[m].push_back(ms);
        }
    }
    double phongGpu = 0;
    for (size_t m = 0; m < modeCount; ++m) {
        std::sort(gpu[m].begin(), gpu[m].end());
        std::sort(wall[m].begin(), wall[m].end());
        const double g = gpu[m][gpu[m].size() / 2], w = wall[m][wall[m].size() / 2];
        if (modes[m].phong)
            phongGpu = g;
        std::printf("%-28s %10.2f %10.2f %10.2f %9.2fx\n", modes[m].name, g, gpu[m].front(), w,
                    g / phongGpu);
    }
    std::printf("\ngpu ms: timestamps around draw() (median; min); wall ms: record + submit + "
                "wait + readback of one frame (median). Modes interleaved frame by frame.\n");
    return 0;
}
