// hand_rig.h: Rigs and Views built by hand for the evaluator's tests, over the test's own
// arrays (no bake, no file), so every expected value can be written out from the numbers here.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "emesh.h"
#include "pose.h"

namespace anim_test {

using inkfin::anim::Rig;

constexpr double kPi = 3.14159265358979323846;

// The unit quaternion (x, y, z, w) of a turn by `degrees` about the unit axis (x, y, z).
inline std::array<float, 4> turn(double x, double y, double z, double degrees) {
    const double half = degrees * kPi / 360.0;
    const double s = std::sin(half);
    return {float(x * s), float(y * s), float(z * s), float(std::cos(half))};
}

inline emesh::Node node(uint32_t parent, std::array<float, 3> translation = {0, 0, 0},
                        std::array<float, 4> rotation = {0, 0, 0, 1}, std::array<float, 3> scale = {1, 1, 1}) {
    emesh::Node n{};
    n.parent = parent;
    for (int i = 0; i < 3; ++i) {
        n.translation[i] = translation[i];
        n.scale[i] = scale[i];
    }
    for (int i = 0; i < 4; ++i) n.rotation[i] = rotation[i];
    return n;
}

// A joint whose inverse bind matrix is a translation by `t` (all these tests need).
inline emesh::Joint joint(uint32_t node, std::array<float, 3> t = {0, 0, 0}) {
    emesh::Joint j{};
    j.node = node;
    for (int i = 0; i < 16; ++i) j.inverse_bind[i] = (i % 5 == 0) ? 1.0f : 0.0f;
    j.inverse_bind[12] = t[0];
    j.inverse_bind[13] = t[1];
    j.inverse_bind[14] = t[2];
    return j;
}

// Appends a sampler (its times, then its values: per key c floats, or for CUBICSPLINE in-tangent,
// value, out-tangent) to the rig's keys; returns its index in rig.samplers.
inline uint32_t add_sampler(Rig& rig, emesh::Interpolation interpolation, const std::vector<float>& times,
                            const std::vector<float>& values, uint32_t components) {
    emesh::Sampler s{};
    s.interpolation = uint32_t(interpolation);
    s.key_count = uint32_t(times.size());
    s.first_float = uint32_t(rig.keys.size());
    s.components = components;
    rig.keys.insert(rig.keys.end(), times.begin(), times.end());
    rig.keys.insert(rig.keys.end(), values.begin(), values.end());
    rig.samplers.push_back(s);
    return uint32_t(rig.samplers.size() - 1);
}

// A new clip; the channels added after it are its own.
inline void begin_clip(Rig& rig, const std::string& name) {
    rig.clips.push_back({uint32_t(rig.channels.size()), 0, 0.0f, 0});
    rig.clip_names.push_back(name);
}

inline void add_channel(Rig& rig, uint32_t node_index, emesh::ChannelPath path, uint32_t sampler) {
    rig.channels.push_back({node_index, uint32_t(path), sampler, 0});
    emesh::Clip& clip = rig.clips.back();
    ++clip.channel_count;
    const emesh::Sampler& s = rig.samplers[sampler];
    clip.duration = std::max(clip.duration, rig.keys[s.first_float + s.key_count - 1]);
}

// Two bones up the y axis: node 0 at the origin, node 1 (its child) one unit up; the joints' inverse
// bind matrices undo the bind pose (identity, and a move by −1 in y). Clip 0, "bend", turns node 1
// from 0° at 0 s to 90° about z at 1 s, linearly.
inline Rig two_bone_rig() {
    Rig rig;
    rig.nodes = {node(emesh::kNoIndex), node(0, {0, 1, 0})};
    rig.joints = {joint(0), joint(1, {0, -1, 0})};
    const std::array<float, 4> a = turn(0, 0, 1, 0), b = turn(0, 0, 1, 90);
    const uint32_t s = add_sampler(rig, emesh::Interpolation::linear, {0.0f, 1.0f},
                                   {a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]}, 4);
    begin_clip(rig, "bend");
    add_channel(rig, 1, emesh::ChannelPath::rotation, s);
    return rig;
}

inline emesh::Vertex vertex(std::array<float, 3> p, std::array<float, 3> n = {0, 0, 1}) {
    return {{p[0], p[1], p[2]}, {n[0], n[1], n[2]}};
}

template <class T>
emesh::Span<T> span(const std::vector<T>& v) {
    return {v.data(), v.size()};
}

// The per-vertex sections of an animated file, held here; view() lays the View's spans over them
// and over a Rig's small sections, as emesh::open() would over a file.
struct HandMesh {
    std::vector<emesh::Vertex> vertices;  // VERT: the rest pose
    std::vector<emesh::Vertex> bind;
    std::vector<emesh::Influence> skin;
    uint32_t influences_per_vertex = 1;
    std::vector<emesh::Vertex> morph_deltas;
    std::vector<emesh::Vertex> render_vertices;
    std::vector<uint32_t> render_map;
    std::vector<emesh::Vec3> render_bind_normals;
    std::vector<emesh::Vec3> render_morph_deltas;
    std::string metadata;

    emesh::View view(const Rig& rig) const {
        emesh::View v;
        v.vertices = span(vertices);
        v.bind = span(bind);
        v.skin = span(skin);
        v.influences_per_vertex = influences_per_vertex;
        v.morph_deltas = span(morph_deltas);
        v.render_vertices = span(render_vertices);
        v.render_map = span(render_map);
        v.render_bind_normals = span(render_bind_normals);
        v.render_morph_deltas = span(render_morph_deltas);
        v.metadata = {metadata.data(), metadata.size()};
        v.nodes = span(rig.nodes);
        v.joints = span(rig.joints);
        v.morph_targets = span(rig.morph_targets);
        v.clips = span(rig.clips);
        v.channels = span(rig.channels);
        v.samplers = span(rig.samplers);
        v.keys = span(rig.keys);
        return v;
    }
};

}  // namespace anim_test
