// Row-work pass (fullscreen.vert + row_work.frag): the shades per image row of the last deferred frame's visibility target, what a progressive step over a band of rows costs.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "gpu/lazy_program.h"
#include "render/frame_targets.h"
#include "render/refinement_band.h"

namespace hairshade {

// Per row, bottom row first (GL's rows, as glScissor and the refinement's bands count them): the sum over its
// pixels of the distinct front strands the deferred pass shades (at most max_shades a pixel), and the columns
// [x_begin, x_end) between its first and last pixel with a shade (x_end <= x_begin: none; the other pixels
// have no hair in any sample).
struct RowWork {
    static constexpr int kUnitRows = 4; // the rows a unit of unit_columns sums (the refinement's band unit)
    std::vector<uint32_t> shades;
    std::vector<int> x_begin, x_end;
    // Per unit of kUnitRows rows from row 0, per column: the shades summed over the unit's rows (unit u's
    // columns at [u * width, (u + 1) * width)); what a band of dense rows cut by columns costs.
    std::vector<uint32_t> unit_columns;
    int width = 0;
    int rows_counted = 0; // rows [0, rows_counted) counted (RowWorkPass::count_rows); the rest to count
    bool complete() const { return !shades.empty() && rows_counted >= int(shades.size()); }
    bool empty() const { return !complete(); } // not (wholly) counted: no rows' work to go by
    // Rectangles {x, y, width, height} that hold every pixel with a shade of the rows [row_begin, row_end):
    // each run of `unit_rows` rows from row_begin its columns' extent, neighbours merged while the merge
    // adds at most a quarter to their area. The whole band when the work is not counted.
    std::vector<std::array<int, 4>> rects(int width, int row_begin, int row_end, int unit_rows) const;
    // The same rectangles cut to the columns [x_begin, x_end) (those left empty dropped).
    std::vector<std::array<int, 4>> rects(int width, const RefinementBand& band, int unit_rows) const;
};

class RowWorkPass {
public:
    // `vertex_array`: any (the draw reads no attributes).
    RowWork count(const FrameTargets& targets, GLuint vertex_array, int max_shades);
    // The same in parts: the rows [rows.rows_counted, row_end) counted into `rows` (begun afresh when it is
    // not of this target's size or has no rows counted), so that the editor spreads a count over UI frames.
    void count_rows(const FrameTargets& targets, GLuint vertex_array, int max_shades, int row_end, RowWork& rows);

private:
    LazyProgram program_{"fullscreen.vert", "row_work.frag"};
    GlTexture shades_tex_; // R32F: a pixel's shades
    GlFramebuffer shades_fbo_;
    int width_ = 0, height_ = 0;
};

} // namespace hairshade
