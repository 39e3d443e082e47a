// The editor's model of what a refinement step costs (an overhead plus the shades it computes), learned from the steps' times, and the bands it cuts a slice into.
#pragma once
#include <cstdint>
#include <vector>

namespace hairshade {

// A step shades `items` lights (the reference: directions) over a band of rows. Its time is an overhead
// plus items x the band's shades (HairRenderer::refinement_row_shades: the hair covers the middle of the
// image, so equal bands cost anything from 3 to 300 ms) x the method's ms a shade and item, which every
// step measures. The planner cuts a slice into bands predicted to fit one budget each.
class BandPlanner {
public:
    static constexpr int kUnitRows = 4; // bands start at multiples of HairRenderer::kRefinementBandRows

    // A stage of this method over an image `width` wide with this work per row (bottom row first).
    void begin(int method, int width, const std::vector<uint32_t>& row_shades);

    double predict(int row_begin, int row_end, int items) const;  // ms a step will take
    double predict_slice(int items) const;                        // ms the slice over the whole image will take
    void learn(int row_begin, int row_end, int items, double ms); // a step's measured time
    // Band starts (HairRenderer::set_refinement_band_starts) for a slice of `items` a step, each band
    // predicted at most `budget_ms` (a band has one unit of rows at least).
    std::vector<int> plan(int items, double budget_ms) const;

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

    int method_ = -1;
    std::vector<double> prefix_{0.0};                  // prefix sums of the rows' shades
    std::vector<std::pair<int, double>> ms_per_shade_; // method -> ms a shade and item
    double shades_per_pixel_ = 1.0;
    double overhead_ms_ = 3.0; // a step without work (an empty band on llvmpipe: about 3 ms)
};

} // namespace hairshade
