// RowWorkPass: a pixel's shades drawn into an R32F target, read back once and summed row by row.
#include "render/passes/row_work_pass.h"

#include <algorithm>

#include "gpu/gl_framebuffers.h"
#include "gpu/gl_textures.h"
#include "hs_bindings.glsl"

namespace hairshade {

std::vector<std::array<int, 4>> RowWork::rects(int width, int row_begin, int row_end, int unit_rows) const {
    std::vector<std::array<int, 4>> out;
    if (empty()) {
        if (row_end > row_begin) out.push_back({0, row_begin, width, row_end - row_begin});
        return out;
    }
    unit_rows = std::max(1, unit_rows);
    row_begin = std::max(row_begin, 0), row_end = std::min(row_end, int(shades.size()));
    long long area = 0; // of the units in the rectangle being grown
    for (int y = row_begin; y < row_end; y += unit_rows) {
        int end = std::min(y + unit_rows, row_end), x0 = width, x1 = 0;
        for (int r = y; r < end; ++r)
            if (x_end[size_t(r)] > x_begin[size_t(r)])
                x0 = std::min(x0, x_begin[size_t(r)]), x1 = std::max(x1, x_end[size_t(r)]);
        if (x1 <= x0) continue;
        long long unit = (long long)(x1 - x0) * (end - y);
        if (!out.empty()) {
            std::array<int, 4>& last = out.back();
            if (last[1] + last[3] == y) { // adjacent rows: merged if it adds little area
                int m0 = std::min(last[0], x0), m1 = std::max(last[0] + last[2], x1);
                long long merged = (long long)(m1 - m0) * (end - last[1]);
                if (4 * merged <= 5 * (area + unit)) {
                    last = {m0, last[1], m1 - m0, end - last[1]};
                    area += unit;
                    continue;
                }
            }
        }
        out.push_back({x0, y, x1 - x0, end - y});
        area = unit;
    }
    return out;
}

std::vector<std::array<int, 4>> RowWork::rects(int width, const RefinementBand& band, int unit_rows) const {
    std::vector<std::array<int, 4>> out;
    for (const std::array<int, 4>& r : rects(width, band.row_begin, band.row_end, unit_rows)) {
        int x0 = std::max(r[0], band.x_begin), x1 = std::min(r[0] + r[2], band.x_end);
        if (x1 > x0) out.push_back({x0, r[1], x1 - x0, r[3]});
    }
    return out;
}

RowWork RowWorkPass::count(const FrameTargets& t, GLuint vertex_array, int max_shades) {
    RowWork rows;
    count_rows(t, vertex_array, max_shades, t.height, rows);
    return rows;
}

void RowWorkPass::count_rows(const FrameTargets& t, GLuint vertex_array, int max_shades, int row_end, RowWork& rows) {
    if (!t.vis_tangent || t.width < 1 || t.height < 1) return;
    if (rows.width != t.width || int(rows.shades.size()) != t.height || rows.rows_counted <= 0) {
        rows = RowWork{};
        rows.shades.assign(size_t(t.height), 0u);
        rows.x_begin.assign(size_t(t.height), t.width);
        rows.x_end.assign(size_t(t.height), 0);
        rows.width = t.width;
        int units = (t.height + RowWork::kUnitRows - 1) / RowWork::kUnitRows;
        rows.unit_columns.assign(size_t(units) * size_t(t.width), 0u);
    }
    int row_begin = rows.rows_counted;
    row_end = std::min(row_end, t.height);
    if (row_end <= row_begin) return;
    int count = row_end - row_begin;
    if (width_ != t.width || height_ != t.height || !shades_fbo_) {
        shades_tex_ = render_target_texture(GL_R32F, t.width, t.height);
        shades_fbo_ = framebuffer_of(shades_tex_, "row work target");
        width_ = t.width, height_ = t.height;
    }
    GlProgram& p = program_.get();
    p.use();
    p.set("u_samples", t.samples);
    p.set("u_max_shades", max_shades);
    glBindFramebuffer(GL_FRAMEBUFFER, shades_fbo_.get());
    glViewport(0, 0, t.width, t.height);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glScissor(0, row_begin, t.width, count);
    glEnable(GL_SCISSOR_TEST);
    glBindVertexArray(vertex_array);
    glActiveTexture(GL_TEXTURE0 + HS_UNIT_VISIBILITY_TANGENT);
    glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t.vis_tangent.get());
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDisable(GL_SCISSOR_TEST);
    std::vector<float> shades(size_t(t.width) * size_t(count));
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, row_begin, t.width, count, GL_RED, GL_FLOAT, shades.data());
    glBindVertexArray(0);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    for (int y = row_begin; y < row_end; ++y) // GL's rows, bottom-up as the read gives them
        for (int x = 0; x < t.width; ++x) {
            uint32_t n = uint32_t(shades[size_t(y - row_begin) * size_t(t.width) + size_t(x)]);
            if (n == 0u) continue;
            rows.shades[size_t(y)] += n;
            rows.unit_columns[size_t(y / RowWork::kUnitRows) * size_t(t.width) + size_t(x)] += n;
            rows.x_begin[size_t(y)] = std::min(rows.x_begin[size_t(y)], x);
            rows.x_end[size_t(y)] = x + 1;
        }
    rows.rows_counted = row_end;
}

} // namespace hairshade
