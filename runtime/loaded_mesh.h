// A baked file, mapped and checked: plain data, no GL. gpu_mesh.cpp is the one place that turns
// it into buffers; passes never see it.
#pragma once

#include <memory>
#include <string>

#include <glm/vec3.hpp>

#include "anim/pose.h"
#include "emesh.h"
#include "verify_hashes.h"

namespace inkfin {

struct LoadedMesh {
    std::string path;
    emesh::MappedFile file;  // owns the bytes the view points into
    emesh::View view;        // checked by emesh::open(): sizes, strides, every index in range
    glm::vec3 bbox_center{0.0f};
    glm::vec3 bbox_half{0.0f};  // half the bounding box's extent on each axis
    float radius = 1.0f;     // largest distance of a vertex from bbox_center (never 0)
    anim::Rig rig;           // the file's animation, copied out of the view (empty for a still file)
    // The section and table hashes, being checked on other threads since the file was mapped
    // (null with --ignore-hashes, or once finish_hash_check() has its answer). Declared after
    // `file` so that it is destroyed, and its threads joined, before the bytes are unmapped.
    std::unique_ptr<emesh::HashCheck> hashes;
    double hash_wait_ms = 0.0;  // how long finish_hash_check() waited for the threads (--profile)

    LoadedMesh() = default;
    LoadedMesh(LoadedMesh&&) = default;
    // Joins this mesh's hash threads before its mapping goes (member order alone would unmap
    // first: assignment runs in declaration order).
    LoadedMesh& operator=(LoadedMesh&& other) noexcept;
};

// Maps and checks the file, and starts checking its hashes on every core (unless
// `check_hashes` is false) so that the caller can make a context and upload meanwhile. The mapping
// is needed only until upload_mesh() has copied it to the GPU; callers drop the LoadedMesh then,
// so that a file changed later cannot fault the viewer. Throws Failure: kExitIo when it cannot be
// read, kExitInvalidFile when emesh::open() refuses it or its header's bounds are not usable
// numbers.
LoadedMesh load_mesh(const std::string& path, bool check_hashes = true);

// Waits for the hash check load_mesh() started (nothing to do without one). Throws Failure
// kExitInvalidFile naming the table or the section whose hash differs. upload_mesh() calls it
// after its last read of the mapping.
void finish_hash_check(LoadedMesh& mesh);

}  // namespace inkfin
