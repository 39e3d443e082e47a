// Golden-image assertions: compare a rendered image with tests/golden/<name>.png, keep evidence on failure.
#pragma once
#include <gtest/gtest.h>

#include <string>

#include "image/image.h"

namespace hairshade {

// Compares `actual_display_encoded` (values already display-encoded, as written to PNG) with
// ${HAIRSHADE_SOURCE_DIR}/tests/golden/<name>.png using compare_images(threshold, allowed_fraction).
// On failure writes <name>.actual.png and <name>.diff.png (|difference| x4) into $HAIRSHADE_GOLDEN_OUT,
// or ${HAIRSHADE_BINARY_DIR}/golden_failures when unset, and names them in the message.
// With HAIRSHADE_UPDATE_GOLDEN=1 it (re)writes the golden file instead and succeeds.
::testing::AssertionResult matches_golden(const Image& actual_display_encoded, const std::string& name, float threshold,
                                          double allowed_fraction);

// The same with explicit folders for the golden files and for the failure evidence.
::testing::AssertionResult matches_golden(const Image& actual_display_encoded, const std::string& name, float threshold,
                                          double allowed_fraction, const std::string& golden_dir,
                                          const std::string& failure_dir);

// The folders the first overload uses.
std::string default_golden_dir();
std::string default_golden_failure_dir();

} // namespace hairshade
