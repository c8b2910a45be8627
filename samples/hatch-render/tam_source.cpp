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

std::variant<TamInput, RenderFailure> prepareTam(const RenderOptions& options) {
    if (!options.tamPath.empty())
        return loadTamFile(options.tamPath);
    auto profile = bake::resolveProfile(options.spec);
    if (!profile)
        return badInput(profile.error().message);
    TamInput input;
    input.profile = std::move(*profile);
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
