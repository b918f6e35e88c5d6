// obj.cpp — Wavefront OBJ: positions (`v`), normals (`vn`) and polygons (`f`).
//
// Everything else is read past: texture coordinates are not needed for baking, groups,
// smoothing groups and materials do not change the surface (so a missing .mtl is fine), and
// points and lines have no surface (one warning per kind says how many were dropped).
//
// A large file is parsed in chunks on all cores: it is cut at line starts, each chunk first
// counts its `v` and `vn` statements and lines (so the next chunk knows where its negative
// indices and line numbers start), then every chunk parses into its own soup, and the parts are
// joined in file order. The result, warnings and errors included, is the same as one pass.
#include <algorithm>
#include <cstring>
#include <vector>

#include "file_bytes.h"
#include "importers.h"
#include "parallel.h"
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

// The largest 1-based index a face used, and where: positive indices may point past what has
// been read so far (some writers put faces first), so they are checked at the end.
struct Reference {
    uint64_t index = 0;
    size_t line = 0;
};

// Where a chunk starts in its file: what the chunks before it hold.
struct ChunkStart {
    size_t positions = 0;  // `v` statements before the chunk
    size_t normals = 0;    // `vn` statements
    size_t lines = 0;      // lines, as LineReader counts them
};

// Joins continued lines the way the parser does; calls `each(line, line_number)` per logical
// line and stops at the first error it returns.
// `lines_read`, when given, receives the number of physical lines (continuations included).
template <class Each>
ImportError for_each_statement(std::string_view text, Each&& each, size_t* lines_read = nullptr) {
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
        if (ImportError error = each(line, line_number)) return error;
    }
    if (lines_read) *lines_read = lines.line_number();
    return {};
}

// What the chunks before the next one hold (phase one of a chunked parse).
ChunkStart count_chunk(std::string_view text) {
    ChunkStart counts;
    for_each_statement(
        text,
        [&](std::string_view line, size_t) -> ImportError {
            text::WordReader words(line);
            std::string_view keyword;
            if (words.next(keyword)) {
                counts.positions += keyword == "v";
                counts.normals += keyword == "vn";
            }
            return {};
        },
        &counts.lines);
    return counts;
}

// One chunk of a file, parsed into its own soup. Indices are resolved against the whole file
// (ChunkStart says what came before) and stored as they will be in the joined soup.
class ObjParser {
public:
    ObjParser(PolygonSoup& part, const ChunkStart& start, size_t position_base, size_t normal_base)
        : out_(part), start_(start), position_base_(position_base), normal_base_(normal_base) {}

    ImportError parse(std::string_view text) {
        reserve_for(text);
        return for_each_statement(text, [&](std::string_view line, size_t line_number) {
            return statement(line, start_.lines + line_number);
        });
    }

    // What the file-level checks after the join need from this chunk.
    struct Summary {
        Reference max_position_reference;
        Reference max_normal_reference;
        std::string broken_normal;
        size_t skipped_lines = 0, skipped_points = 0, skipped_short_faces = 0, unknown_count = 0;
        std::string first_unknown;
        size_t first_unknown_line = 0;
    };
    Summary summary() const {
        return {max_position_reference_, max_normal_reference_, broken_normal_, skipped_lines_, skipped_points_,
                skipped_short_faces_, unknown_count_, first_unknown_, first_unknown_line_};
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
        if (keyword == "v") return vertex(words, out_.positions, start_.positions, "v");
        if (keyword == "f" || keyword == "fo") return face(words);  // "fo": OBJ's old name
        if (keyword == "vn") return vertex(words, out_.normals, start_.normals, "vn");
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
    // `before`: how many of the kind the chunks before this one hold.
    ImportError vertex(text::WordReader& words, std::vector<Vec3f>& into, size_t before, const char* keyword) {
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
        if (before + into.size() >= kMaxIndex) {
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
                    resolve(v, start_.positions + out_.positions.size(), position_base_, "face index",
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
        const size_t count_so_far = start_.normals + out_.normals.size();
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

    PolygonSoup& out_;            // this chunk's part
    const ChunkStart start_;
    const size_t position_base_;  // what the joined soup held before this file: OBJ indices are local
    const size_t normal_base_;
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

// Cuts `text` into about `count` chunks, each ending just after a line break that does not end a
// continued line, so that every chunk starts a statement.
std::vector<std::string_view> split_at_statements(std::string_view text, size_t count) {
    std::vector<std::string_view> chunks;
    size_t begin = 0;
    // Chunk 0 is parsed while the others are still being counted (a pass at about a sixth of
    // a parse's cost), so it gets that much more text: weights 1 + 1/6 : 1 : 1 ...
    const double total = double(count) + 1.0 / 6.0;
    for (size_t i = 1; i < count && begin < text.size(); ++i) {
        size_t cut = std::max(begin, size_t(double(text.size()) * (double(i) + 1.0 / 6.0) / total));
        for (;;) {
            const size_t newline = text.find('\n', cut);
            if (newline == std::string_view::npos) {
                cut = text.size();
                break;
            }
            size_t line_start = text.rfind('\n', newline == 0 ? 0 : newline - 1);
            line_start = line_start == std::string_view::npos || newline == 0 ? 0 : line_start + 1;
            std::string_view line = text.substr(line_start, newline - line_start);
            if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
            cut = newline + 1;
            if (!continues(line)) break;
        }
        if (cut > begin && cut < text.size()) {
            chunks.push_back(text.substr(begin, cut - begin));
            begin = cut;
        }
    }
    chunks.push_back(text.substr(begin));
    return chunks;
}

std::string reference_problem(const Reference& reference, size_t count, const char* what, const char* elements) {
    if (reference.index <= count) return {};
    return at_line(reference.line) + what + " " + std::to_string(reference.index) + " out of range (" +
           std::to_string(count) + " " + elements + ")";
}

// Appends a chunk's part to the soup; its indices are already the joined soup's.
void join(PolygonSoup& out, PolygonSoup& part) {
    const size_t corner_offset = out.corner_position.size();
    out.positions.insert(out.positions.end(), part.positions.begin(), part.positions.end());
    out.normals.insert(out.normals.end(), part.normals.begin(), part.normals.end());
    out.corner_position.insert(out.corner_position.end(), part.corner_position.begin(), part.corner_position.end());
    // corner_normal is empty or one per corner (see PolygonSoup::add_polygon).
    if (!part.corner_normal.empty()) {
        out.corner_normal.resize(corner_offset, kNoNormal);
        out.corner_normal.insert(out.corner_normal.end(), part.corner_normal.begin(), part.corner_normal.end());
    } else if (!out.corner_normal.empty()) {
        out.corner_normal.resize(out.corner_position.size(), kNoNormal);
    }
    for (size_t f = 1; f < part.face_offsets.size(); ++f)
        out.face_offsets.push_back(uint32_t(corner_offset + part.face_offsets[f]));
    part = PolygonSoup();
}

// The checks that need the whole file, and its warnings, in the order one pass gives them.
ImportError finish(PolygonSoup& out, const std::vector<ObjParser::Summary>& chunks, size_t position_base,
                   size_t normal_base, size_t corner_base, bool corner_normal_was_empty) {
    ObjParser::Summary file;
    for (const ObjParser::Summary& chunk : chunks) {
        // Strictly greater: the first line that reached the largest index is the one named.
        if (chunk.max_position_reference.index > file.max_position_reference.index)
            file.max_position_reference = chunk.max_position_reference;
        if (chunk.max_normal_reference.index > file.max_normal_reference.index)
            file.max_normal_reference = chunk.max_normal_reference;
        if (file.broken_normal.empty()) file.broken_normal = chunk.broken_normal;
        file.skipped_lines += chunk.skipped_lines;
        file.skipped_points += chunk.skipped_points;
        file.skipped_short_faces += chunk.skipped_short_faces;
        if (file.unknown_count == 0 && chunk.unknown_count > 0) {
            file.first_unknown = chunk.first_unknown;
            file.first_unknown_line = chunk.first_unknown_line;
        }
        file.unknown_count += chunk.unknown_count;
    }
    if (out.corner_position.size() > kMaxIndex) return invalid_input("more than 2^32 - 2 face corners");
    std::string problem = reference_problem(file.max_position_reference, out.positions.size() - position_base,
                                            "face index", "vertices");
    if (!problem.empty()) return invalid_input(problem);
    if (file.broken_normal.empty())
        file.broken_normal = reference_problem(file.max_normal_reference, out.normals.size() - normal_base,
                                               "normal index", "normals");
    if (!file.broken_normal.empty()) {
        out.normals.resize(normal_base);
        if (corner_normal_was_empty) {
            out.corner_normal.clear();  // the corners before this file had none either
        } else {
            std::fill(out.corner_normal.begin() + static_cast<std::ptrdiff_t>(corner_base), out.corner_normal.end(),
                      kNoNormal);
        }
        out.warnings.push_back(file.broken_normal + ": ignored the file's normals");
    }
    if (file.skipped_lines > 0)
        out.warnings.push_back("skipped " + std::to_string(file.skipped_lines) + " line elements ('l')");
    if (file.skipped_points > 0)
        out.warnings.push_back("skipped " + std::to_string(file.skipped_points) + " point elements ('p')");
    if (file.skipped_short_faces > 0)
        out.warnings.push_back("skipped " + std::to_string(file.skipped_short_faces) +
                               " faces with fewer than 3 corners ('f')");
    if (file.unknown_count > 0)
        out.warnings.push_back("ignored " + std::to_string(file.unknown_count) +
                               " statements of unknown or unsupported kinds (first: " + quoted(file.first_unknown) +
                               " on line " + std::to_string(file.first_unknown_line) + ")");
    return {};
}

// Below this a file is parsed in one piece: threads would cost more than they save.
constexpr size_t kBytesPerChunk = size_t(4) << 20;

ImportError parse_obj(std::string_view bytes, PolygonSoup& out) {
    std::string converted;
    std::string_view text;
    if (ImportError error = decode_text(bytes, converted, text)) return error;
    return parse_obj_text(text, out, std::min<size_t>(bake_threads(), std::max<size_t>(1, text.size() / kBytesPerChunk)));
}

}  // namespace

ImportError parse_obj_text(std::string_view text, PolygonSoup& out, size_t chunk_count) {
    const size_t position_base = out.positions.size(), normal_base = out.normals.size();
    const size_t corner_base = out.corner_position.size();
    const bool corner_normal_was_empty = out.corner_normal.empty();

    const std::vector<std::string_view> chunks = split_at_statements(text, std::max<size_t>(chunk_count, 1));
    std::vector<PolygonSoup> parts(chunks.size());
    std::vector<ImportError> errors(chunks.size());
    std::vector<ObjParser::Summary> summaries(chunks.size());
    auto parse_chunk = [&](size_t i, const ChunkStart& start) {
        ObjParser parser(parts[i], start, position_base, normal_base);
        errors[i] = parser.parse(chunks[i]);
        summaries[i] = parser.summary();
    };
    // The first chunk starts at the file's start: it is parsed at once, while the other threads
    // count what the chunks before theirs hold (phase one) and then parse theirs (phase two).
    // split_at_statements gave it a little more text for the counting the others do first.
    run_concurrently([&] { parse_chunk(0, ChunkStart{}); },
                     [&] {
                         if (chunks.size() < 2) return;
                         std::vector<ChunkStart> counts(chunks.size());
                         parallel_chunks(chunks.size() - 1, 1, [&](size_t begin, size_t end) {
                             for (size_t i = begin; i < end; ++i) counts[i] = count_chunk(chunks[i]);
                         });
                         std::vector<ChunkStart> starts(chunks.size());
                         for (size_t i = 1; i < chunks.size(); ++i)
                             starts[i] = {starts[i - 1].positions + counts[i - 1].positions,
                                          starts[i - 1].normals + counts[i - 1].normals,
                                          starts[i - 1].lines + counts[i - 1].lines};
                         parallel_chunks(chunks.size() - 1, 1, [&](size_t begin, size_t end) {
                             for (size_t i = begin; i < end; ++i) parse_chunk(i + 1, starts[i + 1]);
                         });
                     });
    for (const ImportError& error : errors)
        if (error) return error;  // the first in the file, as one pass would stop at
    size_t joined = 0;
    if (out.positions.empty() && out.normals.empty() && out.corner_position.empty()) {
        parts[0].warnings = std::move(out.warnings);
        out = std::move(parts[0]);  // the first part becomes the soup: no copy
        joined = 1;
    }
    for (size_t i = joined; i < parts.size(); ++i) join(out, parts[i]);
    return finish(out, summaries, position_base, normal_base, corner_base, corner_normal_was_empty);
}

ImportError import_obj(const std::string& path, PolygonSoup& out) {
    return import_file(path, out, parse_obj);
}

}  // namespace inkbake
