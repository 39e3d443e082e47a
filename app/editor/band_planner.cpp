// BandPlanner: steps' times as an overhead plus shades x a learned cost, and bands of one budget each.
#include "band_planner.h"

#include <algorithm>

namespace hairshade {

namespace {
// ms a shade and light on llvmpipe before any step is measured (xu at 2 threads: about 1e-3; set high, so
// that a first step is short rather than long)
constexpr double kFirstGuessMsPerShade = 2e-3;
} // namespace

void BandPlanner::begin(int method, int width, const std::vector<uint32_t>& row_shades) {
    method_ = method;
    prefix_.assign(row_shades.size() + 1, 0.0);
    for (size_t r = 0; r < row_shades.size(); ++r) prefix_[r + 1] = prefix_[r] + double(row_shades[r]);
    if (!row_shades.empty() && width > 0)
        shades_per_pixel_ = prefix_.back() / (double(width) * double(row_shades.size()));
}

double BandPlanner::shades(int row_begin, int row_end) const {
    int h = height();
    row_begin = std::clamp(row_begin, 0, h), row_end = std::clamp(row_end, row_begin, h);
    return prefix_[size_t(row_end)] - prefix_[size_t(row_begin)];
}

void BandPlanner::guess(int method, double ms) {
    for (const auto& [m, v] : ms_per_shade_)
        if (m == method) return;
    ms_per_shade_.push_back({method, ms});
}

double BandPlanner::ms_per_shade(int method) const {
    for (const auto& [m, ms] : ms_per_shade_)
        if (m == method) return ms;
    return kFirstGuessMsPerShade;
}

double BandPlanner::predict(int row_begin, int row_end, int items) const {
    return overhead_ms_ + double(std::max(items, 0)) * shades(row_begin, row_end) * ms_per_shade();
}

double BandPlanner::predict_slice(int items) const {
    return double(std::max(items, 0)) * shades(0, height()) * ms_per_shade();
}

void BandPlanner::learn(int row_begin, int row_end, int items, double ms) {
    double work = double(std::max(items, 0)) * shades(row_begin, row_end);
    // the overhead from the steps with little work (empty bands): at once down, slowly up
    double predicted_work_ms = work * ms_per_shade();
    if (predicted_work_ms < 0.2 * ms) {
        double o = std::max(0.2, ms - predicted_work_ms);
        overhead_ms_ =
            std::min(15.0, o < overhead_ms_ ? o : std::min(2.0 * overhead_ms_, 0.8 * overhead_ms_ + 0.2 * o));
    }
    if (work < 1000.0) return; // too little to tell the cost of a shade
    double measured = std::max(0.0, ms - overhead_ms_) / work;
    for (auto& [m, v] : ms_per_shade_)
        if (m == method_) {
            // quick to follow an edit of m or the hair, steady otherwise; one slow step (a shader compiled at
            // its first draw, the machine busy for a moment) at most doubles it
            v = std::min(2.0 * v, 0.5 * v + 0.5 * measured);
            return;
        }
    // a first measure at most doubles the guess too
    ms_per_shade_.push_back({method_, std::min(measured, 2.0 * kFirstGuessMsPerShade)});
}

std::vector<int> BandPlanner::plan(int items, double budget_ms) const {
    std::vector<int> starts{0};
    int h = height();
    double per_row = double(std::max(items, 0)) * ms_per_shade();
    double cost = overhead_ms_;
    for (int r = 0; r < h; r += kUnitRows) {
        double c = per_row * shades(r, r + kUnitRows);
        if (r > starts.back() && cost + c > budget_ms) {
            starts.push_back(r);
            cost = overhead_ms_;
        }
        cost += c;
    }
    starts.push_back(h);
    return starts;
}

} // namespace hairshade
