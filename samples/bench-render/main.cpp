// hatch-bench-render: frame time of the sample scene (scenes/sample.json: a 65,536-triangle
// trefoil knot over a ground plane, 3 lights) at 1280×720, in each tone-evaluation mode and in
// plain Phong, plus outlines, triplanar and field mapping, the depth prepass and skinning, in one
// run, on the device it runs on: GPU time from timestamps around draw(), and wall time per frame
// (record + submit + wait + readback). The scene is loaded by hatch-render's own code, so this is
// the scene `hatch-render --scene scenes/sample.json` draws. A benchmark, not a test. It also
// times the CPU work uploadMesh and the field mapping add: measureUvQuality and
// buildStrokeMapping of each mesh.
//
//   hatch-bench-render [--device auto|lavapipe|gpu|NAME] [--frames N] [--size WxH]
//                      [--scene FILE.json] [--single-slot-share S]
//
// --single-slot-share: StrokeMappingOptions::singleSlotShare of the field modes' meshes
// (default 0: every triangle with both patch slots, two TAM lookups per fragment; 0.001953125,
// i.e. 1/512, kSingleSlotShareInvisible: one lookup where the second slot cannot show).
#include "part_materials.hpp"
#include "render_options.hpp"
#include "render_session.hpp"
#include "scene.hpp"
#include "scene_objects.hpp"
#include "single_slot_area.hpp"
#include "skinned_copy.hpp"
#include "tam_source.hpp"

#include "hatch/bake/baker.hpp"
#include "hatch/context.hpp"
#include "hatch/form/stroke_mapping.hpp"
#include "hatch/offscreen.hpp"
#include "hatch/renderer.hpp"
#include "hatch/samples/frame_timer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

using namespace hatch;

namespace {

struct Options {
    std::string device = "auto";
    uint32_t frames = 20;
    uint32_t width = 1280, height = 720;
    std::string scene = HATCH_SAMPLE_SCENE;
    float singleSlotShare = form::StrokeMappingOptions{}.singleSlotShare;
};

bool parse(int argc, char** argv, Options& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--device" && i + 1 < argc) {
            o.device = argv[++i];
        } else if (a == "--frames" && i + 1 < argc) {
            o.frames = uint32_t(std::max(1, std::atoi(argv[++i])));
        } else if (a == "--scene" && i + 1 < argc) {
            o.scene = argv[++i];
        } else if (a == "--single-slot-share" && i + 1 < argc &&
                   std::sscanf(argv[++i], "%f", &o.singleSlotShare) == 1 &&
                   o.singleSlotShare >= 0 && o.singleSlotShare < 0.5f) {
        } else if (a == "--size" && i + 1 < argc &&
                   std::sscanf(argv[++i], "%ux%u", &o.width, &o.height) == 2 && o.width > 0 &&
                   o.height > 0) {
        } else {
            std::fprintf(stderr, "usage: hatch-bench-render [--device auto|lavapipe|gpu|NAME] "
                                 "[--frames N] [--size WxH] [--scene FILE.json] "
                                 "[--single-slot-share S (in [0, 0.5))]\n");
            return false;
        }
    }
    return true;
}

int fail(const std::string& message) {
    std::fprintf(stderr, "hatch-bench-render: error: %s\n", message.c_str());
    return 1;
}

} // namespace

int main(int argc, char** argv) {
    Options options;
    if (!parse(argc, argv, options))
        return 2;
    // The scene file through hatch-render's own parser and scene builder.
    const std::string width = std::to_string(options.width),
                      height = std::to_string(options.height);
    const std::string_view args[] = {"--scene", options.scene, "--width",
                                     width,     "--height",    height};
    auto parsed = render_cli::parseCommandLine(args);
    if (auto* failure = std::get_if<render_cli::RenderFailure>(&parsed))
        return fail(failure->message);
    render_cli::RenderOptions scene = std::get<render_cli::ParsedCommandLine>(parsed).options;
    auto tamInput = render_cli::prepareTam(scene);
    if (std::holds_alternative<render_cli::RenderFailure>(tamInput) && !scene.tamPath.empty()) {
        std::printf("note: %s; baking the default TAM instead (scripts/bake.sh writes it)\n",
                    std::get<render_cli::RenderFailure>(tamInput).message.c_str());
        scene.tamPath.clear();
        scene.spec = bake::TamSpec{};
        tamInput = render_cli::prepareTam(scene);
    }
    if (auto* failure = std::get_if<render_cli::RenderFailure>(&tamInput))
        return fail(failure->message);
    auto content = render_cli::buildScene(scene);
    if (auto* failure = std::get_if<render_cli::RenderFailure>(&content))
        return fail(failure->message);
    const render_cli::SceneContent& sceneContent = std::get<render_cli::SceneContent>(content);

    ContextOptions co;
    co.device = options.device;
    auto ctx = HeadlessContext::create(co);
    if (!ctx)
        return fail(ctx.error().message);
    const DeviceHandles& h = ctx->handles();
    render_cli::TamInput& input = std::get<render_cli::TamInput>(tamInput);
    if (!input.loaded) {
        auto baked = render_cli::bakeTam(h, scene.spec, *input.profile);
        if (auto* failure = std::get_if<render_cli::RenderFailure>(&baked))
            return fail(failure->message);
        input.loaded = std::move(std::get<bake::Tam>(baked));
    }
    auto renderer = Renderer::create(h, render_cli::rendererDescFor(sceneContent));
    if (!renderer)
        return fail(renderer.error().message);
    if (auto r = renderer->createTam(bake::toTamTexture(*input.loaded)); !r)
        return fail(r.error().message);
    auto uploaded = render_cli::uploadScene(*renderer, sceneContent);
    if (auto* failure = std::get_if<render_cli::RenderFailure>(&uploaded))
        return fail(failure->message);
    // Every mode draws every object with its one material (the scene's shading, switched).
    std::vector<DrawItem> items = std::get<std::vector<DrawItem>>(uploaded);
    for (DrawItem& item : items)
        item.material = 0;
    // The skinned mode draws the same meshes bound to a bending chain of joints.
    constexpr uint32_t kChainJoints = 8;
    const std::vector<float> chain = bench::chainPalette(kChainJoints, 4.0f);
    std::vector<DrawItem> skinnedItems = items;
    for (size_t i = 0; i < items.size(); ++i) {
        auto id =
            renderer->uploadMesh(bench::withJointChain(sceneContent.draws[i].mesh, kChainJoints));
        if (!id)
            return fail(id.error().message);
        skinnedItems[i].mesh = *id;
        skinnedItems[i].joints = chain;
    }
    // uploadMesh's own CPU work: the UV quality measure that TextureMapping::Auto reads.
    for (size_t i = 0; i < items.size(); ++i) {
        const MeshData& mesh = sceneContent.draws[i].mesh;
        const auto start = std::chrono::steady_clock::now();
        const UvQuality quality = measureUvQuality(mesh);
        std::printf(
            "measureUvQuality of object %zu: %zu triangles in %.1f ms (fit for auto: %s)\n", i,
            triangleCount(mesh),
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                .count(),
            quality.fitForAuto ? "yes" : "no");
    }
    // The field modes draw the same meshes with their lapped-patch stroke mappings (computed
    // here, timed: the preprocessing a model needs once).
    form::StrokeMappingOptions mappingOptions;
    mappingOptions.singleSlotShare = options.singleSlotShare;
    std::vector<DrawItem> fieldItems = items;
    for (size_t i = 0; i < items.size(); ++i) {
        const MeshData& mesh = sceneContent.draws[i].mesh;
        const auto start = std::chrono::steady_clock::now();
        auto mapping = form::buildStrokeMapping(mesh, mappingOptions);
        if (!mapping)
            return fail(mapping.error().message);
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        const size_t triangles = triangleCount(mesh);
        std::printf("field mapping of object %zu: %zu triangles, %u patches, %zu -> %zu vertices "
                    "in %.2f s; %zu triangles (%.1f%%, %.1f%% of the area) single-slot at share "
                    "%g\n",
                    i, triangles, mapping->patchCount, mesh.vertices.size(),
                    mapping->mesh.vertices.size(), seconds, mapping->singleSlotTriangles,
                    100.0 * double(mapping->singleSlotTriangles) / double(triangles),
                    100.0 * bench::singleSlotAreaFraction(mapping->mesh),
                    double(options.singleSlotShare));
        auto id = renderer->uploadMesh(mapping->mesh);
        if (!id)
            return fail(id.error().message);
        fieldItems[i].mesh = *id;
    }
    auto target = Offscreen::create(h, options.width, options.height);
    if (!target)
        return fail(target.error().message);

    auto timer = samples::FrameTimer::create(h);
    if (!timer)
        return fail(timer.error().message);

    std::printf("device: %s%s\n", ctx->deviceName().c_str(),
                ctx->isCpuDevice() ? " (CPU: a lavapipe figure is a CPU figure)" : "");
    const render_cli::FrameView view =
        render_cli::frameView(scene, 0, {sceneContent.center, sceneContent.radius});
    std::printf("scene: %s: %zu objects, %zu triangles, %zu lights, %ux%u, TAM %u tones %u px, "
                "%u frames per mode (median)\n",
                options.scene.c_str(), items.size(), sceneContent.triangles, view.lights.size(),
                options.width, options.height, input.loaded->toneCount, input.loaded->finestSize,
                options.frames);

    struct Mode {
        const char* name;
        bool phong;
        ToneEvaluation tone;
        TextureMapping mapping = TextureMapping::Auto;
        float outlineWidth = 0;
        bool depthPrepass = false;
        bool skinned = false;
    };
    const Mode modes[] = {
        {"no hatching", true, ToneEvaluation::PerFragment},
        {"hatch per-vertex (Praun)", false, ToneEvaluation::PerVertex},
        {"hatch interpolated lookup", false, ToneEvaluation::InterpolatedLookup},
        {"hatch per-fragment", false, ToneEvaluation::PerFragment},
        {"hatch filtered (ours)", false, ToneEvaluation::Filtered},
        {"filtered + 2 px outline", false, ToneEvaluation::Filtered, TextureMapping::Auto, 2},
        {"filtered, triplanar", false, ToneEvaluation::Filtered, TextureMapping::Triplanar},
        {"per-fragment, field", false, ToneEvaluation::PerFragment, TextureMapping::Field},
        {"filtered, field", false, ToneEvaluation::Filtered, TextureMapping::Field},
        {"per-vertex (Praun), field", false, ToneEvaluation::PerVertex, TextureMapping::Field},
        {"per-fragment, depth prepass", false, ToneEvaluation::PerFragment, TextureMapping::Auto, 0,
         true},
        {"filtered, depth prepass", false, ToneEvaluation::Filtered, TextureMapping::Auto, 0, true},
        {"filtered, skinned (8 joints)", false, ToneEvaluation::Filtered, TextureMapping::Auto, 0,
         false, true},
    };
    constexpr size_t modeCount = std::size(modes);
    std::vector<Material> materials(modeCount, scene.shading.material);
    for (size_t m = 0; m < modeCount; ++m) { // the scene's material, with the mode's switches
        materials[m].hatching = !modes[m].phong;
        materials[m].tone = modes[m].tone;
        materials[m].mapping = modes[m].mapping;
        materials[m].outlineWidth = modes[m].outlineWidth;
    }
    // Each mode's material and the copies the model's double-sided and cutout parts ask for,
    // as hatch-render draws them (render_cli::applyPartMaterials). The copies depend on the
    // parts and on the material's doubleSided and alphaCutoff, which no mode switches, so
    // every mode maps the items alike and the three item lists take mode 0's indices.
    std::vector<std::vector<Material>> modeMaterials(modeCount);
    for (size_t m = 0; m < modeCount; ++m) {
        render_cli::PartMaterialDraw parts;
        render_cli::drawWithPartMaterials(std::span(&materials[m], 1), items, sceneContent, parts);
        modeMaterials[m] = std::move(parts.materials);
        if (m == 0)
            for (size_t i = 0; i < items.size(); ++i)
                items[i].material = skinnedItems[i].material = fieldItems[i].material =
                    parts.items[i].material;
    }
    // Compile every variant before timing; how long that takes is the hitch a draw() with
    // new options would otherwise have.
    const auto compileStart = std::chrono::steady_clock::now();
    for (size_t m = 0; m < modeCount; ++m)
        if (auto r = renderer->prepare(modeMaterials[m], view.lights, modes[m].depthPrepass); !r)
            return fail(r.error().message);
    const double compileMs =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - compileStart)
            .count();
    std::printf("prepare(): %zu modes compiled in %.0f ms (%.0f ms per mode)\n\n", modeCount,
                compileMs, compileMs / double(modeCount));
    std::printf("%-28s %10s %10s %10s %10s\n", "mode", "gpu ms", "gpu min", "wall ms",
                "vs no hatch");

    // Modes are interleaved frame by frame, so a change in the machine's load (CPU devices
    // share the host) affects every mode alike.
    std::vector<std::vector<double>> gpu(modeCount), wall(modeCount);
    for (uint32_t f = 0; f < options.frames + 1; ++f) { // frame 0 warms up
        for (size_t m = 0; m < modeCount; ++m) {
            FrameParams frame;
            frame.camera = view.camera;
            frame.materials = modeMaterials[m];
            frame.depthPrepass = modes[m].depthPrepass;
            std::copy(std::begin(scene.shading.ambientColor), std::end(scene.shading.ambientColor),
                      frame.ambientColor);
            frame.ambientStrength = scene.shading.ambientStrength;
            frame.lights = view.lights;
            frame.frameIndex = uint64_t(f) * modeCount + m; // one view per frame
            const auto start = std::chrono::steady_clock::now();
            Result<void> drawn;
            auto pixels = target->render([&](VkCommandBuffer cmd) {
                timer->begin(cmd);
                drawn = renderer->draw(cmd, target->target(), frame,
                                       modes[m].skinned                            ? skinnedItems
                                       : modes[m].mapping == TextureMapping::Field ? fieldItems
                                                                                   : items);
                timer->end(cmd);
            });
            if (!drawn) // a mode that draws nothing must not be timed
                return fail(std::string(modes[m].name) + ": " + drawn.error().message);
            const double ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
            if (!pixels)
                return fail(pixels.error().message);
            const double gpuMs = timer->milliseconds();
            if (f == 0)
                continue;
            gpu[m].push_back(gpuMs);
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
