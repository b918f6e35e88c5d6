// anim/pose.h: a baked file's animation evaluated on the CPU (format/SPEC.md, "Sections added in
// version 1.4"): a clip at a time gives every joint's skin matrix and every morph target's
// weight, which is all the GPU's pose stage needs (inkview uploads them each frame); and the
// mesh posed with them on the CPU, the reference `emesh export --time` writes and the tests hold
// the GPU to. Depends on the format library and GLM only.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "emesh.h"

namespace inkfin::anim {

// A file's animation, copied out of its View (small: nodes, joints, targets, clips, keys; not the
// per-vertex sections). Empty for a still file.
struct Rig {
    std::vector<emesh::Node> nodes;
    std::vector<emesh::Joint> joints;
    std::vector<emesh::MorphTarget> morph_targets;
    std::vector<emesh::Clip> clips;
    std::vector<std::string> clip_names;  // META "clips", one per clip
    std::vector<emesh::Channel> channels;
    std::vector<emesh::Sampler> samplers;
    std::vector<float> keys;

    static Rig from(const emesh::View& view);
    bool empty() const { return joints.empty(); }
    // A clip by name, or by index written as a number ("0", "2"); -1 when there is none such. A
    // name wins: a clip named "2" is that clip, wherever it is.
    int find_clip(const std::string& name_or_index) const;
};

// What a pose is for the GPU: per joint, G(node) * inverse bind (column-major, as GLSL reads a
// mat4); per morph target, its weight.
struct Pose {
    std::vector<glm::mat4> skin;
    std::vector<float> morph_weights;
};

// The rest pose (every node at its rest transform, the default weights) when clip < 0 (or past
// the last clip); else the clip at `seconds` (samplers clamp before their first key and after
// their last: play a loop by passing seconds modulo the clip's duration). `seconds` is placed
// among the keys as the f32 it rounds to (key times are f32: a time typed as 0.1 is at a key
// stored as 0.1f). Computed in double, rounded to float at the end.
Pose evaluate(const Rig& rig, int clip, double seconds);

// One sampler's value at `seconds` (components floats; rotations normalized), for the tests.
// The sampler is taken for a rotation when a rotation channel of the rig names it (by its place
// in rig.samplers when `sampler` is one of them, else by an equal record): a weights sampler
// of 4 components must not be slerped. Empty when the sampler has no key or its floats lie
// outside rig.keys.
std::vector<float> sample(const Rig& rig, const emesh::Sampler& sampler, double seconds);
// The same for a sampler of a channel of `path`, said outright.
std::vector<float> sample(const Rig& rig, const emesh::Sampler& sampler, emesh::ChannelPath path, double seconds);

// The mesh posed on the CPU with SPEC.md's formulas: the welded vertices (VERT's layout) and,
// when the file has render vertices, the render vertices (RVTX's). A still file (no BIND)
// gives its VERT and RVTX as they are. Throws std::invalid_argument when the view's animation
// spans or the pose disagree in their counts (a View from emesh::open() never does) or a vertex
// names a joint the pose lacks.
struct PosedMesh {
    std::vector<emesh::Vertex> vertices;
    std::vector<emesh::Vertex> render_vertices;
};
PosedMesh pose_mesh(const emesh::View& view, const Pose& pose);

}  // namespace inkfin::anim
