// The editor's band planner: steps' costs learned from their times, and bands of one budget each.
#include <gtest/gtest.h>

#include "band_planner.h"

namespace hairshade {
namespace {

// An image 64 rows high whose hair fills rows 24 .. 39 with 1,000 shades a row.
std::vector<uint32_t> middle_rows() {
    std::vector<uint32_t> rows(64, 0u);
    for (int r = 24; r < 40; ++r) rows[size_t(r)] = 1000u;
    return rows;
}

// A step's true time: 1 ms overhead and 1e-3 ms a shade and item.
double true_ms(const std::vector<uint32_t>& rows, int r0, int r1, int items) {
    double shades = 0.0;
    for (int r = r0; r < r1; ++r) shades += rows[size_t(r)];
    return 1.0 + 1e-3 * shades * items;
}

TEST(BandPlanner, LearnsTheCostOfAShadeAndCutsBandsOfOneBudget) {
    BandPlanner p;
    std::vector<uint32_t> rows = middle_rows();
    p.begin(0, 100, rows);
    EXPECT_EQ(p.height(), 64);
    EXPECT_DOUBLE_EQ(p.shades_per_pixel(), 16000.0 / 6400.0);
    // steps over the whole image teach the cost of a shade; empty bands teach the overhead
    for (int i = 0; i < 12; ++i) {
        p.learn(0, 64, 2, true_ms(rows, 0, 64, 2));
        p.learn(0, 8, 2, true_ms(rows, 0, 8, 2));
    }
    EXPECT_NEAR(p.ms_per_shade(), 1e-3, 1e-4);
    EXPECT_NEAR(p.overhead_ms(), 1.0, 0.2);
    EXPECT_NEAR(p.predict(24, 40, 3), true_ms(rows, 24, 40, 3), 0.5);
    EXPECT_NEAR(p.predict_slice(2), 32.0, 2.0);

    // a budget of 6 ms at 2 items: 4-row units of 8 ms each in the hair stand alone; the empty rows above
    // and below it go in one band each
    std::vector<int> starts = p.plan(2, 6.0);
    ASSERT_GE(starts.size(), 3u);
    EXPECT_EQ(starts.front(), 0);
    EXPECT_EQ(starts.back(), 64);
    for (size_t b = 0; b + 1 < starts.size(); ++b) {
        EXPECT_LT(starts[b], starts[b + 1]);
        if (b > 0) {
            EXPECT_EQ(starts[b] % BandPlanner::kUnitRows, 0);
        }
        double ms = true_ms(rows, starts[b], starts[b + 1], 2);
        if (starts[b + 1] - starts[b] > BandPlanner::kUnitRows) {
            EXPECT_LE(ms, 6.5) << "band " << starts[b] << " .. " << starts[b + 1];
        }
    }
    EXPECT_EQ(starts[1], 24) << "the empty rows below the hair in one band";
    EXPECT_EQ(starts[starts.size() - 2], 40) << "and those above it";
    EXPECT_EQ(starts.size(), size_t(2 + 4 + 1)) << "one band a unit of hair";

    // a generous budget: one band
    EXPECT_EQ(p.plan(2, 1000.0), (std::vector<int>{0, 64}));
}

TEST(BandPlanner, AFirstSlowStepAtMostDoublesTheGuessAndCostsAreKeptPerMethod) {
    BandPlanner p;
    std::vector<uint32_t> rows = middle_rows();
    p.begin(1, 100, rows);
    double guess = p.ms_per_shade();
    p.learn(0, 64, 1, 5000.0); // a shader compiled at the first draw
    EXPECT_LE(p.ms_per_shade(), 2.0 * guess);
    p.guess(2, 1e-5);
    EXPECT_DOUBLE_EQ(p.ms_per_shade(2), 1e-5);
    p.guess(2, 1.0); // a guess never replaces a cost already known
    EXPECT_DOUBLE_EQ(p.ms_per_shade(2), 1e-5);
    p.begin(2, 100, rows);
    EXPECT_DOUBLE_EQ(p.ms_per_shade(), 1e-5);
    EXPECT_LE(p.ms_per_shade(1), 2.0 * guess);
}

} // namespace
} // namespace hairshade
