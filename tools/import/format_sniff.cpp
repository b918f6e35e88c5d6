// format_sniff.cpp — the signatures of format_sniff.h.
#include "format_sniff.h"

#include <cstdio>
#include <cstring>

#include "file_bytes.h"
#include "text_scan.h"

namespace inkbake {
namespace {

constexpr uint64_t kStlHeader = 84;    // 80 free bytes and a uint32 triangle count
constexpr uint64_t kStlTriangle = 50;  // normal, three corners, a uint16

// Control bytes other than tabs, line breaks, form feeds and the DOS end-of-file mark (0x1A,
// which old editors leave at the end of text files).
bool has_control_bytes(std::string_view bytes) {
    for (char c : bytes) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte < 0x20 && byte != '\t' && byte != '\n' && byte != '\r' && byte != '\f' &&
            byte != '\v' && byte != 0x1A) {
            return true;
        }
    }
    return false;
}

// The head as the text parsers would see it (UTF-8 without a BOM; UTF-16 converted, up to one
// unit dropped from its end where the cut at kSniffBytes split a character), or false where
// they would refuse it as binary (a NUL byte, broken UTF-16).
bool decode_head(std::string_view head, std::string& converted, std::string_view& text) {
    const bool utf16 = head.substr(0, 2) == "\xFF\xFE" || head.substr(0, 2) == "\xFE\xFF";
    if (utf16) {
        head = head.substr(0, head.size() / 2 * 2);
        for (int drop = 0; drop < 2 && head.size() >= 2; ++drop, head.remove_suffix(2)) {
            if (!decode_text(head, converted, text)) return true;
        }
        return false;
    }
    return !decode_text(head, converted, text);
}

// Text for a signature: decodable, and no control bytes either (binary data without a NUL).
bool head_as_text(std::string_view head, std::string& converted, std::string_view& text) {
    return decode_head(head, converted, text) && !has_control_bytes(text);
}

// The first word of the first line that is neither blank nor a '#' comment.
std::string_view first_word(std::string_view text) {
    text::LineReader lines(text.data(), text.data() + text.size());
    std::string_view line, word;
    while (lines.next(line)) {
        text::WordReader words(line);
        if (words.next(word) && word[0] != '#') return word;
    }
    return {};
}

bool is_obj_statement(std::string_view word) {
    static const char* const kStatements[] = {"v",  "vt",     "vn",     "vp",     "f",
                                              "l",  "p",      "o",      "g",      "s",
                                              "mg", "usemtl", "mtllib", "cstype", "deg"};
    for (const char* statement : kStatements) {
        if (word == statement) return true;
    }
    return false;
}

// [ST][C][N][4][n]OFF as the OFF importer reads it: the prefixes in any order, and a count
// glued to the keyword ("OFF8", a known writer's bug) still counts.
bool is_off_keyword(std::string_view word) {
    const size_t off = word.find("OFF");
    if (off == std::string_view::npos) return false;
    const std::string_view glued = word.substr(off + 3);
    if (!glued.empty() && !text::is_digit(glued[0])) return false;
    std::string_view prefix = word.substr(0, off);
    while (!prefix.empty()) {
        if (prefix.substr(0, 2) == "ST") {
            prefix.remove_prefix(2);
        } else if (prefix[0] != '\0' && std::strchr("CN4n", prefix[0]) != nullptr) {
            prefix.remove_prefix(1);
        } else {
            return false;
        }
    }
    return true;
}

bool contains_ignoring_case(std::string_view text, std::string_view word) {
    for (size_t i = 0; i + word.size() <= text.size(); ++i) {
        if (text::equals_ignore_case(text.substr(i, word.size()), word)) return true;
    }
    return false;
}

std::string_view skip_whitespace(std::string_view text) {
    size_t start = 0;
    while (start < text.size() && (text::is_blank(text[start]) || text::is_line_break(text[start])))
        ++start;
    return text.substr(start);
}

bool starts_with_ignoring_case(std::string_view text, std::string_view prefix) {
    return text::equals_ignore_case(text.substr(0, prefix.size()), prefix);
}

// Up to four bytes as they can be printed: printable ASCII as is, the rest as \xNN.
std::string printable(std::string_view bytes) {
    std::string out;
    for (char c : bytes.substr(0, 4)) {
        const auto byte = static_cast<unsigned char>(c);
        if (byte >= 0x20 && byte < 0x7F && c != '"' && c != '\\') {
            out += c;
        } else {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\x%02X", byte);
            out += hex;
        }
    }
    return out;
}

}  // namespace

InputFormat format_from_extension(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
        return InputFormat::unknown;
    }
    const std::string_view extension = std::string_view(path).substr(dot + 1);
    struct Entry {
        const char* extension;
        InputFormat format;
    };
    static const Entry kEntries[] = {
        {"obj", InputFormat::obj}, {"ply", InputFormat::ply},        {"off", InputFormat::off},
        {"stl", InputFormat::stl}, {"gltf", InputFormat::gltf_json}, {"glb", InputFormat::glb},
    };
    for (const Entry& entry : kEntries) {
        if (text::equals_ignore_case(extension, entry.extension)) return entry.format;
    }
    return InputFormat::unknown;
}

InputFormat format_from_content(std::string_view head, uint64_t file_size) {
    if (head.substr(0, 4) == "glTF") return InputFormat::glb;
    if (head.size() >= kStlHeader) {
        // Text cannot pass: its bytes 80..83 would make a count of at least 0x09090909, a file
        // of 7.5 GB, and its size would still have to match to the byte.
        uint64_t count = 0;
        for (size_t i = kStlHeader; i-- > 80;) count = count << 8 | static_cast<unsigned char>(head[i]);
        if (file_size == kStlHeader + kStlTriangle * count) return InputFormat::stl;
    }
    if (head.substr(0, 4) == "ply\n" || head.substr(0, 5) == "ply\r\n") return InputFormat::ply;

    std::string converted;
    std::string_view text;
    if (!head_as_text(head, converted, text)) return InputFormat::unknown;
    const std::string_view start = skip_whitespace(text);
    if (start.substr(0, 1) == "{") return InputFormat::gltf_json;
    const std::string_view word = first_word(text);
    if (text::equals_ignore_case(word, "solid") &&
        (contains_ignoring_case(start, "facet") || contains_ignoring_case(start, "endsolid"))) {
        return InputFormat::stl;
    }
    if (is_off_keyword(word)) return InputFormat::off;
    if (is_obj_statement(word)) return InputFormat::obj;
    return InputFormat::unknown;
}

bool content_could_be(InputFormat format, std::string_view head, std::string& why) {
    std::string converted;
    std::string_view text;
    // Without a signature a text format's own reader decides, unless it would refuse the bytes
    // outright; binary STL needs only what is not text.
    const bool decodable = decode_head(head, converted, text);
    const bool is_text = decodable && !has_control_bytes(text);
    switch (format) {
    case InputFormat::obj:
        why = "not an OBJ: binary data (an OBJ is text of v, f, ... lines)";
        return decodable;
    case InputFormat::off:
        why = "not an OFF: binary data (an OFF is text starting with OFF)";
        return decodable;
    case InputFormat::gltf_json:
        why = "not a glTF: binary data without the GLB magic \"glTF\" (a .gltf is JSON text)";
        return decodable;
    case InputFormat::ply:
        why = "not a PLY: it starts with \"" + printable(head) +
              "\" (a PLY starts with \"ply\" and a line break)";
        return starts_with_ignoring_case(skip_whitespace(head), "ply");
    case InputFormat::stl:
        why = "not an STL: text that does not start with \"solid\" (ASCII STL), and its size is "
              "not 84 + 50 x the triangle count at bytes 80..83 (binary STL)";
        return !is_text || starts_with_ignoring_case(skip_whitespace(text), "solid");
    case InputFormat::glb:
        why = "not a GLB: bad magic \"" + printable(head) + "\" (a GLB starts with \"glTF\")";
        return false;  // the magic was tested with the signatures
    case InputFormat::unknown: break;
    }
    why = unrecognised_format_message();
    return false;
}

std::string unrecognised_format_message() {
    return "unrecognised file format: looked for glTF (JSON text starting with '{', or a GLB "
           "starting with \"glTF\"), PLY (\"ply\"), OFF (\"OFF\"), STL (text starting with "
           "\"solid\", or 84 + 50 x N bytes) and OBJ (text of v, f, ... lines)";
}

}  // namespace inkbake
