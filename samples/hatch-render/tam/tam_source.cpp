// prepareTam and bakeTam.
#include "tam_source.hpp"

#include "hatch/bake/baker.hpp"
#include "hatch/bake/gpu_baker.hpp"
#include "hatch/bake/ktx2.hpp"

namespace hatch::render_cli {

namespace {

std::variant<TamInput, RenderFailure> loadTamFile(const std::string& path) {
    auto image = bake::readKtx2(path);
    if (!image)
        return badInput("--tam: " + image.error().message);
    auto tam = bake::tamFromKtx2(*image);
    if (!tam)
        return badInput("--tam " + quoted(path) + ": " + tam.error().message);
    TamInput input;
    input.loaded = std::move(*tam);
    return input;
}

} // namespace

namespace {

std::variant<TamInput, RenderFailure> prepareOne(const std::string& path,
                                                 const bake::TamSpec& spec) {
    if (!path.empty())
        return loadTamFile(path);
    auto profile = bake::resolveProfile(spec);
    if (!profile)
        return badInput(profile.error().message);
    TamInput input;
    input.profile = std::move(*profile);
    return input;
}

} // namespace

std::variant<TamInput, RenderFailure> prepareTam(const RenderOptions& options) {
    auto input = prepareOne(options.tamPath, options.spec);
    if (auto* failure = std::get_if<RenderFailure>(&input))
        return *failure;
    for (const NamedTam& tam : options.tams) {
        auto named = prepareOne(tam.path, tam.spec);
        if (auto* failure = std::get_if<RenderFailure>(&named))
            return badInput(tam.origin + ": " + failure->message);
        std::get<TamInput>(input).named.push_back(std::move(std::get<TamInput>(named)));
    }
    return input;
}

std::variant<bake::Tam, RenderFailure> bakeTam(const DeviceHandles& device,
                                               const bake::TamSpec& spec,
                                               const bake::StrokeProfile& profile) {
    auto baker = bake::GpuBaker::create(device);
    if (!baker)
        return runtimeError(baker.error().message);
    auto tam = baker->bake(spec, profile);
    if (!tam)
        return runtimeError(tam.error().message);
    return std::move(*tam);
}

} // namespace hatch::render_cli
