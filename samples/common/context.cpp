// createContext.
#include "hatch/samples/context.hpp"

namespace hatch::samples {

Result<HeadlessContext> createContext(const std::string& device, bool validation) {
    ContextOptions options;
    options.device = device;
    options.validation = validation;
    options.printDevice = false; // the device is reported on stdout at the end
    return HeadlessContext::create(options);
}

} // namespace hatch::samples
