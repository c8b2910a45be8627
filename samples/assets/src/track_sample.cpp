// sampleVector, sampleRotation: a binary search for the key after the time.
#include "track_sample.hpp"

#include "pose_math.hpp"

#include <algorithm>

namespace hatch::assets {

namespace {

/// The keys a, b with a.time <= time < b.time and the fraction of the way from a to b; a single
/// key (a == b, fraction 0) before the first key or from the last on. `keys` is not empty.
template <class Key> struct Bracket {
    const Key* a;
    const Key* b;
    float fraction;
};

template <class Key> Bracket<Key> bracket(std::span<const Key> keys, double time) {
    const auto after = std::upper_bound(keys.begin(), keys.end(), time,
                                        [](double t, const Key& key) { return t < key.time; });
    if (after == keys.begin())
        return {&keys.front(), &keys.front(), 0.0f};
    if (after == keys.end())
        return {&keys.back(), &keys.back(), 0.0f};
    const Key& a = *(after - 1);
    const Key& b = *after;
    return {&a, &b, static_cast<float>((time - a.time) / (b.time - a.time))};
}

} // namespace

std::array<float, 3> sampleVector(std::span<const VectorKey> keys, double time,
                                  const std::array<float, 3>& fallback) {
    if (keys.empty())
        return fallback;
    const Bracket<VectorKey> at = bracket(keys, time);
    std::array<float, 3> value{};
    for (size_t c = 0; c < 3; ++c)
        value[c] = at.a->value[c] + at.fraction * (at.b->value[c] - at.a->value[c]);
    return value;
}

std::array<float, 4> sampleRotation(std::span<const RotationKey> keys, double time) {
    if (keys.empty())
        return {0, 0, 0, 1};
    const Bracket<RotationKey> at = bracket(keys, time);
    if (at.a == at.b)
        return at.a->value;
    return slerp(at.a->value, at.b->value, at.fraction);
}

} // namespace hatch::assets
