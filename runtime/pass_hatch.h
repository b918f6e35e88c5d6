// The `hatch` pass: strokes along the baked direction field (FELD) in the shadow and in a gray
// band above it, drawn over the fill with the fill's own triangles (hatch.vert / hatch.frag).
// Needs the fill's depth (or its pre-pass) and draws nothing for a file without FELD.
#pragma once

#include "camera.h"
#include "gl_objects.h"
#include "gpu_mesh.h"

namespace inkfin {

struct HatchSettings {
    glm::vec3 light_world{0.0f, 0.0f, 1.0f};  // unit, toward the light
    float alpha = 0.35f;
    float ragged_amount = 0.0f;                // as the fill's, so the shadow matches it
    float ragged_frequency = 1.0f;
    float band = 0.15f;                        // the gray band above the shadow: 0 <= f < band
    float spacing = 0.025f;                    // between stripes, world units
    float depth_offset_px = 0.0f;              // the fill's polygon offset (see FillSettings)
    bool two_sided = true;
    glm::vec3 ink{0.0f};
};

class HatchPass {
public:
    HatchPass();
    void attach(const GpuMesh& mesh);  // the vertex format over VERT and FELD; says so once when FELD is missing
    void draw(const GpuMesh& mesh, const Camera& camera, const HatchSettings& settings);

private:
    GlProgram program_;  // made when first used
    GlVertexArray vertex_array_;
    bool told_no_field_ = false;
};

}  // namespace inkfin
