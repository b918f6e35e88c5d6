// validate.cpp — validate(): everything open() checks, then the slow, thorough checks that the
// load path leaves out (hashes, overlap, padding, finite floats, cross-section consistency).
#include <algorithm>
#include <cmath>
#include <cstring>

#include "checks.h"

namespace emesh {
namespace {

using detail::Problems;

std::string num(uint64_t v) { return std::to_string(v); }
std::string flt(double v) {
    char buf[32];
    snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

void check_table_and_layout(const View& view, Problems& problems) {
    const Header& h = *view.header;
    const uint64_t table_bytes = uint64_t(h.section_count) * h.entry_size;
    const uint64_t table_hash = header_table_hash(view.base);
    if (table_hash != h.table_hash)
        problems.add(ErrorCode::hash_mismatch, "header and section table hash " + num(table_hash) +
                                                   ", header.table_hash says " + num(h.table_hash));
    // Minors this library knows (1.0, 1.1) have nothing in their flags or reserved fields; later
    // minors may use them.
    if (h.minor <= kMinorVersion) {
        bool reserved_zero = h.flags == 0 && h.reserved0 == 0 && h.reserved1 == 0;
        for (uint8_t b : h.reserved2) reserved_zero = reserved_zero && b == 0;
        if (!reserved_zero) problems.add(ErrorCode::bad_value, "header flags or reserved fields are not zero in a 1.0 file");
    }

    // Byte ranges that must not overlap: the header, the table, and every non-empty payload.
    struct Range {
        uint64_t begin, end;
        std::string what;
    };
    std::vector<Range> ranges = {{0, h.header_size, "header"},
                                 {h.table_offset, h.table_offset + table_bytes, "section table"}};
    const uint8_t* table = view.base + h.table_offset;
    for (uint32_t i = 0; i < h.section_count; ++i) {
        const SectionEntry& e = *reinterpret_cast<const SectionEntry*>(table + uint64_t(i) * h.entry_size);
        std::string name = "section " + num(i) + " (" + tag_name(e.tag) + ")";
        if (e.size) ranges.push_back({e.offset, e.offset + e.size, name});
        const uint64_t hash = xxh64(view.base + e.offset, size_t(e.size));
        if (hash != e.hash)
            problems.add(ErrorCode::hash_mismatch, name + ": payload hash " + num(hash) + ", table says " + num(e.hash));
    }
    std::sort(ranges.begin(), ranges.end(), [](const Range& a, const Range& b) { return a.begin < b.begin; });
    for (size_t i = 1; i < ranges.size(); ++i)
        if (ranges[i].begin < ranges[i - 1].end)
            problems.add(ErrorCode::section_overlap, ranges[i].what + " [" + num(ranges[i].begin) + ", " +
                                                         num(ranges[i].end) + ") overlaps " + ranges[i - 1].what +
                                                         " [" + num(ranges[i - 1].begin) + ", " +
                                                         num(ranges[i - 1].end) + ")");
    // Every byte that no range covers is padding and must be zero.
    uint64_t cursor = 0, nonzero = 0, first_nonzero = 0;
    auto scan_gap = [&](uint64_t begin, uint64_t end) {
        for (uint64_t b = begin; b < end; ++b)
            if (view.base[b] != 0 && nonzero++ == 0) first_nonzero = b;
    };
    for (const Range& r : ranges) {
        if (r.begin > cursor) scan_gap(cursor, r.begin);
        cursor = std::max(cursor, r.end);
    }
    scan_gap(cursor, view.base_size);
    if (nonzero)
        problems.add(ErrorCode::bad_value, num(nonzero) + " padding bytes are not zero (first at offset " +
                                               num(first_nonzero) + ")");
}

bool finite3(const float v[3]) { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); }

void check_vertices(const View& view, Problems& problems) {
    uint64_t bad_pos = 0, bad_normal = 0;
    size_t first_pos = 0, first_normal = 0;
    for (size_t i = 0; i < view.vertices.size; ++i) {
        const Vertex& v = view.vertices[i];
        if (!finite3(v.position) && bad_pos++ == 0) first_pos = i;
        const double len = std::sqrt(double(v.normal[0]) * v.normal[0] + double(v.normal[1]) * v.normal[1] +
                                     double(v.normal[2]) * v.normal[2]);
        if (!(std::fabs(len - 1.0) <= 1e-3) && bad_normal++ == 0) first_normal = i;
    }
    if (bad_pos)
        problems.add(ErrorCode::non_finite, num(bad_pos) + " vertex positions are NaN or infinite (first VERT[" +
                                                num(first_pos) + "])");
    if (bad_normal)
        problems.add(ErrorCode::bad_value, num(bad_normal) + " vertex normals are not unit length (first VERT[" +
                                               num(first_normal) + "])");
    if (bad_pos || view.vertices.empty()) return;
    float lo[3], hi[3], radius;
    compute_bounds(view.vertices, lo, hi, radius);
    const Header& h = *view.header;
    for (int a = 0; a < 3; ++a)
        if (lo[a] != h.bbox_min[a] || hi[a] != h.bbox_max[a]) {
            problems.add(ErrorCode::bad_value, "header bounds [" + flt(h.bbox_min[a]) + ", " + flt(h.bbox_max[a]) +
                                                   "] on axis " + num(a) + ", vertices span [" + flt(lo[a]) +
                                                   ", " + flt(hi[a]) + "]");
            break;
        }
    if (!(std::fabs(h.radius - radius) <= 1e-5f * std::max(1.0f, radius)))
        problems.add(ErrorCode::bad_value, "header radius " + flt(h.radius) + ", vertices give " + flt(radius));
}

void check_edges(const View& view, Problems& problems) {
    constexpr int kMaxReported = 8;
    int reported = 0;
    auto report = [&](ErrorCode code, std::string message) {
        if (reported++ < kMaxReported) problems.add(code, std::move(message));
    };
    for (size_t i = 0; i < view.edges.size; ++i) {
        const Edge& e = view.edges[i];
        const std::string name = "EDGE[" + num(i) + "]";
        if (e.flags & ~uint32_t(kEdgeKnownFlags)) report(ErrorCode::bad_value, name + ": unknown flags " + num(e.flags));
        if (e.v0 == e.v1) report(ErrorCode::bad_value, name + ": v0 == v1 = " + num(e.v0));
        const bool boundary = e.flags & kEdgeBoundary, nonmanifold = e.flags & kEdgeNonManifold;
        if (boundary != (e.face_count == 1) || nonmanifold != (e.face_count > 2))
            report(ErrorCode::bad_value, name + ": flags " + num(e.flags) + " disagree with face_count " +
                                             num(e.face_count));
        if (boundary != (e.f1 == kNoIndex))
            report(ErrorCode::bad_value, name + ": boundary flag disagrees with f1 = " + num(e.f1));
        // The EVO must be the edge's vertices as stored, so a runtime may use either.
        if (i >= view.evos.size) continue;
        const Evo& evo = view.evos[i];
        const Vertex* vs = view.vertices.data;
        const uint32_t v3 = (e.flags & kEdgeAlwaysDraw) ? e.v2 : e.v3;
        const bool same = std::memcmp(evo.v0, vs[e.v0].position, 12) == 0 &&
                          std::memcmp(evo.v1, vs[e.v1].position, 12) == 0 &&
                          std::memcmp(evo.v2, vs[e.v2].position, 12) == 0 &&
                          std::memcmp(evo.v3, vs[v3].position, 12) == 0 &&
                          std::memcmp(evo.n0, vs[e.v0].normal, 12) == 0 &&
                          std::memcmp(evo.n1, vs[e.v1].normal, 12) == 0;
        if (!same) report(ErrorCode::bad_value, "EVOS[" + num(i) + "] differs from the vertices of " + name);
    }
    if (reported > kMaxReported) problems.add(ErrorCode::bad_value, num(reported) + " edge problems in all");
}

void check_metadata(const View& view, Problems& problems) {
    if (view.metadata.empty()) return;
    // UTF-8 well-formedness (no overlongs, no surrogates) and a JSON object's first byte.
    const auto* s = reinterpret_cast<const uint8_t*>(view.metadata.data);
    const size_t n = view.metadata.size;
    for (size_t i = 0; i < n;) {
        uint8_t c = s[i];
        size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        bool ok = len != 0 && len <= n - i && !(len == 2 && c < 0xC2) && !(c > 0xF4);
        for (size_t k = 1; ok && k < len; ++k) ok = (s[i + k] & 0xC0) == 0x80;
        if (ok && len == 3) ok = !(c == 0xE0 && s[i + 1] < 0xA0) && !(c == 0xED && s[i + 1] >= 0xA0);
        if (ok && len == 4) ok = !(c == 0xF0 && s[i + 1] < 0x90) && !(c == 0xF4 && s[i + 1] >= 0x90);
        if (!ok) {
            problems.add(ErrorCode::bad_value, "META is not valid UTF-8 at byte " + num(i));
            return;
        }
        i += len;
    }
    size_t first = 0;
    while (first < n && (s[first] == ' ' || s[first] == '\n' || s[first] == '\r' || s[first] == '\t')) ++first;
    if (first == n || s[first] != '{') problems.add(ErrorCode::bad_value, "META does not hold a JSON object");
}

void check_evos_finite(const View& view, Problems& problems) {
    uint64_t bad = 0;
    for (const Evo& e : view.evos) {
        const float* f = reinterpret_cast<const float*>(&e);  // 18 packed floats
        for (int k = 0; k < 18; ++k)
            if (!std::isfinite(f[k])) {
                ++bad;
                break;
            }
    }
    if (bad) problems.add(ErrorCode::non_finite, num(bad) + " EVOs hold NaN or infinity");
}

double length3(const float v[3]) {
    return std::sqrt(double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2]);
}
double dot3(const float a[3], const float b[3]) {
    return double(a[0]) * b[0] + double(a[1]) * b[1] + double(a[2]) * b[2];
}

// FELD: finite, unit (±1e-3) and tangent (|d · n| <= 1e-3 against the stored vertex normal)
// directions, finite curvatures with k1 >= k2. Counted per kind, the first offender named.
void check_field(const View& view, Problems& problems) {
    constexpr double kTolerance = 1e-3;
    struct Count {
        uint64_t n = 0;
        size_t first = 0;
        void add(size_t i) {
            if (n++ == 0) first = i;
        }
    } non_finite, not_unit, not_tangent, unordered;
    for (size_t i = 0; i < view.field.size && i < view.vertices.size; ++i) {
        const FieldSample& f = view.field[i];
        if (!finite3(f.direction) || !finite3(f.principal) || !std::isfinite(f.k1) || !std::isfinite(f.k2)) {
            non_finite.add(i);
            continue;
        }
        const float* normal = view.vertices[i].normal;
        if (!(std::fabs(length3(f.direction) - 1) <= kTolerance) || !(std::fabs(length3(f.principal) - 1) <= kTolerance))
            not_unit.add(i);
        if (!(std::fabs(dot3(f.direction, normal)) <= kTolerance) || !(std::fabs(dot3(f.principal, normal)) <= kTolerance))
            not_tangent.add(i);
        if (!(f.k1 >= f.k2)) unordered.add(i);
    }
    auto report = [&](const Count& c, ErrorCode code, const char* what) {
        if (c.n) problems.add(code, num(c.n) + " field samples " + what + " (first FELD[" + num(c.first) + "])");
    };
    report(non_finite, ErrorCode::non_finite, "hold NaN or infinity");
    report(not_unit, ErrorCode::bad_value, "have a direction that is not unit length");
    report(not_tangent, ErrorCode::bad_value, "have a direction not tangent to the vertex normal");
    report(unordered, ErrorCode::bad_value, "have k1 < k2");
}

// SEED: barycentrics finite, >= 0 and summing to 1 (±1e-5); phases in [0, 1); ids a permutation
// of 0..count-1, so every mark has its own look.
void check_seeds(const View& view, Problems& problems) {
    uint64_t bad_bary = 0, bad_phase = 0, bad_id = 0;
    size_t first_bary = 0, first_phase = 0, first_id = 0;
    std::vector<uint8_t> seen(view.seeds.size, 0);
    for (size_t i = 0; i < view.seeds.size; ++i) {
        const Seed& s = view.seeds[i];
        const float* b = s.barycentric;
        const bool bary_ok = finite3(b) && b[0] >= 0 && b[1] >= 0 && b[2] >= 0 &&
                             std::fabs(double(b[0]) + b[1] + b[2] - 1.0) <= 1e-5;
        if (!bary_ok && bad_bary++ == 0) first_bary = i;
        if (!(s.phase >= 0.0f && s.phase < 1.0f) && bad_phase++ == 0) first_phase = i;
        const bool id_ok = s.id < view.seeds.size && !seen[s.id];
        if (id_ok) seen[s.id] = 1;
        if (!id_ok && bad_id++ == 0) first_id = i;
    }
    if (bad_bary)
        problems.add(ErrorCode::bad_value, num(bad_bary) + " seeds have barycentric coordinates that are not finite, "
                                           "non-negative and summing to 1 (first SEED[" + num(first_bary) + "])");
    if (bad_phase)
        problems.add(ErrorCode::bad_value, num(bad_phase) + " seeds have a phase outside [0, 1) (first SEED[" +
                                               num(first_phase) + "])");
    if (bad_id)
        problems.add(ErrorCode::bad_value, num(bad_id) + " seeds have an id that repeats or is not below the seed count " +
                                               num(view.seeds.size) + " (first SEED[" + num(first_id) + "])");
}

}  // namespace

std::vector<Error> validate(const void* data, size_t size) {
    Problems problems(/*first_only=*/false);
    View view;
    detail::check_structure(static_cast<const uint8_t*>(data), size, problems, view);
    if (!problems.empty()) return std::move(problems.list());  // nothing below is safe to read
    detail::check_indices(view, problems);
    check_table_and_layout(view, problems);
    if (!problems.empty()) return std::move(problems.list());  // indices or layout broken
    check_vertices(view, problems);
    check_edges(view, problems);
    check_evos_finite(view, problems);
    check_metadata(view, problems);
    check_field(view, problems);
    check_seeds(view, problems);
    return std::move(problems.list());
}

}  // namespace emesh
