#include "validation_log.hpp"

namespace hatch::viewer {

void ValidationLog::add(std::string message) {
    std::lock_guard lock(mutex_);
    if (count_++ == 0)
        first_ = std::move(message);
}

uint32_t ValidationLog::count() const {
    std::lock_guard lock(mutex_);
    return count_;
}

std::string ValidationLog::first() const {
    std::lock_guard lock(mutex_);
    return first_;
}

} // namespace hatch::viewer
