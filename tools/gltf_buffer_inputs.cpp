// gltf_buffer_inputs.cpp — a glTF's buffer URIs, read before the import (see the header).
#include "gltf_buffer_inputs.h"

#include <sys/stat.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

#include "gltf_buffer_files.h"

namespace inkbake {
namespace {

int hex_digit(char c) {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

// Percent escapes and '+' as tinygltf 2.7 decodes a buffer URI before it opens the file.
std::string decode_uri(const std::string& uri) {
    std::string decoded;
    for (size_t i = 0; i < uri.size(); ++i) {
        if (uri[i] == '+') {
            decoded += ' ';
        } else if (uri[i] == '%' && i + 2 < uri.size()) {
            const int high = hex_digit(uri[i + 1]), low = hex_digit(uri[i + 2]);
            decoded += char(((high < 0 ? 0 : high) << 4) | (low < 0 ? 0 : low));
            i += 2;
        } else {
            decoded += uri[i];
        }
    }
    return decoded;
}

uint32_t little_endian_u32(const std::string& bytes, size_t at) {
    uint32_t value = 0;
    for (size_t i = 4; i-- > 0;) value = value << 8 | static_cast<unsigned char>(bytes[at + i]);
    return value;
}

// The JSON text of a glTF: a GLB's first chunk, or the whole file when it starts with '{'
// (after a BOM and blanks); "" for anything else.
std::string gltf_json(const std::string& path) {
    // Regular files only (a FIFO would block the open, /dev/zero never end); the size bounds
    // what a GLB's chunk length may ask for.
    struct stat info {};
    if (::stat(path.c_str(), &info) != 0 || !S_ISREG(info.st_mode)) return "";
    const uint64_t file_size = uint64_t(info.st_size);
    std::ifstream in(path, std::ios::binary);
    std::string head(20, '\0');
    in.read(head.data(), std::streamsize(head.size()));
    head.resize(size_t(in.gcount()));
    if (head.size() == 20 && head.compare(0, 4, "glTF") == 0 && head.compare(16, 4, "JSON") == 0) {
        const uint64_t length = std::min<uint64_t>(little_endian_u32(head, 12), file_size - 20);
        std::string json(size_t(length), '\0');
        in.read(json.data(), std::streamsize(json.size()));
        json.resize(size_t(in.gcount()));
        return json;
    }
    size_t start = head.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
    while (start < head.size() && std::strchr(" \t\r\n", head[start]) != nullptr) ++start;
    if (start >= head.size() || head[start] != '{') return "";
    in.clear();
    in.seekg(0);
    std::string json(size_t(file_size), '\0');
    in.read(json.data(), std::streamsize(json.size()));
    json.resize(size_t(in.gcount()));
    return json;
}

// The data: URIs tinygltf 2.7 decodes (IsDataURI); any other URI, "data:x" included, is a file.
bool is_data_uri(const char* text, size_t size) {
    static const char* const kPrefixes[] = {
        "data:application/octet-stream;base64,", "data:application/gltf-buffer;base64,",
        "data:image/jpeg;base64,", "data:image/png;base64,", "data:image/bmp;base64,",
        "data:image/gif;base64,", "data:text/plain;base64,"};
    for (const char* prefix : kPrefixes)
        if (size >= std::strlen(prefix) && std::memcmp(text, prefix, std::strlen(prefix)) == 0) return true;
    return false;
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// True when the JSON cannot name an external file: every "uri" key holds a data: URI and no key
// could be spelled with \u escapes. A large .gltf is large because of its data: URIs, so this
// spares it a second full parse (about a quarter of its import); one that names files has them
// outside and its JSON is small.
bool names_no_files(const std::string& json) {
    if (json.find("\\u") != std::string::npos) return false;
    for (size_t at = json.find("\"uri\""); at != std::string::npos; at = json.find("\"uri\"", at + 1)) {
        size_t i = at + 5;
        while (i < json.size() && is_blank(json[i])) ++i;
        if (i >= json.size() || json[i] != ':') continue;  // a string "uri", not the key
        ++i;
        while (i < json.size() && is_blank(json[i])) ++i;
        if (i >= json.size() || json[i] != '"' || !is_data_uri(json.data() + i + 1, json.size() - i - 1))
            return false;
    }
    return true;
}

}  // namespace

std::vector<std::string> gltf_buffer_inputs(const std::string& path) {
    const std::string json = gltf_json(path);
    if (names_no_files(json)) return {};
    // Only "buffers" and their "uri" are kept while parsing: meshes, accessors and extras are
    // dropped as they are read, so the pre-pass holds little beyond the URIs.
    const nlohmann::json::parser_callback_t keep = [](int depth, nlohmann::json::parse_event_t event,
                                                      nlohmann::json& parsed) {
        if (event != nlohmann::json::parse_event_t::key) return true;
        if (depth == 1) return parsed == "buffers";
        if (depth == 3) return parsed == "uri";
        return true;
    };
    const nlohmann::json gltf = nlohmann::json::parse(json, keep, false);
    std::vector<std::string> files;
    if (!gltf.is_object() || !gltf.contains("buffers") || !gltf["buffers"].is_array()) return files;
    const std::string folder = gltf::folder_of(path);  // as the importer resolves the URIs
    for (const nlohmann::json& buffer : gltf["buffers"]) {
        if (!buffer.is_object() || !buffer.contains("uri") || !buffer["uri"].is_string()) continue;
        const std::string uri = buffer["uri"].get<std::string>();
        if (is_data_uri(uri.data(), uri.size())) continue;
        files.push_back((folder == "/" ? "" : folder) + "/" + decode_uri(uri));
    }
    return files;
}

}  // namespace inkbake
