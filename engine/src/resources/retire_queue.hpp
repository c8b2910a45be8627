// RetireQueue: resources that frames in flight may still read, kept until the host has waited
// for those frames. Frame f may be freed from once the host records frame
// f + framesInFlight, since by then it has waited for frame f's fence (the renderer's
// synchronization contract).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace hatch::detail {

class RetireQueue {
public:
    /// Keeps `resource` until collect() reaches `freeFrom`.
    template <class T> void retire(std::unique_ptr<T> resource, uint64_t freeFrom) {
        if (resource)
            entries_.push_back({freeFrom, std::shared_ptr<void>(std::move(resource))});
    }
    /// Frees every resource whose frame has come (frame `frameIndex` is being recorded).
    void collect(uint64_t frameIndex) {
        std::erase_if(entries_, [&](const Entry& e) { return e.freeFrom <= frameIndex; });
    }
    void releaseAll() { entries_.clear(); }
    uint32_t pending() const { return uint32_t(entries_.size()); }

private:
    struct Entry {
        uint64_t freeFrom;
        std::shared_ptr<void> resource; ///< type-erased, destroyed with its own type
    };
    std::vector<Entry> entries_;
};

} // namespace hatch::detail
