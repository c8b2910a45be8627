// Uses the installed package: a spec validates, the CPU reference bakes a tiny TAM, and the
// version matches the headers.
#include <hatch/bake/baker.hpp>
#include <hatch/context.hpp>
#include <hatch/version.hpp>

#include <cstdio>

int main() {
    hatch::bake::TamSpec spec;
    spec.finestSize = 16;
    spec.levelCount = 1;
    spec.toneCount = 2;
    spec.candidates = spec.candidatesDark = 4;
    auto tam = hatch::bake::bakeCpu(spec, hatch::bake::builtinPenProfile());
    if (!tam || hatch::version() != HATCH_VERSION) {
        std::puts("consumer: FAILED");
        return 1;
    }
    std::printf("consumer: hatch %s baked %zu strokes\n", hatch::versionString(),
                tam->strokes.size());
    return 0;
}
