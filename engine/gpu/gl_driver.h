// What the current GL driver is: a software rasteriser or a GPU, and whether its timer queries mean anything.
#pragma once
#include <string>

namespace hairshade {

// Mesa's CPU rasterisers (llvmpipe, softpipe, swrast, "Software Rasterizer"), told by the GL_RENDERER string:
// a frame of the default scene takes seconds at full size, and their GL_TIME_ELAPSED results are not GPU time.
bool software_gl(const std::string& renderer);

// GL_RENDERER of the current context.
std::string current_gl_renderer();

// Whether the current context's GL_TIME_ELAPSED queries measure real GPU time: the driver has them
// (GL_QUERY_COUNTER_BITS > 0) and is no software rasteriser (llvmpipe reports 977725.7 ms for a 43 s frame).
bool real_gpu_timers();

} // namespace hairshade
