// The viewer's objects in creation order (destroyed in reverse: the scene and the UI before the
// device, after a wait for the device to be idle), and the frame loop.
#include "viewer_app.hpp"

#include "control_panel.hpp"
#include "file_drop.hpp"
#include "frame_pass.hpp"
#include "frame_record.hpp"
#include "frame_recorder.hpp"
#include "frame_ring.hpp"
#include "gpu_timer.hpp"
#include "imgui_layer.hpp"
#include "live_rebake.hpp"
#include "orbit_input.hpp"
#include "part_materials.hpp"
#include "render_session.hpp"
#include "scene_io.hpp"
#include "scene_poser.hpp"
#include "screenshot.hpp"
#include "swapchain.hpp"
#include "tam_panel.hpp"
#include "timeline_panel.hpp"
#include "transform_panel.hpp"
#include "viewer_actions.hpp"
#include "viewer_error.hpp"
#include "viewer_presets.hpp"
#include "viewer_scene.hpp"
#include "viewer_session.hpp"
#include "viewer_stats.hpp"
#include "vulkan_device.hpp"
#include "vulkan_instance.hpp"
#include "window_system.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <utility>

namespace hatch::viewer {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// Waits for the device to be idle when it goes out of scope, so that what is destroyed after
/// it (declared before it) is no longer in use, on errors too.
class IdleOnExit {
public:
    explicit IdleOnExit(VkDevice device) : device_(device) {}
    IdleOnExit(const IdleOnExit&) = delete;
    IdleOnExit& operator=(const IdleOnExit&) = delete;
    ~IdleOnExit() { vkDeviceWaitIdle(device_); }

private:
    VkDevice device_;
};

ViewerControls initialControls(const render_cli::RenderOptions& scenery, const ViewerScene& scene,
                               bool showUi) {
    ViewerControls controls;
    controls.materials = scene.materials;
    controls.tiling = scene.tiling;
    controls.objectColors.assign(scene.materials.size(), {1.0f, 1.0f, 1.0f});
    controls.lights = scenery.lights;
    std::copy(std::begin(scenery.shading.ambientColor), std::end(scenery.shading.ambientColor),
              controls.ambientColor);
    controls.ambientStrength = scenery.shading.ambientStrength;
    std::copy(std::begin(scenery.shading.material.hatchBackground),
              std::end(scenery.shading.material.hatchBackground), controls.background);
    controls.camera = scenery.camera;
    for (size_t i = 0; i < controls.materials.size(); ++i)
        controls.transforms.push_back(i < scenery.objects.size() ? scenery.objects[i].transform
                                                                 : render_cli::Transform{});
    controls.showUi = showUi;
    // hatch-viewer's animation rates of the scene file ("spin-speed", "orbit-speed", ...).
    for (size_t i = 0; i < scenery.objects.size(); ++i)
        if (const float spin = scenery.objects[i].spinDegreesPerSecond; spin != 0) {
            controls.animation.spinDegreesPerSecond.resize(scenery.objects.size(), 0.0f);
            controls.animation.spinDegreesPerSecond[i] = spin;
        }
    controls.animation.cameraOrbitDegreesPerSecond = scenery.animation.orbitDegreesPerSecond;
    controls.animation.lightOrbitDegreesPerSecond = scenery.animation.lightOrbitDegreesPerSecond;
    controls.animation.zoomPerSecond = scenery.animation.zoomPerSecond;
    controls.animation.speed = scenery.animation.clipSpeed;
    controls.animation.playing = scenery.animation.clipPlaying;
    return controls;
}

/// Running sums of the frame times for the summary a non-interactive run prints.
struct TimeTotals {
    double frameMs = 0, cpuMs = 0, gpuMs = 0;
    uint32_t frames = 0, gpuFrames = 0;
};

class Viewer {
public:
    /// `log` must outlive the viewer (the instance's destruction can still report).
    Viewer(const ViewerOptions& options, ValidationLog& log);
    /// The loop; returns when the window closes or after options.frames frames.
    void run();
    /// The last frame, read back, with --screenshot.
    std::optional<bake::Image8>& screenshot() { return screenshot_; }

private:
    bool drawFrame(bool last);
    void recordFrame(FrameSlot& slot, uint32_t image, bool copy);
    void printSummary() const;
    /// The script's actions of this frame, dropped files, then every request queued.
    void serviceRequests(bool last);
    void carryOut(const ViewerRequest& request);
    /// Builds the scene of `next` and swaps it in; throws ViewerError (the old scene stays).
    void replaceScene(render_cli::RenderOptions next);
    /// The scene as a scene file's text, for the "modified" state.
    /// Without the animation's pose: a playing animation does not make the scene "modified".
    std::string currentText() const {
        return sceneText(sceneOptions_, controls_, scene_, nullptr, "");
    }
    void writeShot(const bake::Image8& image);
    void stopRecording();
    /// Says, for each recording written (on the recorder's worker thread), where it went.
    void reportRecordings(std::vector<Result<std::string>> written);
    ViewerState state() { return {controls_, scene_, rebake_}; }
    /// The --action entries of this frame, then the re-bake's requests (between frames).
    void runActions();
    /// A failure of an action or of the re-bake: on stderr and in the TAM section.
    void reportFailure(const Error& error);

    const ViewerOptions& options_;
    render_cli::RenderOptions sceneOptions_; ///< the scene shown (options_.scene at the start)
    render_cli::TamInput tamInput_;
    std::unique_ptr<render_cli::SceneContent> content_;
    std::optional<bake::Image8> screenshot_;
    // Set up in this order, torn down in reverse.
    Glfw glfw_;
    Instance instance_;
    Window window_;
    Surface surface_;
    Device device_;
    VkSurfaceFormatKHR format_;
    /// The pass's samples a pixel, fixed at the start (--msaa, else the first scene's "msaa").
    VkSampleCountFlagBits samples_;
    DeviceObject<VkRenderPass> pass_;
    Swapchain swapchain_;
    FrameRing frames_;
    GpuTimer timer_;
    GpuTimer uiTimer_;     ///< the UI's own GPU time, inside the pass
    GpuTimer rebakeTimer_; ///< the re-bake slice's GPU time, before the pass
    ImGuiLayer ui_;
    ViewerScene scene_;
    /// This frame's materials and items with the parts' double-sided and cutout copies
    /// (render_cli::drawWithPartMaterials): what the renderer draws.
    render_cli::PartMaterialDraw drawn_;
    LiveRebake rebake_; // its job and images are destroyed after the idle wait below
    TamCellsView cells_;
    IdleOnExit idle_;
    ViewerControls controls_;
    std::optional<GpuBuffer> readback_;
    std::unique_ptr<ScenePoser> poser_;
    ViewerSession session_;
    FileDrop drop_;
    std::string shotPath_; ///< a screenshot of this frame (script, F12, menu)
    FrameRecorder recorder_;

    uint64_t frameIndex_ = 0;
    bool recreate_ = false;
    Clock::time_point lastStart_{};
    FrameTimes times_;
    TimeTotals totals_;
    TamPanelState tamPanel_;
    ViewerStats stats_;
    size_t nextAction_ = 0; ///< options_.actions run so far
    bool rebakedLastFrame_ = false;
    double uiMs_ = 0; ///< this frame's UI: building the widgets and recording them
};

RendererDesc rendererDesc(const render_cli::SceneContent& content, VkFormat color,
                          VkRenderPass pass, VkSampleCountFlagBits samples) {
    RendererDesc desc = render_cli::rendererDescFor(content);
    desc.colorFormat = color;
    desc.samples = samples; // the pass's: the colour resolves into the swapchain image
    desc.depthFormat = kDepthFormat;
    desc.renderPass = pass; // ImGui 1.86 needs a VkRenderPass: hatch draws in the same one
    desc.subpass = 0;
    desc.framesInFlight = kFramesInFlight;
    return desc;
}

Viewer::Viewer(const ViewerOptions& options, ValidationLog& log)
    : options_(options), sceneOptions_(options.scene),
      // Everything that can be bad input is checked before any window or device work.
      tamInput_(take(render_cli::prepareTam(sceneOptions_))),
      content_(
          std::make_unique<render_cli::SceneContent>(take(render_cli::buildScene(sceneOptions_)))),
      instance_(glfw_.instanceExtensions(), options.scene.validation, log),
      window_(glfw_, options.scene.width, options.scene.height, "hatch-viewer"),
      surface_(instance_.get(), window_), device_(glfw_, instance_.get(), options.scene.device),
      format_(chooseSurfaceFormat(device_, surface_.get())),
      samples_(frameSamples(device_.physical(), options.scene.samples)),
      pass_(makeFramePass(device_.get(), format_.format, kDepthFormat, samples_)),
      swapchain_(device_, surface_.get(), format_, pass_.get(), window_.framebufferExtent(),
                 samples_),
      frames_(device_), timer_(device_, kFramesInFlight), uiTimer_(device_, kFramesInFlight),
      rebakeTimer_(device_, kFramesInFlight),
      ui_(window_, device_, pass_.get(), samples_, swapchain_.imageCount(), frames_),
      scene_(loadScene(device_.hatchHandles(),
                       rendererDesc(*content_, format_.format, pass_.get(), samples_),
                       sceneOptions_, std::move(tamInput_), *content_)),
      rebake_(device_.hatchHandles(), kFramesInFlight),
      cells_(device_, format_.format, swapchain_.copyTarget(), kFramesInFlight),
      idle_(device_.get()), controls_(initialControls(sceneOptions_, scene_, !options.hideUi)),
      poser_(std::make_unique<ScenePoser>(*content_, sceneOptions_)),
      session_(options.script, options.frames == 0), drop_(window_.get()) {
    tamPanel_.cells = &cells_;
    stats_.setCollecting(options.stats || !options.statsTrace.empty());
    rebake_.setSwapPath(options.rebakeSwap == "device"   ? SwapPath::Device
                        : options.rebakeSwap == "upload" ? SwapPath::Upload
                                                         : SwapPath::Auto);
    tamPanel_.swapPath = int(options.rebakeSwap == "device"   ? SwapPath::Device
                             : options.rebakeSwap == "upload" ? SwapPath::Upload
                                                              : SwapPath::Auto);
    if (options.frames != 0) // a steady timeline: frame i shows i / fps seconds
        controls_.animation.fixedStep = 1.0 / sceneOptions_.animation.framesPerSecond;
    session_.setCurrentText(currentText());
    session_.markSaved();
    // Compile the pipelines of the first frame's materials before it.
    unwrap(scene_.renderer.prepare(controls_.materials, controls_.lights),
           "hatch::Renderer::prepare");
}

void Viewer::recordFrame(FrameSlot& slot, uint32_t image, bool copy) {
    const uint32_t slotIndex = frames_.slotIndex(frameIndex_);
    const VkExtent2D extent = swapchain_.extent();
    frames_.begin(slot);
    timer_.begin(slot.cmd, slotIndex);

    PassBegin begin;
    begin.pass = pass_.get();
    begin.framebuffer = swapchain_.framebuffer(image);
    begin.extent = extent;
    std::copy(std::begin(controls_.background), std::end(controls_.background), begin.clearColor);
    begin.clearDepth = sceneOptions_.reverseZ ? 0.0f : 1.0f;
    // A slice of a live re-bake (compute, outside the pass), and the swap once it is done.
    const bool rebaking = rebake_.running();
    rebakeTimer_.reset(slot.cmd, slotIndex);
    rebakeTimer_.beginAfter(slot.cmd, slotIndex);
    if (auto swapped = rebake_.record(slot.cmd, scene_, frameIndex_); !swapped) {
        reportFailure(swapped.error());
        rebake_.requestCancel();
    }
    rebakeTimer_.end(slot.cmd, slotIndex);
    rebakedLastFrame_ = rebaking;
    if (rebaking) {
        const RebakeReport& report = rebake_.report();
        stats_.addSlice(frameIndex_, report.subStepsPerFrame, report.stepsPerFrame,
                        report.sliceLevel);
    }
    uiTimer_.reset(slot.cmd, slotIndex);
    beginFramePass(slot.cmd, begin);

    render_cli::RenderOptions view = sceneOptions_; // the camera and lights of this frame
    view.camera = controls_.camera;
    view.lights = controls_.lights;
    view.width = extent.width;
    view.height = extent.height;
    // The light and camera orbits through hatch-render's own math: frame 1 of 2 turns them by
    // half of the animation's degrees.
    view.animation = render_cli::Animation{};
    view.animation.frames = 2;
    view.animation.lightOrbitDegrees = 2.0f * float(poser_->lightOrbitDegrees());
    view.animation.orbitDegrees = 2.0f * float(poser_->cameraOrbitDegrees());
    render_cli::FrameView frameView = render_cli::frameView(view, 1, scene_.bounds);
    for (size_t i = 0; i < scene_.items.size(); ++i) {
        DrawItem& item = scene_.items[i];
        item.tiling = controls_.tiling[item.material];
        for (int c = 0; c < 3; ++c)
            item.objectColor[c] =
                scene_.itemColors[i][size_t(c)] * controls_.objectColors[item.material][size_t(c)];
    }
    render_cli::drawWithPartMaterials(controls_.materials, scene_.items, *content_, drawn_);
    FrameParams params;
    params.camera = frameView.camera;
    params.lights = frameView.lights;
    params.materials = drawn_.materials;
    std::copy(std::begin(controls_.ambientColor), std::end(controls_.ambientColor),
              params.ambientColor);
    params.ambientStrength = controls_.ambientStrength;
    params.frameIndex = frameIndex_;
    PassState pass;
    pass.extent = extent;
    if (sceneOptions_.reverseZ)
        pass.depthCompare = VK_COMPARE_OP_GREATER;
    // The pipeline variants the edited materials and lights need, compiled before the draw
    // (which would compile them too, with a warning); nothing to do when none is missing.
    unwrap(scene_.renderer.prepare(drawn_.materials, controls_.lights), "hatch::Renderer::prepare");
    unwrap(scene_.renderer.recordInPass(slot.cmd, pass, params, drawn_.items),
           "hatch::Renderer::recordInPass");
    const Clock::time_point uiStart = Clock::now();
    uiTimer_.beginAfter(slot.cmd, slotIndex);
    ui_.record(slot.cmd); // after hatch, in the same pass: the UI is on top
    uiTimer_.end(slot.cmd, slotIndex);
    uiMs_ += millisecondsSince(uiStart);

    const ImageOverlay* cells = cells_.overlayFor(slotIndex, extent); // the TAM's cells
    if (copy)
        endFrameWithCopy(slot.cmd, swapchain_.image(image), extent, *readback_, cells);
    else
        endFrameForPresent(slot.cmd, swapchain_.image(image), cells);
    timer_.end(slot.cmd, slotIndex);
}

/// One frame; false when it was skipped (minimised, or the swapchain was out of date).
bool Viewer::drawFrame(bool last) {
    window_.pollEvents();
    serviceRequests(last);
    const VkExtent2D wanted = window_.framebufferExtent();
    if (wanted.width == 0 || wanted.height == 0) { // minimised: nothing to draw into
        window_.waitEvents();
        return false;
    }
    const VkExtent2D current = swapchain_.extent();
    if (recreate_ || wanted.width != current.width || wanted.height != current.height) {
        swapchain_.recreate(wanted);
        ui_.setImageCount(swapchain_.imageCount());
        recreate_ = false;
    }

    FrameSlot& slot = frames_.wait(frameIndex_);
    const uint32_t slotIndex = frames_.slotIndex(frameIndex_);
    if (const auto gpu = timer_.read(slotIndex)) { // the frame that used this slot last
        times_.gpuMs = *gpu;
        times_.gpuKnown = true;
        totals_.gpuMs += *gpu;
        ++totals_.gpuFrames;
        if (frameIndex_ >= kFramesInFlight) {
            const std::optional<double> sliceMs = rebakeTimer_.read(slotIndex);
            rebake_.observeGpuTime(frameIndex_ - kFramesInFlight, *gpu, sliceMs);
            if (sliceMs)
                stats_.addSliceGpuTime(frameIndex_ - kFramesInFlight, *sliceMs);
            stats_.addGpuTime(frameIndex_ - kFramesInFlight, *gpu);
        }
    }
    if (const auto ui = uiTimer_.read(slotIndex); ui && frameIndex_ >= kFramesInFlight)
        stats_.addUiGpuTime(frameIndex_ - kFramesInFlight, *ui);
    runActions();
    uint32_t image = 0;
    const VkResult acquired = swapchain_.acquire(slot.imageAcquired.get(), image);
    if (acquired == VK_ERROR_OUT_OF_DATE_KHR) {
        recreate_ = true;
        return false;
    }
    recreate_ = acquired == VK_SUBOPTIMAL_KHR;

    const Clock::time_point start = Clock::now();
    if (frameIndex_ > 0) {
        times_.frameMs = std::chrono::duration<double, std::milli>(start - lastStart_).count();
        totals_.frameMs += times_.frameMs;
        ++totals_.frames;
        stats_.addFrameTime(frameIndex_, times_.frameMs, rebakedLastFrame_);
    }
    lastStart_ = start;

    const Clock::time_point uiStart = Clock::now();
    ui_.newFrame();
    applyInput(controls_);
    poser_->advance(controls_.animation, times_.frameMs / 1000.0, controls_.transforms,
                    scene_.items, controls_.camera);
    session_.drawAlways();
    if (controls_.showUi) {
        drawControlPanel(controls_, scene_);
        ViewerState edits = state();
        drawTamSection(edits, tamPanel_);
        drawFrameTimes(times_, device_.name());
        session_.drawMenus();
        drawTransformFields(controls_);
        drawTimeline(controls_, poser_->clipSeconds());
        session_.setCurrentText(currentText()); // for the menu bar's "(modified)"
    }
    uiMs_ = millisecondsSince(uiStart);
    const bool recorded = recorder_.takesFrame(times_.frameMs / 1000.0);
    const bool copy = (last && !options_.screenshot.empty()) || !shotPath_.empty() || recorded;
    if (copy) {
        const VkExtent2D extent = swapchain_.extent();
        readback_ = makeReadbackBuffer(device_, VkDeviceSize(extent.width) * extent.height * 4);
    }
    recordFrame(slot, image, copy);
    stats_.addFrame(frameIndex_, uiMs_, rebakedLastFrame_);
    frames_.submit(slot, slot.imageAcquired.get(), swapchain_.renderFinished(image));
    times_.cpuMs = millisecondsSince(start);
    totals_.cpuMs += times_.cpuMs;

    const VkResult presented = swapchain_.present(image);
    recreate_ = recreate_ || presented != VK_SUCCESS;
    if (copy) {
        frames_.waitAll();
        bake::Image8 shot = readbackToRgb(*readback_, swapchain_.extent(), format_.format);
        if (!shotPath_.empty())
            writeShot(shot);
        if (recorded && recorder_.add(shot))
            stopRecording();
        if (last && !options_.screenshot.empty())
            screenshot_ = std::move(shot);
    }
    ++frameIndex_;
    return true;
}

void Viewer::run() {
    for (;;) {
        if (window_.closeRequested()) // "modified" as of now, before the question
            session_.setCurrentText(currentText());
        if (session_.mayClose(window_.get()))
            break;
        // --frames N: at least N frames, and on until every --action ran and a re-bake they
        // started has swapped in.
        const bool busy = nextAction_ < options_.actions.size() || rebake_.running();
        const bool last = options_.frames != 0 && frameIndex_ + 1 >= options_.frames && !busy;
        if (drawFrame(last) && last)
            break;
    }
    frames_.waitAll();
    stopRecording(); // a recording still running at the end is written
    reportRecordings(recorder_.waitForWritten());
    if (options_.frames != 0)
        printSummary();
    if (options_.stats)
        stats_.print(stdout, rebake_.report());
    if (!options_.statsTrace.empty()) {
        if (auto written = stats_.writeTrace(options_.statsTrace); !written)
            throwRuntime(written.error().message);
        std::printf("wrote %s\n", options_.statsTrace.c_str());
    }
}

void Viewer::runActions() {
    while (nextAction_ < options_.actions.size() &&
           options_.actions[nextAction_].frame <= frameIndex_) {
        const ScheduledAction& action = options_.actions[nextAction_++];
        ViewerState edits = state();
        if (auto done = runAction(edits, action.text); !done)
            reportFailure(
                Error{done.error().code, "action '" + action.text + "': " + done.error().message});
    }
    if (rebake_.needsIdle())
        frames_.waitAll(); // the job's recorded commands must be done before it is dropped
    if (auto applied = rebake_.applyRequests(); !applied)
        reportFailure(applied.error());
    if (auto swapped = rebake_.swapBetweenFrames(scene_, frameIndex_); !swapped) {
        reportFailure(swapped.error());
        rebake_.requestCancel();
    }
}

void Viewer::reportFailure(const Error& error) {
    std::fprintf(stderr, "hatch-viewer: %s\n", error.message.c_str());
    tamPanel_.message = error.message;
    tamPanel_.messageIsError = true;
}

void Viewer::serviceRequests(bool last) {
    if (session_.runScript(frameIndex_, controls_, last)) {
        session_.setCurrentText(currentText()); // the script's edits count for "modified"
        // Compile the pipelines of materials the script changed before they are drawn.
        unwrap(scene_.renderer.prepare(controls_.materials, controls_.lights),
               "hatch::Renderer::prepare");
    }
    reportRecordings(recorder_.takeWritten());
    session_.setStatus(recorder_.active()         ? "recording"
                       : recorder_.writing() != 0 ? "writing the recording"
                                                  : "");
    for (std::string& path : drop_.take()) {
        const bool scene = std::filesystem::path(path).extension() == ".json";
        session_.push(
            {scene ? RequestKind::OpenScene : RequestKind::OpenModel, std::move(path), "drop"});
    }
    while (const auto request = session_.next())
        carryOut(*request);
}

void Viewer::carryOut(const ViewerRequest& request) {
    const std::string origin = request.origin.empty() ? "" : request.origin + ": ";
    switch (request.kind) {
    case RequestKind::SaveScene: {
        render_cli::RenderOptions shown = sceneOptions_; // at the window's size now
        shown.width = swapchain_.extent().width;
        shown.height = swapchain_.extent().height;
        shown.samples = uint32_t(samples_);
        if (auto saved = saveScene(shown, controls_, scene_, poser_.get(), request.path); !saved) {
            session_.report(origin + saved.error().message);
        } else {
            session_.markSaved();
            std::printf("saved %s\n", request.path.c_str());
            std::fflush(stdout);
        }
        return;
    }
    case RequestKind::Screenshot:
        shotPath_ = request.path.empty() ? session_.nextScreenshotPath() : request.path;
        return;
    case RequestKind::ViewerAction: {
        ViewerState edits = state();
        if (auto done = runAction(edits, request.path); !done)
            session_.report(origin + request.path + ": " + done.error().message);
        return;
    }
    case RequestKind::Discard:
        session_.markSaved();
        return;
    case RequestKind::RecordStart:
        recorder_.start(request.path, sceneOptions_.animation.framesPerSecond,
                        controls_.animation.fixedStep.has_value());
        return;
    case RequestKind::RecordStop:
        stopRecording();
        return;
    case RequestKind::OpenScene:
    case RequestKind::OpenModel:
    case RequestKind::LoadPreset:
        break;
    }
    session_.setCurrentText(currentText()); // "modified" as of now
    if (!session_.mayReplace(request))
        return;
    try {
        render_cli::RenderOptions next;
        if (request.kind == RequestKind::OpenModel) {
            next = sceneOfModel(sceneOptions_, request.path);
        } else {
            const Preset* preset = findPreset(request.path);
            const std::string path = request.kind == RequestKind::LoadPreset && preset
                                         ? presetPath(*preset)
                                         : request.path;
            auto read = sceneFromFile(options_.scene, path);
            if (!read) {
                session_.report(origin + read.error().message);
                return;
            }
            next = std::move(*read);
        }
        replaceScene(std::move(next));
        std::printf("opened %s\n", request.path.c_str());
        std::fflush(stdout); // seen at once by whatever reads the viewer's output
    } catch (const ViewerError& error) {
        session_.report(origin + error.what());
    }
}

void Viewer::replaceScene(render_cli::RenderOptions next) {
    render_cli::TamInput tam = take(render_cli::prepareTam(next));
    auto content = std::make_unique<render_cli::SceneContent>(take(render_cli::buildScene(next)));
    frames_.waitAll();       // the old scene's resources are no longer in use
    rebake_.requestCancel(); // a re-bake in flight replaces a TAM of the old scene: stopped
    if (auto applied = rebake_.applyRequests(); !applied)
        reportFailure(applied.error());
    ViewerScene scene = loadScene(device_.hatchHandles(),
                                  rendererDesc(*content, format_.format, pass_.get(), samples_),
                                  next, std::move(tam), *content);
    ViewerControls controls = initialControls(next, scene, controls_.showUi);
    controls.animation.fixedStep = controls_.animation.fixedStep;
    unwrap(scene.renderer.prepare(controls.materials, controls.lights), "hatch::Renderer::prepare");
    poser_.reset();
    next.samples = uint32_t(samples_); // the pass keeps its samples (--msaa, or the first scene's)
    scene_ = std::move(scene);
    content_ = std::move(content);
    sceneOptions_ = std::move(next);
    controls_ = std::move(controls);
    poser_ = std::make_unique<ScenePoser>(*content_, sceneOptions_);
    session_.setCurrentText(currentText());
    session_.markSaved();
}

void Viewer::writeShot(const bake::Image8& image) {
    const std::string path = std::exchange(shotPath_, std::string());
    try {
        writeScreenshot(image, path);
        std::printf("wrote %s\n", path.c_str());
    } catch (const ViewerError& error) {
        session_.report(std::string("screenshot: ") + error.what());
    }
}

void Viewer::stopRecording() {
    if (!recorder_.active())
        return;
    if (auto started = recorder_.stop(); !started)
        session_.report(started.error().message);
}

void Viewer::reportRecordings(std::vector<Result<std::string>> written) {
    for (const Result<std::string>& folder : written) {
        if (!folder) {
            session_.report(folder.error().message);
            continue;
        }
        std::printf("wrote %s/recording.gif\n", folder->c_str());
        std::fflush(stdout);
    }
}

void Viewer::printSummary() const {
    const VkExtent2D extent = swapchain_.extent();
    std::printf("device: %s\n", device_.name().c_str());
    for (const SceneTam& tam : scene_.tams)
        std::printf("tam %s: %s\n", tam.name.c_str(), tam.source.c_str());
    std::printf("frames: %llu at %ux%u\n", static_cast<unsigned long long>(frameIndex_),
                extent.width, extent.height);
    if (totals_.frames > 0) {
        const double frameMs = totals_.frameMs / totals_.frames;
        std::printf("frame time: %.2f ms (%.1f fps), mean of %u frames after the first\n", frameMs,
                    1000.0 / frameMs, totals_.frames);
    }
    std::printf("cpu time: %.2f ms a frame (recording and submitting)\n",
                totals_.cpuMs / double(std::max<uint64_t>(frameIndex_, 1)));
    if (totals_.gpuFrames > 0)
        std::printf("gpu time: %.2f ms a frame (timestamps, %u frames)\n",
                    totals_.gpuMs / totals_.gpuFrames, totals_.gpuFrames);
}

} // namespace

int runViewer(const ViewerOptions& options) {
    // The log outlives every Vulkan object, so leaks reported at teardown count too.
    ValidationLog log;
    std::optional<bake::Image8> screenshot;
    {
        Viewer viewer(options, log);
        viewer.run();
        screenshot = std::move(viewer.screenshot());
    }
    if (const uint32_t count = log.count(); count > 0)
        throwRuntime(std::to_string(count) +
                     " Vulkan validation message(s); first: " + log.first().substr(0, 300));
    if (!options.screenshot.empty()) {
        if (!screenshot)
            throwRuntime("--screenshot: the window was closed before the last frame");
        writeScreenshot(*screenshot, options.screenshot);
        std::printf("wrote %s\n", options.screenshot.c_str());
    }
    return std::fflush(stdout) == 0 ? samples::kExitOk : samples::kExitRuntimeError;
}

} // namespace hatch::viewer
