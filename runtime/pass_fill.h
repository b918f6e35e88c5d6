// The `fill` pass: the mesh's triangles with Brown's thresholded shading. Also draws the same
// triangles into depth alone, for line passes drawn without the fill.
#pragma once

#include "camera.h"
#include "gl_objects.h"
#include "gpu_mesh.h"

namespace inkfin {

struct FillSettings {
    glm::vec3 light_world{0.0f, 0.0f, 1.0f};  // unit, toward the light
    float alpha = 0.35f;
    float ragged_amount = 0.0f;    // see surface_functions.glsl
    float ragged_frequency = 1.0f;
    // Pushes the surface back by this many pixels' worth of its own depth slope, so lines lying
    // on it (a fin reaches half a line width inside the silhouette) pass the depth test.
    float depth_offset_px = 2.5f;
    bool soft_edges = false;  // multisampled target: a pixel-wide blend at the shadow line
    bool two_sided = true;    // back faces lit as their other side (open meshes; see fill.frag)
};

class FillPass {
public:
    FillPass();
    void attach(const GpuMesh& mesh);  // builds the vertex format over the mesh's buffers
    void draw(const GpuMesh& mesh, const Camera& camera, const FillSettings& settings, bool depth_only) const;

private:
    GlProgram program_;
    GlVertexArray vertex_array_;
};

}  // namespace inkfin
