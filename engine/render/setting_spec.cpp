// Ranges of settings as tests and as text, and the numbers of their messages.
#include "render/setting_spec.h"

#include <cmath>
#include <cstdio>

namespace hairshade {

namespace {

std::string with_unit(const std::string& text, const char* unit) { return unit && *unit ? text + " " + unit : text; }

} // namespace

std::string number_text(double v) {
    char s[64];
    if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15)
        std::snprintf(s, sizeof s, "%.0f", v);
    else
        std::snprintf(s, sizeof s, "%g", v);
    return s;
}

bool SettingRange::contains(double v) const {
    if (!std::isfinite(v)) return false;
    if (zero_means && v == 0.0) return true;
    return (min_open ? v > min : v >= min) && (max_open ? v < max : v <= max);
}

std::string SettingRange::text(const char* unit) const {
    const bool low = std::isfinite(min), high = std::isfinite(max);
    std::string interval;
    if (!low && !high) return "any";
    const std::string lo = zero_means && min == 0.0 ? std::string("0 (") + zero_means + ")" : number_text(min);
    if (low && !high)
        interval = (min_open ? "> " : ">= ") + lo;
    else if (!low)
        interval = (max_open ? "< " : "<= ") + number_text(max);
    else if (!min_open && !max_open)
        interval = lo + " .. " + number_text(max);
    else
        interval = (min_open ? "(" : "[") + lo + ", " + number_text(max) + (max_open ? ")" : "]");
    if (zero_means && min != 0.0) interval = std::string("0 (") + zero_means + ") or " + interval;
    return with_unit(interval, unit);
}

std::string SettingRange::requirement(const char* unit) const {
    const bool low = std::isfinite(min), high = std::isfinite(max);
    if (!low && !high) return "be finite";
    if (!zero_means && low && !high) {
        if (min == 0.0) return min_open ? "be positive" : "not be negative";
        return with_unit((min_open ? "be greater than " : "be at least ") + number_text(min), unit);
    }
    if (low && high && (min_open || max_open)) return "be in " + text(unit);
    return "be " + text(unit);
}

std::string out_of_range_message(const std::string& where, const SettingRange& range, const char* unit,
                                 const std::string& got) {
    return where + " must " + range.requirement(unit) + " (got " + got + ")";
}

} // namespace hairshade
