// loadTamKtx2: a baked TAM from its KTX2 file, ready for Renderer::createTam. Part of the light
// hatch::tam library (the TAM spec, its text form, KTX2 reading and writing): a program that
// only renders links it and hatch::hatch, not the baker and not OpenImageIO.
#pragma once

#include "hatch/bake/tam.hpp"
#include "hatch/result.hpp"

#include <string>

namespace hatch::bake {

/// Reads a TAM that hatch-bake (or writeKtx2) wrote: the texels and the spec it was baked
/// from (report and strokes are not in the file and stay empty). Errors name the path:
/// ErrorCode::Io when the file cannot be read, InvalidArgument when it is not such a TAM.
/// Pass toTamTexture(result) to Renderer::createTam / updateTam.
Result<Tam> loadTamKtx2(const std::string& path);

} // namespace hatch::bake
