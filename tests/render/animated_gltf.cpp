#include "animated_gltf.h"

#include <cstring>
#include <fstream>

#include <nlohmann/json.hpp>

namespace inkfin_test {

namespace {

// Appends `bytes` to the binary chunk (4-aligned) and returns its buffer view.
size_t add_view(std::vector<char>& blob, nlohmann::json& views, const void* bytes, size_t size) {
    while (blob.size() % 4) blob.push_back(0);
    views.push_back({{"buffer", 0}, {"byteOffset", blob.size()}, {"byteLength", size}});
    const char* p = static_cast<const char*>(bytes);
    blob.insert(blob.end(), p, p + size);
    return views.size() - 1;
}

}  // namespace

void write_animated_glb(const std::string& path, const TestMesh& mesh, const std::vector<NodeKey>& keys) {
    using nlohmann::json;
    std::vector<char> blob;
    json views = json::array(), accessors = json::array();
    auto accessor = [&](const void* data, size_t size, int component, size_t count, const char* type) {
        accessors.push_back({{"bufferView", add_view(blob, views, data, size)}, {"componentType", component},
                             {"count", count}, {"type", type}});
        return accessors.size() - 1;
    };
    std::vector<float> positions, normals, times, translations, rotations;
    float lo[3] = {1e30f, 1e30f, 1e30f}, hi[3] = {-1e30f, -1e30f, -1e30f};
    for (const emesh::Vertex& v : mesh.vertices)
        for (int k = 0; k < 3; ++k) {
            positions.push_back(v.position[k]);
            normals.push_back(v.normal[k]);
            lo[k] = std::min(lo[k], v.position[k]);
            hi[k] = std::max(hi[k], v.position[k]);
        }
    std::vector<uint32_t> indices;
    for (const emesh::Triangle& t : mesh.triangles) indices.insert(indices.end(), t.v, t.v + 3);
    for (const NodeKey& key : keys) {
        times.push_back(key.time);
        translations.insert(translations.end(), key.translation.begin(), key.translation.end());
        rotations.insert(rotations.end(), key.rotation.begin(), key.rotation.end());
    }
    const size_t position = accessor(positions.data(), positions.size() * 4, 5126, mesh.vertices.size(), "VEC3");
    accessors[position]["min"] = {lo[0], lo[1], lo[2]};
    accessors[position]["max"] = {hi[0], hi[1], hi[2]};
    const size_t normal = accessor(normals.data(), normals.size() * 4, 5126, mesh.vertices.size(), "VEC3");
    const size_t index = accessor(indices.data(), indices.size() * 4, 5125, indices.size(), "SCALAR");
    const size_t time = accessor(times.data(), times.size() * 4, 5126, times.size(), "SCALAR");
    accessors[time]["min"] = {times.front()};
    accessors[time]["max"] = {times.back()};
    const size_t translation = accessor(translations.data(), translations.size() * 4, 5126, keys.size(), "VEC3");
    const size_t rotation = accessor(rotations.data(), rotations.size() * 4, 5126, keys.size(), "VEC4");
    while (blob.size() % 4) blob.push_back(0);
    json gltf = {
        {"asset", {{"version", "2.0"}}},
        {"scene", 0},
        {"scenes", {{{"nodes", {0}}}}},
        {"nodes", {{{"mesh", 0}}}},
        {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", position}, {"NORMAL", normal}}}, {"indices", index}}}}}}},
        {"animations",
         {{{"name", "move"},
           {"samplers", {{{"input", time}, {"output", translation}, {"interpolation", "LINEAR"}},
                         {{"input", time}, {"output", rotation}, {"interpolation", "LINEAR"}}}},
           {"channels", {{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}},
                         {{"sampler", 1}, {"target", {{"node", 0}, {"path", "rotation"}}}}}}}}},
        {"buffers", {{{"byteLength", blob.size()}}}},
        {"bufferViews", views},
        {"accessors", accessors},
    };
    std::string text = gltf.dump();
    while (text.size() % 4) text.push_back(' ');
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    auto u32 = [&](uint32_t v) { out.write(reinterpret_cast<const char*>(&v), 4); };
    out.write("glTF", 4);
    u32(2);
    u32(uint32_t(12 + 8 + text.size() + 8 + blob.size()));
    u32(uint32_t(text.size()));
    out.write("JSON", 4);
    out.write(text.data(), std::streamsize(text.size()));
    u32(uint32_t(blob.size()));
    out.write("BIN\0", 4);
    out.write(blob.data(), std::streamsize(blob.size()));
}

}  // namespace inkfin_test
