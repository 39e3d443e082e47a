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
        p.learn(p.whole(0, 64), 2, true_ms(rows, 0, 64, 2));
        p.learn(p.whole(0, 8), 2, true_ms(rows, 0, 8, 2));
    }
    EXPECT_NEAR(p.ms_per_shade(), 1e-3, 1e-4);
    EXPECT_NEAR(p.overhead_ms(), 1.0, 0.2);
    EXPECT_NEAR(p.predict(p.whole(24, 40), 3), true_ms(rows, 24, 40, 3), 0.5);
    EXPECT_NEAR(p.predict_slice(2), 32.0, 2.0);

    // a budget of 6 ms at 2 items: 4-row units of 8 ms each in the hair stand alone; the empty rows above
    // and below it go in one band each
    std::vector<int> starts;
    for (const RefinementBand& b : p.plan(2, 6.0)) {
        EXPECT_EQ(b.x_begin, 0);
        EXPECT_EQ(b.x_end, 100) << "without the columns' work no band is cut by columns";
        starts.push_back(b.row_begin);
    }
    starts.push_back(64);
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
    EXPECT_EQ(p.plan(2, 1000.0), (std::vector<RefinementBand>{{0, 64, 0, 100}}));
}

TEST(BandPlanner, AFirstSlowStepAtMostDoublesTheGuessAndCostsAreKeptPerMethod) {
    BandPlanner p;
    std::vector<uint32_t> rows = middle_rows();
    p.begin(1, 100, rows);
    double guess = p.ms_per_shade();
    p.learn(p.whole(0, 64), 1, 5000.0); // a shader compiled at the first draw
    EXPECT_LE(p.ms_per_shade(), 2.0 * guess);
    p.guess(2, 1e-5);
    EXPECT_DOUBLE_EQ(p.ms_per_shade(2), 1e-5);
    p.guess(2, 1.0); // a guess never replaces a cost already known
    EXPECT_DOUBLE_EQ(p.ms_per_shade(2), 1e-5);
    p.begin(2, 100, rows);
    EXPECT_DOUBLE_EQ(p.ms_per_shade(), 1e-5);
    EXPECT_LE(p.ms_per_shade(1), 2.0 * guess);
}

// The same hair with its work per column: 10 shades a pixel in columns 20 .. 79 of each row 24 .. 39 (600 a
// row, as middle_rows has 1,000 over its width; here 600 over 60 columns).
std::vector<uint32_t> middle_unit_columns(int width) {
    std::vector<uint32_t> units(size_t(16) * size_t(width), 0u);
    for (int u = 6; u < 10; ++u)
        for (int x = 20; x < 80; ++x) units[size_t(u) * size_t(width) + size_t(x)] = 4u * 10u; // 4 rows a unit
    return units;
}

TEST(BandPlanner, CutsAUnitOfRowsOverTheBudgetByColumns) {
    BandPlanner p;
    std::vector<uint32_t> rows(64, 0u);
    for (int r = 24; r < 40; ++r) rows[size_t(r)] = 600u;
    p.begin(0, 100, rows, middle_unit_columns(100));
    p.guess(0, 1e-3);                                            // known: the first guess is replaced
    for (int i = 0; i < 12; ++i) p.learn(p.whole(0, 8), 2, 1.0); // the overhead: 1 ms
    p.learn(p.whole(0, 64), 2, 1.0 + 1e-3 * 9600.0 * 2);         // the cost of a shade: 1e-3 ms
    ASSERT_NEAR(p.ms_per_shade(), 1e-3, 1e-4);
    ASSERT_NEAR(p.overhead_ms(), 1.0, 0.2);
    // a unit of hair rows: 2,400 shades x 2 items x 1e-3 = 4.8 ms + 1 ms, over a budget of 3 ms: cut by columns
    std::vector<RefinementBand> bands = p.plan(2, 3.0);
    EXPECT_TRUE(bands_tile_the_image(bands, 100, 64, BandPlanner::kUnitRows));
    int cut_units = 0;
    for (size_t b = 0; b < bands.size(); ++b) {
        const RefinementBand& band = bands[b];
        EXPECT_EQ(band.x_begin % BandPlanner::kUnitRows, 0);
        bool part = band.x_begin > 0 || band.x_end < 100;
        if (part) {
            EXPECT_EQ(band.row_end - band.row_begin, BandPlanner::kUnitRows) << "a unit alone is cut";
            EXPECT_LE(p.predict(band, 2), 3.3) << band.row_begin << " columns " << band.x_begin << " .. " << band.x_end;
        }
        if (band.x_begin == 0 && part) ++cut_units;
    }
    EXPECT_EQ(cut_units, 4) << "each of the four units of hair rows cut";
    // the parts' shades add up to the unit's: a band's prediction is the work it covers
    double sum = 0.0;
    for (const RefinementBand& band : bands)
        if (band.row_begin == 24) sum += p.predict(band, 2) - p.overhead_ms();
    EXPECT_NEAR(sum, p.predict(p.whole(24, 28), 2) - p.overhead_ms(), 1e-9);
    // a budget the units fit: no cut
    for (const RefinementBand& band : p.plan(2, 10.0)) {
        EXPECT_EQ(band.x_begin, 0);
        EXPECT_EQ(band.x_end, 100);
    }
    // a unit over the budget but within the limit for a unit alone stays whole (a cut costs an overhead)
    for (const RefinementBand& band : p.plan(2, 3.0, 6.0)) {
        EXPECT_EQ(band.x_begin, 0);
        EXPECT_EQ(band.x_end, 100);
    }
    // over that limit: cut into the fewest parts within it (4.8 ms of shading in parts of at most 3 ms: 2)
    int parts = 0;
    for (const RefinementBand& band : p.plan(2, 2.0, 4.0)) {
        if (band.row_begin == 24) {
            ++parts;
            EXPECT_LE(p.predict(band, 2), 4.0 + 0.3);
        }
    }
    EXPECT_EQ(parts, 2);
}

TEST(RefinementBands, TileTheImageOnceInReadingOrder) {
    EXPECT_TRUE(bands_tile_the_image({{0, 10, 0, 8}}, 8, 10, 4));
    EXPECT_TRUE(bands_tile_the_image({{0, 4, 0, 8}, {4, 8, 0, 4}, {4, 8, 4, 8}, {8, 10, 0, 8}}, 8, 10, 4));
    EXPECT_FALSE(bands_tile_the_image({}, 8, 10, 4)) << "nothing";
    EXPECT_FALSE(bands_tile_the_image({{0, 6, 0, 8}, {6, 10, 0, 8}}, 8, 10, 4)) << "a row band off the unit";
    EXPECT_FALSE(bands_tile_the_image({{0, 4, 0, 8}, {4, 8, 0, 4}, {4, 8, 5, 8}, {8, 10, 0, 8}}, 8, 10, 4))
        << "a column left out";
    EXPECT_FALSE(bands_tile_the_image({{0, 4, 0, 8}, {4, 8, 0, 4}, {4, 12, 4, 8}}, 8, 10, 4))
        << "parts of one band of different rows";
    EXPECT_FALSE(bands_tile_the_image({{0, 4, 0, 8}, {4, 8, 0, 8}}, 8, 10, 4)) << "short of the height";
    EXPECT_FALSE(bands_tile_the_image({{0, 4, 0, 9}, {4, 10, 0, 8}}, 8, 10, 4)) << "beyond the width";
    EXPECT_FALSE(bands_tile_the_image({{4, 10, 0, 8}, {0, 4, 0, 8}}, 8, 10, 4)) << "out of order";
}

} // namespace
} // namespace hairshade
