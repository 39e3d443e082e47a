// BandPlanner: steps' times as an overhead plus shades x a learned cost, and bands of one budget each.
#include "band_planner.h"

#include <algorithm>
#include <cmath>

namespace hairshade {

namespace {
// ms a shade and light on llvmpipe before any step is measured (xu at 2 threads: about 1e-3; set high, so
// that a first step is short rather than long)
constexpr double kFirstGuessMsPerShade = 2e-3;
} // namespace

void BandPlanner::begin(int method, int width, const std::vector<uint32_t>& row_shades,
                        const std::vector<uint32_t>& unit_columns) {
    method_ = method;
    width_ = std::max(width, 0);
    prefix_.assign(row_shades.size() + 1, 0.0);
    for (size_t r = 0; r < row_shades.size(); ++r) prefix_[r + 1] = prefix_[r] + double(row_shades[r]);
    size_t units = (row_shades.size() + size_t(kUnitRows) - 1) / size_t(kUnitRows), w = size_t(width_);
    column_prefix_.clear();
    if (w > 0 && unit_columns.size() == units * w) {
        column_prefix_.assign(units * (w + 1), 0.0);
        for (size_t u = 0; u < units; ++u)
            for (size_t x = 0; x < w; ++x)
                column_prefix_[u * (w + 1) + x + 1] = column_prefix_[u * (w + 1) + x] + double(unit_columns[u * w + x]);
    }
    if (!row_shades.empty() && width > 0)
        shades_per_pixel_ = prefix_.back() / (double(width) * double(row_shades.size()));
}

double BandPlanner::shades(int row_begin, int row_end) const {
    int h = height();
    row_begin = std::clamp(row_begin, 0, h), row_end = std::clamp(row_end, row_begin, h);
    return prefix_[size_t(row_end)] - prefix_[size_t(row_begin)];
}

double BandPlanner::unit_shades(int unit, int x_begin, int x_end) const {
    size_t w1 = size_t(width_) + 1;
    x_begin = std::clamp(x_begin, 0, width_), x_end = std::clamp(x_end, x_begin, width_);
    return column_prefix_[size_t(unit) * w1 + size_t(x_end)] - column_prefix_[size_t(unit) * w1 + size_t(x_begin)];
}

double BandPlanner::shades(const RefinementBand& band) const {
    bool full = band.x_begin <= 0 && band.x_end >= width_;
    if (full || column_prefix_.empty()) return shades(band.row_begin, band.row_end);
    double sum = 0.0;
    int h = height();
    for (int r = std::max(band.row_begin, 0) / kUnitRows * kUnitRows; r < std::min(band.row_end, h); r += kUnitRows)
        sum += unit_shades(r / kUnitRows, band.x_begin, band.x_end);
    return sum;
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

double BandPlanner::predict(const RefinementBand& band, int items) const {
    return overhead_ms_ + double(std::max(items, 0)) * shades(band) * ms_per_shade();
}

double BandPlanner::predict_slice(int items) const {
    return double(std::max(items, 0)) * shades(0, height()) * ms_per_shade();
}

void BandPlanner::learn(const RefinementBand& band, int items, double ms) {
    double work = double(std::max(items, 0)) * shades(band);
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

void BandPlanner::cut_by_columns(int r, int parts, std::vector<RefinementBand>& out) const {
    int unit = r / kUnitRows, row_end = std::min(r + kUnitRows, height());
    double total = unit_shades(unit, 0, width_);
    int x = 0;
    for (int p = 1; p < parts && x < width_; ++p) {
        // the first multiple of kUnitRows columns past p / parts of the unit's shades, after the last cut
        double target = total * double(p) / double(parts);
        int cut = x + kUnitRows;
        while (cut < width_ && unit_shades(unit, 0, cut) < target) cut += kUnitRows;
        if (cut >= width_) break;
        out.push_back({r, row_end, x, cut});
        x = cut;
    }
    out.push_back({r, row_end, x, width_});
}

std::vector<RefinementBand> BandPlanner::plan(int items, double budget_ms, double unit_limit_ms) const {
    std::vector<RefinementBand> bands;
    int h = height(), start = 0;
    double per_shade = double(std::max(items, 0)) * ms_per_shade();
    double cost = overhead_ms_;
    double limit = unit_limit_ms > 0.0 ? unit_limit_ms : budget_ms;
    // the time a column band may take beyond the overhead, at least a tenth of the limit
    double room = std::max(limit - overhead_ms_, 0.1 * limit);
    for (int r = 0; r < h; r += kUnitRows) {
        double c = per_shade * shades(r, r + kUnitRows);
        if (!column_prefix_.empty() && width_ > kUnitRows && overhead_ms_ + c > limit) {
            // one unit alone over the budget: the band before it ends, and the unit is cut by columns
            if (r > start) bands.push_back(whole(start, r));
            int parts = std::clamp(int(std::ceil(c / room)), 1, width_ / kUnitRows);
            cut_by_columns(r, parts, bands);
            start = std::min(r + kUnitRows, h);
            cost = overhead_ms_;
            continue;
        }
        if (r > start && cost + c > budget_ms) {
            bands.push_back(whole(start, r));
            start = r;
            cost = overhead_ms_;
        }
        cost += c;
    }
    if (start < h || bands.empty()) bands.push_back(whole(start, h));
    return bands;
}

} // namespace hairshade
