// renderFrames: context, TAM, frames, then the validation verdict.
#include "render_session.hpp"

#include "tam_cache.hpp"

#include "hatch/samples/context.hpp"

#include <chrono>

namespace hatch::render_cli {

namespace {

constexpr size_t kMaxQuotedMessage = 300;

std::optional<RenderFailure> validationVerdict(const HeadlessContext& context) {
    const ValidationCounts counts = context.validation();
    if (counts.errors + counts.warnings == 0)
        return std::nullopt;
    std::string message = std::to_string(counts.errors) + " Vulkan validation error(s) and " +
                          std::to_string(counts.warnings) + " warning(s)";
    if (!counts.messages.empty())
        message += "; first: " + counts.messages.front().substr(0, kMaxQuotedMessage);
    return runtimeError(message);
}

} // namespace

std::variant<RenderedFrames, RenderFailure> renderFrames(const RenderOptions& options, TamInput tam,
                                                         const SceneContent& content) {
    auto context = samples::createContext(options.device, options.validation);
    if (!context)
        return runtimeError(context.error().message);

    RenderedFrames frames;
    frames.device = context->deviceName();
    if (!tam.loaded) {
        const auto start = std::chrono::steady_clock::now();
        auto baked = bakeOrReuse(context->handles(), options.spec, *tam.profile, frames.cachedTam);
        if (auto* failure = std::get_if<RenderFailure>(&baked))
            return *failure;
        frames.bakeSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        tam.loaded = std::move(std::get<bake::Tam>(baked));
    }
    for (size_t i = 0; i < tam.named.size(); ++i) {
        TamInput& named = tam.named[i];
        if (named.loaded)
            continue;
        std::string cached;
        auto baked = bakeOrReuse(context->handles(), options.tams[i].spec, *named.profile, cached);
        if (auto* failure = std::get_if<RenderFailure>(&baked))
            return runtimeError(options.tams[i].origin + ": " + failure->message);
        named.loaded = std::move(std::get<bake::Tam>(baked));
    }
    frames.toneCount = tam.loaded->toneCount;
    frames.finestSize = tam.loaded->finestSize;
    frames.levelCount = tam.loaded->spec.levelCount;

    // The renderer's resources are gone before the context that owns the device.
    if (auto failure = drawFrames(context->handles(), options, tam, content, frames))
        return *failure;
    if (auto failure = validationVerdict(*context))
        return *failure;
    return frames;
}

} // namespace hatch::render_cli
