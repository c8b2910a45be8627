// Result<T>: errors at the API boundary are values, never exceptions. An Error carries a code
// a program can test, the VkResult where a Vulkan call failed, and one line of text.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <utility>
#include <variant>

namespace hatch {

/// What kind of failure an Error is.
enum class ErrorCode : uint32_t {
    InvalidArgument = 0, ///< a parameter, a mesh, a spec or a file's content is malformed
    Unsupported,         ///< the device or the build lacks something the call needs
    NotFound,            ///< an id that was never created or was destroyed; a missing file
    InvalidState,        ///< the call is not allowed now (e.g. draw() before any TAM)
    OutOfMemory,         ///< host or device memory ran out (VK_ERROR_OUT_OF_*_MEMORY)
    DeviceLost,          ///< VK_ERROR_DEVICE_LOST: the device must be recreated
    VulkanFailure,       ///< another Vulkan error (see Error::vkResult)
    Io,                  ///< reading or writing a file failed
    Cancelled,           ///< the caller cancelled the work (a bake job)
};

/// The code's name, e.g. "invalid argument".
inline const char* toString(ErrorCode code) {
    switch (code) {
    case ErrorCode::InvalidArgument:
        return "invalid argument";
    case ErrorCode::Unsupported:
        return "unsupported";
    case ErrorCode::NotFound:
        return "not found";
    case ErrorCode::InvalidState:
        return "invalid state";
    case ErrorCode::OutOfMemory:
        return "out of memory";
    case ErrorCode::DeviceLost:
        return "device lost";
    case ErrorCode::VulkanFailure:
        return "Vulkan failure";
    case ErrorCode::Io:
        return "I/O error";
    case ErrorCode::Cancelled:
        return "cancelled";
    }
    return "unknown error";
}

/// What went wrong: a code, the failing VkResult (VK_SUCCESS when no Vulkan call failed), and
/// one line that names the problem.
struct Error {
    ErrorCode code = ErrorCode::InvalidArgument;
    std::string message;
    VkResult vkResult = VK_SUCCESS;
};

/// Either a value or an Error. Check with `ok()` / `operator bool` before `value()`.
template <class T> class [[nodiscard]] Result {
public:
    Result(T value) : state_(std::move(value)) {}
    Result(Error error) : state_(std::move(error)) {}

    bool ok() const { return state_.index() == 0; }
    explicit operator bool() const { return ok(); }

    T& value() & { return std::get<0>(state_); }
    const T& value() const& { return std::get<0>(state_); }
    T&& value() && { return std::get<0>(std::move(state_)); }
    T* operator->() { return &value(); }
    const T* operator->() const { return &value(); }
    T& operator*() & { return value(); }
    const T& operator*() const& { return value(); }
    T&& operator*() && { return std::move(*this).value(); }
    /// The value, or `fallback` when this holds an error.
    T valueOr(T fallback) const& { return ok() ? value() : std::move(fallback); }

    const Error& error() const { return std::get<1>(state_); }

private:
    std::variant<T, Error> state_;
};

/// Result without a value.
template <> class [[nodiscard]] Result<void> {
public:
    Result() = default;
    Result(Error error) : error_(std::move(error)), failed_(true) {}

    bool ok() const { return !failed_; }
    explicit operator bool() const { return ok(); }
    const Error& error() const { return error_; }

private:
    Error error_;
    bool failed_ = false;
};

/// An InvalidArgument error.
inline Error makeError(std::string message) {
    return Error{ErrorCode::InvalidArgument, std::move(message)};
}
inline Error makeError(ErrorCode code, std::string message) {
    return Error{code, std::move(message)};
}

} // namespace hatch
