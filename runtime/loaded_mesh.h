// A baked file, mapped and checked: plain data, no GL. gpu_mesh.cpp is the one place that turns
// it into buffers; passes never see it.
#pragma once

#include <string>

#include <glm/vec3.hpp>

#include "emesh.h"

namespace inkfin {

struct LoadedMesh {
    std::string path;
    emesh::MappedFile file;  // owns the bytes the view points into
    emesh::View view;        // checked by emesh::open(): sizes, strides, every index in range
    glm::vec3 bbox_center{0.0f};
    float radius = 1.0f;     // largest distance of a vertex from bbox_center (never 0)
};

// Maps and checks the file. The mapping is needed only until upload_mesh() has copied it to the
// GPU; callers drop the LoadedMesh then, so that a file changed later cannot fault the viewer. Throws Failure: kExitIo when it cannot be read, kExitInvalidFile
// when emesh::open() refuses it or its header's bounds are not usable numbers.
LoadedMesh load_mesh(const std::string& path);

}  // namespace inkfin
