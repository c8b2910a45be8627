// ValidationLog: what the host's debug messenger heard. The layers may call the messenger
// from any thread, so it is guarded by a mutex.
#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace host {

class ValidationLog {
public:
    struct Counts {
        uint32_t warnings = 0;
        uint32_t errors = 0;
    };

    void add(bool error, std::string message);
    Counts counts() const;
    std::vector<std::string> messages() const;

private:
    mutable std::mutex mutex_;
    Counts counts_;
    std::vector<std::string> messages_;
};

} // namespace host
