// off.cpp — Geomview OFF: `[ST][C][N]OFF`, a counts line, vertex lines, face lines.
//
// A vertex line is x y z, then nx ny nz for NOFF, then colors and texture coordinates, which
// are not needed (so COFF's three or four color numbers never matter). A face line is
// n i1 .. in, maybe followed by a color. `#` starts a comment anywhere on a line.
#include <vector>

#include "file_bytes.h"
#include "importers.h"
#include "text_scan.h"

namespace inkbake {
namespace {

using text::at_line;
using text::quoted;

constexpr uint64_t kMaxIndex = 0xFFFFFFFEull;  // kNoNormal (2^32 - 1) is taken

// Lines with the comments cut off and the blank ones left out.
class ContentLines {
public:
    explicit ContentLines(std::string_view text) : lines_(text.data(), text.data() + text.size()) {}

    bool next(std::string_view& line) {
        while (lines_.next(line)) {
            line = line.substr(0, line.find('#'));
            if (!text::WordReader(line).at_end()) return true;
        }
        return false;
    }
    size_t line_number() const { return lines_.line_number(); }
    size_t bytes_left(const std::string_view& text) const {
        return static_cast<size_t>(text.data() + text.size() - lines_.position());
    }

private:
    text::LineReader lines_;
};

struct Keyword {
    bool normals = false;
    std::string_view glued_count;  // "OFF8" (a known writer bug): the 8 belongs to the counts
};

// [ST][C][N][4][n]OFF. Returns false when `word` is not a keyword at all (the keyword is
// optional: a file may start with its counts); sets `error` for keywords that are not supported.
bool parse_keyword(std::string_view word, size_t line, Keyword& keyword, ImportError& error) {
    const size_t off = word.find("OFF");
    if (off == std::string_view::npos) return false;
    std::string_view prefix = word.substr(0, off);
    keyword.glued_count = word.substr(off + 3);
    if (!keyword.glued_count.empty() && !text::is_digit(keyword.glued_count[0])) return false;
    while (!prefix.empty()) {
        if (prefix.substr(0, 2) == "ST") {
            prefix.remove_prefix(2);
            continue;
        }
        const char letter = prefix[0];
        prefix.remove_prefix(1);
        if (letter == 'C') continue;
        if (letter == 'N') {
            keyword.normals = true;
        } else if (letter == '4' || letter == 'n') {
            error = invalid_input(at_line(line) + quoted(word) +
                                  ": only three-dimensional OFF is supported");
            return true;
        } else {
            return false;
        }
    }
    return true;
}

ImportError parse_count(std::string_view word, size_t line, const char* what, uint64_t& count) {
    int64_t value = 0;
    if (!text::parse_int64(word, value) || value < 0) {
        return invalid_input(at_line(line) + "bad " + what + " count " + quoted(word));
    }
    count = static_cast<uint64_t>(value);
    return {};
}

class OffParser {
public:
    OffParser(std::string_view text, PolygonSoup& out)
        : text_(text),
          lines_(text),
          out_(out),
          position_base_(out.positions.size()),
          normal_base_(out.normals.size()) {}

    ImportError parse() {
        if (ImportError error = header()) return error;
        if (ImportError error = vertices()) return error;
        if (ImportError error = faces()) return error;
        if (skipped_short_faces_ > 0) {
            out_.warnings.push_back("skipped " + std::to_string(skipped_short_faces_) +
                                    " faces with fewer than 3 corners");
        }
        return {};
    }

private:
    ImportError header() {
        std::string_view line;
        if (!lines_.next(line)) return invalid_input("empty OFF file");
        text::WordReader words(line);
        std::string_view word;
        words.next(word);
        Keyword keyword;
        ImportError error;
        const bool has_keyword = parse_keyword(word, lines_.line_number(), keyword, error);
        if (error) return error;
        std::vector<std::string_view> counts;
        if (has_keyword) {
            normals_ = keyword.normals;
            if (!keyword.glued_count.empty()) counts.push_back(keyword.glued_count);
        } else {
            counts.push_back(word);
        }
        while (words.next(word)) counts.push_back(word);
        if (!counts.empty() && counts[0] == "BINARY") {
            return invalid_input(at_line(lines_.line_number()) + "binary OFF is not supported");
        }
        if (counts.empty()) {
            if (!lines_.next(line)) return invalid_input("OFF file ends before its counts");
            text::WordReader count_words(line);
            while (count_words.next(word)) counts.push_back(word);
        }
        const size_t line_number = lines_.line_number();
        if (counts.size() < 2) {
            return invalid_input(at_line(line_number) + "needs vertex and face counts ('8 6 12')");
        }
        if (ImportError e = parse_count(counts[0], line_number, "vertex", vertex_count_)) return e;
        if (ImportError e = parse_count(counts[1], line_number, "face", face_count_)) return e;
        return check_counts(line_number);
    }

    // A vertex line is at least "0 0 0\n" and a face line "0\n": counts that the rest of the
    // file cannot back are refused before anything is reserved.
    ImportError check_counts(size_t line_number) {
        const uint64_t left = lines_.bytes_left(text_);
        const uint64_t vertex_bytes = normals_ ? 12 : 6;
        bool fits = vertex_count_ <= left && face_count_ <= left;
        const uint64_t need = fits ? vertex_count_ * vertex_bytes + face_count_ * 2 : 0;
        if (fits && (need == 0 || need - 1 <= left)) {
            if (vertex_count_ <= kMaxIndex) return {};
            return invalid_input(at_line(line_number) + "vertex count " +
                                 std::to_string(vertex_count_) + " is over 2^32 - 2");
        }
        return invalid_input(at_line(line_number) + "vertex count " +
                             std::to_string(vertex_count_) + " and face count " +
                             std::to_string(face_count_) + " need more bytes than the " +
                             std::to_string(left) + " left in the file (" +
                             std::to_string(text_.size()) + " bytes)");
    }

    ImportError vertices() {
        out_.positions.reserve(position_base_ + vertex_count_);
        if (normals_) out_.normals.reserve(normal_base_ + vertex_count_);
        const int wanted = normals_ ? 6 : 3;
        for (uint64_t v = 0; v < vertex_count_; ++v) {
            std::string_view line;
            if (!lines_.next(line)) {
                return invalid_input("file ends after " + std::to_string(v) + " of " +
                                     std::to_string(vertex_count_) + " vertices");
            }
            text::WordReader words(line);
            float values[6];
            for (int i = 0; i < wanted; ++i) {
                std::string_view word;
                if (!words.next(word)) {
                    return invalid_input(at_line(lines_.line_number()) + "vertex " +
                                         std::to_string(v) + " needs " + std::to_string(wanted) +
                                         " numbers, has " + std::to_string(i));
                }
                if (!text::parse_float(word, values[i])) {
                    return invalid_input(at_line(lines_.line_number()) + "bad number " +
                                         quoted(word) + " in vertex " + std::to_string(v));
                }
            }
            out_.positions.push_back({values[0], values[1], values[2]});
            if (normals_) out_.normals.push_back({values[3], values[4], values[5]});
        }
        return {};
    }

    ImportError faces() {
        out_.face_offsets.reserve(out_.face_offsets.size() + face_count_);
        for (uint64_t f = 0; f < face_count_; ++f) {
            std::string_view line;
            if (!lines_.next(line)) {
                return invalid_input("file ends after " + std::to_string(f) + " of " +
                                     std::to_string(face_count_) + " faces");
            }
            if (ImportError error = face(line, f)) return error;
        }
        return {};
    }

    ImportError face(std::string_view line, uint64_t f) {
        const std::string where = at_line(lines_.line_number()) + "face " + std::to_string(f);
        text::WordReader words(line);
        std::string_view word;
        int64_t corner_count = 0;
        words.next(word);  // a content line has a word
        if (!text::parse_int64(word, corner_count) || corner_count < 0) {
            return invalid_input(where + ": bad corner count " + quoted(word));
        }
        positions_.clear();
        normals_idx_.clear();
        for (int64_t i = 0; i < corner_count; ++i) {  // bounded by the words of this line
            int64_t index = 0;
            if (!words.next(word)) {
                return invalid_input(where + " has " + std::to_string(i) + " of " +
                                     std::to_string(corner_count) + " indices");
            }
            if (!text::parse_int64(word, index)) {
                return invalid_input(where + ": bad vertex index " + quoted(word));
            }
            if (index < 0 || static_cast<uint64_t>(index) >= vertex_count_) {
                return invalid_input(where + ": vertex index " + std::to_string(index) +
                                     " out of range (" + std::to_string(vertex_count_) +
                                     " vertices)");
            }
            const auto vertex = static_cast<size_t>(index);  // checked: 0 <= index < count
            positions_.push_back(static_cast<uint32_t>(position_base_ + vertex));
            if (normals_) normals_idx_.push_back(static_cast<uint32_t>(normal_base_ + vertex));
        }
        if (positions_.size() < 3) {
            ++skipped_short_faces_;
            return {};
        }
        if (out_.corner_position.size() + positions_.size() > kMaxIndex) {
            return invalid_input(where + ": more than 2^32 - 2 face corners");
        }
        out_.add_polygon(positions_.data(), normals_ ? normals_idx_.data() : nullptr,
                         positions_.size());
        return {};
    }

    std::string_view text_;
    ContentLines lines_;
    PolygonSoup& out_;
    const size_t position_base_;  // what `out` held before this file: OFF indices are local
    const size_t normal_base_;
    bool normals_ = false;
    uint64_t vertex_count_ = 0;
    uint64_t face_count_ = 0;
    std::vector<uint32_t> positions_;  // scratch for one face, reused
    std::vector<uint32_t> normals_idx_;
    uint64_t skipped_short_faces_ = 0;
};

ImportError parse_off(std::string_view bytes, PolygonSoup& out) {
    std::string converted;
    std::string_view text;
    if (ImportError error = decode_text(bytes, converted, text)) return error;
    return OffParser(text, out).parse();
}

}  // namespace

ImportError import_off(const std::string& path, PolygonSoup& out) {
    return import_file(path, out, parse_off);
}

}  // namespace inkbake
