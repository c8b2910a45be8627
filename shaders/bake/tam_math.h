// tam_math.h — the TAM bake's arithmetic, shared verbatim by the GLSL compute shaders and
// the C++ reference baker. Everything is integer (fixed point), so the GPU and the CPU
// produce the same strokes and the same pixels on any device and any thread count.
//
// Conventions
//   Q16 fraction : 0..65535 ↔ 0..1 of the tile width (stroke centre, length)
//   Q8 pixels    : 1/256 px (geometry at one level)
//   Q12 trig     : cos/sin × 4096, from a table of HATCH_ANGLE_STEPS entries per turn
//   darkness     : Q16 per pixel, 0 = white paper … 65535 = black ink
//   coverage     : 0..256 per pixel (stroke ink opacity)
//
// Including code defines, before including this file:
//   HATCH_TABLES_PARAM  C++: `const TamTables& tables,`   GLSL: empty
//   HATCH_TABLES_ARG    C++: `tables,`                    GLSL: empty
//   HATCH_TRIG(i)       element i of the trig table (cos at 2i, sin at 2i+1)
//   HATCH_PROFILE(i)    element i of the stroke-profile table (0..256)
#ifndef HATCH_TAM_MATH_H
#define HATCH_TAM_MATH_H

#ifdef __cplusplus
#define HFN inline
#define HOUT(T) T&
#define HINOUT(T) T&
#else
#define HFN
#define HOUT(T) out T
#define HINOUT(T) inout T
#endif

#define HATCH_ANGLE_STEPS 4096
#define HATCH_MAX_LEVELS 8
#define HATCH_MAX_LAYERS 8
#define HATCH_PROFILE_W 128       // samples along a stroke
#define HATCH_PROFILE_H 32        // samples across a stroke
#define HATCH_PYRAMID_MIN 4       // Gaussian pyramids stop at 4×4 (thesis §4.2.2)
#define HATCH_DARK_NONWHITE 129   // Q16 darkness that rounds to a non-white 8-bit texel
#define HATCH_FAILED_STEPS_NEAR 8 // give up on a cell within tolerance after this many
#define HATCH_FAILED_STEPS_MAX 64 // give up on a cell after this many failed steps

// ---- per-cell parameters (std430; uint64 members first so C++ and GLSL layouts agree) ----
struct CellParams {
    uint64_t stopAt[HATCH_MAX_LEVELS];      // measure sum at which a level counts as done
    uint64_t nearAt[HATCH_MAX_LEVELS];      // measure sum within tolerance
    uint64_t rejectAbove[HATCH_MAX_LEVELS]; // a candidate may not push the sum above this
    uint seedLo;
    uint seedHi;
    uint tone;
    uint level; // current level (0 = coarsest)
    uint levelCount;
    uint coarsestLog; // log2 of the coarsest level's size
    uint candidateCount;
    uint layerMask;
    uint measure; // 0 darkness, 1 non-white fraction
    uint lenMinQ16;
    uint lenMaxQ16;
    uint jitterSteps; // orientation jitter in angle-table steps
    int halfWidthQ8;  // stroke half width, Q8 pixels
    uint stipple;     // 1: dots (length 0)
    uint maxSteps;    // safety bound on steps per cell
    uint pad0;
    uint layerAngle[HATCH_MAX_LAYERS]; // angle-table index of each layer
};

// ---- the state of the cell being filled (GPU-resident, read back once per batch) ----
struct CellState {
    uint64_t measureSum[HATCH_MAX_LEVELS]; // per level: Σ darkness, or 65535 × non-white count
    uint step;                             // steps run in this cell (the random stream counter)
    uint failedRun;                        // consecutive steps without an acceptable candidate
    uint done;
    uint added;       // strokes added in this cell
    uint strokeCount; // strokes recorded in total
    uint hasStroke;   // the last step selected a stroke
    uint selCenterX;
    uint selCenterY;
    uint selLength;
    uint selAngle;
    uint pad0;
    uint pad1;
};

// ---- one candidate's score (written by the scoring pass, read by selection) ----
struct CandidateScore {
    uint64_t goodness;                       // 0 = rejected
    uint64_t measureAdded[HATCH_MAX_LEVELS]; // what drawing it adds to each receiving level
};

// ---- hashing: a counter-based random stream (no state, same on every device) ----
HFN uint hatchHash(uint x) {
    x ^= x >> 16;
    x *= 0x7feb352du;
    x ^= x >> 15;
    x *= 0x846ca68bu;
    x ^= x >> 16;
    return x;
}

// Random word k of candidate `index` at step `step` of cell (tone, level).
HFN uint hatchRandom(CellParams p, uint step, uint index, uint k) {
    uint h = hatchHash(p.seedLo ^ hatchHash(p.seedHi + 0x9e3779b9u));
    h = hatchHash(h ^ (p.tone * 0x100u + p.level));
    h = hatchHash(h ^ step);
    h = hatchHash(h ^ (index * 8u + k));
    return h;
}

HFN int hatchMin(int a, int b) {
    return a < b ? a : b;
}
HFN int hatchMax(int a, int b) {
    return a > b ? a : b;
}
HFN int hatchClamp(int v, int lo, int hi) {
    return hatchMax(lo, hatchMin(v, hi));
}
HFN int hatchAbs(int v) {
    return v < 0 ? -v : v;
}

// Integer square root (floor). C++: bit by bit. GLSL: the float square root, corrected to
// the exact floor (both give the same integer; the float form has no data-dependent loop,
// which SIMD devices would otherwise run for every lane while any lane needs it). For every
// n below 2^31 the float result is within one of the floor, and r² and (r + 1)² fit a uint.
#ifndef __cplusplus
HFN uint hatchIsqrt(uint n) {
    uint r = uint(sqrt(float(n)));
    r = r * r > n ? r - 1u : r;
    r = (r + 1u) * (r + 1u) <= n ? r + 1u : r;
    return r;
}
#else
HFN uint hatchIsqrt(uint n) {
    uint r = 0u;
    uint bit = 1u << 30;
    while (bit > n)
        bit >>= 2;
    while (bit != 0u) {
        if (n >= r + bit) {
            n -= r + bit;
            r = (r >> 1) + bit;
        } else {
            r >>= 1;
        }
        bit >>= 2;
    }
    return r;
}
#endif

// Floor of a / b for 0 <= a < 2^31 - 64 and b >= 1. C++: plain division. GLSL: from the float
// quotient, corrected twice with exact (wrapping) integer remainders, so it equals the
// integer quotient exactly; SIMD devices without vector integer division otherwise divide
// lane by lane.
#ifndef __cplusplus
HFN int hatchDiv(int a, int b) {
    float fb = float(b);
    int q = int(float(a) / fb);
    q += int(floor(float(a - q * b) / fb));
    int r = a - q * b;
    return q + (r < 0 ? -1 : (r >= b ? 1 : 0));
}
#else
HFN int hatchDiv(int a, int b) {
    return a / b;
}
#endif

// ---- candidate generation ----
struct StrokeSpec {
    uint centerX; // Q16
    uint centerY; // Q16
    uint len;     // Q16 (65536 = one tile width)
    uint angle;   // angle-table index
};

HFN StrokeSpec hatchCandidate(CellParams p, uint step, uint index) {
    StrokeSpec s;
    s.centerX = hatchRandom(p, step, index, 0u) & 0xffffu;
    s.centerY = hatchRandom(p, step, index, 1u) & 0xffffu;
    uint range = p.lenMaxQ16 - p.lenMinQ16 + 1u;
    s.len = p.lenMinQ16 + (((hatchRandom(p, step, index, 2u) & 0xffffu) * range) >> 16);
    if (p.stipple != 0u)
        s.len = 0u;
    // Layer: the k-th set bit of the column's mask, k uniform.
    uint r3 = hatchRandom(p, step, index, 3u);
    uint n = uint(bitCount(p.layerMask));
    uint k = ((r3 & 0xffffu) * n) >> 16;
    uint layer = 0u;
    for (uint b = 0u; b < uint(HATCH_MAX_LAYERS); ++b) {
        if ((p.layerMask & (1u << b)) != 0u) {
            if (k == 0u) {
                layer = b;
                break;
            }
            k -= 1u;
        }
    }
    int jitter = int(((r3 >> 16) * (2u * p.jitterSteps + 1u)) >> 16) - int(p.jitterSteps);
    s.angle = uint(int(p.layerAngle[layer]) + jitter) & uint(HATCH_ANGLE_STEPS - 1);
    return s;
}

// ---- a stroke's footprint at one level ----
// The stroke is a capsule: a segment of half length `halfLen` with round caps of radius
// `radius`, anti-aliased over one pixel, inked with the profile table. Pixels are visited
// column by column along the major axis (x when the stroke is more horizontal), which never
// visits a wrapped pixel twice: the major extent is capped to the tile size and each
// column's minor extent is far below it.
struct Footprint {
    int cx; // centre, Q8 pixels
    int cy;
    int c;        // cos, Q12
    int s;        // sin, Q12
    int halfLen;  // Q8
    int radius;   // Q8 (half width)
    int xMajor;   // 1: columns are x
    int m0;       // first major pixel index (unwrapped, may be negative)
    int mCount;   // number of major columns (<= size)
    int overlap;  // leading columns that the stroke's far end also covers (one tile on)
    int slopeQ12; // minor/major slope, Q12, signed
    int bandQ8;   // half height of the band of minor pixels around the centre line
    int uScale;   // Q16 factor: (along + halfLen) → profile u in Q8
    int vScale;   // Q16 factor: (perp + radius) → profile v in Q8
    uint sizeLog;
};

HFN Footprint hatchFootprint(HATCH_TABLES_PARAM StrokeSpec st, int halfWidthQ8, uint sizeLog) {
    Footprint f;
    f.sizeLog = sizeLog;
    int size = 1 << sizeLog;
    f.cx = int((st.centerX << sizeLog) >> 8);
    f.cy = int((st.centerY << sizeLog) >> 8);
    f.halfLen = int((st.len << sizeLog) >> 9);
    f.radius = halfWidthQ8;
    f.c = int(HATCH_TRIG(2u * st.angle));
    f.s = int(HATCH_TRIG(2u * st.angle + 1u));
    int ac = hatchAbs(f.c);
    int as = hatchAbs(f.s);
    f.xMajor = ac >= as ? 1 : 0;
    int major = f.xMajor != 0 ? ac : as;
    int minor = f.xMajor != 0 ? as : ac;
    int reach = f.radius + 128; // coverage is zero beyond radius + half a pixel
    int ext = ((f.halfLen + reach) * major + reach * minor) >> 12;
    int mc = f.xMajor != 0 ? f.cx : f.cy;
    int lo = mc - ext - 128;
    int hi = mc + ext - 128;
    f.m0 = -((-lo) >> 8); // ceil(lo / 256)
    int m1 = hi >> 8;     // floor(hi / 256)
    f.mCount = hatchMin(m1 - f.m0 + 1, size);
    // A stroke (with its caps) longer than the tile meets its own tail: its last columns
    // wrap onto its first ones, which then take the ink of both ends.
    f.overlap = hatchMax(m1 - f.m0 + 1 - size, 0);
    // Centre line: minor = minorCentre + (major - majorCentre) * slope.
    int sMinor = f.xMajor != 0 ? f.s : f.c;
    int sMajor = f.xMajor != 0 ? f.c : f.s;
    int slopeAbs = hatchDiv(hatchAbs(sMinor) << 12, hatchMax(hatchAbs(sMajor), 1));
    f.slopeQ12 = ((sMinor < 0) != (sMajor < 0)) ? -slopeAbs : slopeAbs;
    f.bandQ8 = hatchDiv(reach << 12, hatchMax(major, 1)) + 64; // + slope rounding (< 32)
    f.uScale = hatchDiv((HATCH_PROFILE_W - 1) * 256 * 65536, hatchMax(2 * f.halfLen, 1));
    f.vScale = hatchDiv((HATCH_PROFILE_H - 1) * 256 * 65536, hatchMax(2 * f.radius, 1));
    return f;
}

// Minor pixel range of column `i` (0 <= i < mCount): [first, first + count). An overlap
// column spans the bands of both ends of the stroke (one tile apart along the major axis).
HFN void hatchColumnRange(Footprint f, int i, HOUT(int) majorPixel, HOUT(int) first,
                          HOUT(int) count) {
    majorPixel = f.m0 + i;
    int mc = f.xMajor != 0 ? f.cx : f.cy;
    int nc = f.xMajor != 0 ? f.cy : f.cx;
    int dm = majorPixel * 256 + 128 - mc;
    int centre = nc + ((dm * f.slopeQ12) >> 12);
    int lo = centre - f.bandQ8 - 128;
    int hi = centre + f.bandQ8 - 128;
    if (i < f.overlap) {
        int far = centre + (((256 << f.sizeLog) * f.slopeQ12) >> 12);
        lo = hatchMin(lo, far - f.bandQ8 - 128);
        hi = hatchMax(hi, far + f.bandQ8 - 128);
    }
    first = -((-lo) >> 8);
    count = hatchClamp((hi >> 8) - first + 1, 0, 1 << f.sizeLog);
}

// Profile table sample nearest to (u, v), both Q8 in table samples. The table is an area
// average of the stroke image, so nearest sampling does not alias; the stroke's edges are
// anti-aliased analytically in hatchCoverage.
HFN int hatchProfile(HATCH_TABLES_PARAM int uq, int vq) {
    int u = hatchMin((uq + 128) >> 8, HATCH_PROFILE_W - 1);
    int v = hatchMin((vq + 128) >> 8, HATCH_PROFILE_H - 1);
    return int(HATCH_PROFILE(uint(v * HATCH_PROFILE_W + u)));
}

// Coverage (0..256) of a pixel at stroke coordinates (along, perp), Q8 pixels from the
// stroke centre.
HFN int hatchCoverageAt(HATCH_TABLES_PARAM Footprint f, int along, int perp) {
    int beyond = hatchMax(hatchAbs(along) - f.halfLen, 0);
    int ap = hatchAbs(perp);
    int dist = beyond == 0 ? ap : int(hatchIsqrt(uint(beyond * beyond + ap * ap)));
    int edge = hatchClamp(f.radius + 128 - dist, 0, 256);
    if (edge == 0)
        return 0;
    int uq = ((hatchClamp(along + f.halfLen, 0, 2 * f.halfLen)) * f.uScale) >> 16;
    int vq = ((hatchClamp(perp + f.radius, 0, 2 * f.radius)) * f.vScale) >> 16;
    if (f.halfLen == 0)
        uq = (HATCH_PROFILE_W - 1) * 128;
    int ink = hatchProfile(HATCH_TABLES_ARG uq, vq);
    return (edge * ink + 128) >> 8;
}

// Unshifted stroke coordinates of the centre of unwrapped pixel (px, py): along = a >> 12,
// perp = p >> 12. Moving one pixel along x adds (256 c, -256 s); along y adds (256 s, 256 c),
// so callers may step them incrementally and get exactly the same values.
HFN void hatchStrokeCoords(Footprint f, int px, int py, HOUT(int) a, HOUT(int) p) {
    int dx = px * 256 + 128 - f.cx;
    int dy = py * 256 + 128 - f.cy;
    a = dx * f.c + dy * f.s;
    p = dy * f.c - dx * f.s;
}

// Coverage (0..256) of the pixel whose unwrapped indices are (px, py).
HFN int hatchCoverage(HATCH_TABLES_PARAM Footprint f, int px, int py) {
    int a, p;
    hatchStrokeCoords(f, px, py, a, p);
    return hatchCoverageAt(HATCH_TABLES_ARG f, a >> 12, p >> 12);
}

// Coverage of pixel (px, py) of column i: in an overlap column, the stronger of the stroke's
// two ends (a stroke never inks a pixel twice).
HFN int hatchColumnCoverage(HATCH_TABLES_PARAM Footprint f, int i, int px, int py) {
    int cov = hatchCoverage(HATCH_TABLES_ARG f, px, py);
    if (i < f.overlap) {
        int far = 1 << f.sizeLog;
        int other = f.xMajor != 0 ? hatchCoverage(HATCH_TABLES_ARG f, px + far, py)
                                  : hatchCoverage(HATCH_TABLES_ARG f, px, py + far);
        cov = hatchMax(cov, other);
    }
    return cov;
}

// Darkness a pixel gains from ink of coverage `cov` (multiplicative ink: only darkens).
HFN uint hatchInk(uint darkness, int cov) {
    return ((65535u - darkness) * uint(cov) + 128u) >> 8;
}

// Pixel index in a level of size 1 << sizeLog (toroidal wrap).
HFN uint hatchWrapIndex(int px, int py, uint sizeLog) {
    int mask = (1 << sizeLog) - 1;
    return uint(((py & mask) << sizeLog) + (px & mask));
}

// Unwrapped pixel of (column i's major pixel, minor pixel).
HFN void hatchPixel(Footprint f, int majorPixel, int minorPixel, HOUT(int) px, HOUT(int) py) {
    px = f.xMajor != 0 ? majorPixel : minorPixel;
    py = f.xMajor != 0 ? minorPixel : majorPixel;
}

// ---- the measure a pixel contributes (darkness sum units) ----
HFN uint hatchMeasureGain(uint measure, uint before, uint gain) {
    if (measure == 0u)
        return gain;
    return (before < uint(HATCH_DARK_NONWHITE) && before + gain >= uint(HATCH_DARK_NONWHITE))
               ? 65535u
               : 0u;
}

// ---- Gaussian pyramid (Burt–Adelson 1-4-6-4-1), toroidal ----
HFN int hatchBinomial(int i) { // i in -2..2
    int a = hatchAbs(i);
    return a == 0 ? 6 : (a == 1 ? 4 : 1);
}

// Goodness of a scored candidate: Σ over receiving levels of its pyramid-weighted ink,
// divided by its length (Praun et al.); 0 = rejected (it would overshoot the cell's tone or
// adds nothing).
HFN uint64_t hatchGoodness(CellParams p, CellState st, uint64_t total, uint64_t addedHere,
                           uint strokeLen) {
    if (total == uint64_t(0) || st.measureSum[p.level] + addedHere > p.rejectAbove[p.level])
        return uint64_t(0);
    uint64_t g = (total * uint64_t(256)) / uint64_t(hatchMax(int(strokeLen >> 4), 1));
    return g > uint64_t(0) ? g : uint64_t(1);
}

// Level weight: scores of a level of 2^sizeLog pixels are scaled by (finest / size)², i.e.
// every level's term is a mean over its own pixels.
HFN uint hatchLevelShift(CellParams p, uint sizeLog) {
    return 2u * (p.coarsestLog + p.levelCount - 1u - sizeLog);
}

// Whiteness (Q8) of a Q16 darkness: the base of each level's pyramid.
HFN uint hatchWhiteness(uint darkness) {
    return (65535u - darkness) >> 8;
}

// ---- step bookkeeping, shared so both bakers stop at exactly the same point ----
// Applies the step's outcome (best candidate `best`, or none when bestGoodness == 0).
HFN void hatchFinishStep(HINOUT(CellState) st, CellParams p, uint64_t bestGoodness, StrokeSpec best,
                         CandidateScore bestScore) {
    st.step += 1u;
    st.hasStroke = 0u;
    if (bestGoodness != uint64_t(0)) {
        st.hasStroke = 1u;
        st.selCenterX = best.centerX;
        st.selCenterY = best.centerY;
        st.selLength = best.len;
        st.selAngle = best.angle;
        for (uint l = p.level; l < p.levelCount; ++l)
            st.measureSum[l] += bestScore.measureAdded[l];
        st.added += 1u;
        st.strokeCount += 1u;
        st.failedRun = 0u;
    } else {
        st.failedRun += 1u;
    }
    uint64_t m = st.measureSum[p.level];
    if (m >= p.stopAt[p.level] ||
        (st.failedRun >= uint(HATCH_FAILED_STEPS_NEAR) && m >= p.nearAt[p.level]) ||
        st.failedRun >= uint(HATCH_FAILED_STEPS_MAX) || st.step >= p.maxSteps)
        st.done = 1u;
}

#endif // HATCH_TAM_MATH_H
