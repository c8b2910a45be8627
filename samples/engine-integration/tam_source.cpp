#include "tam_source.hpp"

#include "host_error.hpp"

#include "hatch/bake/gpu_baker.hpp"
#include "hatch/bake/ktx2.hpp"

namespace host {

hatch::bake::Tam loadTam(const std::string& path) {
    auto image = hatch::bake::readKtx2(path);
    if (!image) {
        std::string message = "--tam: ";
        message += image.error().message;
        throw InputError(message);
    }
    auto tam = hatch::bake::tamFromKtx2(*image);
    if (!tam) {
        std::string message = "--tam ";
        message += path;
        message += ": ";
        message += tam.error().message;
        throw InputError(message);
    }
    return std::move(*tam);
}

namespace {

hatch::bake::TamSpec smallSpec(const TamRequest& request) {
    hatch::bake::TamSpec spec;
    spec.toneCount = request.tones;
    spec.finestSize = request.size;
    spec.levelCount = request.levels;
    spec.candidates = request.candidates;
    spec.candidatesDark = request.candidates;
    return spec;
}

} // namespace

hatch::bake::Tam bakeTam(const hatch::DeviceHandles& device, const TamRequest& request) {
    const hatch::bake::TamSpec spec = smallSpec(request);
    if (const std::string problem = hatch::bake::validate(spec); !problem.empty()) {
        std::string message = "TAM spec: ";
        message += problem;
        throw InputError(message);
    }
    auto profile = hatch::bake::resolveProfile(spec);
    if (!profile)
        throw InputError(profile.error().message);
    auto baker = unwrap(hatch::bake::GpuBaker::create(device), "hatch::bake::GpuBaker::create");
    // The baker submits to the host's queue and waits: the host calls it before its frames.
    return unwrap(baker.bake(spec, *profile), "hatch::bake::GpuBaker::bake");
}

} // namespace host
