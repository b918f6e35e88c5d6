// import_any.cpp — picks an importer by extension, or by the first bytes when that fails.
#include <cstring>

#include "file_bytes.h"
#include "importers.h"
#include "text_scan.h"

namespace inkbake {
namespace {

using Importer = ImportError (*)(const std::string&, PolygonSoup&);

Importer importer_for_extension(const std::string& path) {
    const size_t slash = path.find_last_of('/');
    const size_t dot = path.find_last_of('.');
    if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) return nullptr;
    const std::string_view extension = std::string_view(path).substr(dot + 1);
    struct Entry {
        const char* extension;
        Importer importer;
    };
    static const Entry kEntries[] = {
        {"obj", import_obj}, {"ply", import_ply},   {"off", import_off},
        {"stl", import_stl}, {"gltf", import_gltf}, {"glb", import_gltf},
    };
    for (const Entry& entry : kEntries) {
        if (text::equals_ignore_case(extension, entry.extension)) return entry.importer;
    }
    return nullptr;
}

// The first word of the first line that is not blank or a '#' comment.
std::string_view first_word(std::string_view head) {
    text::LineReader lines(head.data(), head.data() + head.size());
    std::string_view line, word;
    while (lines.next(line)) {
        text::WordReader words(line);
        if (words.next(word) && word[0] != '#') return word;
    }
    return {};
}

bool is_obj_keyword(std::string_view word) {
    static const char* const kKeywords[] = {"v", "vn",     "vt",     "f", "o", "g",
                                            "s", "usemtl", "mtllib", "l", "p"};
    for (const char* keyword : kKeywords) {
        if (word == keyword) return true;
    }
    return false;
}

bool is_off_keyword(std::string_view word) {
    const size_t off = word.find("OFF");
    if (off == std::string_view::npos) return false;
    for (char c : word.substr(0, off)) {
        if (std::strchr("STCN", c) == nullptr) return false;
    }
    return true;
}

// Magic bytes first (they cannot be mistaken), then the text formats by their first word.
Importer importer_for_content(std::string_view head, uint64_t file_size) {
    if (head.substr(0, 4) == "glTF") return import_gltf;
    if (head.size() >= 84) {
        uint32_t count = 0;
        for (size_t i = 84; i-- > 80;) count = count << 8 | static_cast<unsigned char>(head[i]);
        if (file_size == 84 + 50 * uint64_t{count}) return import_stl;
    }
    if (head.substr(0, 3) == "ply" && head.size() > 3 && text::is_line_break(head[3])) {
        return import_ply;
    }
    if (head.substr(0, 3) == "\xEF\xBB\xBF") head.remove_prefix(3);
    if (head.substr(0, 2) == "\xFF\xFE" || head.substr(0, 2) == "\xFE\xFF") {
        return import_obj;  // of our formats, only OBJ files come in UTF-16
    }
    size_t start = 0;
    while (start < head.size() && std::strchr(" \t\r\n", head[start]) != nullptr) ++start;
    if (start < head.size() && head[start] == '{') return import_gltf;
    if (text::equals_ignore_case(head.substr(start, 5), "solid")) return import_stl;
    const std::string_view word = first_word(head);
    if (is_off_keyword(word)) return import_off;
    if (is_obj_keyword(word)) return import_obj;
    return nullptr;
}

}  // namespace

ImportError import_any(const std::string& path, PolygonSoup& out) {
    if (Importer importer = importer_for_extension(path)) return importer(path, out);
    std::string head;
    uint64_t file_size = 0;
    if (ImportError error = read_file_head(path, 4096, head, file_size)) return error;
    if (Importer importer = importer_for_content(head, file_size)) return importer(path, out);
    return invalid_input("unrecognised file format");
}

}  // namespace inkbake
