// RefinementBand: the check that a slice's bands cover the image once.
#include "render/refinement_band.h"

namespace hairshade {

bool bands_tile_the_image(const std::vector<RefinementBand>& bands, int width, int height, int unit_rows) {
    if (bands.empty() || width < 1 || height < 1 || unit_rows < 1) return false;
    int row = 0, x = 0; // where the next band must begin
    int row_end = 0;    // the current row band's end (x > 0: inside it)
    for (const RefinementBand& b : bands) {
        if (b.x_begin != x || b.x_end <= b.x_begin || b.x_end > width || b.row_end <= b.row_begin) return false;
        if (x == 0) { // a new row band
            if (b.row_begin != row || b.row_begin % unit_rows != 0) return false;
            if (b.row_end > height || (b.row_end % unit_rows != 0 && b.row_end != height)) return false;
            row_end = b.row_end;
        } else if (b.row_begin != row || b.row_end != row_end) {
            return false; // a column part of another row band
        }
        x = b.x_end;
        if (x == width) x = 0, row = row_end;
    }
    return x == 0 && row == height;
}

} // namespace hairshade
