// gltf_container.cpp — telling .gltf from .glb, and walking the GLB chunks.
#include "gltf_container.h"

#include <cstdint>
#include <cstdio>

#include "file_bytes.h"

namespace inkbake {
namespace gltf {
namespace {

// From the glTF 2.0 specification, "Binary glTF Layout".
constexpr uint32_t kGlbMagic = 0x46546C67;   // "glTF"
constexpr uint32_t kChunkJson = 0x4E4F534A;  // "JSON"
constexpr uint32_t kChunkBin = 0x004E4942;   // "BIN\0"
constexpr size_t kHeaderSize = 12;
constexpr size_t kChunkHeaderSize = 8;

uint32_t read_u32_le(const char* p) {
    const auto* b = reinterpret_cast<const unsigned char*>(p);
    return uint32_t(b[0]) | uint32_t(b[1]) << 8 | uint32_t(b[2]) << 16 | uint32_t(b[3]) << 24;
}

void append_u32_le(std::string& out, uint32_t value) {
    for (int shift = 0; shift < 32; shift += 8) out += static_cast<char>((value >> shift) & 0xFF);
}

std::string chunk_name(uint32_t type) {
    if (type == kChunkJson) return "JSON";
    if (type == kChunkBin) return "BIN";
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%08X", static_cast<unsigned>(type));
    return hex;
}

ImportError split_glb(const std::string& bytes, Container& out,
                      std::vector<std::string>& warnings) {
    if (bytes.size() < kHeaderSize) {
        return invalid_input("GLB header truncated: " + std::to_string(bytes.size()) +
                             " of 12 bytes");
    }
    const uint32_t version = read_u32_le(bytes.data() + 4);
    const uint32_t length = read_u32_le(bytes.data() + 8);
    if (version != 2) {
        return invalid_input("GLB version " + std::to_string(version) +
                             " is not supported (glTF 2.0 only)");
    }
    if (length > bytes.size()) {
        return invalid_input("GLB truncated: its header says " + std::to_string(length) +
                             " bytes, the file has " + std::to_string(bytes.size()));
    }
    if (length < kHeaderSize) {
        return invalid_input("GLB header gives a length of " + std::to_string(length) +
                             " bytes, less than the header itself");
    }
    if (length < bytes.size()) {
        warnings.push_back(std::to_string(bytes.size() - length) +
                           " bytes after the end of the GLB ignored");
    }

    bool have_json = false;
    size_t offset = kHeaderSize;
    while (offset < length) {
        const size_t remaining = length - offset;
        if (remaining < kChunkHeaderSize) {
            return invalid_input("GLB chunk header at byte " + std::to_string(offset) +
                                 " truncated: " + std::to_string(remaining) + " of 8 bytes");
        }
        const uint32_t chunk_size = read_u32_le(bytes.data() + offset);
        const uint32_t chunk_type = read_u32_le(bytes.data() + offset + 4);
        const size_t data_offset = offset + kChunkHeaderSize;
        if (chunk_size > remaining - kChunkHeaderSize) {
            return invalid_input("GLB " + chunk_name(chunk_type) + " chunk at byte " +
                                 std::to_string(offset) + " says " + std::to_string(chunk_size) +
                                 " bytes, only " + std::to_string(remaining - kChunkHeaderSize) +
                                 " remain");
        }
        if (!have_json) {
            if (chunk_type != kChunkJson) {
                return invalid_input("GLB's first chunk is " + chunk_name(chunk_type) +
                                     ", not JSON");
            }
            out.json = bytes.data() + data_offset;
            out.json_size = chunk_size;
            have_json = true;
        } else if (chunk_type == kChunkBin && !out.has_bin_chunk) {
            out.has_bin_chunk = true;
            out.bin = reinterpret_cast<const unsigned char*>(bytes.data() + data_offset);
            out.bin_size = chunk_size;
        }
        // The specification asks readers to skip chunks of unknown types.
        offset = data_offset + chunk_size;
    }
    if (!have_json) return invalid_input("GLB has no JSON chunk");
    // The specification pads the JSON chunk with spaces; some writers pad with zero bytes,
    // which no JSON parser accepts.
    while (out.json_size > 0 && out.json[out.json_size - 1] == '\0') --out.json_size;
    return {};
}

}  // namespace

ImportError split_container(const std::string& bytes, Container& out,
                            std::vector<std::string>& warnings) {
    out = Container{};
    if (bytes.empty()) return invalid_input("the file is empty");
    if (bytes.size() >= 4 && read_u32_le(bytes.data()) == kGlbMagic) {
        out.binary = true;
        return split_glb(bytes, out, warnings);
    }
    out.json = bytes.data();
    out.json_size = bytes.size();
    return {};
}

ImportError build_glb(const std::string& json, const Container& container, std::string& glb) {
    auto padded = [](size_t n) { return (n + 3) / 4 * 4; };
    // An empty BIN chunk is left out: tinygltf refuses one, and the specification says a GLB
    // without binary data should omit the chunk.
    const bool with_bin = container.has_bin_chunk && container.bin_size > 0;
    const uint64_t total = kHeaderSize + kChunkHeaderSize + uint64_t(padded(json.size())) +
                           (with_bin ? kChunkHeaderSize + uint64_t(padded(container.bin_size)) : 0);
    if (total > UINT32_MAX) {
        return invalid_input("glTF data of " + std::to_string(total) +
                             " bytes is more than the 4 GiB a GLB can hold");
    }
    glb.clear();
    glb.reserve(static_cast<size_t>(total));
    append_u32_le(glb, kGlbMagic);
    append_u32_le(glb, 2);
    append_u32_le(glb, static_cast<uint32_t>(total));
    append_u32_le(glb, static_cast<uint32_t>(padded(json.size())));
    append_u32_le(glb, kChunkJson);
    glb += json;
    glb.append(padded(json.size()) - json.size(), ' ');  // JSON pads with spaces
    if (with_bin) {
        append_u32_le(glb, static_cast<uint32_t>(padded(container.bin_size)));
        append_u32_le(glb, kChunkBin);
        glb.append(reinterpret_cast<const char*>(container.bin), container.bin_size);
        glb.append(padded(container.bin_size) - container.bin_size, '\0');
    }
    return {};
}

}  // namespace gltf
}  // namespace inkbake
