// The viewer's errors. Inside the viewer they are exceptions carrying their exit code (caught
// in main and printed as one line); hatch's Result values and hatch-render's failures are
// unwrapped into them at the boundary.
#pragma once

#include "hatch/result.hpp"
#include "hatch/samples/failure.hpp"

#include <vulkan/vulkan.h>

#include <stdexcept>
#include <string>
#include <utility>
#include <variant>

namespace hatch::viewer {

class ViewerError : public std::runtime_error {
public:
    explicit ViewerError(const samples::Failure& failure)
        : std::runtime_error(failure.message), exitCode_(failure.exitCode) {}
    int exitCode() const { return exitCode_; }

private:
    int exitCode_;
};

/// Exit code 1: no device, no window, a Vulkan call failed, validation messages.
[[noreturn]] void throwRuntime(const std::string& message);
/// Exit code 2: a flag, a value or an input file.
[[noreturn]] void throwInput(const std::string& message);

/// "VK_ERROR_OUT_OF_DATE_KHR" etc.
const char* resultName(VkResult result);

/// Throws a runtime ViewerError "<what>: <VkResult>" unless `result` is VK_SUCCESS.
void check(VkResult result, const char* what);

/// The value of a hatch Result, or a runtime ViewerError "<what>: <hatch's message>".
template <class T> T unwrap(Result<T>&& result, const char* what) {
    if (!result)
        throwRuntime(std::string(what) + ": " + result.error().message);
    return std::move(result).value();
}
void unwrap(Result<void>&& result, const char* what);

/// The value of one of hatch-render's steps, or its failure (with its exit code) thrown.
template <class T> T take(std::variant<T, samples::Failure>&& result) {
    if (auto* failure = std::get_if<samples::Failure>(&result))
        throw ViewerError(*failure);
    return std::get<T>(std::move(result));
}

} // namespace hatch::viewer
