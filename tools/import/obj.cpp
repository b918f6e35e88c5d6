// obj.cpp — Wavefront OBJ: positions (`v`), normals (`vn`) and polygons (`f`).
//
// Everything else is read past: texture coordinates are not needed for baking, groups,
// smoothing groups and materials do not change the surface (so a missing .mtl is fine), and
// points and lines have no surface (one warning per kind says how many were dropped).
#include <algorithm>
#include <cstring>
#include <vector>

#include "file_bytes.h"
#include "importers.h"
#include "text_scan.h"

namespace inkbake {
namespace {

using text::at_line;
using text::quoted;

constexpr uint64_t kMaxIndex = 0xFFFFFFFEull;  // kNoNormal (2^32 - 1) is taken

// A trailing backslash joins a line with the next (after blanks, which some writers leave).
bool continues(std::string_view line) {
    size_t n = line.size();
    while (n > 0 && text::is_blank(line[n - 1])) --n;
    return n > 0 && line[n - 1] == '\\';
}

std::string_view without_continuation(std::string_view line) {
    size_t n = line.size();
    while (n > 0 && text::is_blank(line[n - 1])) --n;
    return line.substr(0, n - 1);
}

class ObjParser {
public:
    explicit ObjParser(PolygonSoup& out)
        : out_(out),
          position_base_(out.positions.size()),
          normal_base_(out.normals.size()),
          corner_base_(out.corner_position.size()),
          corner_normal_was_empty_(out.corner_normal.empty()) {}

    ImportError parse(std::string_view text) {
        reserve_for(text);
        text::LineReader lines(text.data(), text.data() + text.size());
        std::string joined;  // a logical line made of continued ones; rare, so kept apart
        std::string_view line;
        while (lines.next(line)) {
            const size_t line_number = lines.line_number();
            if (continues(line)) {
                joined.clear();
                std::string_view part = line;
                while (continues(part)) {
                    joined.append(without_continuation(part));
                    joined += ' ';
                    if (!lines.next(part)) part = {};
                }
                joined.append(part);
                line = joined;
            }
            if (ImportError error = statement(line, line_number)) return error;
        }
        return finish();
    }

private:
    // Growing the soup's arrays by doubling copies and page-faults them several times over;
    // one pass over the line starts (memchr is fast) sizes them once. Only a hint: lines
    // broken by a lone CR are not counted, and the counts are bounded by the file's size.
    void reserve_for(std::string_view text) {
        size_t vertices = 0, normals = 0, faces = 0;
        for (size_t start = 0; start + 2 < text.size();) {
            const char* line = text.data() + start;
            if (line[1] == ' ' || line[1] == '\t') {
                vertices += line[0] == 'v';
                faces += line[0] == 'f';
            } else if (line[0] == 'v' && line[1] == 'n') {
                ++normals;
            }
            const void* next = std::memchr(line, '\n', text.size() - start);
            if (next == nullptr) break;
            start = static_cast<size_t>(static_cast<const char*>(next) - text.data()) + 1;
        }
        out_.positions.reserve(out_.positions.size() + vertices);
        out_.normals.reserve(out_.normals.size() + normals);
        out_.face_offsets.reserve(out_.face_offsets.size() + faces);
        out_.corner_position.reserve(out_.corner_position.size() + 3 * faces);
    }

    ImportError statement(std::string_view line, size_t line_number) {
        text::WordReader words(line);
        std::string_view keyword;
        if (!words.next(keyword) || keyword[0] == '#') return {};
        line_number_ = line_number;
        if (keyword == "v") return vertex(words, out_.positions, "v");
        if (keyword == "f" || keyword == "fo") return face(words);  // "fo": OBJ's old name
        if (keyword == "vn") return vertex(words, out_.normals, "vn");
        if (keyword == "vt" || keyword == "vp" || keyword == "o" || keyword == "g" ||
            keyword == "s" || keyword == "usemtl" || keyword == "mtllib") {
            return {};
        }
        if (keyword == "l") {
            ++skipped_lines_;
        } else if (keyword == "p") {
            ++skipped_points_;
        } else if (unknown_count_++ == 0) {
            first_unknown_ = std::string(keyword.substr(0, 40));
            first_unknown_line_ = line_number;
        }
        return {};
    }

    // `v x y z [w | r g b ...]` and `vn x y z`: numbers after the third are not needed.
    ImportError vertex(text::WordReader& words, std::vector<Vec3f>& into, const char* keyword) {
        float xyz[3];
        for (float& value : xyz) {
            std::string_view word;
            if (!words.next(word)) {
                return invalid_input(at_line(line_number_) + "'" + keyword + "' needs 3 numbers");
            }
            if (!text::parse_float(word, value)) {
                return invalid_input(at_line(line_number_) + "bad number " + quoted(word) +
                                     " in '" + keyword + "'");
            }
        }
        if (into.size() >= kMaxIndex) {
            return invalid_input(at_line(line_number_) + "more than 2^32 - 2 '" + keyword + "'");
        }
        into.push_back({xyz[0], xyz[1], xyz[2]});
        return {};
    }

    // `f v v/vt v//vn v/vt/vn ...`; the texture index is read past unchecked (it is not used).
    ImportError face(text::WordReader& words) {
        corner_positions_.clear();
        corner_normals_.clear();
        bool any_normal = false;
        std::string_view corner;
        while (words.next(corner)) {
            if (corner[0] == '#') break;  // a trailing comment
            const size_t slash1 = corner.find('/');
            const std::string_view v = corner.substr(0, slash1);
            std::string_view vn;
            if (slash1 != std::string_view::npos) {
                const size_t slash2 = corner.find('/', slash1 + 1);
                if (slash2 != std::string_view::npos) {
                    vn = corner.substr(slash2 + 1);
                    if (vn.find('/') != std::string_view::npos) {
                        return invalid_input(at_line(line_number_) + "bad face corner " +
                                             quoted(corner));
                    }
                }
            }
            uint32_t index = 0;
            if (ImportError error =
                    resolve(v, out_.positions.size() - position_base_, position_base_, "face index",
                            "vertices", max_position_reference_, index)) {
                return error;
            }
            corner_positions_.push_back(index);
            uint32_t normal = kNoNormal;
            if (!vn.empty()) {
                if (ImportError error = resolve_normal(vn, normal)) return error;
                any_normal = true;
            }
            corner_normals_.push_back(normal);
        }
        if (corner_positions_.size() < 3) {
            ++skipped_short_faces_;
            return {};
        }
        if (out_.corner_position.size() + corner_positions_.size() > kMaxIndex) {
            return invalid_input(at_line(line_number_) + "more than 2^32 - 2 face corners");
        }
        out_.add_polygon(corner_positions_.data(), any_normal ? corner_normals_.data() : nullptr,
                         corner_positions_.size());
        return {};
    }

    // The largest 1-based index a face used, and where: positive indices may point past what
    // has been read so far (some writers put faces first), so they are checked at the end.
    struct Reference {
        uint64_t index = 0;
        size_t line = 0;
    };

    // OBJ indices are 1-based, or negative: -1 is the last element read so far.
    ImportError resolve(std::string_view word, size_t count_so_far, size_t base, const char* what,
                        const char* elements, Reference& max_reference, uint32_t& index) {
        int64_t value = 0;
        if (!text::parse_int64(word, value)) {
            return invalid_input(at_line(line_number_) + "bad " + what + " " + quoted(word));
        }
        uint64_t zero_based = 0;
        if (value > 0) {
            if (static_cast<uint64_t>(value) > kMaxIndex) {
                return invalid_input(at_line(line_number_) + what + " " + std::to_string(value) +
                                     " out of range");
            }
            zero_based = static_cast<uint64_t>(value) - 1;
            if (static_cast<uint64_t>(value) > max_reference.index) {
                max_reference = {static_cast<uint64_t>(value), line_number_};
            }
        } else if (value < 0) {
            if (static_cast<uint64_t>(-value) > count_so_far) {
                return invalid_input(at_line(line_number_) + what + " " + std::to_string(value) +
                                     " out of range (" + std::to_string(count_so_far) + " " +
                                     elements + " so far)");
            }
            zero_based = count_so_far - static_cast<uint64_t>(-value);
        } else {
            return invalid_input(at_line(line_number_) + what + " 0 (OBJ indices start at 1)");
        }
        if (base + zero_based > kMaxIndex) {
            return invalid_input(at_line(line_number_) + what + " " + std::to_string(value) +
                                 " out of range");
        }
        index = static_cast<uint32_t>(base + zero_based);
        return {};
    }

    // Given normals are optional (the pipeline computes them) and files whose `vn` lines were
    // stripped while their faces still name them are common, so a normal index that points
    // nowhere drops this file's normals with a warning; it does not refuse the surface.
    ImportError resolve_normal(std::string_view word, uint32_t& index) {
        int64_t value = 0;
        const size_t count_so_far = out_.normals.size() - normal_base_;
        if (text::parse_int64(word, value) && value < 0 &&
            static_cast<uint64_t>(-value) > count_so_far) {
            if (broken_normal_.empty()) {
                broken_normal_ = at_line(line_number_) + "normal index " + std::to_string(value) +
                                 " out of range (" + std::to_string(count_so_far) +
                                 " normals so far)";
            }
            index = kNoNormal;
            return {};
        }
        return resolve(word, count_so_far, normal_base_, "normal index", "normals",
                       max_normal_reference_, index);
    }

    std::string reference_problem(const Reference& reference, size_t count, const char* what,
                                  const char* elements) {
        if (reference.index <= count) return {};
        return at_line(reference.line) + what + " " + std::to_string(reference.index) +
               " out of range (" + std::to_string(count) + " " + elements + ")";
    }

    void drop_normals() {
        out_.normals.resize(normal_base_);
        if (corner_normal_was_empty_) {
            out_.corner_normal.clear();  // the corners before this file had none either
        } else {
            std::fill(out_.corner_normal.begin() + static_cast<std::ptrdiff_t>(corner_base_),
                      out_.corner_normal.end(), kNoNormal);
        }
        out_.warnings.push_back(broken_normal_ + ": ignored the file's normals");
    }

    ImportError finish() {
        std::string problem =
            reference_problem(max_position_reference_, out_.positions.size() - position_base_,
                              "face index", "vertices");
        if (!problem.empty()) return invalid_input(problem);
        if (broken_normal_.empty()) {
            broken_normal_ =
                reference_problem(max_normal_reference_, out_.normals.size() - normal_base_,
                                  "normal index", "normals");
        }
        if (!broken_normal_.empty()) drop_normals();
        if (skipped_lines_ > 0) {
            out_.warnings.push_back("skipped " + std::to_string(skipped_lines_) +
                                    " line elements ('l')");
        }
        if (skipped_points_ > 0) {
            out_.warnings.push_back("skipped " + std::to_string(skipped_points_) +
                                    " point elements ('p')");
        }
        if (skipped_short_faces_ > 0) {
            out_.warnings.push_back("skipped " + std::to_string(skipped_short_faces_) +
                                    " faces with fewer than 3 corners ('f')");
        }
        if (unknown_count_ > 0) {
            out_.warnings.push_back(
                "ignored " + std::to_string(unknown_count_) +
                " statements of unknown or unsupported kinds (first: " + quoted(first_unknown_) +
                " on line " + std::to_string(first_unknown_line_) + ")");
        }
        return {};
    }

    PolygonSoup& out_;
    const size_t position_base_;  // what `out` held before this file: OBJ indices are local
    const size_t normal_base_;
    const size_t corner_base_;
    const bool corner_normal_was_empty_;
    size_t line_number_ = 0;
    std::string broken_normal_;               // the first normal index that points nowhere, if any
    std::vector<uint32_t> corner_positions_;  // scratch for one face, reused
    std::vector<uint32_t> corner_normals_;
    Reference max_position_reference_;
    Reference max_normal_reference_;
    size_t skipped_lines_ = 0;
    size_t skipped_points_ = 0;
    size_t skipped_short_faces_ = 0;
    size_t unknown_count_ = 0;
    std::string first_unknown_;
    size_t first_unknown_line_ = 0;
};

ImportError parse_obj(std::string_view bytes, PolygonSoup& out) {
    std::string converted;
    std::string_view text;
    if (ImportError error = decode_text(bytes, converted, text)) return error;
    return ObjParser(out).parse(text);
}

}  // namespace

ImportError import_obj(const std::string& path, PolygonSoup& out) {
    return import_file(path, out, parse_obj);
}

}  // namespace inkbake
