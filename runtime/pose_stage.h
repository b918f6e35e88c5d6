// The animation's pose stage on the GPU (format 1.4): before the passes of a posed frame,
// pose_vertices.comp writes the posed vertices (the drawn ones, and for a file with render
// vertices the welded ones too) and the turned direction field; the fins read EDGE through the
// posed welded vertices (pulled, geometry) or, for paper fins, pose_evos.comp builds their EVOs
// again, so every pass draws the pose as it draws a still mesh. The CPU's part is anim::evaluate(): a matrix per joint and a weight per morph
// target, uploaded here. A still file never gets here.
#pragma once

#include "anim/pose.h"
#include "gl_objects.h"
#include "gpu_mesh.h"
#include "uniform_blocks.h"
#include "uniform_buffer.h"

namespace inkfin {

// shaders/evo_from_edges.glsl's storage bindings: EDGE and the posed welded vertices, bound by the
// outline for posed fins and by build_evos().
constexpr GLuint kEvoEdgesBinding = 7;
constexpr GLuint kEvoVerticesBinding = 8;

class PoseStage {
public:
    // Poses `mesh` with `pose` (its skin matrices and morph weights, as many as the mesh's
    // joints and targets: Failure kExitInternal otherwise). Needs an animated mesh.
    void apply(GpuMesh& mesh, const anim::Pose& pose);
    // The fins' EVOs built again from the posed welded vertices (pose_evos.comp), when a pass
    // needs them (paper fins; the others read EDGE itself): apply() leaves them stale.
    void build_evos(GpuMesh& mesh);
    // Puts the file's rest pose back (nothing when the mesh is not posed).
    void rest(GpuMesh& mesh);

private:
    void pose_vertices(GpuMesh& mesh, bool render, const GlBuffer& out);
    GlProgram vertices_program_, evos_program_;  // compiled on the first pose
    UniformBuffer<PoseBlock> uniforms_;
};

}  // namespace inkfin
