#include "validation_log.hpp"

namespace host {

void ValidationLog::add(bool error, std::string message) {
    std::lock_guard lock(mutex_);
    (error ? counts_.errors : counts_.warnings)++;
    messages_.push_back(std::move(message));
}

ValidationLog::Counts ValidationLog::counts() const {
    std::lock_guard lock(mutex_);
    return counts_;
}

std::vector<std::string> ValidationLog::messages() const {
    std::lock_guard lock(mutex_);
    return messages_;
}

} // namespace host
