// BakeJob: the host-facing state machine of a GPU-driven bake (bake_job.hpp). Pieces of work
// are recorded into the job's command buffers (own mode) or the host's (host mode); the job
// polls fences or events, never waits unless asked to, and reads back a small status block
// per piece.
#include "bake_job_impl.hpp"

#include "hatch/vk/one_shot.hpp"

#include <cstring>

namespace hatch::bake {

using namespace detail;

Result<void> BakeJob::Impl::useMode(Mode wanted) {
    if (buffers.set == VK_NULL_HANDLE)
        return makeError("the bake job was cancelled or finished");
    if (mode == wanted)
        return {};
    if (mode != Mode::Unset)
        return makeError(wanted == Mode::Own
                             ? "advance(): this job records into the host's command buffers"
                             : "record(): this job submits its own command buffers");
    const vk::DeviceRef& d = ctx().device;
    if (wanted == Mode::Own) {
        VkCommandPoolCreateInfo info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
        info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
        info.queueFamilyIndex = queueFamily;
        VkCommandPool raw = VK_NULL_HANDLE;
        if (VkResult r = d.fn->vkCreateCommandPool(d.device, &info, d.allocator, &raw);
            r != VK_SUCCESS)
            return vk::vkError("vkCreateCommandPool", r);
        pool = vk::Unique<VkCommandPool>(d, raw);
        std::array<VkCommandBuffer, kOwnInFlight> cmds{};
        VkCommandBufferAllocateInfo alloc{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
        alloc.commandPool = raw;
        alloc.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
        alloc.commandBufferCount = kOwnInFlight;
        if (VkResult r = d.fn->vkAllocateCommandBuffers(d.device, &alloc, cmds.data());
            r != VK_SUCCESS)
            return vk::vkError("vkAllocateCommandBuffers", r);
        for (uint32_t i = 0; i < kOwnInFlight; ++i) {
            ring[i].cmd = cmds[i];
            VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
            VkFence fence = VK_NULL_HANDLE;
            if (VkResult r = d.fn->vkCreateFence(d.device, &fenceInfo, d.allocator, &fence);
                r != VK_SUCCESS)
                return vk::vkError("vkCreateFence", r);
            ring[i].fence = vk::Unique<VkFence>(d, fence);
        }
    } else {
        for (Piece& p : ring) {
            auto event = createJobEvent(d, *ctx().job);
            if (!event)
                return event.error();
            p.event = std::move(*event);
        }
    }
    mode = wanted;
    return {};
}

Result<uint32_t> BakeJob::Impl::freePiece() {
    const uint32_t count = mode == Mode::Own ? kOwnInFlight : kJobRing;
    for (uint32_t i = 0; i < count; ++i)
        if (!ring[i].busy)
            return i;
    return makeError("busy");
}

void BakeJob::Impl::recordWork(VkCommandBuffer cmd, const BakeBudget& budget, GpuTimer* timer) {
    const uint32_t perSlot = plan.subSteps;
    if (budget.subSteps > 0) {
        recordSubSteps(ctx(), shared->pipelines, buffers, plan, cmd, nextSubStep, budget.subSteps,
                       timer);
        // Slots begun: the sub-steps 0 (control.comp) among those recorded.
        const uint32_t from = nextSubStep, to = from + budget.subSteps;
        timings.slots += (to + perSlot - 1) / perSlot - (from + perSlot - 1) / perSlot;
        timings.subSteps += budget.subSteps;
        nextSubStep = to % perSlot;
        return;
    }
    uint32_t slots = budget.steps;
    if (nextSubStep != 0) { // a slot begun in sub-steps ends in sub-steps: it counts as one
        const uint32_t rest = perSlot - nextSubStep;
        recordSubSteps(ctx(), shared->pipelines, buffers, plan, cmd, nextSubStep, rest, timer);
        timings.subSteps += rest; // the slot was counted when it began
        nextSubStep = 0;
        slots -= 1;
    }
    recordSlots(ctx(), shared->pipelines, buffers, plan, cmd, slots, timer);
    timings.slots += slots;
    timings.subSteps += slots * perSlot;
}

Result<void> BakeJob::Impl::recordPiece(VkCommandBuffer cmd, uint32_t index,
                                        const BakeBudget& budget) {
    const vk::Dispatch& fn = *ctx().fn;
    Piece& piece = ring[index];
    piece.publish = finishedSeen;
    piece.subSteps = budget.subSteps > 0;
    piece.slots = piece.publish ? 0 : piece.subSteps ? budget.subSteps : budget.steps;
    if (piece.publish) {
        if (auto r = prepareReadback(); !r)
            return r;
    }
    piece.timer.reset();
    if (options.profile && mode == Mode::Own && !piece.publish) {
        // A whole slot marks at most 6 passes, a sub-step fewer; a slot finished in sub-steps
        // first (recordWork) takes at most plan.subSteps more.
        auto timer = GpuTimer::create(ctx(), (piece.slots + plan.subSteps) * 6 + 2);
        if (!timer)
            return timer.error();
        piece.timer = std::move(*timer);
        piece.timer->begin(cmd);
    }
    bakeBarrier(fn, cmd); // earlier pieces' writes, in submission order
    if (!cleared) {
        buffers.recordClear(ctx(), cmd);
        cleared = true;
    }
    fn.vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, shared->pipelines.layout.get(),
                               0, 1, &buffers.set, 0, nullptr);
    if (piece.publish) {
        recordPublish(cmd);
        publishRecorded = true;
    } else {
        recordWork(cmd, budget, piece.timer ? &*piece.timer : nullptr);
    }
    buffers.recordStatusCopy(ctx(), cmd, status, VkDeviceSize(index) * sizeof(BakeStatus));
    vk::hostReadBarrier(fn, cmd);
    if (mode == Mode::Host) {
        VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
        barrier.srcStageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
        barrier.srcAccessMask = VK_ACCESS_2_MEMORY_WRITE_BIT;
        barrier.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
        barrier.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
        VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
        dep.memoryBarrierCount = 1;
        dep.pMemoryBarriers = &barrier;
        ctx().job->vkCmdSetEvent2(cmd, piece.event.get(), &dep);
    }
    piece.busy = true;
    inFlight.push_back(index);
    ++timings.pieces;
    return {};
}

Result<void> BakeJob::Impl::poll() {
    const vk::DeviceRef& d = ctx().device;
    while (!inFlight.empty()) {
        Piece& piece = ring[inFlight.front()];
        const JobDispatch& job = *ctx().job;
        VkResult r = mode == Mode::Own ? job.vkGetFenceStatus(d.device, piece.fence.get())
                                       : job.vkGetEventStatus(d.device, piece.event.get());
        if (r == VK_NOT_READY || r == VK_EVENT_RESET)
            return {};
        if (r != VK_SUCCESS && r != VK_EVENT_SET)
            return vk::vkError(mode == Mode::Own ? "vkGetFenceStatus" : "vkGetEventStatus", r);
        const uint32_t index = inFlight.front();
        inFlight.pop_front();
        if (auto c = completePiece(index); !c)
            return c;
    }
    return {};
}

Result<void> BakeJob::Impl::completePiece(uint32_t index) {
    Piece& piece = ring[index];
    status.invalidate();
    std::memcpy(&last, static_cast<const char*>(status.mapped()) + index * sizeof(BakeStatus),
                sizeof last);
    if (piece.timer)
        piece.timer->collect(timings);
    piece.timer.reset();
    piece.busy = false;
    timings.steps = last.control.activeSlots;
    if (last.control.overflow != 0u)
        return makeError("bake exceeded its stroke capacity of " +
                         std::to_string(buffers.strokeCapacity));
    if (last.control.finished != 0u)
        finishedSeen = true;
    if (piece.publish) {
        published = true;
        return assembleResult();
    }
    return {};
}

BakeProgress BakeJob::Impl::progress() const {
    BakeProgress p;
    p.cellsTotal = buffers.cellCount;
    const uint32_t cell = last.control.started != 0u ? last.control.cell : 0u;
    p.cellsDone = last.control.finished != 0u ? buffers.cellCount : cell;
    p.strokes = last.state.strokeCount;
    p.fraction = published ? 1.0 : std::min(schedule.fractionBefore(p.cellsDone), 0.999);
    return p;
}

void BakeJob::Impl::release() {
    // Own mode: nothing of the job may be in use when it goes.
    if (mode == Mode::Own) {
        const vk::DeviceRef& d = ctx().device;
        for (uint32_t index : inFlight) {
            VkFence fence = ring[index].fence.get();
            (void)d.fn->vkWaitForFences(d.device, 1, &fence, VK_TRUE, UINT64_MAX);
        }
    }
    inFlight.clear();
    ring = {};
    pool = {};
    image.reset();
    finishedImage.reset();
    readback = {};
    status = {};
    buffers = {};
    result.reset();
}

BakeJob::BakeJob(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
BakeJob::BakeJob(BakeJob&&) noexcept = default;
BakeJob& BakeJob::operator=(BakeJob&& other) noexcept {
    if (this != &other) {
        cancel();
        impl_ = std::move(other.impl_);
    }
    return *this;
}
BakeJob::~BakeJob() {
    cancel();
}

void BakeJob::cancel() {
    if (impl_)
        impl_->release();
    impl_.reset();
}

Result<BakeProgress> BakeJob::advance(const BakeBudget& budget) {
    if (!impl_)
        return makeError("the bake job was cancelled or finished");
    Impl& j = *impl_;
    if (auto m = j.useMode(Impl::Mode::Own); !m)
        return m.error();
    if (auto p = j.poll(); !p)
        return p.error();
    if (j.publishRecorded || j.inFlight.size() >= kOwnInFlight ||
        (budget.steps == 0 && budget.subSteps == 0))
        return j.progress();
    auto index = j.freePiece();
    if (!index)
        return j.progress();
    const vk::Dispatch& fn = *j.ctx().fn;
    Impl::Piece& piece = j.ring[*index];
    if (VkResult r = fn.vkResetCommandBuffer(piece.cmd, 0); r != VK_SUCCESS)
        return vk::vkError("vkResetCommandBuffer", r);
    VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    if (VkResult r = fn.vkBeginCommandBuffer(piece.cmd, &begin); r != VK_SUCCESS)
        return vk::vkError("vkBeginCommandBuffer", r);
    if (auto r = j.recordPiece(piece.cmd, *index, budget); !r)
        return r.error();
    if (VkResult r = fn.vkEndCommandBuffer(piece.cmd); r != VK_SUCCESS)
        return vk::vkError("vkEndCommandBuffer", r);
    VkFence fence = piece.fence.get();
    const VkDevice device = j.ctx().device.device;
    if (VkResult r = fn.vkResetFences(device, 1, &fence); r != VK_SUCCESS)
        return vk::vkError("vkResetFences", r);
    VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    submit.commandBufferCount = 1;
    submit.pCommandBuffers = &piece.cmd;
    if (VkResult r = fn.vkQueueSubmit(j.queue, 1, &submit, fence); r != VK_SUCCESS)
        return vk::vkError("vkQueueSubmit", r);
    ++j.timings.submissions;
    return j.progress();
}

Result<BakeProgress> BakeJob::record(VkCommandBuffer cmd, const BakeBudget& budget) {
    if (!impl_)
        return makeError("the bake job was cancelled or finished");
    Impl& j = *impl_;
    if (cmd == VK_NULL_HANDLE)
        return makeError("record(): no command buffer");
    if (auto m = j.useMode(Impl::Mode::Host); !m)
        return m.error();
    if (auto p = j.poll(); !p)
        return p.error();
    if (j.publishRecorded || (budget.steps == 0 && budget.subSteps == 0))
        return j.progress();
    auto index = j.freePiece();
    if (!index)
        return j.progress();
    const VkDevice device = j.ctx().device.device;
    if (VkResult r = j.ctx().job->vkResetEvent(device, j.ring[*index].event.get()); r != VK_SUCCESS)
        return vk::vkError("vkResetEvent", r);
    if (auto r = j.recordPiece(cmd, *index, budget); !r)
        return r.error();
    return j.progress();
}

Result<void> BakeJob::wait() {
    if (!impl_)
        return makeError("the bake job was cancelled or finished");
    Impl& j = *impl_;
    if (j.mode == Impl::Mode::Host)
        return makeError("wait(): the host submits this job's work; wait on your own fences");
    if (j.inFlight.empty())
        return {};
    const vk::DeviceRef& d = j.ctx().device;
    VkFence fence = j.ring[j.inFlight.front()].fence.get();
    if (VkResult r = d.fn->vkWaitForFences(d.device, 1, &fence, VK_TRUE, UINT64_MAX);
        r != VK_SUCCESS)
        return vk::vkError("vkWaitForFences", r);
    return j.poll();
}

BakeProgress BakeJob::progress() const {
    return impl_ ? impl_->progress() : BakeProgress{};
}

bool BakeJob::done() const {
    return impl_ && impl_->published;
}

bool BakeJob::idle() const {
    return !impl_ || impl_->inFlight.empty();
}

Result<Tam> BakeJob::finish() {
    if (!impl_)
        return makeError("the bake job was cancelled or finished");
    Impl& j = *impl_;
    if (j.mode != Impl::Mode::Host) {
        while (!j.published) {
            // One submission in flight at a time, sized from what the GPU did so far.
            if (j.inFlight.empty()) {
                const BakeProgress p = j.progress();
                BakeBudget budget{j.schedule.nextSlots(p.cellsDone, j.last.control.activeSlots)};
                if (auto r = advance(budget); !r)
                    return r.error();
            }
            if (auto w = wait(); !w)
                return w.error();
        }
    }
    return takeResult();
}

Result<Tam> BakeJob::takeResult() {
    if (!impl_)
        return makeError("the bake job was cancelled or finished");
    if (!impl_->published || !impl_->result)
        return makeError("the bake is not done yet");
    Tam tam = std::move(*impl_->result);
    impl_->result.reset();
    return tam;
}

const TamImage* BakeJob::image() const {
    return impl_ && impl_->finishedImage ? &*impl_->finishedImage : nullptr;
}

Result<TamImage> BakeJob::takeImage() {
    if (!impl_ || !impl_->finishedImage)
        return makeError(impl_ && impl_->options.keepImage && !impl_->published
                             ? "the bake is not done yet"
                             : "this job has no TAM image (GpuBakeOptions::keepImage)");
    TamImage out = std::move(*impl_->finishedImage);
    impl_->finishedImage.reset();
    return out;
}

uint32_t BakeJob::subStepsPerStep() const {
    return impl_ ? impl_->plan.subSteps : 0;
}

BakeTimings BakeJob::timings() const {
    return impl_ ? impl_->timings : BakeTimings{};
}

} // namespace hatch::bake
