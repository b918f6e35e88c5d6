// Which edges the outline draws, on the C++ side: the settings of shaders/fin_rule.glsl's rule and
// the one place that turns them into the fins' block and bindings. The fins (pass_outline.cpp)
// and the outline's segments (outline_segments.cpp) both set the rule up here, so they draw and
// extract the same edges.
#pragma once

#include <cstddef>

#include <epoxy/gl.h>

#include "gpu_mesh.h"
#include "inkfin/render.h"
#include "uniform_blocks.h"

namespace inkfin {

// Which edges besides silhouettes and boundaries the outline draws (fin_rule.glsl).
enum class CreaseRule {
    none,
    baked,  // the edges the bake flagged CREASE
    angle,  // edges whose face normals differ by more than crease_angle_deg
};

// What the outline needs beyond the frame block (camera, light and cutoff for the creases, ink,
// viewport, soft edges). No look of its own: frame_drawer.cpp sets every field from InkSettings.
struct OutlineSettings {
    FinMode mode{};  // the fins' only; the rule is the same in every mode
    float line_width_px = 0.0f;
    CreaseRule creases = CreaseRule::none;
    float crease_angle_deg = 0.0f;  // CreaseRule::angle
    // Shape simplification (InkSettings::simplify, 0..1): silhouettes inside the model's picture
    // (CoverageMask `coverage`, this frame's) where the smoothed surface faces the viewer by more
    // than kSimplifyDropFacing are left out (fin_rule.glsl). No coverage texture: none are.
    float simplify = 0.0f;
    GLuint coverage = 0;
};

// |n.v| of the smoothed normal above which a silhouette inside the model's picture is a bump's,
// not the form's (about 80 degrees from the view line; real folds are near 0 there), from
// simplification kSimplifyDropFull on; below it the threshold rises toward 1 (nothing dropped) as
// S falls to 0, so the outline changes as gradually as the shading.
constexpr float kSimplifyDropFacing = 0.15f;
constexpr float kSimplifyDropFull = 0.5f;
float simplify_drop_facing(float simplify);

// Whether the simplification's drop rule runs for `mesh` at `simplify`: SNRM, S > 0, and the
// edges' smoothed normals within `storage_block_bytes` (GL_MAX_SHADER_STORAGE_BLOCK_SIZE; the rule
// reads them through one binding, so a smaller GL keeps every silhouette instead).
bool fin_rule_simplifies(const GpuMesh& mesh, float simplify, size_t storage_block_bytes);

// Fills the rule's fields of `block` (half_width, crease_rule, crease_cos, two_sided, simplify,
// simplify_levels, drop_facing, edge_count, evo_from_edges) from `settings` and binds what the
// rule reads: the CREASE bits for baked creases, the edges' smoothed normals and
// `settings.coverage` when the drop rule runs, and with `posed_edges` EDGE and the posed welded
// vertices for evo_from_edges.glsl. The caller fills the rest of the block and uploads it.
void set_up_fin_rule(const GpuMesh& mesh, const OutlineSettings& settings, size_t storage_block_bytes,
                     bool posed_edges, FinBlock& block);

}  // namespace inkfin
