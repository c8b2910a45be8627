// The bake as a job the host schedules (bake_job.hpp), on lavapipe with synchronization
// validation: a job advanced a little per "frame" gives the bytes of bake() and of the CPU
// reference, in both driving modes; a bake takes a bounded number of submissions; cancel
// leaves no Vulkan object or allocation behind; the finished TAM image holds the texels.
#include "vulkan_fixture.hpp"

#include "hatch/bake/bake_job.hpp"
#include "hatch/vk/buffer.hpp"
#include "hatch/vk/dispatch.hpp"
#include "hatch/vk/one_shot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <vector>

using namespace hatch;
using namespace hatch::bake;

namespace {

/// A quick spec: 4 tones, 64…16 px, 64 candidates.
TamSpec jobSpec(HatchStyle style = HatchStyle::Cross90) {
    TamSpec spec = test::smallSpec(style);
    spec.toneCount = 4;
    spec.seed = 5;
    return spec;
}

void putWord(std::string& out, uint32_t v) {
    for (int shift = 0; shift < 32; shift += 8)
        out.push_back(static_cast<char>((v >> shift) & 0xFFu));
}

/// Everything a bake decides, as bytes: texels, stroke records and per-cell counts.
std::string serialize(const Tam& tam) {
    std::string out(tam.texels.begin(), tam.texels.end());
    for (const Stroke& s : tam.strokes)
        for (uint32_t v : {s.centerX, s.centerY, s.length, s.angle, s.tone, s.level})
            putWord(out, v);
    for (const CellReport& c : tam.report)
        for (uint32_t v : {c.strokes, c.added, c.steps})
            putWord(out, v);
    return out;
}

/// Counts the host allocations Vulkan makes through these callbacks. Each block keeps its
/// base pointer and size just before the pointer handed out, for realloc and free.
struct AllocationCounter {
    std::atomic<int64_t> live{0};
    VkAllocationCallbacks callbacks{};

    struct Header {
        void* base;
        size_t size;
    };

    static void* allocate(size_t size, size_t alignment) {
        const size_t align = std::max<size_t>(alignment, alignof(Header));
        const size_t offset = (sizeof(Header) + align - 1) / align * align;
        const size_t total = (offset + size + align - 1) / align * align;
        auto* base = static_cast<char*>(std::aligned_alloc(align, total));
        if (base == nullptr)
            return nullptr;
        char* user = base + offset;
        const Header header{base, size};
        std::memcpy(user - sizeof(Header), &header, sizeof(Header));
        return user;
    }
    static Header headerOf(void* p) {
        Header h{};
        std::memcpy(&h, static_cast<char*>(p) - sizeof(Header), sizeof(Header));
        return h;
    }

    AllocationCounter() {
        callbacks.pUserData = this;
        callbacks.pfnAllocation = [](void* user, size_t size, size_t alignment,
                                     VkSystemAllocationScope) -> void* {
            void* p = allocate(size, alignment);
            if (p != nullptr)
                ++static_cast<AllocationCounter*>(user)->live;
            return p;
        };
        callbacks.pfnReallocation = [](void* user, void* old, size_t size, size_t alignment,
                                       VkSystemAllocationScope) -> void* {
            auto* self = static_cast<AllocationCounter*>(user);
            if (old == nullptr) {
                void* p = allocate(size, alignment);
                if (p != nullptr)
                    ++self->live;
                return p;
            }
            const Header h = headerOf(old);
            if (size == 0) {
                std::free(h.base);
                --self->live;
                return nullptr;
            }
            void* p = allocate(size, alignment);
            if (p == nullptr)
                return nullptr;
            std::memcpy(p, old, std::min(size, h.size));
            std::free(h.base);
            return p;
        };
        callbacks.pfnFree = [](void* user, void* p) {
            if (p == nullptr)
                return;
            std::free(headerOf(p).base);
            --static_cast<AllocationCounter*>(user)->live;
        };
    }
};

/// A command pool, one command buffer and a fence of the test's own: the "host".
class HostFrames {
public:
    explicit HostFrames(const DeviceHandles& handles) : handles_(handles) {
        auto fn = vk::loadDispatch(handles);
        if (!fn)
            throw std::runtime_error(fn.error().message);
        fn_ = *fn;
        VkCommandPoolCreateInfo pool{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        pool.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        pool.queueFamilyIndex = handles.queueFamily;
        check(fn_.vkCreateCommandPool(handles.device, &pool, nullptr, &pool_));
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = pool_;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = 1;
        check(fn_.vkAllocateCommandBuffers(handles.device, &alloc, &cmd_));
        VkFenceCreateInfo fence{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
        check(fn_.vkCreateFence(handles.device, &fence, nullptr, &fence_));
    }
    ~HostFrames() {
        fn_.vkDestroyFence(handles_.device, fence_, nullptr);
        fn_.vkDestroyCommandPool(handles_.device, pool_, nullptr);
    }
    HostFrames(const HostFrames&) = delete;
    HostFrames& operator=(const HostFrames&) = delete;

    VkCommandBuffer begin() {
        check(fn_.vkResetCommandBuffer(cmd_, 0));
        VkCommandBufferBeginInfo info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
        info.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
        check(fn_.vkBeginCommandBuffer(cmd_, &info));
        return cmd_;
    }
    /// Ends, submits with the host's own fence and waits for it (the end of a frame).
    void submitAndWait() {
        check(fn_.vkEndCommandBuffer(cmd_));
        check(fn_.vkResetFences(handles_.device, 1, &fence_));
        VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
        submit.commandBufferCount = 1;
        submit.pCommandBuffers = &cmd_;
        check(fn_.vkQueueSubmit(handles_.queue, 1, &submit, fence_));
        check(fn_.vkWaitForFences(handles_.device, 1, &fence_, VK_TRUE, UINT64_MAX));
    }
    const vk::Dispatch& fn() const { return fn_; }

private:
    static void check(VkResult r) {
        if (r != VK_SUCCESS)
            throw std::runtime_error(std::string("Vulkan call failed: ") + vk::resultName(r));
    }
    DeviceHandles handles_;
    vk::Dispatch fn_{};
    VkCommandPool pool_ = VK_NULL_HANDLE;
    VkCommandBuffer cmd_ = VK_NULL_HANDLE;
    VkFence fence_ = VK_NULL_HANDLE;
};

class BakeJobTest : public test::VulkanTest {
protected:
    HeadlessContext& sync() { return test::syncValidationContext(); }

    GpuBaker& baker() {
        if (!baker_) {
            auto created = GpuBaker::create(sync().handles());
            if (!created)
                throw std::runtime_error(created.error().message);
            baker_ = std::make_unique<GpuBaker>(std::move(*created));
        }
        return *baker_;
    }

    StrokeProfile profileOf(const TamSpec& spec) {
        auto profile = resolveProfile(spec);
        if (!profile)
            throw std::runtime_error(profile.error().message);
        return std::move(*profile);
    }

    std::string blockingBake(const TamSpec& spec) {
        auto tam = baker().bake(spec, profileOf(spec));
        if (!tam) {
            ADD_FAILURE() << tam.error().message;
            return {};
        }
        return serialize(*tam);
    }

private:
    std::unique_ptr<GpuBaker> baker_;
};

} // namespace

TEST_F(BakeJobTest, OneStepPerFrameGivesTheBytesOfBakeAndOfTheCpuReference) {
    const TamSpec spec = jobSpec();
    auto job = baker().begin(spec, profileOf(spec));
    ASSERT_TRUE(job.ok()) << job.error().message;
    EXPECT_FALSE(job->done());
    uint32_t frames = 0;
    double fraction = 0;
    uint32_t cellsDone = 0;
    while (!job->done()) {
        auto p = job->advance({1}); // one step slot per frame
        ASSERT_TRUE(p.ok()) << p.error().message;
        EXPECT_GE(p->fraction, fraction);
        EXPECT_GE(p->cellsDone, cellsDone);
        EXPECT_LE(p->fraction, 1.0);
        fraction = p->fraction;
        cellsDone = p->cellsDone;
        ASSERT_TRUE(job->wait().ok());
        ASSERT_LT(++frames, 5000u) << "the job does not finish";
    }
    EXPECT_EQ(job->progress().fraction, 1.0);
    EXPECT_EQ(job->progress().cellsDone, spec.toneCount * spec.levelCount);
    const BakeTimings t = job->timings();
    auto tam = job->finish();
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    // One slot per submission: every step and the end each took a frame of their own.
    EXPECT_GT(t.steps, spec.toneCount * spec.levelCount / 2);
    EXPECT_GE(t.submissions, t.steps + 1);
    const std::string scheduled = serialize(*tam);
    const std::optional<Tam> cpu = test::bakeOnCpu(spec);
    ASSERT_TRUE(cpu.has_value());
    EXPECT_TRUE(scheduled == serialize(*cpu)) << "the scheduled bake differs from bakeCpu";
    EXPECT_TRUE(scheduled == blockingBake(spec)) << "the scheduled bake differs from bake()";
    EXPECT_FALSE(job->takeResult().ok()) << "the result was moved out already";
}

TEST_F(BakeJobTest, HostCommandBufferModeWithTheHostsOwnSubmit) {
    const TamSpec spec = jobSpec(HatchStyle::Cross45);
    GpuBakeOptions options;
    options.keepImage = true;
    auto job = baker().begin(spec, profileOf(spec), options);
    ASSERT_TRUE(job.ok()) << job.error().message;
    HostFrames host(sync().handles());
    uint32_t frames = 0;
    while (!job->done()) {
        VkCommandBuffer cmd = host.begin();
        auto p = job->record(cmd, {3});
        ASSERT_TRUE(p.ok()) << p.error().message;
        host.submitAndWait();
        ASSERT_LT(++frames, 2000u) << "the job does not finish";
    }
    EXPECT_TRUE(job->idle());
    EXPECT_EQ(job->timings().submissions, 0u) << "host mode must never submit";
    EXPECT_FALSE(job->advance().ok()) << "modes may not be mixed";
    EXPECT_FALSE(job->wait().ok()) << "host mode cannot wait";

    // The TAM image: read it back on the host's own command buffer and compare.
    auto image = job->takeImage();
    ASSERT_TRUE(image.ok()) << image.error().message;
    EXPECT_EQ(job->image(), nullptr);
    auto tam = job->takeResult();
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    EXPECT_EQ(image->size(), spec.finestSize);
    EXPECT_EQ(image->layerCount(), spec.toneCount);
    EXPECT_EQ(image->mipCount(), tam->mipCount);
    EXPECT_EQ(image->state().layout, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
    EXPECT_NE(image->view(), VK_NULL_HANDLE);
    const DeviceHandles& handles = sync().handles();
    vk::MemoryContext memory;
    memory.device = {handles.device, &host.fn(), nullptr};
    host.fn().vkGetPhysicalDeviceMemoryProperties(handles.physicalDevice, &memory.memory);
    auto readback = vk::Buffer::create(memory, tam->texels.size(), VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                                       vk::MemoryUse::Readback);
    ASSERT_TRUE(readback.ok()) << readback.error().message;
    VkCommandBuffer cmd = host.begin();
    VkImageMemoryBarrier2 toCopy{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
    toCopy.srcStageMask = image->state().stage;
    toCopy.srcAccessMask = image->state().access;
    toCopy.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toCopy.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
    toCopy.oldLayout = image->state().layout;
    toCopy.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    toCopy.srcQueueFamilyIndex = toCopy.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    toCopy.image = image->image();
    toCopy.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, image->mipCount(), 0,
                               image->layerCount()};
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.imageMemoryBarrierCount = 1;
    dep.pImageMemoryBarriers = &toCopy;
    host.fn().vkCmdPipelineBarrier2(cmd, &dep);
    std::vector<VkBufferImageCopy> regions;
    for (uint32_t mip = 0; mip < tam->mipCount; ++mip) {
        VkBufferImageCopy r{};
        r.bufferOffset = tam->mipOffset(mip);
        r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, mip, 0, spec.toneCount};
        r.imageExtent = {tam->mipSize(mip), tam->mipSize(mip), 1};
        regions.push_back(r);
    }
    host.fn().vkCmdCopyImageToBuffer(cmd, image->image(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                     readback->get(), uint32_t(regions.size()), regions.data());
    vk::hostReadBarrier(host.fn(), cmd);
    host.submitAndWait();
    readback->invalidate();
    EXPECT_EQ(std::memcmp(readback->mapped(), tam->texels.data(), tam->texels.size()), 0)
        << "the TAM image differs from the TAM's texels";

    const std::optional<Tam> cpu = test::bakeOnCpu(spec);
    ASSERT_TRUE(cpu.has_value());
    EXPECT_TRUE(serialize(*tam) == serialize(*cpu)) << "the host-mode bake differs from bakeCpu";
}

TEST_F(BakeJobTest, StepsSplitIntoSubStepsGiveTheBytesOfBake) {
    // 64 candidates in the lightest tone, 24 in the darkest: with ranges of 16, a step has
    // 4 scoring sub-steps, and the dark tones' last ranges are empty.
    TamSpec spec = jobSpec(HatchStyle::Cross45);
    spec.candidatesDark = 24;
    GpuBakeOptions options;
    options.subStepCandidates = 16;
    auto job = baker().begin(spec, profileOf(spec), options);
    ASSERT_TRUE(job.ok()) << job.error().message;
    EXPECT_EQ(job->subStepsPerStep(), 2u + 4u);
    HostFrames host(sync().handles());
    // Sub-step budgets that end pieces at every point of a slot, and whole-step budgets in
    // between (the first finishes the slot begun in sub-steps).
    const BakeBudget budgets[] = {{0, 1}, {0, 2}, {0, 3}, {2, 0}, {0, 5}, {0, 7}, {1, 0}};
    uint32_t frames = 0;
    while (!job->done()) {
        VkCommandBuffer cmd = host.begin();
        auto p = job->record(cmd, budgets[frames % std::size(budgets)]);
        ASSERT_TRUE(p.ok()) << p.error().message;
        host.submitAndWait();
        ASSERT_LT(++frames, 5000u) << "the job does not finish";
    }
    const BakeTimings t = job->timings();
    EXPECT_GE(t.slots, t.steps);
    EXPECT_GE(t.subSteps, t.steps * job->subStepsPerStep());
    auto tam = job->takeResult();
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    const std::string split = serialize(*tam);
    EXPECT_TRUE(split == blockingBake(spec)) << "the bake in sub-steps differs from bake()";
    const std::optional<Tam> cpu = test::bakeOnCpu(spec);
    ASSERT_TRUE(cpu.has_value());
    EXPECT_TRUE(split == serialize(*cpu)) << "the bake in sub-steps differs from bakeCpu";
}

TEST_F(BakeJobTest, SubStepsInOwnSubmissionModeGiveTheBytesOfBake) {
    TamSpec spec = jobSpec(HatchStyle::Parallel);
    GpuBakeOptions options;
    options.subStepCandidates = 24; // 64 candidates: ranges of 24, 24 and 16
    options.profile = true;         // the timer sized for sub-steps
    auto job = baker().begin(spec, profileOf(spec), options);
    ASSERT_TRUE(job.ok()) << job.error().message;
    EXPECT_EQ(job->subStepsPerStep(), 2u + 3u);
    uint32_t frames = 0;
    while (!job->done()) {
        auto p = job->advance(frames % 2 == 0 ? BakeBudget{0, 4} : BakeBudget{3, 0});
        ASSERT_TRUE(p.ok()) << p.error().message;
        ASSERT_TRUE(job->wait().ok());
        ASSERT_LT(++frames, 5000u) << "the job does not finish";
    }
    EXPECT_GT(job->timings().scoreSeconds, 0.0);
    auto tam = job->finish();
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    EXPECT_TRUE(serialize(*tam) == blockingBake(spec)) << "the bake in sub-steps differs";
}

TEST_F(BakeJobTest, EveryStyleBakesInAtMostTenSubmissions) {
    for (HatchStyle style : {HatchStyle::Parallel, HatchStyle::Cross90, HatchStyle::Stipple}) {
        SCOPED_TRACE(static_cast<int>(style));
        TamSpec spec = test::smallSpec(style);
        auto tam = baker().bake(spec, profileOf(spec));
        ASSERT_TRUE(tam.ok()) << tam.error().message;
        const BakeTimings& t = baker().lastTimings();
        EXPECT_LE(t.submissions, 10u);
        EXPECT_GE(t.submissions, 2u) << "the steps and the read-back";
        EXPECT_GE(t.slots, t.steps);
        EXPECT_EQ(
            t.steps, tam->strokes.size() +
                         [&] {
                             uint32_t rejected = 0;
                             for (const CellReport& c : tam->report)
                                 rejected += c.steps - c.added;
                             return rejected;
                         }())
            << "steps run = strokes + rejected steps";
    }
}

TEST_F(BakeJobTest, BakeWithAProgressCallbackReportsAsItGoes) {
    const TamSpec spec = test::smallSpec(HatchStyle::Cross90);
    std::vector<BakeProgress> reports;
    auto tam =
        baker().bake(spec, profileOf(spec), [&](const BakeProgress& p) { reports.push_back(p); });
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    const BakeTimings t = baker().lastTimings();
    EXPECT_LE(t.submissions, 10u);
    ASSERT_GE(reports.size(), 3u) << "progress should come in several pieces";
    for (size_t i = 1; i < reports.size(); ++i) {
        EXPECT_GT(reports[i].cellsDone, reports[i - 1].cellsDone);
        EXPECT_GE(reports[i].fraction, reports[i - 1].fraction);
    }
    EXPECT_EQ(reports.back().cellsDone, spec.toneCount * spec.levelCount);
    EXPECT_EQ(reports.back().cellsTotal, spec.toneCount * spec.levelCount);
    EXPECT_TRUE(serialize(*tam) == blockingBake(spec)) << "the callback changed the bake";
}

TEST_F(BakeJobTest, CancelMidwayLeavesNothingBehind) {
    AllocationCounter counter;
    DeviceHandles handles = sync().handles();
    handles.allocator = &counter.callbacks;
    auto counted = GpuBaker::create(handles);
    ASSERT_TRUE(counted.ok()) << counted.error().message;
    const int64_t baseline = counter.live.load();
    const TamSpec spec = jobSpec();
    {
        // Own submissions, cancelled with work in flight.
        GpuBakeOptions options;
        options.keepImage = true;
        auto job = counted->begin(spec, profileOf(spec), options);
        ASSERT_TRUE(job.ok()) << job.error().message;
        ASSERT_TRUE(job->advance({4}).ok());
        ASSERT_TRUE(job->wait().ok());
        ASSERT_TRUE(job->advance({64}).ok());
        EXPECT_GT(counter.live.load(), baseline);
        job->cancel();
        EXPECT_FALSE(job->done());
        EXPECT_FALSE(job->advance().ok()) << "a cancelled job records nothing";
        EXPECT_FALSE(job->finish().ok());
        EXPECT_EQ(counter.live.load(), baseline) << "cancel() left allocations behind";
    }
    {
        // Host mode: the host's frame has completed, then the job is dropped.
        auto job = counted->begin(spec, profileOf(spec));
        ASSERT_TRUE(job.ok()) << job.error().message;
        HostFrames host(sync().handles());
        VkCommandBuffer cmd = host.begin();
        ASSERT_TRUE(job->record(cmd, {8}).ok());
        host.submitAndWait();
        EXPECT_FALSE(job->done());
        EXPECT_FALSE(job->takeResult().ok()) << "not done yet";
    } // ~BakeJob cancels
    EXPECT_EQ(counter.live.load(), baseline) << "destroying the job left allocations behind";
}

TEST_F(BakeJobTest, JobsOutliveTheirBaker) {
    const TamSpec spec = jobSpec(HatchStyle::Parallel);
    std::optional<BakeJob> job;
    {
        auto own = GpuBaker::create(sync().handles());
        ASSERT_TRUE(own.ok()) << own.error().message;
        auto begun = own->begin(spec, profileOf(spec));
        ASSERT_TRUE(begun.ok()) << begun.error().message;
        job.emplace(std::move(*begun));
    }
    auto tam = job->finish();
    ASSERT_TRUE(tam.ok()) << tam.error().message;
    EXPECT_TRUE(serialize(*tam) == blockingBake(spec));
    EXPECT_LE(job->timings().submissions, 10u);
}
