#include "viewer_session.hpp"

#include "script_actions.hpp"
#include "viewer_presets.hpp"

#include "hatch/samples/failure.hpp"
#include "hatch/samples/message_text.hpp"

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cstdio>
#include <filesystem>
#include <utility>

namespace hatch::viewer {

namespace {

constexpr const char* kUnsavedModal = "Unsaved changes";

bool replacesScene(RequestKind kind) {
    return kind == RequestKind::OpenScene || kind == RequestKind::OpenModel ||
           kind == RequestKind::LoadPreset;
}

} // namespace

float menuBarHeight() {
    return ImGui::GetFrameHeight();
}

ViewerSession::ViewerSession(std::optional<Script> script, bool interactive)
    : script_(std::move(script)), interactive_(interactive) {}

bool ViewerSession::runScript(uint64_t frame, ViewerControls& controls, bool last) {
    frame_ = frame;
    if (!script_ || lastScriptFrame_ == frame)
        return false;
    lastScriptFrame_ = frame;
    const size_t first = nextAction_;
    while (nextAction_ < script_->actions.size() &&
           (script_->actions[nextAction_].frame == kLastFrame
                ? last
                : scriptBase_ + script_->actions[nextAction_].frame <= frame)) {
        const ScriptAction& action = script_->actions[nextAction_++];
        auto ran = runAction(action.words, controls);
        if (!ran) {
            report(action.where + ": " + ran.error().message);
            continue;
        }
        if (*ran) {
            (*ran)->origin = action.where;
            push(std::move(**ran));
        }
    }
    return nextAction_ != first;
}

void ViewerSession::startScript(Script script, uint64_t frame) {
    script_ = std::move(script);
    scriptBase_ = frame;
    nextAction_ = 0;
    lastScriptFrame_.reset();
}

void ViewerSession::push(ViewerRequest request) {
    requests_.push_back(std::move(request));
}

std::optional<ViewerRequest> ViewerSession::next() {
    if (requests_.empty())
        return std::nullopt;
    ViewerRequest request = std::move(requests_.front());
    requests_.pop_front();
    return request;
}

void ViewerSession::report(const std::string& message) {
    error_ = samples::escapedText(message);
    std::fprintf(stderr, "hatch-viewer: %s\n", error_.c_str());
    std::fflush(stderr);
}

bool ViewerSession::mayReplace(const ViewerRequest& request) {
    if (!replacesScene(request.kind) || !modified())
        return true;
    if (!interactive_) {
        report((request.origin.empty() ? "" : request.origin + ": ") +
               "the scene has unsaved changes; not replaced (save it first, or 'discard')");
        return false;
    }
    waiting_ = request;
    return false;
}

bool ViewerSession::mayClose(GLFWwindow* window) {
    // The question was answered "go on": close once its save (if any) has been carried out.
    if (quitConfirmed_ && requests_.empty())
        return true;
    if (std::exchange(quitKey_, false))
        glfwSetWindowShouldClose(window, GLFW_TRUE); // as the window's close button
    if (!glfwWindowShouldClose(window))
        return false;
    if (!interactive_ || !modified())
        return true;
    glfwSetWindowShouldClose(window, GLFW_FALSE);
    askQuit_ = true;
    return false;
}

void ViewerSession::drawAlways() {
    const ImGuiIO& io = ImGui::GetIO();
    if (!io.WantCaptureKeyboard && ImGui::IsKeyPressed(GLFW_KEY_F12, false))
        push({RequestKind::Screenshot, "", "F12"});
    if (!io.WantCaptureKeyboard && io.KeyCtrl && ImGui::IsKeyPressed(GLFW_KEY_Q, false))
        quitKey_ = true;
    if (!waiting_ && !askQuit_)
        return;
    if (!ImGui::IsPopupOpen(kUnsavedModal))
        ImGui::OpenPopup(kUnsavedModal);
    if (!ImGui::BeginPopupModal(kUnsavedModal, nullptr, ImGuiWindowFlags_AlwaysAutoResize))
        return;
    ImGui::TextUnformatted(askQuit_ ? "The scene has unsaved changes. Quit anyway?"
                                    : "The scene has unsaved changes. Replace it anyway?");
    ImGui::InputText("save as", savePath_, sizeof savePath_);
    const auto finish = [&](bool go, bool save) {
        if (save)
            push({RequestKind::SaveScene, savePath_, "menu"});
        if (go) {
            if (!save)
                push({RequestKind::Discard, "", "menu"});
            if (askQuit_)
                quitConfirmed_ = true;
            else if (waiting_)
                push(*waiting_);
        }
        waiting_.reset();
        askQuit_ = false;
        ImGui::CloseCurrentPopup();
    };
    if (ImGui::Button("Save and go on"))
        finish(true, true);
    ImGui::SameLine();
    if (ImGui::Button("Discard changes"))
        finish(true, false);
    ImGui::SameLine();
    if (ImGui::Button("Cancel"))
        finish(false, false);
    ImGui::EndPopup();
}

void ViewerSession::drawMenus() {
    if (ImGui::BeginMainMenuBar()) {
        if (ImGui::BeginMenu("File")) {
            ImGui::InputText("path", path_, sizeof path_);
            if (ImGui::MenuItem("Open scene (path)"))
                push({RequestKind::OpenScene, path_, "menu"});
            if (ImGui::MenuItem("Open model (path)"))
                push({RequestKind::OpenModel, path_, "menu"});
            if (ImGui::MenuItem("Save scene (path)"))
                push({RequestKind::SaveScene, path_, "menu"});
            if (ImGui::MenuItem("Run script (path)")) {
                if (auto script = readScript(path_); !script)
                    report(script.error().message);
                else
                    startScript(std::move(*script), frame_ + 1);
            }
            if (ImGui::MenuItem("Start recording (path: folder)"))
                push({RequestKind::RecordStart, path_, "menu"});
            if (ImGui::MenuItem("Stop recording (PNGs and a GIF)"))
                push({RequestKind::RecordStop, "", "menu"});
            if (ImGui::MenuItem("Screenshot", "F12"))
                push({RequestKind::Screenshot, "", "menu"});
            ImGui::EndMenu();
        }
        if (ImGui::BeginMenu("Presets")) {
            for (const Preset& preset : presets())
                if (ImGui::MenuItem(preset.title))
                    push({RequestKind::LoadPreset, preset.name, "menu"});
            ImGui::EndMenu();
        }
        if (modified())
            ImGui::TextUnformatted("  (modified)");
        if (!status_.empty())
            ImGui::Text("  %s", status_.c_str());
        ImGui::EndMainMenuBar();
    }
    if (error_.empty())
        return;
    const ImGuiViewport* viewport = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(ImVec2(4.0f, viewport->Size.y - 4.0f), ImGuiCond_Always,
                            ImVec2(0.0f, 1.0f));
    ImGui::SetNextWindowBgAlpha(0.8f);
    const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration |
                                   ImGuiWindowFlags_AlwaysAutoResize |
                                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoNav;
    if (ImGui::Begin("error", nullptr, flags)) {
        ImGui::PushTextWrapPos(viewport->Size.x * 0.6f);
        ImGui::TextColored(ImVec4(1.0f, 0.25f, 0.2f, 1.0f), "%s", error_.c_str());
        ImGui::PopTextWrapPos();
        if (ImGui::SmallButton("dismiss"))
            error_.clear();
    }
    ImGui::End();
}

std::string ViewerSession::nextScreenshotPath() {
    for (;;) {
        char name[64];
        std::snprintf(name, sizeof name, "hatch-viewer_%04u.png", ++screenshotNumber_);
        std::error_code ec;
        if (!std::filesystem::exists(name, ec))
            return name;
    }
}

} // namespace hatch::viewer
