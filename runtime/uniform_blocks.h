// The uniform blocks the shaders declare (shaders/*_block.glsl), laid out in C++ as std140 lays
// them out in GLSL, so a pass fills one struct and uploads it whole (uniform_buffer.h). The
// binding points come from shaders/uniform_bindings.glsl, which both languages include.
//
// std140, as used here: a scalar (float, int, uint) is 4-aligned, a vec2 8-aligned, a vec3 and
// a mat4's columns 16-aligned; a vec3 is 12 bytes, so a scalar after it fills its last 4; a
// block's size rounds up to 16. Hence the alignas(16) on every vec3 and on each struct, and the
// static_asserts on every offset; tests/render/uniform_blocks_test.cpp asks the GL for the
// linked programs' layouts and compares them with these.
//
// GL-free: plain data, so the layouts can be checked at compile time.
#pragma once

#include <cstddef>
#include <cstdint>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "uniform_bindings.glsl"

namespace inkfin {

// frame_block.glsl: the camera, the light and the look's shared numbers, one upload a frame
// (frame_drawer.cpp) read by every pass.
struct alignas(16) FrameBlock {
    static constexpr uint32_t kBinding = INKFIN_FRAME_BLOCK;
    glm::mat4 view_projection{1.0f};
    alignas(16) glm::vec3 eye{0.0f};
    int32_t ortho = 0;
    alignas(16) glm::vec3 toward_viewer{0.0f};
    float alpha = 0.0f;
    alignas(16) glm::vec3 light_world{0.0f};
    float ragged_amount = 0.0f;
    alignas(16) glm::vec3 camera_right{0.0f};
    float ragged_frequency = 0.0f;
    alignas(16) glm::vec3 ink{0.0f};
    int32_t soft_edges = 0;
    glm::vec2 viewport{0.0f};
};
static_assert(offsetof(FrameBlock, view_projection) == 0);
static_assert(offsetof(FrameBlock, eye) == 64);
static_assert(offsetof(FrameBlock, ortho) == 76);
static_assert(offsetof(FrameBlock, toward_viewer) == 80);
static_assert(offsetof(FrameBlock, alpha) == 92);
static_assert(offsetof(FrameBlock, light_world) == 96);
static_assert(offsetof(FrameBlock, ragged_amount) == 108);
static_assert(offsetof(FrameBlock, camera_right) == 112);
static_assert(offsetof(FrameBlock, ragged_frequency) == 124);
static_assert(offsetof(FrameBlock, ink) == 128);
static_assert(offsetof(FrameBlock, soft_edges) == 140);
static_assert(offsetof(FrameBlock, viewport) == 144);
static_assert(sizeof(FrameBlock) == 160);

// fill_block.glsl
struct alignas(16) FillBlock {
    static constexpr uint32_t kBinding = INKFIN_FILL_BLOCK;
    int32_t two_sided = 0;
};
static_assert(offsetof(FillBlock, two_sided) == 0);
static_assert(sizeof(FillBlock) == 16);

// hatch_block.glsl
struct alignas(16) HatchBlock {
    static constexpr uint32_t kBinding = INKFIN_HATCH_BLOCK;
    int32_t two_sided = 0;
    float band = 0.0f;
    float frequency = 0.0f;
};
static_assert(offsetof(HatchBlock, two_sided) == 0);
static_assert(offsetof(HatchBlock, band) == 4);
static_assert(offsetof(HatchBlock, frequency) == 8);
static_assert(sizeof(HatchBlock) == 16);

// fin_block.glsl: the outline, every fin mode.
struct alignas(16) FinBlock {
    static constexpr uint32_t kBinding = INKFIN_FIN_BLOCK;
    float half_width = 0.0f;
    float crease_cos = 0.0f;
    float depth_bias = 0.0f;
    float stroke_period = 0.0f;
    int32_t two_sided = 0;
    int32_t crease_rule = 0;
    uint32_t first_edge = 0;
    uint32_t edge_count = 0;
    float drop_facing = 0.0f;
    float simplify = 0.0f;
    uint32_t simplify_levels = 0;
    uint32_t evo_from_edges = 0;  // a posed mesh: the fins read EDGE and the posed vertices
};
static_assert(offsetof(FinBlock, half_width) == 0);
static_assert(offsetof(FinBlock, crease_cos) == 4);
static_assert(offsetof(FinBlock, depth_bias) == 8);
static_assert(offsetof(FinBlock, stroke_period) == 12);
static_assert(offsetof(FinBlock, two_sided) == 16);
static_assert(offsetof(FinBlock, crease_rule) == 20);
static_assert(offsetof(FinBlock, first_edge) == 24);
static_assert(offsetof(FinBlock, edge_count) == 28);
static_assert(offsetof(FinBlock, drop_facing) == 32);
static_assert(offsetof(FinBlock, simplify) == 36);
static_assert(offsetof(FinBlock, simplify_levels) == 40);
static_assert(offsetof(FinBlock, evo_from_edges) == 44);
static_assert(sizeof(FinBlock) == 48);

// paper_expand_block.glsl: one slice of the paper layout's expansion.
struct alignas(16) PaperExpandBlock {
    static constexpr uint32_t kBinding = INKFIN_PAPER_EXPAND_BLOCK;
    uint32_t first_edge = 0;
    uint32_t edge_count = 0;
};
static_assert(offsetof(PaperExpandBlock, first_edge) == 0);
static_assert(offsetof(PaperExpandBlock, edge_count) == 4);
static_assert(sizeof(PaperExpandBlock) == 16);

// contour_block.glsl: the surface strokes' three programs.
struct alignas(16) ContourBlock {
    static constexpr uint32_t kBinding = INKFIN_CONTOUR_BLOCK;
    alignas(16) glm::vec3 param_center{0.0f};
    uint32_t triangle_count = 0;
    alignas(16) glm::vec3 param_axis_x{0.0f};
    int32_t pieces = 0;
    alignas(16) glm::vec3 param_axis_y{0.0f};
    int32_t has_boundary = 0;
    int32_t kind = 0;
    uint32_t vertex_count = 0;
    uint32_t capacity = 0;
    float half_width = 0.0f;
    float depth_bias = 0.0f;
    float param_scale = 0.0f;
    float stroke_period = 0.0f;
    float taper = 0.0f;
    float taper_period = 0.0f;
};
static_assert(offsetof(ContourBlock, param_center) == 0);
static_assert(offsetof(ContourBlock, triangle_count) == 12);
static_assert(offsetof(ContourBlock, param_axis_x) == 16);
static_assert(offsetof(ContourBlock, pieces) == 28);
static_assert(offsetof(ContourBlock, param_axis_y) == 32);
static_assert(offsetof(ContourBlock, has_boundary) == 44);
static_assert(offsetof(ContourBlock, kind) == 48);
static_assert(offsetof(ContourBlock, vertex_count) == 52);
static_assert(offsetof(ContourBlock, capacity) == 56);
static_assert(offsetof(ContourBlock, half_width) == 60);
static_assert(offsetof(ContourBlock, depth_bias) == 64);
static_assert(offsetof(ContourBlock, param_scale) == 68);
static_assert(offsetof(ContourBlock, stroke_period) == 72);
static_assert(offsetof(ContourBlock, taper) == 76);
static_assert(offsetof(ContourBlock, taper_period) == 80);
static_assert(sizeof(ContourBlock) == 96);

// marks_block.glsl
struct alignas(16) MarksBlock {
    static constexpr uint32_t kBinding = INKFIN_MARKS_BLOCK;
    float size_px = 0.0f;
    float depth_bias = 0.0f;
    float band = 0.0f;
    float curvature = 0.0f;
    float radius = 0.0f;
    float area_per_seed = 0.0f;
};
static_assert(offsetof(MarksBlock, size_px) == 0);
static_assert(offsetof(MarksBlock, depth_bias) == 4);
static_assert(offsetof(MarksBlock, band) == 8);
static_assert(offsetof(MarksBlock, curvature) == 12);
static_assert(offsetof(MarksBlock, radius) == 16);
static_assert(offsetof(MarksBlock, area_per_seed) == 20);
static_assert(sizeof(MarksBlock) == 32);

// blend_block.glsl: --simplify's normal blend.
struct alignas(16) BlendBlock {
    static constexpr uint32_t kBinding = INKFIN_BLEND_BLOCK;
    uint32_t vertex_count = 0;
    float simplify = 0.0f;
    uint32_t simplify_levels = 0;
};
static_assert(offsetof(BlendBlock, vertex_count) == 0);
static_assert(offsetof(BlendBlock, simplify) == 4);
static_assert(offsetof(BlendBlock, simplify_levels) == 8);
static_assert(sizeof(BlendBlock) == 16);

// pose_block.glsl: one dispatch of the pose stage (pose_vertices.comp, pose_evos.comp).
struct alignas(16) PoseBlock {
    static constexpr uint32_t kBinding = INKFIN_POSE_BLOCK;
    uint32_t vertex_count = 0;    // the vertices this dispatch poses (welded, or render)
    uint32_t welded_count = 0;    // VERT's count: the stride of a morph target's welded deltas
    uint32_t influences = 0;      // SKIN's K
    uint32_t target_count = 0;    // morph targets
    uint32_t render = 0;          // 1: render vertices (through RMAP, normals from RBND / RMPH)
    uint32_t edge_count = 0;      // pose_evos.comp: EDGE's count
    uint32_t has_field = 0;       // the drawn vertices' direction field is turned too
};
static_assert(offsetof(PoseBlock, vertex_count) == 0);
static_assert(offsetof(PoseBlock, welded_count) == 4);
static_assert(offsetof(PoseBlock, influences) == 8);
static_assert(offsetof(PoseBlock, target_count) == 12);
static_assert(offsetof(PoseBlock, render) == 16);
static_assert(offsetof(PoseBlock, edge_count) == 20);
static_assert(offsetof(PoseBlock, has_field) == 24);
static_assert(sizeof(PoseBlock) == 32);

// outline_segments_block.glsl: the outline's segment extraction and linking.
struct alignas(16) OutlineSegmentsBlock {
    static constexpr uint32_t kBinding = INKFIN_OUTLINE_SEGMENTS_BLOCK;
    uint32_t capacity = 0;    // segments the buffer holds
    uint32_t key_stride = 0;  // words per edge in the key buffer (2: edge_vertices, 8: EDGE)
    uint32_t phase = 0;       // outline_link.comp: 0 gather, 1 pair
};
static_assert(offsetof(OutlineSegmentsBlock, capacity) == 0);
static_assert(offsetof(OutlineSegmentsBlock, key_stride) == 4);
static_assert(offsetof(OutlineSegmentsBlock, phase) == 8);
static_assert(sizeof(OutlineSegmentsBlock) == 16);
// chain_block.glsl: the chained strokes (stroke_chains.h), one upload per line pass.
struct alignas(16) ChainBlock {
    static constexpr uint32_t kBinding = INKFIN_CHAIN_BLOCK;
    glm::vec2 viewport_origin{0.0f};
    float min_stroke = 0.0f;
    float half_width = 0.0f;
    float stroke_period = 0.0f;
    float taper = 0.0f;
    float taper_period = 0.0f;
    float depth_tolerance = 0.0f;
    uint32_t capacity = 0;
    int32_t has_previous = 0;
    int32_t has_depth = 0;
    float end_taper_px = 0.0f;
    int32_t still = 0;
    int32_t count_ink = 0;
};
static_assert(offsetof(ChainBlock, viewport_origin) == 0);
static_assert(offsetof(ChainBlock, min_stroke) == 8);
static_assert(offsetof(ChainBlock, half_width) == 12);
static_assert(offsetof(ChainBlock, stroke_period) == 16);
static_assert(offsetof(ChainBlock, taper) == 20);
static_assert(offsetof(ChainBlock, taper_period) == 24);
static_assert(offsetof(ChainBlock, depth_tolerance) == 28);
static_assert(offsetof(ChainBlock, capacity) == 32);
static_assert(offsetof(ChainBlock, has_previous) == 36);
static_assert(offsetof(ChainBlock, has_depth) == 40);
static_assert(offsetof(ChainBlock, end_taper_px) == 44);
static_assert(offsetof(ChainBlock, still) == 48);
static_assert(offsetof(ChainBlock, count_ink) == 52);
static_assert(sizeof(ChainBlock) == 64);

}  // namespace inkfin
