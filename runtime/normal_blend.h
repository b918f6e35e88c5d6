// Shape simplification on the GPU: rewrites a mesh's drawn vertex normals for an amount of
// simplification (simplify.glsl, blend_normals.comp) when that amount changes, so every pass
// that reads the vertices shades with the same blended normal.
#pragma once

#include "gl_objects.h"
#include "gpu_mesh.h"
#include "uniform_blocks.h"
#include "uniform_buffer.h"

namespace inkfin {

class NormalBlend {
public:
    // Makes mesh.vertices hold the normals of simplification `amount` (0..1) and records it in
    // mesh.simplify_applied; nothing when that is already so or the mesh has no SNRM. Returns the
    // amount in effect: 0 when the mesh's vertices or SNRM pass this GL's storage block size
    // (the blend reads each whole), which too_large() then says.
    float apply(GpuMesh& mesh, float amount);
    bool too_large(const GpuMesh& mesh) const;

private:
    GlProgram program_;  // compiled on the first blend
    UniformBuffer<BlendBlock> uniforms_;
    GLint max_storage_block_bytes_ = -1;  // asked of the GL once
};

}  // namespace inkfin
