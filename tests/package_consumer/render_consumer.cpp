// A render-only program against the installed package: it links hatch::hatch and hatch::tam
// alone (no baker, no OpenImageIO). It writes a blank TAM as KTX2, loads it back with
// loadTamKtx2, and takes the renderer's view of it; Renderer::create is referenced so that the
// renderer's code links too.
#include <hatch/bake/ktx2.hpp>
#include <hatch/bake/tam_file.hpp>
#include <hatch/renderer.hpp>

#include <cstdio>
#include <string>

int main(int argc, char** argv) {
    const std::string path = std::string(argc > 1 ? argv[1] : ".") + "/render_consumer.ktx2";
    hatch::bake::TamSpec spec;
    spec.finestSize = 16;
    spec.levelCount = 1;
    spec.toneCount = 2;
    const hatch::bake::Tam blank = hatch::bake::makeEmptyTam(spec);
    if (!hatch::bake::writeKtx2(blank, path)) {
        std::puts("render consumer: FAILED to write");
        return 1;
    }
    auto loaded = hatch::bake::loadTamKtx2(path);
    if (!loaded || loaded->texels != blank.texels) {
        std::puts("render consumer: FAILED to load");
        return 1;
    }
    const hatch::TamTexture texture = hatch::bake::toTamTexture(*loaded);
    auto create = &hatch::Renderer::create;
    std::printf("render consumer: %u tones of %u px, renderer %s\n", texture.layers, texture.size,
                create ? "linked" : "missing");
    return 0;
}
