#version 450 core
// The pose stage (format/SPEC.md, "Sections added in version 1.4"): the bind pose plus the morph
// targets at this frame's weights, skinned by this frame's joint matrices, into the vertex buffer
// the passes read. One dispatch for the welded vertices (the topology's: EDGE, the fins, the
// seeds) and, for a file with render vertices, one for those (the surface's: fill, strokes,
// hatch). anim/pose_mesh.cpp is the same arithmetic on the CPU, and the tests hold them equal.

layout(local_size_x = 64) in;

#include "pose_block.glsl"

layout(std430, binding = 0) readonly buffer BindVertices { float bind_floats[]; };        // BIND: 6 per welded vertex
layout(std430, binding = 1) readonly buffer RenderBindNormals { float render_bind[]; };   // RBND: 3 per render vertex
layout(std430, binding = 2) readonly buffer Influences { uint influence_words[]; };       // SKIN: (joint, weight bits) x K
layout(std430, binding = 3) readonly buffer MorphDeltas { float morph_floats[]; };        // MRPH: 6 per target and welded vertex
layout(std430, binding = 4) readonly buffer RenderMorphDeltas { float render_morph[]; };  // RMPH: 3 per target and render vertex
layout(std430, binding = 5) readonly buffer RenderMap { uint render_map[]; };             // RMAP
layout(std430, binding = 6) readonly buffer SkinMatrices { mat4 skin_matrix[]; };        // per joint, this frame
layout(std430, binding = 7) readonly buffer MorphWeights { float morph_weight[]; };      // per target, this frame
layout(std430, binding = 8) writeonly buffer PosedVertices { float posed_floats[]; };    // 6 per vertex
layout(std430, binding = 9) readonly buffer RestField { float rest_field[]; };           // FELD per drawn vertex: 8 floats
layout(std430, binding = 10) writeonly buffer PosedField { float posed_field[]; };

vec3 bind_position(uint w) { return vec3(bind_floats[6 * w], bind_floats[6 * w + 1], bind_floats[6 * w + 2]); }

// The cofactor matrix of m: how m carries a surface's normals (for a rotation, m itself).
mat3 cofactor(mat3 m) { return mat3(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1])); }

void main() {
    uint stride = gl_NumWorkGroups.x * gl_WorkGroupSize.x;
    for (uint v = gl_GlobalInvocationID.x; v < pose.vertex_count; v += stride) {
        uint w = pose.render == 1u ? render_map[v] : v;
        vec3 p = bind_position(w);
        vec3 n = pose.render == 1u ? vec3(render_bind[3 * v], render_bind[3 * v + 1], render_bind[3 * v + 2])
                                   : vec3(bind_floats[6 * w + 3], bind_floats[6 * w + 4], bind_floats[6 * w + 5]);
        for (uint k = 0u; k < pose.target_count; ++k) {
            float m = morph_weight[k];
            if (m == 0.0) continue;
            uint d = 6u * (k * pose.welded_count + w);
            p += m * vec3(morph_floats[d], morph_floats[d + 1], morph_floats[d + 2]);
            if (pose.render == 1u) {
                uint r = 3u * (k * pose.vertex_count + v);
                n += m * vec3(render_morph[r], render_morph[r + 1], render_morph[r + 2]);
            } else {
                n += m * vec3(morph_floats[d + 3], morph_floats[d + 4], morph_floats[d + 5]);
            }
        }
        mat4 skin = mat4(0.0);
        for (uint i = 0u; i < pose.influences; ++i) {
            uint at = 2u * (w * pose.influences + i);
            float weight = uintBitsToFloat(influence_words[at + 1u]);
            if (weight == 0.0) break;  // weights are in decreasing order: the rest are unused
            skin += weight * skin_matrix[influence_words[at]];
        }
        vec3 posed = (skin * vec4(p, 1.0)).xyz;
        mat3 turn = cofactor(mat3(skin));
        vec3 normal = normalize(turn * n);
        posed_floats[6 * v] = posed.x;
        posed_floats[6 * v + 1] = posed.y;
        posed_floats[6 * v + 2] = posed.z;
        posed_floats[6 * v + 3] = normal.x;
        posed_floats[6 * v + 4] = normal.y;
        posed_floats[6 * v + 5] = normal.z;
        if (pose.has_field == 1u) {
            // The direction field turns with the surface (the skin's linear part), kept tangent to
            // the posed normal; the curvatures are the rest pose's.
            vec3 d = mat3(skin) * vec3(rest_field[8 * v], rest_field[8 * v + 1], rest_field[8 * v + 2]);
            vec3 q = mat3(skin) * vec3(rest_field[8 * v + 4], rest_field[8 * v + 5], rest_field[8 * v + 6]);
            d = normalize(d - dot(d, normal) * normal);
            q = normalize(q - dot(q, normal) * normal);
            posed_field[8 * v] = d.x;
            posed_field[8 * v + 1] = d.y;
            posed_field[8 * v + 2] = d.z;
            posed_field[8 * v + 3] = rest_field[8 * v + 3];
            posed_field[8 * v + 4] = q.x;
            posed_field[8 * v + 5] = q.y;
            posed_field[8 * v + 6] = q.z;
            posed_field[8 * v + 7] = rest_field[8 * v + 7];
        }
    }
}
