// The viewer's objects in creation order (destroyed in reverse: the scene and the UI before the
// device, after a wait for the device to be idle), and the frame loop.
#include "viewer_app.hpp"

#include "control_panel.hpp"
#include "frame_pass.hpp"
#include "frame_record.hpp"
#include "frame_ring.hpp"
#include "gpu_timer.hpp"
#include "imgui_layer.hpp"
#include "live_rebake.hpp"
#include "orbit_input.hpp"
#include "render_session.hpp"
#include "screenshot.hpp"
#include "swapchain.hpp"
#include "tam_panel.hpp"
#include "viewer_actions.hpp"
#include "viewer_error.hpp"
#include "viewer_scene.hpp"
#include "viewer_stats.hpp"
#include "vulkan_device.hpp"
#include "vulkan_instance.hpp"
#include "window_system.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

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

ViewerControls initialControls(const ViewerOptions& options, const ViewerScene& scene) {
    const render_cli::RenderOptions& scenery = options.scene;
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
    controls.showUi = !options.hideUi;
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
    ViewerState state() { return {controls_, scene_, rebake_}; }
    /// The --action entries of this frame, then the re-bake's requests (between frames).
    void runActions();
    /// A failure of an action or of the re-bake: on stderr and in the TAM section.
    void reportFailure(const Error& error);

    const ViewerOptions& options_;
    render_cli::TamInput tamInput_;
    render_cli::SceneContent content_;
    std::optional<bake::Image8> screenshot_;
    // Set up in this order, torn down in reverse.
    Glfw glfw_;
    Instance instance_;
    Window window_;
    Surface surface_;
    Device device_;
    VkSurfaceFormatKHR format_;
    DeviceObject<VkRenderPass> pass_;
    Swapchain swapchain_;
    FrameRing frames_;
    GpuTimer timer_;
    GpuTimer uiTimer_; ///< the UI's own GPU time, inside the pass
    ImGuiLayer ui_;
    ViewerScene scene_;
    LiveRebake rebake_; // its job and images are destroyed after the idle wait below
    TamCellsView cells_;
    IdleOnExit idle_;
    ViewerControls controls_;
    std::optional<GpuBuffer> readback_;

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
                          VkRenderPass pass) {
    RendererDesc desc = render_cli::rendererDescFor(content);
    desc.colorFormat = color;
    desc.depthFormat = kDepthFormat;
    desc.renderPass = pass; // ImGui 1.86 needs a VkRenderPass: hatch draws in the same one
    desc.subpass = 0;
    desc.framesInFlight = kFramesInFlight;
    return desc;
}

Viewer::Viewer(const ViewerOptions& options, ValidationLog& log)
    : options_(options),
      // Everything that can be bad input is checked before any window or device work.
      tamInput_(take(render_cli::prepareTam(options.scene))),
      content_(take(render_cli::buildScene(options.scene))),
      instance_(glfw_.instanceExtensions(), options.scene.validation, log),
      window_(glfw_, options.scene.width, options.scene.height, "hatch-viewer"),
      surface_(instance_.get(), window_), device_(glfw_, instance_.get(), options.scene.device),
      format_(chooseSurfaceFormat(device_, surface_.get())),
      pass_(makeFramePass(device_.get(), format_.format, kDepthFormat)),
      swapchain_(device_, surface_.get(), format_, pass_.get(), window_.framebufferExtent()),
      frames_(device_), timer_(device_, kFramesInFlight), uiTimer_(device_, kFramesInFlight),
      ui_(window_, device_, pass_.get(), swapchain_.imageCount(), frames_),
      scene_(loadScene(device_.hatchHandles(), rendererDesc(content_, format_.format, pass_.get()),
                       options.scene, std::move(tamInput_), content_)),
      rebake_(device_.hatchHandles(), kFramesInFlight),
      cells_(device_, format_.format, swapchain_.copyTarget(), kFramesInFlight),
      idle_(device_.get()), controls_(initialControls(options, scene_)) {
    tamPanel_.cells = &cells_;
    rebake_.setSwapPath(options.rebakeSwap == "device"   ? SwapPath::Device
                        : options.rebakeSwap == "upload" ? SwapPath::Upload
                                                         : SwapPath::Auto);
    tamPanel_.swapPath = int(options.rebakeSwap == "device"   ? SwapPath::Device
                             : options.rebakeSwap == "upload" ? SwapPath::Upload
                                                              : SwapPath::Auto);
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
    begin.clearDepth = options_.scene.reverseZ ? 0.0f : 1.0f;
    // A slice of a live re-bake (compute, outside the pass), and the swap once it is done.
    const bool rebaking = rebake_.running();
    if (auto swapped = rebake_.record(slot.cmd, scene_, frameIndex_); !swapped) {
        reportFailure(swapped.error());
        rebake_.requestCancel();
    }
    rebakedLastFrame_ = rebaking;
    uiTimer_.reset(slot.cmd, slotIndex);
    beginFramePass(slot.cmd, begin);

    render_cli::RenderOptions view = options_.scene; // the camera and lights of this frame
    view.camera = controls_.camera;
    view.lights = controls_.lights;
    view.width = extent.width;
    view.height = extent.height;
    const render_cli::FrameView frameView = render_cli::frameView(view, 0, scene_.bounds);
    for (size_t i = 0; i < scene_.items.size(); ++i) {
        DrawItem& item = scene_.items[i];
        item.tiling = controls_.tiling[item.material];
        for (int c = 0; c < 3; ++c)
            item.objectColor[c] =
                scene_.itemColors[i][size_t(c)] * controls_.objectColors[item.material][size_t(c)];
    }
    FrameParams params;
    params.camera = frameView.camera;
    params.lights = frameView.lights;
    params.materials = controls_.materials;
    std::copy(std::begin(controls_.ambientColor), std::end(controls_.ambientColor),
              params.ambientColor);
    params.ambientStrength = controls_.ambientStrength;
    params.frameIndex = frameIndex_;
    PassState pass;
    pass.extent = extent;
    if (options_.scene.reverseZ)
        pass.depthCompare = VK_COMPARE_OP_GREATER;
    // The pipeline variants the edited materials and lights need, compiled before the draw
    // (which would compile them too, with a warning); nothing to do when none is missing.
    unwrap(scene_.renderer.prepare(controls_.materials, controls_.lights),
           "hatch::Renderer::prepare");
    unwrap(scene_.renderer.recordInPass(slot.cmd, pass, params, scene_.items),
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
            rebake_.observeGpuTime(frameIndex_ - kFramesInFlight, *gpu);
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
    if (controls_.showUi) {
        drawControlPanel(controls_, scene_);
        ViewerState edits = state();
        drawTamSection(edits, tamPanel_);
        drawFrameTimes(times_, device_.name());
    }
    uiMs_ = millisecondsSince(uiStart);
    const bool copy = last && !options_.screenshot.empty();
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
        screenshot_ = readbackToRgb(*readback_, swapchain_.extent(), format_.format);
    }
    ++frameIndex_;
    return true;
}

void Viewer::run() {
    while (!window_.closeRequested()) {
        // --frames N: at least N frames, and on until every --action ran and a re-bake they
        // started has swapped in.
        const bool busy = nextAction_ < options_.actions.size() || rebake_.running();
        const bool last = options_.frames != 0 && frameIndex_ + 1 >= options_.frames && !busy;
        if (drawFrame(last) && last)
            break;
    }
    frames_.waitAll();
    if (options_.frames != 0)
        printSummary();
    if (options_.stats)
        stats_.print(stdout, rebake_.report());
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
