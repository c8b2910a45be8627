// ValidationLog: the warnings and errors the debug messenger heard. The layers may call the
// messenger from any thread, so it is guarded by a mutex.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>

namespace hatch::viewer {

class ValidationLog {
public:
    void add(std::string message);
    uint32_t count() const;
    std::string first() const; ///< empty when there is none

private:
    mutable std::mutex mutex_;
    uint32_t count_ = 0;
    std::string first_;
};

} // namespace hatch::viewer
