// read_animation.cpp — open()'s checks of the 1.4 animation sections: which come together, how
// long each is, and every index in them, so that an evaluator or a GPU pose stage that follows
// them stays inside the file. Also the enumerations (interpolation, path) and the sampler sizes
// that an evaluator sizes its reads by. Values (finite, unit, ordered) are validate()'s.
#include <string>
#include <vector>

#include "checks.h"

namespace emesh::detail {
namespace {

std::string num(uint64_t v) { return std::to_string(v); }

// The first offender of a rule and how many there were, added as one problem.
class FirstOf {
public:
    FirstOf(ErrorCode code, std::string what) : code_(code), what_(std::move(what)) {}
    template <class Describe>
    void add(Describe&& describe) {
        if (count_++ == 0) first_ = describe();
    }
    void report(Problems& problems) const {
        if (count_) problems.add(code_, num(count_) + " " + what_ + " (first " + first_ + ")");
    }

private:
    ErrorCode code_;
    std::string what_;
    uint64_t count_ = 0;
    std::string first_;
};

template <class T>
bool present(const Span<T>& span) {
    return span.data != nullptr;
}

// "SKIN, BIND without NODE, JNTS" when some of a group are present and some not.
bool all_or_none(const std::vector<std::pair<const char*, bool>>& group, const char* rule, Problems& problems) {
    std::string have, lack;
    for (const auto& [tag, is_present] : group) {
        std::string& list = is_present ? have : lack;
        list += (list.empty() ? "" : ", ") + std::string(tag);
    }
    if (have.empty() || lack.empty()) return true;
    problems.add(ErrorCode::missing_section, have + " without " + lack + ": " + rule);
    return false;
}

void check_together(const View& v, Problems& problems) {
    const bool core = present(v.skin) && present(v.bind) && present(v.nodes) && present(v.joints);
    if (!all_or_none({{"SKIN", present(v.skin)}, {"BIND", present(v.bind)}, {"NODE", present(v.nodes)},
                      {"JNTS", present(v.joints)}},
                     "the skin sections come all four or none", problems))
        return;
    if (!all_or_none({{"MTGT", present(v.morph_targets)}, {"MRPH", present(v.morph_deltas)}},
                     "the morph sections come both or none", problems))
        return;
    if (!all_or_none({{"CLIP", present(v.clips)}, {"CHAN", present(v.channels)}, {"SAMP", present(v.samplers)},
                      {"KEYS", present(v.keys)}},
                     "the clip sections come all four or none", problems))
        return;
    if (!core && (present(v.morph_targets) || present(v.clips))) {
        problems.add(ErrorCode::missing_section,
                     std::string(present(v.morph_targets) ? "MTGT and MRPH" : "CLIP, CHAN, SAMP and KEYS") +
                         " without SKIN, BIND, NODE and JNTS: morphs and clips act on the bind pose");
        return;
    }
    const bool render = present(v.render_vertices);
    if (present(v.render_bind_normals) != (core && render)) {
        problems.add(ErrorCode::missing_section, present(v.render_bind_normals)
                                                     ? "RBND without BIND and RVTX: it comes exactly with both"
                                                     : "BIND and RVTX without RBND: the render vertices need their bind normals");
        return;
    }
    if (present(v.render_morph_deltas) != (present(v.morph_deltas) && render))
        problems.add(ErrorCode::missing_section, present(v.render_morph_deltas)
                                                     ? "RMPH without MRPH and RVTX: it comes exactly with both"
                                                     : "MRPH and RVTX without RMPH: the render vertices need their morph normal deltas");
}

// `count` entries expected of `tag`, as `per` vertices times `times` targets (overflow-safe).
void check_count(const char* tag, uint64_t count, uint64_t per, uint64_t times, const char* why, Problems& problems) {
    const bool fits = times == 0 || per <= UINT64_MAX / times;
    if (fits && count == per * times) return;
    problems.add(ErrorCode::size_mismatch, std::string(tag) + " has " + num(count) + " entries, " +
                                               (times == 1 ? num(per) : num(times) + " x " + num(per)) + " expected (" + why + ")");
}

void check_animation_counts(const View& v, Problems& problems) {
    const uint64_t nv = v.vertices.size, nr = v.render_vertices.size, nk = v.morph_targets.size;
    const uint64_t skin_vertices = v.influences_per_vertex ? v.skin.size / v.influences_per_vertex : 0;
    if (present(v.skin)) check_count("SKIN", skin_vertices, nv, 1, "one per vertex", problems);
    if (present(v.bind)) check_count("BIND", v.bind.size, nv, 1, "one per vertex", problems);
    if (present(v.render_bind_normals)) check_count("RBND", v.render_bind_normals.size, nr, 1, "one per render vertex", problems);
    if (present(v.morph_deltas)) check_count("MRPH", v.morph_deltas.size, nv, nk, "MTGT targets x VERT vertices", problems);
    if (present(v.render_morph_deltas))
        check_count("RMPH", v.render_morph_deltas.size, nr, nk, "MTGT targets x RVTX render vertices", problems);
}

// A sampler's floats in KEYS: n times, then n values of c floats (three per key, cubic).
bool sampler_fits(const Sampler& s, uint64_t key_count) {
    if (s.first_float > key_count) return false;
    const uint64_t per_key = 1 + uint64_t(s.components) * (s.interpolation == uint32_t(Interpolation::cubic_spline) ? 3 : 1);
    return s.key_count <= (key_count - s.first_float) / per_key;
}

// The number of floats a channel of `path` reads per key: 3, 4, or the node's target count.
uint64_t components_of(uint32_t path, uint32_t node, const std::vector<uint32_t>& targets_of_node) {
    switch (ChannelPath(path)) {
        case ChannelPath::translation:
        case ChannelPath::scale: return 3;
        case ChannelPath::rotation: return 4;
        case ChannelPath::weights: return targets_of_node[node];
    }
    return 0;
}

void check_animation_indices(const View& v, Problems& problems) {
    const uint64_t n_nodes = v.nodes.size, n_joints = v.joints.size, n_samplers = v.samplers.size,
                   n_channels = v.channels.size;
    FirstOf parent(ErrorCode::index_out_of_range, "NODE parents are not an earlier node or none");
    for (size_t i = 0; i < v.nodes.size; ++i)
        if (v.nodes[i].parent != kNoIndex && v.nodes[i].parent >= i)
            parent.add([&] { return "NODE[" + num(i) + "].parent = " + num(v.nodes[i].parent); });
    FirstOf joint_node(ErrorCode::index_out_of_range, "JNTS nodes are past NODE");
    for (size_t j = 0; j < v.joints.size; ++j)
        if (v.joints[j].node >= n_nodes)
            joint_node.add([&] { return "JNTS[" + num(j) + "].node = " + num(v.joints[j].node) + ", " + num(n_nodes) + " nodes"; });
    // SKIN is per vertex: one branch-free pass first, the description only when it finds one.
    uint32_t bad = 0;
    for (size_t i = 0; i < v.skin.size; ++i) bad |= uint32_t(v.skin.data[i].joint >= n_joints);
    FirstOf skin_joint(ErrorCode::index_out_of_range, "SKIN joints are past JNTS");
    if (bad)
        for (size_t i = 0; i < v.skin.size; ++i)
            if (v.skin[i].joint >= n_joints)
                skin_joint.add([&] {
                    return "SKIN[" + num(i / v.influences_per_vertex) + "] influence " + num(i % v.influences_per_vertex) +
                           ": joint " + num(v.skin[i].joint) + ", " + num(n_joints) + " joints";
                });
    // Targets per node, so that a weights channel's components and a target's slot can be
    // checked against them.
    FirstOf target_node(ErrorCode::index_out_of_range, "MTGT nodes are past NODE");
    std::vector<uint32_t> targets_of_node(size_t(n_nodes), 0);
    for (size_t k = 0; k < v.morph_targets.size; ++k) {
        if (v.morph_targets[k].node < n_nodes) {
            ++targets_of_node[v.morph_targets[k].node];
            continue;
        }
        target_node.add([&] { return "MTGT[" + num(k) + "].node = " + num(v.morph_targets[k].node) + ", " + num(n_nodes) + " nodes"; });
    }
    FirstOf target_slot(ErrorCode::index_out_of_range, "MTGT slots are not below their node's target count");
    for (size_t k = 0; k < v.morph_targets.size; ++k) {
        const MorphTarget& t = v.morph_targets[k];
        if (t.node < n_nodes && t.slot >= targets_of_node[t.node])
            target_slot.add([&] { return "MTGT[" + num(k) + "].slot = " + num(t.slot) + ", node " + num(t.node) + " has " +
                                         num(targets_of_node[t.node]) + " targets"; });
    }
    FirstOf sampler_enum(ErrorCode::bad_animation, "SAMP entries have an unknown interpolation or no key");
    FirstOf sampler_keys(ErrorCode::index_out_of_range, "SAMP entries run past KEYS");
    for (size_t s = 0; s < v.samplers.size; ++s) {
        const Sampler& sm = v.samplers[s];
        if (sm.interpolation > uint32_t(Interpolation::cubic_spline) || sm.key_count == 0)
            sampler_enum.add([&] { return "SAMP[" + num(s) + "]: interpolation " + num(sm.interpolation) + ", " + num(sm.key_count) + " keys"; });
        else if (!sampler_fits(sm, v.keys.size))
            sampler_keys.add([&] {
                return "SAMP[" + num(s) + "]: " + num(sm.key_count) + " keys of " + num(sm.components) + " components from float " +
                       num(sm.first_float) + ", KEYS has " + num(v.keys.size);
            });
    }
    FirstOf channel_index(ErrorCode::index_out_of_range, "CHAN entries name a node or a sampler past NODE or SAMP");
    FirstOf channel_path(ErrorCode::bad_animation, "CHAN entries have an unknown path or a sampler whose components do not match it");
    for (size_t c = 0; c < v.channels.size; ++c) {
        const Channel& ch = v.channels[c];
        if (ch.node >= n_nodes || ch.sampler >= n_samplers) {
            channel_index.add([&] { return "CHAN[" + num(c) + "]: node " + num(ch.node) + ", sampler " + num(ch.sampler); });
            continue;
        }
        const uint64_t expected = components_of(ch.path, ch.node, targets_of_node);
        if (expected == 0 || v.samplers[ch.sampler].components != expected)
            channel_path.add([&] {
                return "CHAN[" + num(c) + "]: path " + num(ch.path) + ", sampler " + num(ch.sampler) + " has " +
                       num(v.samplers[ch.sampler].components) + " components, " + num(expected) + " expected";
            });
    }
    FirstOf clip_range(ErrorCode::index_out_of_range, "CLIP channel ranges run past CHAN");
    for (size_t i = 0; i < v.clips.size; ++i) {
        const Clip& cl = v.clips[i];
        if (cl.first_channel > n_channels || cl.channel_count > n_channels - cl.first_channel)
            clip_range.add([&] {
                return "CLIP[" + num(i) + "]: channels " + num(cl.first_channel) + " + " + num(cl.channel_count) + ", " +
                       num(n_channels) + " in CHAN";
            });
    }
    for (const FirstOf* f : {&parent, &joint_node, &skin_joint, &target_node, &target_slot, &sampler_enum, &sampler_keys,
                             &channel_index, &channel_path, &clip_range})
        f->report(problems);
}

}  // namespace

void check_animation_structure(const View& view, Problems& problems) {
    // Each step relies on the one before (the counts on the sections being there, the indices
    // on the counts), so a problem in one ends the checks here.
    const size_t before = problems.list().size();
    check_together(view, problems);
    if (problems.list().size() != before) return;
    check_animation_counts(view, problems);
    if (problems.list().size() != before) return;
    check_animation_indices(view, problems);
}

}  // namespace emesh::detail
