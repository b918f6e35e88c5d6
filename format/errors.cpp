// errors.cpp — stable names for error codes, and tag spelling.
#include <cstdio>

#include "emesh.h"

namespace emesh {

const char* error_code_name(ErrorCode code) {
    switch (code) {
        case ErrorCode::ok: return "ok";
        case ErrorCode::io: return "io";
        case ErrorCode::truncated: return "truncated";
        case ErrorCode::bad_magic: return "bad_magic";
        case ErrorCode::unsupported_major: return "unsupported_major";
        case ErrorCode::bad_header: return "bad_header";
        case ErrorCode::table_out_of_range: return "table_out_of_range";
        case ErrorCode::section_out_of_range: return "section_out_of_range";
        case ErrorCode::section_misaligned: return "section_misaligned";
        case ErrorCode::section_overlap: return "section_overlap";
        case ErrorCode::bad_stride: return "bad_stride";
        case ErrorCode::size_mismatch: return "size_mismatch";
        case ErrorCode::missing_section: return "missing_section";
        case ErrorCode::duplicate_section: return "duplicate_section";
        case ErrorCode::index_out_of_range: return "index_out_of_range";
        case ErrorCode::hash_mismatch: return "hash_mismatch";
        case ErrorCode::non_finite: return "non_finite";
        case ErrorCode::bad_value: return "bad_value";
        case ErrorCode::too_large: return "too_large";
        case ErrorCode::reserved_not_zero: return "reserved_not_zero";
        case ErrorCode::padding_not_zero: return "padding_not_zero";
        case ErrorCode::wrong_minor: return "wrong_minor";
        case ErrorCode::file_size_unaligned: return "file_size_unaligned";
        case ErrorCode::bad_tag: return "bad_tag";
        case ErrorCode::bad_bounds: return "bad_bounds";
        case ErrorCode::bad_normal: return "bad_normal";
        case ErrorCode::unused_vertex: return "unused_vertex";
        case ErrorCode::degenerate_triangle: return "degenerate_triangle";
        case ErrorCode::degenerate_edge: return "degenerate_edge";
        case ErrorCode::edges_unsorted: return "edges_unsorted";
        case ErrorCode::duplicate_edge: return "duplicate_edge";
        case ErrorCode::missing_edge: return "missing_edge";
        case ErrorCode::unused_edge: return "unused_edge";
        case ErrorCode::edge_faces_mismatch: return "edge_faces_mismatch";
        case ErrorCode::edge_vertices_mismatch: return "edge_vertices_mismatch";
        case ErrorCode::bad_edge_flags: return "bad_edge_flags";
        case ErrorCode::evo_mismatch: return "evo_mismatch";
        case ErrorCode::bad_metadata: return "bad_metadata";
        case ErrorCode::metadata_type: return "metadata_type";
        case ErrorCode::field_not_unit: return "field_not_unit";
        case ErrorCode::field_not_tangent: return "field_not_tangent";
        case ErrorCode::curvature_unordered: return "curvature_unordered";
        case ErrorCode::seed_bad_barycentric: return "seed_bad_barycentric";
        case ErrorCode::seed_bad_phase: return "seed_bad_phase";
        case ErrorCode::seed_bad_id: return "seed_bad_id";
        case ErrorCode::render_position_mismatch: return "render_position_mismatch";
        case ErrorCode::render_map_unordered: return "render_map_unordered";
        case ErrorCode::render_map_uncovered: return "render_map_uncovered";
        case ErrorCode::render_redundant_split: return "render_redundant_split";
        case ErrorCode::render_triangle_mismatch: return "render_triangle_mismatch";
        case ErrorCode::smoothed_scales_mismatch: return "smoothed_scales_mismatch";
        case ErrorCode::bad_skin_weights: return "bad_skin_weights";
        case ErrorCode::bad_animation: return "bad_animation";
        case ErrorCode::bad_morph_targets: return "bad_morph_targets";
        case ErrorCode::rest_pose_mismatch: return "rest_pose_mismatch";
    }
    return "unknown";
}

std::string tag_name(uint32_t tag) {
    std::string name;
    for (int i = 0; i < 4; ++i) {
        char c = char((tag >> (8 * i)) & 0xFF);
        if (c < 0x20 || c > 0x7E) {
            char hex[16];
            snprintf(hex, sizeof hex, "0x%08X", tag);
            return hex;
        }
        name += c;
    }
    return name;
}

}  // namespace emesh
