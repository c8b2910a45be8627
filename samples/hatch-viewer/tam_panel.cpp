#include "tam_panel.hpp"

#include "hatch/bake/spec_text.hpp"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>

namespace hatch::viewer {

namespace {

/// The outcome of an action: shown in the panel, and on stderr when it failed.
void report(TamPanelState& ui, const Result<void>& result, const std::string& done) {
    ui.messageIsError = !result.ok();
    ui.message = result.ok() ? done : result.error().message;
    if (!result.ok())
        std::fprintf(stderr, "hatch-viewer: %s\n", ui.message.c_str());
}

void takeDraft(TamPanelState& ui, const SceneTam& tam, size_t index) {
    ui.draft = tam.tam.spec;
    ui.draftOf = index;
    const auto& fields = bake::specFields();
    ui.fieldText.assign(fields.size(), {});
    ui.fieldError.assign(fields.size(), {});
    for (size_t i = 0; i < fields.size(); ++i)
        ui.fieldText[i] = bake::getSpecField(ui.draft, fields[i].key);
}

void tamList(ViewerState& state, TamPanelState& ui) {
    const std::vector<SceneTam>& tams = state.scene.tams;
    for (size_t i = 0; i < tams.size(); ++i) {
        char label[160];
        std::snprintf(label, sizeof label, "%zu: %s  (%u tones, %u px)", i, tams[i].name.c_str(),
                      tams[i].tam.toneCount, tams[i].tam.finestSize);
        if (ImGui::Selectable(label, ui.selected == i))
            ui.selected = i;
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s", tams[i].source.c_str());
    }
    ImGui::InputText("##tam path", &ui.loadPath);
    ImGui::SameLine();
    if (ImGui::Button("load KTX2")) {
        auto loaded = loadTam(state, ui.loadPath);
        report(ui, loaded ? Result<void>{} : Result<void>{loaded.error()}, "loaded " + ui.loadPath);
        if (loaded)
            ui.selected = *loaded;
    }
}

void specEditor(TamPanelState& ui) {
    const auto& fields = bake::specFields();
    if (!ImGui::TreeNode("spec (every field; hatch-bake's keys)"))
        return;
    for (size_t i = 0; i < fields.size(); ++i) {
        ImGui::PushID(int(i));
        const bool bad = !ui.fieldError[i].empty();
        if (bad)
            ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0.6f, 0.1f, 0.1f, 1.0f));
        if (ImGui::InputText(fields[i].key.c_str(), &ui.fieldText[i])) {
            auto set = bake::setSpecField(ui.draft, fields[i].key, ui.fieldText[i]);
            ui.fieldError[i] = set ? std::string() : set.error().message;
        }
        if (bad)
            ImGui::PopStyleColor();
        if (ImGui::IsItemHovered())
            ImGui::SetTooltip("%s %s\n%s%s%s", fields[i].key.c_str(), fields[i].valueHint.c_str(),
                              fields[i].help.c_str(), bad ? "\n" : "", ui.fieldError[i].c_str());
        ImGui::PopID();
    }
    ImGui::TreePop();
}

void rebakeControls(ViewerState& state, TamPanelState& ui) {
    const RebakeReport& r = state.rebake.report();
    const std::string problem = bake::validate(ui.draft);
    const bool fieldsOk = std::all_of(ui.fieldError.begin(), ui.fieldError.end(),
                                      [](const std::string& e) { return e.empty(); });
    if (!problem.empty())
        ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "spec: %s", problem.c_str());
    ImGui::BeginDisabled(!problem.empty() || !fieldsOk);
    if (ImGui::Button(state.rebake.running() ? "restart re-bake" : "re-bake"))
        report(ui, startRebake(state, ui.draft, ui.selected), "re-bake started");
    ImGui::EndDisabled();
    ImGui::SameLine();
    ImGui::BeginDisabled(!state.rebake.running());
    if (ImGui::Button("cancel")) {
        cancelRebake(state);
        report(ui, {}, "re-bake cancelled; the old TAM stays");
    }
    ImGui::EndDisabled();
    if (ImGui::SliderInt("steps a frame", &ui.stepsPerFrame, 0, 64,
                         ui.stepsPerFrame == 0 ? "auto" : "%d"))
        state.rebake.setStepsPerFrame(uint32_t(ui.stepsPerFrame));
    static constexpr const char* kSwap[] = {"auto", "on the device (updateTam(cmd))",
                                            "upload the read-back"};
    if (ImGui::Combo("swap", &ui.swapPath, kSwap, 3))
        state.rebake.setSwapPath(SwapPath(ui.swapPath));
    if (state.rebake.running()) {
        char text[80];
        if (r.subStepsPerFrame > 0)
            std::snprintf(text, sizeof text, "%u / %u cells, %u/%u step a frame",
                          r.progress.cellsDone, r.progress.cellsTotal, r.subStepsPerFrame,
                          r.subStepsPerStep);
        else
            std::snprintf(text, sizeof text, "%u / %u cells, %u a frame", r.progress.cellsDone,
                          r.progress.cellsTotal, r.stepsPerFrame);
        ImGui::ProgressBar(float(r.progress.fraction), ImVec2(-1, 0), text);
    } else if (r.completed > 0) {
        ImGui::Text("last re-bake: %.2f s over %llu frames", r.lastSeconds,
                    static_cast<unsigned long long>(r.lastFrames));
    }
    if (!r.error.empty())
        ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "re-bake: %s", r.error.c_str());
}

void exports(ViewerState& state, TamPanelState& ui) {
    ImGui::InputText("##ktx2", &ui.ktx2Path);
    ImGui::SameLine();
    if (ImGui::Button("export KTX2"))
        report(ui, exportTam(state, ui.selected, TamExport::Ktx2, ui.ktx2Path),
               "wrote " + ui.ktx2Path);
    ImGui::InputText("##sheet", &ui.sheetPath);
    ImGui::SameLine();
    if (ImGui::Button("export sheet PNG"))
        report(ui, exportTam(state, ui.selected, TamExport::ContactSheet, ui.sheetPath),
               "wrote " + ui.sheetPath);
}

void tamSectionBody(ViewerState& state, TamPanelState& ui) {
    if (state.controls.openTamCells)
        ui.selected = state.controls.tamCellsOf;
    ui.selected = std::min(ui.selected, state.scene.tams.size() - 1);
    tamList(state, ui);
    ImGui::Separator();
    const SceneTam& tam = state.scene.tams[ui.selected];
    // A fresh draft when another TAM is chosen, or when a re-bake replaced this one's spec.
    if (ui.draftOf != ui.selected)
        takeDraft(ui, tam, ui.selected);
    ImGui::Text("TAM %zu: %s", ui.selected, tam.name.c_str());
    if (state.controls.openTamCells)
        ImGui::SetNextItemOpen(true, ImGuiCond_Always);
    if (ui.cells && ImGui::TreeNode("cells")) {
        ui.cells->reserve(tam, ui.selected);
        if (state.controls.openTamCells)
            ImGui::SetScrollHereY(1.0f); // bring the cells into view (from the next frame)
        ImGui::TreePop();
    }
    specEditor(ui);
    if (ImGui::SmallButton("reset spec to the TAM's"))
        takeDraft(ui, tam, ui.selected);
    rebakeControls(state, ui);
    exports(state, ui);
    if (!ui.message.empty())
        ImGui::TextColored(ui.messageIsError ? ImVec4(1, 0.4f, 0.4f, 1) : ImVec4(0.6f, 1, 0.6f, 1),
                           "%s", ui.message.c_str());
}

} // namespace

void drawTamSection(ViewerState& state, TamPanelState& ui) {
    if (!ImGui::Begin("hatch")) {
        ImGui::End();
        return;
    }
    if (state.rebake.running()) {
        const RebakeReport& r = state.rebake.report();
        ImGui::ProgressBar(float(r.progress.fraction), ImVec2(-1, 0), "re-baking");
    }
    const bool open = state.controls.openTamCells;
    if (open)
        ImGui::SetNextItemOpen(true, ImGuiCond_Always);
    if (ImGui::CollapsingHeader("TAMs"))
        tamSectionBody(state, ui);
    if (open)
        state.controls.openTamCells = false;
    ImGui::End();
}

} // namespace hatch::viewer
