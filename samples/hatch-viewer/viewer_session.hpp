// ViewerSession: what the viewer does besides drawing. The script's timed actions, the
// requests of the menus, keys and dropped files (taken one by one by the frame loop), the
// error line, the "modified" state of the scene and the question before unsaved changes are
// lost, and the names of numbered screenshots.
#pragma once

#include "viewer_controls.hpp"
#include "viewer_requests.hpp"
#include "viewer_script.hpp"

#include <deque>
#include <optional>
#include <string>

struct GLFWwindow;

namespace hatch::viewer {

/// The height of the menu bar that ViewerSession::drawMenus draws at the top of the window.
float menuBarHeight();

class ViewerSession {
public:
    /// `interactive`: a person may answer questions (no --frames); otherwise what would need
    /// an answer is refused with a message.
    ViewerSession(std::optional<Script> script, bool interactive);

    /// Runs the script's actions of `frame` (once per frame, however often it is called): edits
    /// of `controls` at once, requests queued. A failing action is reported and skipped.
    /// Returns whether any action ran.
    /// `last`: the run's last frame, when the "end" actions run too.
    bool runScript(uint64_t frame, ViewerControls& controls, bool last = false);
    /// Replaces the script; its frame numbers count from `frame`.
    void startScript(Script script, uint64_t frame);

    void push(ViewerRequest request);
    /// The next request to carry out, if any.
    std::optional<ViewerRequest> next();

    /// An error for the user: on stderr at once ("hatch-viewer: MESSAGE") and in the UI's
    /// error line until the next error or until dismissed.
    void report(const std::string& message);
    const std::string& error() const { return error_; }

    /// The scene as it is now (scene_io's sceneText), compared with the last saved or loaded.
    void setCurrentText(std::string text) { current_ = std::move(text); }
    /// The scene was just loaded or saved: what is shown now is not modified.
    void markSaved() { saved_ = current_; }
    bool modified() const { return current_ != saved_; }
    /// A line of state for the menu bar, after "(modified)" ("recording").
    void setStatus(std::string status) { status_ = std::move(status); }

    /// Whether `request` (an open or preset over the scene) may replace the scene now: yes when
    /// nothing is unsaved; else asks (interactive: the request waits for the answer in a modal)
    /// or refuses (non-interactive: reported).
    bool mayReplace(const ViewerRequest& request);

    /// Whether the window may close: asks first when the scene has unsaved changes
    /// (interactive).
    bool mayClose(GLFWwindow* window);

    /// F12 (a screenshot), Ctrl+Q (close the window, asking as its close button does) and the
    /// questions; called every frame, UI shown or not.
    void drawAlways();
    /// The menu bar (File: path field, open, save, run a script; Presets) and the error line.
    void drawMenus();

    /// The next free "hatch-viewer_NNNN.png" in the current folder.
    std::string nextScreenshotPath();

private:
    std::optional<Script> script_;
    uint64_t scriptBase_ = 0;
    size_t nextAction_ = 0;
    std::optional<uint64_t> lastScriptFrame_;
    uint64_t frame_ = 0; ///< the frame runScript saw last
    bool interactive_;
    std::deque<ViewerRequest> requests_;
    std::string error_;
    std::string current_, saved_;
    std::string status_;
    std::optional<ViewerRequest> waiting_; ///< an open over unsaved changes, being asked about
    bool askQuit_ = false, quitConfirmed_ = false;
    bool quitKey_ = false; ///< Ctrl+Q: closes the window at the next mayClose()
    char path_[1024] = {};
    char savePath_[1024] = "scene.json";
    uint32_t screenshotNumber_ = 0;
};

} // namespace hatch::viewer
