// IdTable: resources by id. Ids count up from 0 and are never reused, so a destroyed id stays
// unknown forever (an error where it is used, never another resource).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace hatch::detail {

template <class T> class IdTable {
public:
    uint32_t insert(T value) {
        slots_.push_back(std::make_unique<T>(std::move(value)));
        ++live_;
        return uint32_t(slots_.size() - 1);
    }
    /// The resource of `id`, or null for an id never created or destroyed.
    T* find(uint32_t id) const { return id < slots_.size() ? slots_[id].get() : nullptr; }
    /// Removes and returns the resource of `id` (null if there is none).
    std::unique_ptr<T> take(uint32_t id) {
        if (id >= slots_.size() || !slots_[id])
            return nullptr;
        --live_;
        return std::move(slots_[id]);
    }
    /// Ids handed out so far (live or destroyed).
    uint32_t idCount() const { return uint32_t(slots_.size()); }
    uint32_t live() const { return live_; }
    template <class F> bool any(F&& predicate) const {
        for (const auto& slot : slots_)
            if (slot && predicate(*slot))
                return true;
        return false;
    }

private:
    std::vector<std::unique_ptr<T>> slots_;
    uint32_t live_ = 0;
};

} // namespace hatch::detail
