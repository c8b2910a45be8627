#include "png_output.hpp"

#include "host_error.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>

namespace host {

void writePng(const std::string& path, uint32_t width, uint32_t height,
              const std::vector<uint8_t>& rgb) {
    auto fail = [&](std::string why) {
        std::replace(why.begin(), why.end(), '\n', ' ');
        std::string message = "cannot write ";
        message += path;
        message += ": ";
        message += why.empty() ? "unknown error" : why;
        throw HostError(message);
    };
    auto out = OIIO::ImageOutput::create("png"); // a PNG whatever the file is called
    if (!out)
        fail(OIIO::geterror());
    const OIIO::ImageSpec spec(int(width), int(height), 3, OIIO::TypeDesc::UINT8);
    if (!out->open(path, spec))
        fail(out->geterror());
    if (!out->write_image(OIIO::TypeDesc::UINT8, rgb.data()))
        fail(out->geterror());
    if (!out->close())
        fail(out->geterror());
}

} // namespace host
