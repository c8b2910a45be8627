// The CPU reference baker: the same algorithm as the GPU baker (shaders/bake/*.comp) on the
// same random stream, in plain C++ over the shared integer arithmetic of tam_math.h.
#include "bake_plan.hpp"
#include "hatch/bake/baker.hpp"

#include <chrono>

static_assert(hatch::bake::kAngleSteps == HATCH_ANGLE_STEPS,
              "the public angle unit must match the bakers' table");

namespace hatch::bake {

using namespace detail;

namespace {

/// One TAM level's working images: darkness and the Gaussian-pyramid weight map.
struct LevelImages {
    uint32_t sizeLog = 0;
    std::vector<uint32_t> darkness;            ///< Q16
    std::vector<std::vector<uint32_t>> reduce; ///< whiteness pyramid R_0 … R_K
    std::vector<std::vector<uint32_t>> expand; ///< A_0 (= weight map M) … A_{K-1}
};

uint32_t reducePixel(const std::vector<uint32_t>& src, int x, int y, uint32_t dstLog) {
    const uint32_t srcLog = dstLog + 1;
    const int mask = (1 << srcLog) - 1;
    uint32_t sum = 0;
    for (int j = -2; j <= 2; ++j)
        for (int i = -2; i <= 2; ++i) {
            const uint32_t w = uint32_t(hatchBinomial(i) * hatchBinomial(j));
            sum += w * src[(uint32_t((2 * y + j) & mask) << srcLog) + uint32_t((2 * x + i) & mask)];
        }
    return (sum + 128u) >> 8;
}

uint32_t expandPixel(const std::vector<uint32_t>& coarse, int x, int y, uint32_t fineLog) {
    const uint32_t coarseLog = fineLog - 1;
    const int mask = (1 << coarseLog) - 1;
    uint32_t sum = 0;
    for (int j = -2; j <= 2; ++j) {
        if (((y - j) & 1) != 0)
            continue;
        for (int i = -2; i <= 2; ++i) {
            if (((x - i) & 1) != 0)
                continue;
            const uint32_t w = uint32_t(hatchBinomial(i) * hatchBinomial(j));
            const int cx = ((x - i) >> 1) & mask;
            const int cy = ((y - j) >> 1) & mask;
            sum += w * coarse[(uint32_t(cy) << coarseLog) + uint32_t(cx)];
        }
    }
    return (sum + 32u) >> 6;
}

void computeWeightMap(LevelImages& li) {
    const uint32_t depth = pyramidDepth(li.sizeLog);
    auto& r = li.reduce;
    for (size_t i = 0; i < li.darkness.size(); ++i)
        r[0][i] = hatchWhiteness(li.darkness[i]);
    for (uint32_t k = 0; k < depth; ++k) {
        const uint32_t dstLog = li.sizeLog - k - 1;
        const int n = 1 << dstLog;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x)
                r[k + 1][(uint32_t(y) << dstLog) + uint32_t(x)] = reducePixel(r[k], x, y, dstLog);
    }
    for (uint32_t kk = depth; kk > 0; --kk) {
        const uint32_t k = kk - 1; // A_k = R_k + EXPAND(A_{k+1}), A_depth = R_depth
        const auto& coarse = (k + 1 == depth) ? r[depth] : li.expand[k + 1];
        const uint32_t fineLog = li.sizeLog - k;
        const int n = 1 << fineLog;
        for (int y = 0; y < n; ++y)
            for (int x = 0; x < n; ++x) {
                const uint32_t idx = (uint32_t(y) << fineLog) + uint32_t(x);
                li.expand[k][idx] = r[k][idx] + expandPixel(coarse, x, y, fineLog);
            }
    }
}

class CpuBake {
public:
    CpuBake(const TamSpec& spec, const StrokeProfile& profile)
        : spec_(spec), tables_(makeTables(profile)) {
        for (uint32_t l = 0; l < spec.levelCount; ++l) {
            LevelImages li;
            li.sizeLog = log2u(levelSize(spec, l));
            const size_t n = size_t(1) << (2 * li.sizeLog);
            li.darkness.assign(n, 0);
            const uint32_t depth = pyramidDepth(li.sizeLog);
            for (uint32_t k = 0; k <= depth; ++k)
                li.reduce.emplace_back(n >> (2 * k), 0);
            for (uint32_t k = 0; k < depth; ++k)
                li.expand.emplace_back(n >> (2 * k), 0);
            levels_.push_back(std::move(li));
        }
    }

    Tam run(const ProgressCallback& progress) {
        const auto start = std::chrono::steady_clock::now();
        Tam tam = makeEmptyTam(spec_);
        tam.device = "CPU reference";
        CellState state = initialState();
        const uint32_t cells = spec_.toneCount * spec_.levelCount;
        for (uint32_t tone = 0; tone < spec_.toneCount; ++tone) {
            std::vector<uint32_t> added(spec_.levelCount), steps(spec_.levelCount);
            for (uint32_t level = 0; level < spec_.levelCount; ++level) {
                const CellParams params = makeCellParams(spec_, tone, level);
                beginCell(state, params);
                while (state.done == 0u)
                    step(params, state, tam.strokes);
                added[level] = state.added;
                steps[level] = state.step;
                if (progress) {
                    const uint32_t doneCells = tone * spec_.levelCount + level + 1;
                    progress({doneCells, cells, state.strokeCount, double(doneCells) / cells});
                }
            }
            snapshot(tam, tone);
            reportTone(tam, tone, added, steps);
        }
        boxFilterSmallMips(tam);
        tam.bakeSeconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        return tam;
    }

private:
    void step(const CellParams& p, CellState& state, std::vector<Stroke>& strokes) {
        for (uint32_t l = p.level; l < p.levelCount; ++l)
            computeWeightMap(levels_[l]);
        uint64_t bestGoodness = 0;
        uint32_t bestIndex = 0;
        CandidateScore bestScore{};
        StrokeSpec best{};
        for (uint32_t i = 0; i < p.candidateCount; ++i) {
            const StrokeSpec cand = hatchCandidate(p, state.step, i);
            CandidateScore score{};
            const uint64_t g = scoreCandidate(p, state, cand, score);
            if (g > bestGoodness) {
                bestGoodness = g;
                bestIndex = i;
                bestScore = score;
                best = cand;
            }
        }
        (void)bestIndex;
        hatchFinishStep(state, p, bestGoodness, best, bestScore);
        if (state.hasStroke != 0u) {
            draw(p, best);
            strokes.push_back({best.centerX, best.centerY, best.len, best.angle, p.tone, p.level});
        }
    }

    uint64_t scoreCandidate(const CellParams& p, const CellState& state, const StrokeSpec& cand,
                            CandidateScore& out) const {
        uint64_t total = 0;
        for (uint32_t l = p.level; l < p.levelCount; ++l) {
            const LevelImages& li = levels_[l];
            const Footprint f = hatchFootprint(tables_, cand, p.halfWidthQ8, li.sizeLog);
            const auto& map = li.expand[0];
            uint64_t score = 0, added = 0;
            for (int i = 0; i < f.mCount; ++i) {
                int major = 0, first = 0, count = 0;
                hatchColumnRange(f, i, major, first, count);
                for (int j = 0; j < count; ++j) {
                    int px = 0, py = 0;
                    hatchPixel(f, major, first + j, px, py);
                    const int cov = hatchColumnCoverage(tables_, f, i, px, py);
                    if (cov == 0)
                        continue;
                    const uint32_t idx = hatchWrapIndex(px, py, li.sizeLog);
                    const uint32_t d = li.darkness[idx];
                    added += hatchMeasureGain(p.measure, d, hatchInk(d, cov));
                    score += uint64_t(map[idx] * uint32_t(cov));
                }
            }
            out.measureAdded[l] = added;
            total += score << hatchLevelShift(p, li.sizeLog);
        }
        return hatchGoodness(p, state, total, out.measureAdded[p.level], cand.len);
    }

    void draw(const CellParams& p, const StrokeSpec& stroke) {
        for (uint32_t l = p.level; l < p.levelCount; ++l) {
            LevelImages& li = levels_[l];
            const Footprint f = hatchFootprint(tables_, stroke, p.halfWidthQ8, li.sizeLog);
            for (int i = 0; i < f.mCount; ++i) {
                int major = 0, first = 0, count = 0;
                hatchColumnRange(f, i, major, first, count);
                for (int j = 0; j < count; ++j) {
                    int px = 0, py = 0;
                    hatchPixel(f, major, first + j, px, py);
                    const int cov = hatchColumnCoverage(tables_, f, i, px, py);
                    if (cov == 0)
                        continue;
                    uint32_t& d = li.darkness[hatchWrapIndex(px, py, li.sizeLog)];
                    d += hatchInk(d, cov);
                }
            }
        }
    }

    void snapshot(Tam& tam, uint32_t tone) const {
        for (uint32_t l = 0; l < spec_.levelCount; ++l) {
            auto img = tam.image(tone, tam.mipOfLevel(l));
            const auto& dark = levels_[l].darkness;
            for (size_t i = 0; i < dark.size(); ++i)
                img[i] = intensityOf(dark[i]);
        }
    }

    TamSpec spec_;
    TamTables tables_;
    std::vector<LevelImages> levels_;
};

} // namespace

Result<StrokeProfile> resolveProfile(const TamSpec& spec) {
    if (!spec.strokeImage.empty())
        return loadStrokeProfile(spec.strokeImage);
    if (spec.style == HatchStyle::Stipple)
        return uniformProfile();
    return builtinPenProfile();
}

Result<Tam> bakeCpu(const TamSpec& spec, const StrokeProfile& profile,
                    const ProgressCallback& progress) {
    if (std::string problem = validate(spec); !problem.empty())
        return makeError(problem);
    if (profile.width == 0 || profile.height == 0 ||
        profile.darkness.size() != size_t(profile.width) * profile.height)
        return makeError("stroke profile is empty or malformed");
    CpuBake bake(spec, profile);
    return bake.run(progress);
}

} // namespace hatch::bake
