#include "fin_rule.h"

#include <algorithm>
#include <cmath>

#include "pose_stage.h"

namespace inkfin {

namespace {

// fin_rule.glsl's crease rules, and the bindings of its buffers and its coverage sampler.
constexpr GLint kShaderNoCreases = 0, kShaderBakedCreases = 1, kShaderCreaseByAngle = 2;
constexpr GLuint kCreaseBitsBinding = 5;
constexpr GLuint kEdgeSmoothedBinding = 6;
constexpr GLuint kCoverageUnit = 3;

}  // namespace

float simplify_drop_facing(float simplify) {
    const float full = std::clamp(simplify / kSimplifyDropFull, 0.0f, 1.0f);
    return 1.0f - (1.0f - kSimplifyDropFacing) * full;
}

bool fin_rule_simplifies(const GpuMesh& mesh, float simplify, size_t storage_block_bytes) {
    return simplify > 0.0f && mesh.edge_smoothed_normals &&
           size_t(mesh.smoothed_levels) * mesh.edge_count * 4 <= storage_block_bytes;
}

void set_up_fin_rule(const GpuMesh& mesh, const OutlineSettings& settings, size_t storage_block_bytes,
                     bool posed_edges, FinBlock& block) {
    block.half_width = 0.5f * settings.line_width_px;
    // Baked creases on a file that flags none: nothing to read, nothing drawn.
    block.crease_rule = settings.creases == CreaseRule::angle ? kShaderCreaseByAngle
                        : settings.creases == CreaseRule::baked && mesh.crease_bits ? kShaderBakedCreases
                                                                                    : kShaderNoCreases;
    block.crease_cos = std::cos(settings.crease_angle_deg * 3.14159265358979f / 180.0f);
    if (block.crease_rule == kShaderBakedCreases)
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kCreaseBitsBinding, mesh.crease_bits.get());
    const bool drop = settings.coverage && fin_rule_simplifies(mesh, settings.simplify, storage_block_bytes);
    block.simplify = drop ? settings.simplify : 0.0f;
    block.simplify_levels = drop ? mesh.smoothed_levels : 0u;
    block.edge_count = mesh.edge_count;
    block.drop_facing = simplify_drop_facing(settings.simplify);
    if (drop) {
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kEdgeSmoothedBinding, mesh.edge_smoothed_normals.get());
        glBindTextureUnit(kCoverageUnit, settings.coverage);
    }
    block.evo_from_edges = posed_edges ? 1u : 0u;
    if (posed_edges) {
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kEvoEdgesBinding, mesh.animation.edges.get());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kEvoVerticesBinding,
                         (mesh.welded_vertices ? mesh.welded_vertices : mesh.vertices).get());
    }
    // Creases from both sides where the windings cannot tell the side the camera sees: an open
    // mesh, or one whose windings disagree somewhere (fin_rule.glsl, fin_is_drawn).
    block.two_sided = mesh.has_boundary || mesh.inconsistent_windings ? 1 : 0;
}

}  // namespace inkfin
