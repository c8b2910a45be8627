#include "imgui_layer.hpp"

#include "viewer_error.hpp"

#include <algorithm>

#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>
#include <imgui.h>

namespace hatch::viewer {

namespace {

void checkImGuiVulkan(VkResult result) {
    if (result < 0) // negative results are errors; the backend reports positive ones too
        check(result, "Dear ImGui's Vulkan backend");
}

DeviceObject<VkDescriptorPool> makePool(VkDevice device) {
    // The backend needs one combined image sampler set (the font atlas).
    const VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 4};
    VkDescriptorPoolCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    info.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    info.maxSets = 4;
    info.poolSizeCount = 1;
    info.pPoolSizes = &size;
    VkDescriptorPool pool = VK_NULL_HANDLE;
    check(vkCreateDescriptorPool(device, &info, nullptr, &pool), "vkCreateDescriptorPool");
    return {device, pool, vkDestroyDescriptorPool};
}

/// The backend's own buffers are per swapchain image it is told of; at least one per frame in
/// flight keeps a frame's vertex buffer from being rewritten while the GPU reads it.
uint32_t backendImageCount(uint32_t swapchainImages) {
    return std::max(swapchainImages, kFramesInFlight);
}

/// Dear ImGui's dark style with opaque window, popup and menu backgrounds and no dimming of the
/// scene behind a modal: the UI covers its own rectangles only and shows nothing of the scene
/// through them (its pipeline still blends; an opaque colour makes the blend a copy).
void makeOpaque(ImGuiStyle& style) {
    ImGui::StyleColorsDark(&style);
    for (ImGuiCol col : {ImGuiCol_WindowBg, ImGuiCol_PopupBg, ImGuiCol_MenuBarBg, ImGuiCol_TitleBg,
                         ImGuiCol_TitleBgActive, ImGuiCol_TitleBgCollapsed})
        style.Colors[col].w = 1.0f;
    style.Colors[ImGuiCol_ModalWindowDimBg].w = 0.0f; // ImGui draws no full-window rectangle
    style.Colors[ImGuiCol_NavWindowingDimBg].w = 0.0f;
}

} // namespace

ImGuiLayer::ImGuiLayer(const Window& window, const Device& device, VkRenderPass pass,
                       VkSampleCountFlagBits samples, uint32_t swapchainImages, FrameRing& frames)
    : pool_(makePool(device.get())) {
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr; // no imgui.ini in the working folder
    makeOpaque(ImGui::GetStyle());
    try {
        if (!ImGui_ImplGlfw_InitForVulkan(window.get(), true))
            throwRuntime("Dear ImGui's GLFW backend failed to start");
        glfwBackend_ = true;
        ImGui_ImplVulkan_InitInfo info{};
        info.Instance = device.instance();
        info.PhysicalDevice = device.physical();
        info.Device = device.get();
        info.QueueFamily = device.queueFamily();
        info.Queue = device.queue();
        info.DescriptorPool = pool_.get();
        info.Subpass = 0;
        info.MinImageCount = backendImageCount(swapchainImages);
        info.ImageCount = backendImageCount(swapchainImages);
        info.MSAASamples = samples;
        info.CheckVkResultFn = checkImGuiVulkan;
        if (!ImGui_ImplVulkan_Init(&info, pass))
            throwRuntime("Dear ImGui's Vulkan backend failed to start");
        vulkanBackend_ = true;
        frames.submitOnce([](VkCommandBuffer cmd) {
            if (!ImGui_ImplVulkan_CreateFontsTexture(cmd))
                throwRuntime("Dear ImGui could not upload its fonts");
        });
        ImGui_ImplVulkan_DestroyFontUploadObjects();
    } catch (...) {
        if (vulkanBackend_)
            ImGui_ImplVulkan_Shutdown();
        if (glfwBackend_)
            ImGui_ImplGlfw_Shutdown();
        ImGui::DestroyContext();
        throw;
    }
}

ImGuiLayer::~ImGuiLayer() {
    ImGui_ImplVulkan_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
}

void ImGuiLayer::newFrame() const {
    ImGui_ImplVulkan_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
}

void ImGuiLayer::record(VkCommandBuffer cmd) const {
    ImGui::Render();
    ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
}

void ImGuiLayer::setImageCount(uint32_t swapchainImages) const {
    ImGui_ImplVulkan_SetMinImageCount(backendImageCount(swapchainImages));
}

} // namespace hatch::viewer
