// runViewer: the window, the device and the frame loop. Interactive until the window closes,
// or --frames N frames and then exit (with --screenshot, the last frame is read back and
// written). With --validation any validation warning or error fails the run (exit 1, no
// screenshot written).
#pragma once

#include "viewer_options.hpp"

namespace hatch::viewer {

/// Returns the exit code; throws ViewerError on failure.
int runViewer(const ViewerOptions& options);

} // namespace hatch::viewer
