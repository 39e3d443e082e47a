// The baselines' shader math of glsl/hs_baselines.glsl compiled as C++ over the mirror (the tests' CPU side).
// Kept out of glsl_mirror.h because no engine code needs it: only the tests compare it with the reference.
#pragma once
#include "glsl_mirror.h"

namespace hairshade::sl {
namespace {
using namespace glm;
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-variable"
#include "hs_baselines.glsl"
#pragma GCC diagnostic pop
} // namespace
} // namespace hairshade::sl
