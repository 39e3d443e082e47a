// Under AddressSanitizer: keeps the GL driver libraries loaded until exit, so that leak reports can name them.
#pragma once

namespace hairshade {

// In a sanitizer build, marks every loaded Mesa and glvnd library (the DRI driver, libEGL_mesa, LLVM, ...)
// RTLD_NODELETE, so that eglTerminate or glvnd's teardown does not unload it before LeakSanitizer's check at
// exit: the driver keeps process-lifetime allocations, and once its library is unloaded their stacks point
// into nothing ("<unknown module>", or whatever library is mapped there later), which no suppression can
// match (tests/sanitizers/lsan.supp). Called after each context is created; does nothing in other builds.
void pin_gl_drivers_for_leak_reports();

} // namespace hairshade
