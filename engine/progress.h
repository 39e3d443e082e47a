// Progress of long work (an SRBF fit, the self-shadowing, the reference's shading passes) as the stage it is
// in and the fraction of that stage done, and the one printer the command line shows it with.
#pragma once
#include <cstdio>
#include <functional>
#include <string>

namespace hairshade {

using ProgressFn = std::function<void(const std::string& stage, double fraction)>;

// A stage that starts with this is a whole line of its own (the light-count choice's trials).
inline constexpr const char* kProgressLine = "choose: ";

// Writes "<what>: <stage> NN%" on stderr, rewritten in place at each tenth of a stage, and ends the line when
// the stage reaches 1 or another begins; a kProgressLine stage is printed as a line, without its prefix.
inline ProgressFn stderr_progress(const std::string& what) {
    return [what, stage_now = std::string(), tenth_now = -1](const std::string& stage, double fraction) mutable {
        const std::string line_prefix = kProgressLine;
        if (stage.rfind(line_prefix, 0) == 0) {
            std::fprintf(stderr, "%s%s\n", tenth_now >= 0 && tenth_now < 10 ? "\n" : "",
                         stage.c_str() + line_prefix.size());
            stage_now.clear(), tenth_now = -1;
            return;
        }
        const int tenth = fraction >= 1.0 ? 10 : fraction > 0.0 ? int(10.0 * fraction) : 0;
        if (stage == stage_now && tenth == tenth_now) return;
        if (stage != stage_now && tenth_now >= 0 && tenth_now < 10) std::fprintf(stderr, "\n");
        stage_now = stage, tenth_now = tenth;
        std::fprintf(stderr, "\r%s: %-28s %3d%%%s", what.c_str(), stage.c_str(), 10 * tenth, tenth == 10 ? "\n" : "");
        std::fflush(stderr);
    };
}

} // namespace hairshade
