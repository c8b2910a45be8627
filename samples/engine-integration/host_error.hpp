// The host engine's errors. Inside the host they are exceptions (caught in main and printed
// as one line); at hatch's boundary, its Result values are unwrapped into them.
#pragma once

#include "hatch/result.hpp"

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>
#include <utility>

namespace host {

/// A runtime failure: exit code 1.
struct HostError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// Something wrong with what the user asked for (a flag, a value, an input file): exit code 2.
struct InputError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

/// "VK_ERROR_OUT_OF_DEVICE_MEMORY" etc.
const char* resultName(VkResult result);

/// Throws HostError "<what>: <VkResult>" unless `result` is VK_SUCCESS.
void check(VkResult result, const char* what);

/// The value of a hatch Result, or a HostError "<what>: <hatch's message>".
template <class T> T unwrap(hatch::Result<T>&& result, const char* what) {
    if (!result) {
        std::string message = what;
        message += ": ";
        message += result.error().message;
        throw HostError(message);
    }
    return std::move(result).value();
}

/// Throws HostError "<what>: <hatch's message>" if `result` failed.
void unwrap(hatch::Result<void>&& result, const char* what);

} // namespace host
