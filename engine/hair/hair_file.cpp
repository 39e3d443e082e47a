// Hair file reading (.hair, .data) with every count checked against the file's size, and atomic .hair writing.
#include "hair/hair_file.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include <unistd.h>

#include "input_error.h"
#include "io/atomic_file.h"
#include "io/file_names.h"

namespace hairshade {

namespace {

namespace fs = std::filesystem;

constexpr size_t kHairHeaderBytes = 128;
constexpr uint32_t kSegmentsBit = 1, kPointsBit = 2, kThicknessBit = 4, kTransparencyBit = 8, kColorsBit = 16;
constexpr size_t kMaxPoints = std::numeric_limits<uint32_t>::max(); // StrandSet offsets are 32-bit

[[noreturn]] void fail(const std::string& path, const std::string& problem) {
    throw InputError("hair file " + path + ": " + problem);
}

std::vector<unsigned char> read_bytes(const std::string& path) {
    std::error_code ec;
    fs::file_status status = fs::status(path, ec);
    if (ec || !fs::exists(status)) fail(path, "cannot open it: " + (ec ? ec.message() : std::string("no such file")));
    if (!fs::is_regular_file(status)) fail(path, "is not a regular file");
    std::ifstream in(path, std::ios::binary);
    if (!in) fail(path, std::string("cannot open it: ") + std::strerror(errno));
    in.seekg(0, std::ios::end);
    std::streamoff size = in.tellg();
    if (size < 0) fail(path, "cannot read it");
    in.seekg(0, std::ios::beg);
    std::vector<unsigned char> bytes(static_cast<size_t>(size));
    if (!bytes.empty() && !in.read(reinterpret_cast<char*>(bytes.data()), size)) fail(path, "cannot read it");
    return bytes;
}

// Little-endian fields from a byte buffer whose bounds the caller has checked.
uint32_t u32_at(const unsigned char* p) {
    return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24;
}
uint16_t u16_at(const unsigned char* p) { return uint16_t(p[0] | p[1] << 8); }
float f32_at(const unsigned char* p) {
    uint32_t bits = u32_at(p);
    float f;
    std::memcpy(&f, &bits, sizeof f);
    return f;
}
glm::vec3 vec3_at(const unsigned char* p) { return glm::vec3(f32_at(p), f32_at(p + 4), f32_at(p + 8)); }

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string printable(const unsigned char* p, size_t n) {
    std::string s;
    for (size_t i = 0; i < n; ++i) {
        if (std::isprint(p[i])) {
            s += char(p[i]);
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02x", p[i]);
            s += hex;
        }
    }
    return s;
}

// Cem Yuksel's .hair: the header, then the arrays its bit field names, sized by its counts (DESIGN §5).
struct HairArrays {
    const unsigned char* segments = nullptr;
    const unsigned char* points = nullptr;
    const unsigned char* thickness = nullptr;
    const unsigned char* transparency = nullptr;
    const unsigned char* colors = nullptr;
};

StrandSet read_yuksel(const std::string& path, const std::vector<unsigned char>& bytes, const HairFileOptions& options,
                      bool& has_thickness) {
    if (bytes.size() < kHairHeaderBytes)
        fail(path, "truncated header: the file has " + std::to_string(bytes.size()) + " bytes; a .hair header is " +
                       std::to_string(kHairHeaderBytes) + " bytes");
    const unsigned char* h = bytes.data();
    if (std::memcmp(h, "HAIR", 4) != 0)
        fail(path, "bad magic \"" + printable(h, 4) + "\" (a .hair file starts with \"HAIR\")");
    const uint32_t hair_count = u32_at(h + 4), point_count = u32_at(h + 8), arrays = u32_at(h + 12);
    const uint32_t d_segments = u32_at(h + 16);
    const float d_thickness = f32_at(h + 20);
    if (hair_count == 0) fail(path, "the header's hair_count is 0 (no hairs)");
    if (point_count == 0) fail(path, "the header's point_count is 0 (no points)");
    if (!(arrays & kPointsBit)) fail(path, "the header has no points array (bit 2 of the arrays field is not set)");
    if (!(arrays & kSegmentsBit)) {
        if (d_segments == 0)
            fail(path, "there is no segments array and the header's d_segments is 0 (hairs of one point)");
        if (uint64_t(hair_count) * (uint64_t(d_segments) + 1) != point_count)
            fail(path, "the header lies: hair_count " + std::to_string(hair_count) + " x (d_segments " +
                           std::to_string(d_segments) + " + 1) is not its point_count " + std::to_string(point_count));
    } else if (point_count < 2ull * hair_count) {
        fail(path, "the header lies: point_count " + std::to_string(point_count) +
                       " is less than two points for each of " + std::to_string(hair_count) + " hairs");
    }

    // Where each array starts, and the file's size checked against their sum before anything is read.
    HairArrays at;
    uint64_t offset = kHairHeaderBytes;
    auto place = [&](uint32_t bit, const unsigned char*& start, uint64_t size, const char* name) {
        if (!(arrays & bit)) return;
        if (offset + size > bytes.size())
            fail(path, std::string("truncated ") + name + " array: it needs " + std::to_string(size) +
                           " bytes from offset " + std::to_string(offset) + " (hair_count " +
                           std::to_string(hair_count) + ", point_count " + std::to_string(point_count) +
                           "), but the file has " + std::to_string(bytes.size()) + " bytes");
        start = bytes.data() + offset;
        offset += size;
    };
    place(kSegmentsBit, at.segments, 2ull * hair_count, "segments");
    place(kPointsBit, at.points, 12ull * point_count, "points");
    place(kThicknessBit, at.thickness, 4ull * point_count, "thickness");
    place(kTransparencyBit, at.transparency, 4ull * point_count, "transparency");
    place(kColorsBit, at.colors, 12ull * point_count, "colors");
    if (offset < bytes.size())
        fail(path, std::to_string(bytes.size() - offset) +
                       " trailing bytes after the arrays (the header's counts and arrays "
                       "make " +
                       std::to_string(offset) + " bytes)");

    StrandSet s;
    s.strand_start.reserve(size_t(hair_count) + 1);
    s.strand_start.push_back(0);
    uint64_t total = 0;
    for (uint32_t k = 0; k < hair_count; ++k) {
        uint32_t segments = at.segments ? u16_at(at.segments + 2 * size_t(k)) : d_segments;
        if (segments == 0)
            fail(path, "hair " + std::to_string(k) + " has 0 segments (a single point); hairs need at least one");
        total += segments + 1;
        if (total > point_count) break; // reported below
        s.strand_start.push_back(uint32_t(total));
    }
    if (at.segments && total != point_count) {
        uint64_t sum = 0;
        for (uint32_t k = 0; k < hair_count; ++k) sum += u16_at(at.segments + 2 * size_t(k)) + 1u;
        fail(path, "the header lies: the segments array makes " + std::to_string(sum) +
                       " points (the sum of segments + 1), "
                       "but point_count is " +
                       std::to_string(point_count));
    }

    s.points.resize(point_count);
    for (size_t i = 0; i < point_count; ++i) {
        s.points[i] = vec3_at(at.points + 12 * i);
        if (!finite(s.points[i]))
            fail(path, "point " + std::to_string(i) + " has a coordinate that is NaN or infinite");
    }
    has_thickness = at.thickness || d_thickness > 0.0f;
    if (at.thickness) {
        s.radius.resize(point_count);
        for (size_t i = 0; i < point_count; ++i) {
            float thickness = f32_at(at.thickness + 4 * i);
            if (!std::isfinite(thickness))
                fail(path, "the thickness of point " + std::to_string(i) + " is NaN or infinite");
            if (!(thickness > 0.0f) && options.radius <= 0.0f)
                fail(path, "the thickness of point " + std::to_string(i) + " is " + std::to_string(thickness) +
                               "; it must be positive (hair.radius replaces the file's thickness)");
            s.radius[i] = 0.5f * thickness;
        }
    } else if (!std::isfinite(d_thickness)) {
        fail(path, "the header's d_thickness is NaN or infinite");
    } else if (d_thickness > 0.0f) {
        s.radius.assign(point_count, 0.5f * d_thickness);
    }
    if (at.transparency) {
        s.transparency.resize(point_count);
        for (size_t i = 0; i < point_count; ++i) {
            s.transparency[i] = f32_at(at.transparency + 4 * i);
            if (!std::isfinite(s.transparency[i]))
                fail(path, "the transparency of point " + std::to_string(i) + " is NaN or infinite");
        }
    }
    if (at.colors) {
        s.color.resize(point_count);
        for (size_t i = 0; i < point_count; ++i) {
            s.color[i] = vec3_at(at.colors + 12 * i);
            if (!finite(s.color[i])) fail(path, "the colour of point " + std::to_string(i) + " is NaN or infinite");
        }
    }
    return s;
}

// USC-HairSalon's .data: int32 strands, then per strand int32 n and n points of three floats.
StrandSet read_usc(const std::string& path, const std::vector<unsigned char>& bytes, const HairFileOptions& options) {
    if (bytes.size() < 4)
        fail(path, "truncated: the file has " + std::to_string(bytes.size()) + " bytes, no strand count");
    const int32_t strands = int32_t(u32_at(bytes.data()));
    if (strands <= 0) fail(path, "the strand count is " + std::to_string(strands) + " (no strands)");
    if (uint64_t(strands) * 4 > bytes.size() - 4)
        fail(path, "the strand count " + std::to_string(strands) + " needs at least " +
                       std::to_string(4ull * uint64_t(strands)) + " more bytes, but the file has " +
                       std::to_string(bytes.size()) + " bytes");
    StrandSet s;
    s.strand_start.push_back(0);
    size_t offset = 4, single_point = 0;
    for (int32_t k = 0; k < strands; ++k) {
        if (bytes.size() - offset < 4)
            fail(path,
                 "truncated at strand " + std::to_string(k) + " of " + std::to_string(strands) + ": no point count");
        const int32_t n = int32_t(u32_at(bytes.data() + offset));
        offset += 4;
        if (n == 0) fail(path, "strand " + std::to_string(k) + " has no points (n = 0)");
        if (n < 0) fail(path, "strand " + std::to_string(k) + " has a negative point count " + std::to_string(n));
        if (uint64_t(n) * 12 > bytes.size() - offset)
            fail(path, "truncated in strand " + std::to_string(k) + ": its " + std::to_string(n) + " points need " +
                           std::to_string(12ull * uint64_t(n)) + " bytes, " + std::to_string(bytes.size() - offset) +
                           " remain");
        for (int32_t i = 0; i < n; ++i) {
            glm::vec3 p = vec3_at(bytes.data() + offset + 12 * size_t(i));
            if (!finite(p))
                fail(path, "point " + std::to_string(i) + " of strand " + std::to_string(k) +
                               " has a coordinate that is NaN or infinite");
            if (n > 1) s.points.push_back(p);
        }
        offset += 12 * size_t(n);
        if (n == 1) {
            ++single_point;
            continue;
        }
        if (s.points.size() > kMaxPoints) fail(path, "more than " + std::to_string(kMaxPoints) + " points");
        s.strand_start.push_back(uint32_t(s.points.size()));
    }
    if (offset < bytes.size())
        fail(path, std::to_string(bytes.size() - offset) + " trailing bytes after the last of " +
                       std::to_string(strands) + " strands");
    if (s.strand_count() == 0) fail(path, "none of its " + std::to_string(strands) + " strands has two or more points");
    if (single_point > 0) {
        std::string note = "hair file " + path + ": skipped " + std::to_string(single_point) + " of " +
                           std::to_string(strands) + " strands that have a single point";
        if (options.warnings)
            options.warnings->push_back(note);
        else
            std::fprintf(stderr, "hairshade: warning: %s\n", note.c_str());
    }
    return s;
}

// The fraction kDefaultRadiusPerBoundingRadius of the points' bounding radius (1e-3 when they coincide).
float default_radius(const StrandSet& s) {
    float r = kDefaultRadiusPerBoundingRadius * bounds_of(s).radius();
    return r > 0.0f && std::isfinite(r) ? r : 1e-3f;
}

} // namespace

StrandSet read_hair_file(const std::string& path, const HairFileOptions& options) {
    if (!(options.scale > 0.0f) || !std::isfinite(options.scale)) fail(path, "the scale must be positive and finite");
    if (!(options.radius >= 0.0f) || !std::isfinite(options.radius))
        fail(path, "the radius must be positive and finite");
    const std::string ext = lower_extension(path);
    if (ext != ".hair" && ext != ".data")
        fail(path, "unknown extension '" + ext + "' (known: .hair for Cem Yuksel's format, .data for USC-HairSalon's)");
    const std::vector<unsigned char> bytes = read_bytes(path);
    bool has_thickness = false;
    StrandSet s = ext == ".hair" ? read_yuksel(path, bytes, options, has_thickness) : read_usc(path, bytes, options);
    if (options.scale != 1.0f) {
        for (glm::vec3& p : s.points) p *= options.scale;
        for (float& r : s.radius) r *= options.scale;
        for (const glm::vec3& p : s.points)
            if (!finite(p))
                fail(path, "a point is out of float range after scaling by " + std::to_string(options.scale));
    }
    if (options.radius > 0.0f)
        s.radius.assign(s.points.size(), options.radius);
    else if (!has_thickness)
        s.radius.assign(s.points.size(), default_radius(s));
    finalize_strands(s, ("hair file " + path).c_str());
    return s;
}

namespace {

void put_u32(std::vector<unsigned char>& out, uint32_t v) {
    for (int b = 0; b < 4; ++b) out.push_back((unsigned char)(v >> (8 * b)));
}
void put_u16(std::vector<unsigned char>& out, uint16_t v) {
    out.push_back((unsigned char)(v & 0xff));
    out.push_back((unsigned char)(v >> 8));
}
void put_f32(std::vector<unsigned char>& out, float f) {
    uint32_t bits;
    std::memcpy(&bits, &f, sizeof bits);
    put_u32(out, bits);
}
void put_vec3(std::vector<unsigned char>& out, const glm::vec3& v) {
    put_f32(out, v.x), put_f32(out, v.y), put_f32(out, v.z);
}

[[noreturn]] void fail_writing(const std::string& path, const std::string& problem) {
    throw InputError("cannot write hair file " + path + ": " + problem);
}

// The whole file in memory: header, then the arrays in the format's order.
std::vector<unsigned char> encode_yuksel(const std::string& path, const StrandSet& hair) {
    const size_t hairs = hair.strand_count(), points = hair.points.size();
    if (hairs == 0) fail_writing(path, "the hair has no strands");
    if (hair.strand_start.front() != 0 || hair.strand_start.back() != points)
        fail_writing(path, "its strand offsets do not cover its points");
    if (hairs > kMaxPoints || points > kMaxPoints)
        fail_writing(path, "more strands or points than a .hair file can count");
    if (hair.radius.size() != points) fail_writing(path, "its radius count differs from its point count");
    if (!hair.transparency.empty() && hair.transparency.size() != points)
        fail_writing(path, "its transparency count differs from its point count");
    if (!hair.color.empty() && hair.color.size() != points)
        fail_writing(path, "its colour count differs from its point count");
    bool same_segments = true, same_radius = true;
    for (size_t k = 0; k < hairs; ++k) {
        uint32_t n = hair.strand_start[k + 1] - hair.strand_start[k];
        if (hair.strand_start[k + 1] < hair.strand_start[k] + 2 || n > 65536)
            fail_writing(path, "strand " + std::to_string(k) + " has " + std::to_string(n) +
                                   " points; a .hair strand has 2 .. 65536");
        same_segments = same_segments && n == hair.strand_start[1];
    }
    for (size_t i = 0; i < points; ++i) {
        if (!finite(hair.points[i])) fail_writing(path, "point " + std::to_string(i) + " is not finite");
        if (!(hair.radius[i] > 0.0f) || !std::isfinite(hair.radius[i]))
            fail_writing(path, "the radius of point " + std::to_string(i) + " is not positive and finite");
        same_radius = same_radius && hair.radius[i] == hair.radius[0];
    }

    uint32_t arrays = kPointsBit | (same_segments ? 0 : kSegmentsBit) | (same_radius ? 0 : kThicknessBit) |
                      (hair.transparency.empty() ? 0 : kTransparencyBit) | (hair.color.empty() ? 0 : kColorsBit);
    std::vector<unsigned char> out;
    out.reserve(kHairHeaderBytes + 2 * hairs + 32 * points);
    out.insert(out.end(), {'H', 'A', 'I', 'R'});
    put_u32(out, uint32_t(hairs));
    put_u32(out, uint32_t(points));
    put_u32(out, arrays);
    put_u32(out, hair.strand_start[1] - 1); // d_segments
    put_f32(out, 2.0f * hair.radius[0]);    // d_thickness (a diameter)
    put_f32(out, kDefaultTransparency);     // d_transparency
    put_vec3(out, kDefaultColor);           // d_color
    const char info[] = "hairshade";
    for (size_t i = 0; i < 88; ++i) out.push_back(i < sizeof info ? (unsigned char)info[i] : 0);
    if (!same_segments)
        for (size_t k = 0; k < hairs; ++k) put_u16(out, uint16_t(hair.strand_start[k + 1] - hair.strand_start[k] - 1));
    for (const glm::vec3& p : hair.points) put_vec3(out, p);
    if (!same_radius)
        for (float r : hair.radius) put_f32(out, 2.0f * r);
    for (float t : hair.transparency) put_f32(out, t);
    for (const glm::vec3& c : hair.color) put_vec3(out, c);
    return out;
}

} // namespace

void write_hair_file(const std::string& path, const StrandSet& hair) {
    if (lower_extension(path) != ".hair") fail_writing(path, "the name must end in .hair");
    const std::vector<unsigned char> bytes = encode_yuksel(path, hair);
    write_file_atomically(path, std::string(bytes.begin(), bytes.end()), "cannot write hair file");
}

} // namespace hairshade
