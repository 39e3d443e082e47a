// The distinct front strands of a pixel's MSAA samples in the visibility target: what the deferred pass shades, and what a step of it costs.
#ifndef HS_PIXEL_SHADES_GLSL
#define HS_PIXEL_SHADES_GLSL

#include "hs_bindings.glsl"

const int HS_MAX_SHADES = 32; // render.samples' limit

// The first `max_shades` distinct strands of the samples (each strand once, its samples consecutive or
// not: A B A shares A's shade), the first sample of each and how many samples each covers; `pending`
// samples show a strand past the limit, `empty` ones no hair. The head (HS_HEAD_ID) counts as a strand.
struct HsPixelShades {
    int strand_of[HS_MAX_SHADES];
    int first_sample[HS_MAX_SHADES];
    int covered[HS_MAX_SHADES];
    int empty, pending, shades;
};

HsPixelShades hs_pixel_shades(sampler2DMS visibility_tangent, ivec2 pixel, int samples, int max_shades) {
    HsPixelShades p;
    p.empty = 0, p.pending = 0, p.shades = 0;
    int last_strand = -1, last_shade = -1;
    for (int s = 0; s < samples; ++s) {
        int strand = int(texelFetch(visibility_tangent, pixel, s).w); // a strand, HS_HEAD_ID or HS_NO_HAIR_ID
        if (strand == HS_NO_HAIR_ID) {
            ++p.empty;
            continue;
        }
        if (strand != last_strand) {
            last_strand = strand;
            last_shade = -1;
            for (int k = 0; k < p.shades; ++k)
                if (p.strand_of[k] == strand) last_shade = k; // A B A: A's shade again
            if (last_shade < 0 && p.shades < max_shades) {
                p.strand_of[p.shades] = strand;
                p.first_sample[p.shades] = s;
                p.covered[p.shades] = 0;
                last_shade = p.shades++;
            }
        }
        if (last_shade >= 0) ++p.covered[last_shade];
        else ++p.pending;
    }
    return p;
}

#endif
