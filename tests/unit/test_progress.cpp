// The one progress printer: a line rewritten in place at each tenth of a stage, ended at 1 or by the next stage.
#include <gtest/gtest.h>

#include <string>

#include "progress.h"

namespace hairshade {
namespace {

std::string printed(const std::function<void(const ProgressFn&)>& work) {
    testing::internal::CaptureStderr();
    work(stderr_progress("fit"));
    return testing::internal::GetCapturedStderr();
}

int count(const std::string& text, const std::string& what) {
    int n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
}

TEST(Progress, RewritesALineAtEachTenthAndEndsItAtOne) {
    std::string out = printed([](const ProgressFn& p) {
        for (int i = 0; i <= 100; ++i) p("optimise", i / 100.0);
    });
    EXPECT_EQ(count(out, "\r"), 11) << out; // 0%, 10%, ..., 100%: not a line a call
    EXPECT_EQ(count(out, "\n"), 1) << out;
    EXPECT_NE(out.find("fit: optimise"), std::string::npos) << out;
    EXPECT_NE(out.find("100%\n"), std::string::npos) << out;
}

TEST(Progress, ANewStageEndsTheUnfinishedLineAndChoiceLinesStandAlone) {
    std::string out = printed([](const ProgressFn& p) {
        p("initialise", 0.5);
        p("optimise", 0.2);
        p(std::string(kProgressLine) + "N = 4 gives 3%", 1.0);
    });
    EXPECT_NE(out.find("50%\n\r"), std::string::npos) << out;
    EXPECT_NE(out.find("20%\nN = 4 gives 3%\n"), std::string::npos) << out;
    EXPECT_EQ(out.find(kProgressLine), std::string::npos) << "the prefix is not printed: " << out;
}

} // namespace
} // namespace hairshade
