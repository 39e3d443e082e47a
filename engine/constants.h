// Mathematical constants of the CPU code in double precision (the shaders' float HS_PI is glsl/hs_common.glsl's).
#pragma once

namespace hairshade {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kTwoPi = 2.0 * kPi;
inline constexpr double kFourPi = 4.0 * kPi;

} // namespace hairshade
