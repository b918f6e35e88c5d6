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
