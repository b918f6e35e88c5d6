// metadata.cpp — the JSON of the META section. Deterministic: no time stamps, so the same input
// and options always give the same bytes.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "bake.h"

namespace inkbake {
namespace {

std::string json_string(const std::string& s) {
    std::string out = "\"";
    for (unsigned char c : s) {
        switch (c) {
            case '"': out += "\\\""; break;
            case '\\': out += "\\\\"; break;
            case '\n': out += "\\n"; break;
            case '\r': out += "\\r"; break;
            case '\t': out += "\\t"; break;
            default:
                if (c < 0x20) {
                    char buf[8];
                    snprintf(buf, sizeof buf, "\\u%04x", c);
                    out += buf;
                } else {
                    out += char(c);  // UTF-8 passes through; invalid bytes are replaced below
                }
        }
    }
    return out + "\"";
}

// Invalid UTF-8 in a file name would make the META section invalid: replace it with '?'.
std::string sanitize_utf8(const std::string& s) {
    std::string out;
    for (size_t i = 0; i < s.size();) {
        const unsigned char c = s[i];
        size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
        bool ok = len && len <= s.size() - i && !(len == 2 && c < 0xC2) && c <= 0xF4;
        for (size_t k = 1; ok && k < len; ++k) ok = (static_cast<unsigned char>(s[i + k]) & 0xC0) == 0x80;
        if (ok && len == 3) {
            const unsigned char d = s[i + 1];
            ok = !(c == 0xE0 && d < 0xA0) && !(c == 0xED && d >= 0xA0);
        }
        if (ok && len == 4) {
            const unsigned char d = s[i + 1];
            ok = !(c == 0xF0 && d < 0x90) && !(c == 0xF4 && d >= 0x90);
        }
        if (!ok) {
            out += '?';
            ++i;
            continue;
        }
        out.append(s, i, len);
        i += len;
    }
    return out;
}

// The shortest decimal text that reads back as `v` ("0.2", not "0.200000003"). The keys older
// than crease_min_run keep their %.9g text, so their files keep their bytes.
std::string shortest_float(float v) {
    char buf[32];
    for (int digits = 1; digits <= 9; ++digits) {
        snprintf(buf, sizeof buf, "%.*g", digits, double(v));
        if (std::strtof(buf, nullptr) == v) break;
    }
    return buf;
}

std::string field(const char* name, uint64_t v) { return std::string("\"") + name + "\":" + std::to_string(v); }

}  // namespace

std::string bake_metadata(const std::string& source_name, const BakeOptions& o, const BakedMesh& m) {
    const BakeStats& s = m.stats;
    char buf[64];
    std::string j = "{";
    j += "\"generator\":" + json_string("inkbake " INKFIN_VERSION) + ",";
    j += "\"source\":" + json_string(sanitize_utf8(source_name)) + ",";
    snprintf(buf, sizeof buf, "%.9g", double(o.weld_epsilon));
    j += std::string("\"options\":{\"weld\":") + buf;
    j += std::string(",\"up\":\"") + (o.up == UpAxis::z ? "z" : "y") + "\"";
    snprintf(buf, sizeof buf, "%.9g", double(o.crease_angle_deg));
    j += std::string(",\"crease_angle\":") + buf;
    // Only a file of 1.2 or later (one with render vertices or SNRM) carries the run rule's CREASE
    // flags; a 1.0 or 1.1 file's are the plain angle rule, and its META stays as it was.
    const bool render = !m.render_vertices.empty();
    if (render || !m.smoothed_normals.empty()) {
        j += ",\"crease_min_run\":" + shortest_float(o.crease_min_run);
    }
    j += std::string(",\"fix_orientation\":") + (o.fix_orientation ? "true" : "false");
    if (o.subdivide_levels > 0) {
        const char* scheme = o.scheme == SubdivisionScheme::loop ? "loop" : o.scheme == SubdivisionScheme::bilinear ? "bilinear" : "catmark";
        j += ",\"subdivide\":" + std::to_string(o.subdivide_levels) + ",\"scheme\":\"" + scheme + "\"";
    }
    if (o.field) {
        snprintf(buf, sizeof buf, "%.9g", double(o.field_smoothing));
        j += ",\"field\":{\"symmetry\":" + std::to_string(o.field_symmetry) + ",\"smoothing\":" + buf + "}";
    }
    if (o.marks) j += ",\"marks\":" + std::to_string(o.marks);
    if (!m.smoothed_normals.empty()) {
        j += ",\"simplify_scales\":[";
        for (size_t i = 0; i < o.simplify_scales.size(); ++i)
            j += (i ? "," : "") + shortest_float(o.simplify_scales[i]);
        j += "]";
    }
    j += "},";
    j += "\"stats\":{" + field("input_positions", s.input_positions) + "," + field("input_polygons", s.input_polygons) +
         "," + field("vertices", m.vertices.size()) + "," + field("triangles", m.triangles.size()) + "," +
         field("edges", m.edges.size()) + "," + field("boundary_edges", s.boundary_edges) + "," +
         field("nonmanifold_edges", s.nonmanifold_edges) + "," + field("crease_edges", s.crease_edges) + "," +
         field("diagonal_edges", s.diagonal_edges) + "," + field("degenerate_dropped", s.degenerate_dropped) + "," +
         field("nonfinite_positions", s.nonfinite_positions) + "," +
         field("inconsistent_edges_found", s.inconsistent_edges_found) + "," +
         field("inconsistent_edges", s.inconsistent_edges) + "," + field("flipped_triangles", s.flipped_triangles) + "," + field("resplit_quads", s.resplit_quads) +
         "," + field("components", s.components) + "," + field("given_normals", s.given_normals_used) + "," +
         field("computed_normals", s.computed_normals);
    if (o.subdivide_levels > 0)
        j += "," + field("subdivision_input_faces", s.subdivision_input_faces) + "," +
             field("subdivision_output_faces", s.subdivision_output_faces) + "," + field("sharp_edges", s.sharp_edges) +
             "," + field("dropped_given_normals", s.dropped_given_normals);
    if (render)
        j += "," + field("render_vertices", m.render_vertices.size()) + "," + field("split_vertices", s.split_vertices) +
             "," + field("angle_crease_edges", s.angle_crease_edges) + "," + field("run_crease_edges", s.run_crease_edges) +
             "," + field("hard_normal_edges", s.hard_normal_edges);
    if (!m.field.empty()) j += "," + field("field_undirected_vertices", s.field_undirected_vertices);
    if (!m.seeds.empty()) {
        snprintf(buf, sizeof buf, "%.9g", s.seed_spacing);
        j += "," + field("seeds", m.seeds.size()) + ",\"seed_spacing\":" + buf;
    }
    const BakedAnimation& a = m.animation;
    if (!a.empty())
        j += "," + field("joints", a.joints.size()) + "," + field("morph_targets", a.targets.size()) + "," +
             field("clips", a.clips.size()) + "," + field("animation_differing_sources", s.animation_differing_sources);
    j += "}";
    if (!a.empty()) {  // the clips' names, in CLIP order (SPEC.md)
        j += ",\"clips\":[";
        for (size_t i = 0; i < a.clip_names.size(); ++i) j += (i ? "," : "") + json_string(sanitize_utf8(a.clip_names[i]));
        j += "]";
    }
    j += "}";
    return j;
}

}  // namespace inkbake
