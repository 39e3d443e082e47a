// A progressive frame's step area: a band of rows and the columns of it that one step shades.
#pragma once
#include <vector>

namespace hairshade {

// Rows [row_begin, row_end) (bottom row 0, as glScissor counts them) and columns [x_begin, x_end) of the
// image. A slice of a progressive frame is a list of these that covers the image once: full-width bands of
// rows, and dense rows cut by columns where one band of them would take longer than a UI frame allows.
struct RefinementBand {
    int row_begin = 0, row_end = 0, x_begin = 0, x_end = 0;
    bool operator==(const RefinementBand& o) const {
        return row_begin == o.row_begin && row_end == o.row_end && x_begin == o.x_begin && x_end == o.x_end;
    }
};

// True when `bands` covers a width x height image exactly once in reading order: each band's rows start at a
// multiple of `unit_rows` and end at one or at the height, a row band's column parts follow each other from
// 0 to the width, and row bands follow each other from 0 to the height.
bool bands_tile_the_image(const std::vector<RefinementBand>& bands, int width, int height, int unit_rows);

} // namespace hairshade
