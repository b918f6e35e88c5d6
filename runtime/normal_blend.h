// Shape simplification on the GPU: rewrites a mesh's drawn vertex normals for an amount of
// simplification (simplify.glsl, blend_normals.comp) when that amount changes, so every pass
// that reads the vertices shades with the same blended normal.
#pragma once

#include "gl_objects.h"
#include "gpu_mesh.h"

namespace inkfin {

// The shader uniforms simplify.glsl declares, set by every program that includes it.
constexpr GLint kSimplifyAmountLocation = 30;
constexpr GLint kSimplifyLevelsLocation = 31;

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
    GLint max_storage_block_bytes_ = -1;  // asked of the GL once
};

}  // namespace inkfin
