// skeleton.cpp: a clip at a time as the GPU needs it: every node's local T·R·S (rest, or what
// the clip's channels say), the globals parents first, the joints' skin matrices, the morph
// weights. In double throughout (a few hundred nodes: it costs nothing), rounded to float last,
// so a deep chain of joints adds no float error of its own.
#include <algorithm>
#include <cmath>

#include <glm/mat4x4.hpp>

#include "sample_values.h"

namespace inkfin::anim {
namespace {

using emesh::ChannelPath;

struct Local {
    double translation[3];
    double rotation[4];  // x, y, z, w
    double scale[3];
};

// T · R · S as one column-major matrix (glTF's order: scale first, then rotate, then move).
glm::dmat4 trs_matrix(const Local& l) {
    double q[4] = {l.rotation[0], l.rotation[1], l.rotation[2], l.rotation[3]};
    // A rest rotation is unit within the validator's 1e-3: normalized, so that R is a rotation
    // and not a rotation times a scale.
    const double length_squared = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
    if (length_squared > 0) {
        const double inverse = 1.0 / std::sqrt(length_squared);
        for (double& c : q) c *= inverse;
    } else {
        q[0] = q[1] = q[2] = 0;
        q[3] = 1;
    }
    const double x = q[0], y = q[1], z = q[2], w = q[3];
    // The rotation matrix of the unit quaternion (x, y, z, w), column by column.
    const glm::dvec3 c0(1 - 2 * (y * y + z * z), 2 * (x * y + w * z), 2 * (x * z - w * y));
    const glm::dvec3 c1(2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x));
    const glm::dvec3 c2(2 * (x * z + w * y), 2 * (y * z - w * x), 1 - 2 * (x * x + y * y));
    glm::dmat4 m(1.0);
    m[0] = glm::dvec4(c0 * l.scale[0], 0);
    m[1] = glm::dvec4(c1 * l.scale[1], 0);
    m[2] = glm::dvec4(c2 * l.scale[2], 0);
    m[3] = glm::dvec4(l.translation[0], l.translation[1], l.translation[2], 1);
    return m;
}

Local rest_of(const emesh::Node& node) {
    Local l;
    for (int i = 0; i < 3; ++i) {
        l.translation[i] = node.translation[i];
        l.scale[i] = node.scale[i];
    }
    for (int i = 0; i < 4; ++i) l.rotation[i] = node.rotation[i];
    return l;
}

glm::dmat4 matrix_of(const float column_major[16]) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) m[c][r] = column_major[4 * c + r];
    return m;
}

// The clip's channels applied to the locals; a weights channel's values kept per node for the
// morph targets. A channel naming a node, sampler or path that is not there is passed over
// (the reader refuses such files; a hand-built Rig must not crash the evaluator either).
void apply_clip(const Rig& rig, const emesh::Clip& clip, double seconds, std::vector<Local>& locals,
                std::vector<std::vector<double>>& node_weights) {
    std::vector<double> values;
    const uint64_t end = uint64_t(clip.first_channel) + clip.channel_count;
    for (uint64_t c = clip.first_channel; c < end && c < rig.channels.size(); ++c) {
        const emesh::Channel& channel = rig.channels[c];
        if (channel.node >= locals.size() || channel.sampler >= rig.samplers.size()) continue;
        const emesh::Sampler& sampler = rig.samplers[channel.sampler];
        const bool rotation = channel.path == uint32_t(ChannelPath::rotation);
        if (!detail::sample_values(rig, sampler, rotation, seconds, values)) continue;
        Local& l = locals[channel.node];
        switch (ChannelPath(channel.path)) {
            case ChannelPath::translation:
                if (values.size() == 3) std::copy(values.begin(), values.end(), l.translation);
                break;
            case ChannelPath::rotation:
                std::copy(values.begin(), values.end(), l.rotation);  // 4, sample_values checked
                break;
            case ChannelPath::scale:
                if (values.size() == 3) std::copy(values.begin(), values.end(), l.scale);
                break;
            case ChannelPath::weights:
                node_weights[channel.node] = values;
                break;
        }
    }
}

}  // namespace

Pose evaluate(const Rig& rig, int clip, double seconds) {
    const size_t node_count = rig.nodes.size();
    std::vector<Local> locals(node_count);
    for (size_t i = 0; i < node_count; ++i) locals[i] = rest_of(rig.nodes[i]);
    std::vector<std::vector<double>> node_weights(node_count);
    if (clip >= 0 && size_t(clip) < rig.clips.size()) apply_clip(rig, rig.clips[size_t(clip)], seconds, locals, node_weights);

    // Parents come before children (SPEC.md), so one pass in order finds every parent's global
    // ready. A parent index that breaks the rule is taken for a root rather than read early.
    std::vector<glm::dmat4> globals(node_count);
    for (size_t i = 0; i < node_count; ++i) {
        const uint32_t parent = rig.nodes[i].parent;
        globals[i] = parent < i ? globals[parent] * trs_matrix(locals[i]) : trs_matrix(locals[i]);
    }

    Pose pose;
    pose.skin.reserve(rig.joints.size());
    for (const emesh::Joint& joint : rig.joints) {
        const glm::dmat4 g = joint.node < node_count ? globals[joint.node] : glm::dmat4(1.0);
        pose.skin.push_back(glm::mat4(g * matrix_of(joint.inverse_bind)));
    }
    // A target keeps its default unless a weights channel of the clip drives its node and has a
    // value for its slot.
    pose.morph_weights.reserve(rig.morph_targets.size());
    for (const emesh::MorphTarget& target : rig.morph_targets) {
        double weight = target.default_weight;
        if (target.node < node_count && target.slot < node_weights[target.node].size())
            weight = node_weights[target.node][target.slot];
        pose.morph_weights.push_back(float(weight));
    }
    return pose;
}

}  // namespace inkfin::anim
