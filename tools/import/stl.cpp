// stl.cpp — STL, ASCII and binary: every facet is a triangle of three new positions.
//
// STL has no shared vertices (the bake pipeline welds) and its facet normals are not vertex
// normals (they are often zero or stale), so no normals are filled.
//
// Which of the two encodings a file uses cannot be read from its start: many binary files
// begin their 80-byte header with "solid". So: a file whose size is exactly 84 + 50 * count
// is binary; else one that is text and starts with "solid" is ASCII; else it is binary.
#include <cstring>
#include <vector>

#include "file_bytes.h"
#include "importers.h"
#include "text_scan.h"

namespace inkbake {
namespace {

using text::at_line;
using text::quoted;

constexpr uint64_t kMaxTriangles = 0xFFFFFFFEull / 3;  // corners must fit uint32
constexpr size_t kBinaryHeader = 84;                   // 80 free bytes and a uint32 count
constexpr size_t kBinaryTriangle = 50;  // normal, three corners (float32 x 12), uint16 spare

uint32_t load_u32_le(const unsigned char* p) {
    return uint32_t{p[0]} | uint32_t{p[1]} << 8 | uint32_t{p[2]} << 16 | uint32_t{p[3]} << 24;
}

float load_f32_le(const unsigned char* p) {
    const uint32_t bits = load_u32_le(p);
    float value;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

// Text has no control bytes other than tabs and line breaks; binary floats almost always do.
bool looks_like_text(std::string_view bytes) {
    for (char c : bytes) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r' && byte != '\f' &&
            byte != '\v') {
            return false;
        }
    }
    return true;
}

bool starts_with_solid(std::string_view bytes) {
    size_t i = 0;
    while (i < bytes.size() && (text::is_blank(bytes[i]) || text::is_line_break(bytes[i]))) ++i;
    return text::equals_ignore_case(bytes.substr(i, 5), "solid");
}

void add_triangles(PolygonSoup& out, size_t first_position, uint64_t count) {
    uint32_t corners[3];
    for (uint64_t t = 0; t < count; ++t) {
        for (uint32_t c = 0; c < 3; ++c) {
            corners[c] = static_cast<uint32_t>(first_position + 3 * t + c);
        }
        out.add_polygon(corners, nullptr, 3);
    }
}

ImportError parse_binary(std::string_view bytes, PolygonSoup& out) {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const uint64_t count = load_u32_le(data + 80);
    const uint64_t needed = kBinaryHeader + kBinaryTriangle * count;
    if (bytes.size() < needed) {
        return invalid_input("binary STL with " + std::to_string(count) + " triangles needs " +
                             std::to_string(needed) + " bytes, file has " +
                             std::to_string(bytes.size()));
    }
    if (out.positions.size() + 3 * count > 3 * kMaxTriangles ||
        out.corner_position.size() + 3 * count > 3 * kMaxTriangles) {
        return invalid_input("binary STL with " + std::to_string(count) +
                             " triangles: more than 2^32 - 2 corners");
    }
    if (bytes.size() > needed) {
        out.warnings.push_back("ignored " + std::to_string(bytes.size() - needed) +
                               " bytes after the last of " + std::to_string(count) + " triangles");
    }
    const size_t first = out.positions.size();
    out.positions.reserve(first + 3 * count);  // backed by the bytes checked above
    for (uint64_t t = 0; t < count; ++t) {
        const unsigned char* corner = data + kBinaryHeader + kBinaryTriangle * t + 12;
        for (int c = 0; c < 3; ++c, corner += 12) {
            out.positions.push_back(
                {load_f32_le(corner), load_f32_le(corner + 4), load_f32_le(corner + 8)});
        }
    }
    out.face_offsets.reserve(out.face_offsets.size() + count);
    out.corner_position.reserve(out.corner_position.size() + 3 * count);
    add_triangles(out, first, count);
    return {};
}

// solid [name] { facet normal n n n  outer loop  vertex x y z (x3)  endloop  endfacet }
// endsolid [name]; more than one solid per file is read too. Keywords in any case (some CAD
// exporters write them in capitals).
class AsciiStlParser {
public:
    AsciiStlParser(std::string_view text, PolygonSoup& out)
        : words_(text.data(), text.data() + text.size()), out_(out) {}

    ImportError parse() {
        std::string_view word;
        bool ended = true;  // outside a solid
        while (words_.next(word)) {
            if (is(word, "solid")) {
                words_.skip_rest_of_line();  // the name may be anything, spaces included
                ended = false;
            } else if (is(word, "endsolid")) {
                words_.skip_rest_of_line();
                ended = true;
            } else if (is(word, "facet")) {
                if (ImportError error = facet()) return error;
            } else {
                return invalid_input(at_line(words_.line()) +
                                     "expected 'facet' or 'endsolid', got " + quoted(word));
            }
        }
        if (!ended) out_.warnings.push_back("the file ends without 'endsolid'");
        if (skipped_short_ > 0) {
            out_.warnings.push_back("skipped " + std::to_string(skipped_short_) +
                                    " facets with fewer than 3 vertices");
        }
        return {};
    }

private:
    static bool is(std::string_view word, const char* keyword) {
        return text::equals_ignore_case(word, keyword);
    }

    ImportError expect(const char* keyword) {
        std::string_view word;
        if (!words_.next(word)) {
            return invalid_input(at_line(words_.line()) + "file ends where '" + keyword +
                                 "' was expected");
        }
        if (!is(word, keyword)) {
            return invalid_input(at_line(words_.line()) + "expected '" + keyword + "', got " +
                                 quoted(word));
        }
        return {};
    }

    ImportError numbers(float* values, int n, const char* what) {
        for (int i = 0; i < n; ++i) {
            std::string_view word;
            if (!words_.next(word)) {
                return invalid_input(at_line(words_.line()) + "file ends inside '" + what + "'");
            }
            if (!text::parse_float(word, values[i])) {
                return invalid_input(at_line(words_.line()) + "bad number " + quoted(word) +
                                     " in '" + what + "'");
            }
        }
        return {};
    }

    // After "facet": the normal (read, unused), then a loop of vertices. A loop of more than
    // three vertices is kept as one polygon rather than refused; the pipeline triangulates.
    ImportError facet() {
        float normal[3];
        if (ImportError error = expect("normal")) return error;
        if (ImportError error = numbers(normal, 3, "facet normal")) return error;
        if (ImportError error = expect("outer")) return error;
        if (ImportError error = expect("loop")) return error;
        corners_.clear();
        std::string_view word;
        for (;;) {
            if (!words_.next(word)) {
                return invalid_input(at_line(words_.line()) + "file ends inside a facet");
            }
            if (is(word, "endloop")) break;
            if (!is(word, "vertex")) {
                return invalid_input(at_line(words_.line()) +
                                     "expected 'vertex' or 'endloop', got " + quoted(word));
            }
            float xyz[3];
            if (ImportError error = numbers(xyz, 3, "vertex")) return error;
            if (out_.positions.size() >= 3 * kMaxTriangles) {
                return invalid_input(at_line(words_.line()) + "more than 2^32 - 2 vertices");
            }
            corners_.push_back(static_cast<uint32_t>(out_.positions.size()));
            out_.positions.push_back({xyz[0], xyz[1], xyz[2]});
        }
        if (ImportError error = expect("endfacet")) return error;
        if (corners_.size() < 3) {
            ++skipped_short_;
            return {};
        }
        if (out_.corner_position.size() + corners_.size() > 3 * kMaxTriangles) {
            return invalid_input(at_line(words_.line()) + "more than 2^32 - 2 corners");
        }
        out_.add_polygon(corners_.data(), nullptr, corners_.size());
        return {};
    }

    text::StreamReader words_;
    PolygonSoup& out_;
    std::vector<uint32_t> corners_;  // scratch for one facet, reused
    uint64_t skipped_short_ = 0;
};

ImportError parse_stl(std::string_view bytes, PolygonSoup& out) {
    if (bytes.size() >= kBinaryHeader) {
        const uint64_t count =
            load_u32_le(reinterpret_cast<const unsigned char*>(bytes.data() + 80));
        if (bytes.size() == kBinaryHeader + kBinaryTriangle * count)
            return parse_binary(bytes, out);
    }
    if (starts_with_solid(bytes) && looks_like_text(bytes)) {
        return AsciiStlParser(bytes, out).parse();
    }
    if (bytes.size() >= kBinaryHeader) return parse_binary(bytes, out);
    return invalid_input("not an STL file: " + std::to_string(bytes.size()) +
                         " bytes, neither ASCII ('solid ...') nor a binary header (84 bytes)");
}

}  // namespace

ImportError import_stl(const std::string& path, PolygonSoup& out) {
    return import_file(path, out, parse_stl);
}

}  // namespace inkbake
