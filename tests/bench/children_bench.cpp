// hairshade_children_bench: time and memory of child strands (hair.children) per child, for the default head's guides.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "hair/children.h"
#include "hair/procedural.h"
#include "render/gpu_layout.h"

using namespace hairshade;

namespace {

// The strand set's own arrays, bytes.
size_t cpu_bytes(const StrandSet& s) {
    return s.points.size() * sizeof(glm::vec3) + s.radius.size() * sizeof(float) +
           s.strand_start.size() * sizeof(uint32_t) + s.major_axis.size() * sizeof(glm::vec3) +
           s.modifiers.size() * sizeof(glm::vec4) + s.transparency.size() * sizeof(float) +
           s.color.size() * sizeof(glm::vec3);
}

// What HairBuffers::upload puts on the GPU: a Point a point, a Strand a strand, six indices a segment (triangles).
size_t gpu_bytes(const StrandSet& s) {
    return s.points.size() * sizeof(gpu::Point) + s.strand_count() * sizeof(gpu::Strand) +
           s.segment_count() * 6 * sizeof(uint32_t);
}

} // namespace

int main(int argc, char** argv) {
    ProceduralHair spec; // the default head style: 27 segments
    spec.strands = argc > 1 ? std::atoi(argv[1]) : 1000;
    StrandSet guides = generate_hair(spec);
    std::printf("%d guides of %d segments (procedural head); children radius 0.5, jitter 0.2, clump 0.5, length "
                "variation 0.2\n",
                spec.strands, spec.segments);
    std::printf("%8s %9s %10s %10s %11s %11s %13s\n", "children", "strands", "points", "build ms", "CPU MB", "GPU MB",
                "ns a child pt");
    for (int count : {0, 4, 16, 64}) {
        ChildStrands c;
        c.count = count;
        c.jitter = 0.2f;
        c.clump = 0.5f;
        c.length_variation = 0.2f;
        std::vector<double> ms;
        StrandSet h;
        for (int rep = 0; rep < 3; ++rep) {
            auto t0 = std::chrono::steady_clock::now();
            h = with_children(guides, c);
            ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
        }
        std::sort(ms.begin(), ms.end());
        size_t child_points = h.points.size() - guides.points.size();
        std::printf("%8d %9zu %10zu %10.1f %11.2f %11.2f %13.1f\n", count, h.strand_count(), h.points.size(), ms[1],
                    double(cpu_bytes(h)) / 1e6, double(gpu_bytes(h)) / 1e6,
                    child_points ? 1e6 * ms[1] / double(child_points) : 0.0);
    }
    return 0;
}
