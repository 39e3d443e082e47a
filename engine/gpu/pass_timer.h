// GL_TIME_ELAPSED around one pass of a frame, read after the frame.
#pragma once
#include "gpu/gl_objects.h"

namespace hairshade {

class PassTimer {
public:
    // enabled: the frame is timed (real_gpu_timers()); a disabled timer issues no query and reads 0.
    void begin(bool enabled);
    void end();
    // The pass's GPU time, waiting for it; 0 when it was not begun (enabled) since the last take_ms.
    double take_ms();

private:
    GlQuery query_;
    bool running_ = false, pending_ = false;
};

} // namespace hairshade
