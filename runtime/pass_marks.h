// The `marks` pass: small ink marks (strokes, ticks, arcs) at the seeds the bake placed on the
// surface (SEED), oriented by its direction field (FELD) projected to the screen. One quad per
// seed, pulled from the seed buffer by marks.vert, which also decides which marks the style
// keeps (lit band by the terminator, curved regions) and thins them to a fixed density on screen.
// Depth-tested against the fill (or its depth pre-pass), never written.
#pragma once

#include "camera.h"
#include "gl_objects.h"
#include "gpu_mesh.h"

namespace inkfin {

struct MarkSettings {
    glm::vec3 light_world{0.0f, 0.0f, 1.0f};  // unit, toward the light
    float alpha = 0.35f;                       // the fill's shadow cutoff
    float band = 0.3f;                         // kept where 0 < n.l - alpha < band ...
    float curvature = 4.0f;                    // ... or where |k1| * radius > curvature
    float size_px = 10.0f;
    glm::vec3 ink{0.0f};
    int viewport_width = 1;
    int viewport_height = 1;
};

class MarksPass {
public:
    MarksPass();
    // Compiles the program when the mesh has marks; says once on stderr when it has none.
    void prepare(const GpuMesh& mesh);
    void draw(const GpuMesh& mesh, const Camera& camera, const MarkSettings& settings);

private:
    GlProgram program_;  // made when first used
    GlVertexArray empty_vertex_array_;
    bool told_no_marks_ = false;
};

}  // namespace inkfin
