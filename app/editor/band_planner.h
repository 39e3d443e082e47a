// The editor's model of what a refinement step costs (an overhead plus the shades it computes), learned from the steps' times, and the bands (cut by columns where rows are dense) it cuts a slice into.
#pragma once
#include <cstdint>
#include <vector>

#include "render/refinement_band.h"

namespace hairshade {

// A step shades `items` lights (the reference: directions) over a band of rows. Its time is an overhead
// plus items x the band's shades (HairRenderer::refinement_row_shades: the hair covers the middle of the
// image, so equal bands cost anything from 3 to 300 ms) x the method's ms a shade and item, which every
// step measures. The planner cuts a slice into bands predicted to fit one budget each; where one unit of
// rows alone would exceed it (xu's lights over the dense middle of a head), it cuts that unit by columns.
class BandPlanner {
public:
    static constexpr int kUnitRows = 4; // bands start at multiples of HairRenderer::kRefinementBandRows

    // A stage of this method over an image `width` wide with this work per row (bottom row first) and, when
    // given, per unit of kUnitRows rows and column (RowWork::unit_columns; without it no band is cut by
    // columns).
    void begin(int method, int width, const std::vector<uint32_t>& row_shades,
               const std::vector<uint32_t>& unit_columns = {});

    double predict(const RefinementBand& band, int items) const;  // ms a step will take
    double predict_slice(int items) const;                        // ms the slice over the whole image will take
    void learn(const RefinementBand& band, int items, double ms); // a step's measured time
    // Bands (HairRenderer::set_refinement_band_list) for a slice of `items` a step, each predicted at most
    // `budget_ms` where whole units of rows allow: full-width bands of units of rows. A unit that alone would
    // take longer than `unit_limit_ms` (0: budget_ms) is cut into the fewest columns (multiples of kUnitRows
    // pixels) predicted within that limit: each cut adds a step's overhead, so a unit a little over the
    // budget is left whole.
    std::vector<RefinementBand> plan(int items, double budget_ms, double unit_limit_ms = 0.0) const;
    RefinementBand whole(int row_begin, int row_end) const { return {row_begin, row_end, 0, width_}; }

    // A method's cost before any step measured it (the first guess otherwise: 2e-3 ms, xu's order on llvmpipe).
    void guess(int method, double ms_per_shade);
    double ms_per_shade() const { return ms_per_shade(method_); } // the stage's method's
    double ms_per_shade(int method) const;                        // as measured (an llvmpipe guess before)
    // The last stage's shades a pixel (the hair's coverage times its shades), 1 before any stage.
    double shades_per_pixel() const { return shades_per_pixel_; }
    double overhead_ms() const { return overhead_ms_; }
    int height() const { return int(prefix_.size()) - 1; }

private:
    double shades(int row_begin, int row_end) const;
    double shades(const RefinementBand& band) const;
    double unit_shades(int unit, int x_begin, int x_end) const; // unit_columns' columns [x_begin, x_end)
    // Cuts of the unit of rows at row r into `parts` column bands of about equal shades.
    void cut_by_columns(int r, int parts, std::vector<RefinementBand>& out) const;

    int method_ = -1;
    int width_ = 0;
    std::vector<double> prefix_{0.0};                  // prefix sums of the rows' shades
    std::vector<double> column_prefix_;                // per unit, prefix sums (width + 1) of its columns' shades
    std::vector<std::pair<int, double>> ms_per_shade_; // method -> ms a shade and item
    double shades_per_pixel_ = 1.0;
    double overhead_ms_ = 3.0; // a step without work (an empty band on llvmpipe: about 3 ms)
};

} // namespace hairshade
