#include "loaded_mesh.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "inkfin/failure.h"
#include "thread_count.h"

namespace inkfin {
namespace {

// Test seam: INKFIN_TEST_TRUNCATE_AFTER_CHECK=BYTES cuts the file to BYTES right after it was
// checked, before anything is uploaded: what a bake rewriting the file in place would do at the
// worst moment. The render tests use it to show that this is reported, not a SIGBUS crash.
void truncate_for_test(const LoadedMesh& mesh) {
    const char* bytes = std::getenv("INKFIN_TEST_TRUNCATE_AFTER_CHECK");
    if (!bytes || !*bytes) return;
    if (::truncate(mesh.path.c_str(), off_t(std::strtoll(bytes, nullptr, 10))) != 0)
        throw Failure(kExitIo, mesh.path, "test truncation failed");
}

// The importers' formats (inkbake's): a file named so is a model to bake, not a damaged .emesh.
bool is_model_source(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    for (char& c : extension) c = char(std::tolower(static_cast<unsigned char>(c)));
    for (const char* known : {".obj", ".ply", ".off", ".stl", ".gltf", ".glb"})
        if (extension == known) return true;
    return false;
}

}  // namespace

LoadedMesh& LoadedMesh::operator=(LoadedMesh&& other) noexcept {
    hashes.reset();  // joins, while this mesh's bytes are still mapped
    path = std::move(other.path);
    file = std::move(other.file);
    view = other.view;
    bbox_center = other.bbox_center;
    bbox_half = other.bbox_half;
    radius = other.radius;
    rig = std::move(other.rig);
    hashes = std::move(other.hashes);
    hash_wait_ms = other.hash_wait_ms;
    return *this;
}

void finish_hash_check(LoadedMesh& mesh) {
    if (!mesh.hashes) return;
    const auto start = std::chrono::steady_clock::now();
    const emesh::Error error = mesh.hashes->wait();
    mesh.hashes.reset();
    mesh.hash_wait_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    if (error)
        throw HashMismatch(mesh.path, std::string(emesh::error_code_name(error.code)) + ": " + error.message +
                                          " (the file is damaged or was edited)");
}

LoadedMesh load_mesh(const std::string& path, bool check_hashes) {
    LoadedMesh mesh;
    mesh.path = path;
    if (emesh::Error error = mesh.file.map(path, emesh::MappedFile::Prefault::all)) throw Failure(kExitIo, path, error.message);
    if (emesh::Error error = emesh::open(mesh.file.data(), mesh.file.size(), mesh.view)) {
        std::string message = std::string(emesh::error_code_name(error.code)) + ": " + error.message;
        // A model given where a baked file is wanted: say how to get one.
        if (error.code == emesh::ErrorCode::bad_magic && is_model_source(path))
            message += "; bake it first: inkbake " + path + " -o MODEL.emesh (or drop it on the window)";
        throw Failure(kExitInvalidFile, path, message);
    }

    // The camera is built from the header's bounds; open() leaves float checks to validate(),
    // so the few floats this program does compute with are checked here.
    const emesh::Header& header = *mesh.view.header;
    for (int i = 0; i < 3; ++i) {
        if (!std::isfinite(header.bbox_min[i]) || !std::isfinite(header.bbox_max[i]) ||
            header.bbox_min[i] > header.bbox_max[i])
            throw Failure(kExitInvalidFile, path,
                          "bad_value: header bbox axis " + std::to_string(i) + " is [" +
                              std::to_string(header.bbox_min[i]) + ", " +
                              std::to_string(header.bbox_max[i]) + "]");
    }
    if (!std::isfinite(header.radius) || header.radius < 0.0f)
        throw Failure(kExitInvalidFile, path,
                      "bad_value: header radius is " + std::to_string(header.radius));
    mesh.bbox_center = 0.5f * (glm::vec3(header.bbox_min[0], header.bbox_min[1], header.bbox_min[2]) +
                               glm::vec3(header.bbox_max[0], header.bbox_max[1], header.bbox_max[2]));
    mesh.bbox_half = 0.5f * (glm::vec3(header.bbox_max[0], header.bbox_max[1], header.bbox_max[2]) -
                             glm::vec3(header.bbox_min[0], header.bbox_min[1], header.bbox_min[2]));
    // A single point (or an empty mesh) still gets a camera.
    mesh.radius = header.radius > 0.0f ? header.radius : 1.0f;
    mesh.rig = anim::Rig::from(mesh.view);  // small; the per-vertex sections go to the GPU
    truncate_for_test(mesh);
    // Last, once nothing here can throw: the threads read the mapping until they are joined.
    // One thread per core (INKFIN_THREADS as for the bake): the upload runs beside them, so the
    // check costs a load only its longest section.
    if (check_hashes) mesh.hashes = std::make_unique<emesh::HashCheck>(mesh.view, emesh::thread_count(64));
    return mesh;
}

}  // namespace inkfin
