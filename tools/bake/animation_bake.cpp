// animation_bake.cpp — the 1.4 sections from the rig (animation_bake.h).
#include "animation_bake.h"

#include <algorithm>
#include <cmath>

namespace inkbake {
namespace {

using Matrix = std::array<double, 16>;

Matrix blend(const SoupAnimation& rig, const emesh::Influence* influences, uint32_t k) {
    Matrix m{};
    for (uint32_t i = 0; i < k; ++i)
        for (int e = 0; e < 16; ++e) m[size_t(e)] += double(influences[i].weight) * rig.rest_skin[influences[i].joint][size_t(e)];
    return m;
}

// The unit bind normal nb with normalize(cof(M) (nb + d)) == n, d the default weights' normal
// deltas: (nb + d) must point along u = cof(M)^-1 n / |...| = sign(det M) M^T n / |M^T n|, so
// nb = s u - d with |nb| = 1: s = u.d + sqrt((u.d)^2 - |d|^2 + 1), the root that keeps s > 0.
// Where none does (deltas longer than the normal), u itself.
void bind_normal(const Matrix& m, const float n[3], const double d[3], float out[3]) {
    const double a[3] = {m[0], m[1], m[2]}, b[3] = {m[4], m[5], m[6]}, c[3] = {m[8], m[9], m[10]};
    const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - b[0] * (a[1] * c[2] - a[2] * c[1]) + c[0] * (a[1] * b[2] - a[2] * b[1]);
    double u[3] = {a[0] * n[0] + a[1] * n[1] + a[2] * n[2], b[0] * n[0] + b[1] * n[1] + b[2] * n[2],
                   c[0] * n[0] + c[1] * n[1] + c[2] * n[2]};  // M^T n
    const double len = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    const double sign = det < 0 ? -1.0 : 1.0;
    for (double& x : u) x = len > 0 ? sign * x / len : 0;
    const double ud = u[0] * d[0] + u[1] * d[1] + u[2] * d[2], dd = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const double disc = ud * ud - dd + 1;
    const double s = disc >= 0 ? ud + std::sqrt(disc) : 0;
    double nb[3];
    for (int e = 0; e < 3; ++e) nb[e] = s > 0 ? s * u[e] - d[e] : u[e];
    const double nl = std::sqrt(nb[0] * nb[0] + nb[1] * nb[1] + nb[2] * nb[2]);
    for (int e = 0; e < 3; ++e) out[e] = float(nl > 0 ? nb[e] / nl : u[e]);
}

// q turned by -90 degrees about X first: (-h, 0, 0, h) * q, Hamilton's product (x, y, z, w).
// Linear in q, so it turns CUBICSPLINE tangents alike.
void turn_quaternion(float x[4]) {
    const double h = std::sqrt(0.5);
    const double qr[4] = {-h, 0, 0, h};
    const double q[4] = {x[0], x[1], x[2], x[3]};
    const double r[4] = {qr[3] * q[0] + qr[0] * q[3] + qr[1] * q[2] - qr[2] * q[1],
                         qr[3] * q[1] - qr[0] * q[2] + qr[1] * q[3] + qr[2] * q[0],
                         qr[3] * q[2] + qr[0] * q[1] - qr[1] * q[0] + qr[2] * q[3],
                         qr[3] * q[3] - qr[0] * q[0] - qr[1] * q[1] - qr[2] * q[2]};
    for (int a = 0; a < 4; ++a) x[a] = float(r[a]);
}

bool near(float a, float b) { return std::fabs(double(a) - b) <= 1e-6 * std::max(1.0, std::fabs(double(a))); }

}  // namespace

void turn_rig_z_up_to_y_up(SoupAnimation& rig) {
    for (emesh::Node& n : rig.nodes) {
        if (n.parent != emesh::kNoIndex) continue;
        const float t[3] = {n.translation[0], n.translation[1], n.translation[2]};
        n.translation[0] = t[0], n.translation[1] = t[2], n.translation[2] = -t[1];
        turn_quaternion(n.rotation);
    }
    for (Matrix& m : rig.rest_skin)
        for (int c = 0; c < 4; ++c) {
            const double y = m[size_t(c * 4 + 1)], z = m[size_t(c * 4 + 2)];
            m[size_t(c * 4 + 1)] = z, m[size_t(c * 4 + 2)] = -y;
        }
    // Channels that animate a root's translation or rotation would undo the turn: their keys
    // are turned the same way (a root's scale is along its own axes and needs nothing).
    for (const emesh::Channel& ch : rig.channels) {
        if (rig.nodes[ch.node].parent != emesh::kNoIndex || ch.path > 1) continue;
        const emesh::Sampler& s = rig.samplers[ch.sampler];
        const bool cubic = s.interpolation == uint32_t(emesh::Interpolation::cubic_spline);
        float* v = rig.keys.data() + s.first_float + s.key_count;
        const size_t items = size_t(s.key_count) * (cubic ? 3 : 1);
        for (size_t i = 0; i < items; ++i) {
            float* x = v + i * s.components;
            if (ch.path == 0) {
                const float y = x[1], z = x[2];
                x[1] = z, x[2] = -y;
            } else {
                turn_quaternion(x);
            }
        }
    }
}

uint64_t count_differing_sources(const SoupAnimation& rig, const std::vector<uint32_t>& welded_of_source,
                                 const std::vector<uint32_t>& first_source_of_welded) {
    const uint32_t k = emesh::kMaxInfluences;
    uint64_t differing = 0;
    for (size_t s = 0; s < welded_of_source.size(); ++s) {
        const uint32_t f = first_source_of_welded[welded_of_source[s]];
        if (f == s) continue;
        bool same = rig.first_target[s] == rig.first_target[f] &&
                    rig.delta_offset[s + 1] - rig.delta_offset[s] == rig.delta_offset[f + 1] - rig.delta_offset[f];
        for (uint32_t i = 0; same && i < k; ++i)
            same = rig.skin[s * k + i].joint == rig.skin[f * k + i].joint && near(rig.skin[s * k + i].weight, rig.skin[f * k + i].weight);
        for (int a = 0; same && a < 3; ++a) same = near(rig.bind[s].xyz[a], rig.bind[f].xyz[a]);
        // Normal deltas may differ across a hard edge, as the normals do: not counted.
        for (uint32_t i = 0; same && i < rig.delta_offset[s + 1] - rig.delta_offset[s]; ++i)
            for (int a = 0; same && a < 3; ++a)
                same = near(rig.deltas[rig.delta_offset[s] + i].position[a], rig.deltas[rig.delta_offset[f] + i].position[a]);
        differing += !same;
    }
    return differing;
}

BakedAnimation bake_animation(const SoupAnimation& rig, const std::vector<uint32_t>& source_of_vertex,
                              const std::vector<emesh::Vertex>& vertices, const std::vector<emesh::Vertex>& render_vertices,
                              const std::vector<uint32_t>& render_map) {
    BakedAnimation out;
    out.nodes = rig.nodes;
    out.joints = rig.joints;
    out.targets = rig.targets;
    out.clips = rig.clips;
    out.clip_names = rig.clip_names;
    out.channels = rig.channels;
    out.samplers = rig.samplers;
    out.keys = rig.keys;
    const size_t nv = vertices.size(), nr = render_vertices.size(), nt = rig.targets.size();
    const uint32_t k = std::max<uint32_t>(1, rig.influences);
    out.influences = k;
    out.skin.resize(nv * k);
    out.bind.resize(nv);
    out.morph_deltas.assign(nt * nv, emesh::Vertex{});
    std::vector<Matrix> blends(nv);
    std::vector<double> default_normal_delta(3 * nv, 0.0);
    for (size_t v = 0; v < nv; ++v) {
        const uint32_t s = source_of_vertex[v];
        const emesh::Influence* in = rig.skin.data() + size_t(s) * emesh::kMaxInfluences;
        std::copy(in, in + k, out.skin.begin() + std::ptrdiff_t(v * k));
        blends[v] = blend(rig, in, k);
        const uint32_t first = rig.first_target[s];
        for (uint32_t i = 0; i < rig.delta_offset[s + 1] - rig.delta_offset[s]; ++i) {
            const emesh::Vertex& d = rig.deltas[rig.delta_offset[s] + i];
            out.morph_deltas[(first + i) * nv + v] = d;
            for (int a = 0; a < 3; ++a) default_normal_delta[3 * v + a] += double(rig.targets[first + i].default_weight) * d.normal[a];
        }
        for (int a = 0; a < 3; ++a) out.bind[v].position[a] = rig.bind[s].xyz[a];
        bind_normal(blends[v], vertices[v].normal, &default_normal_delta[3 * v], out.bind[v].normal);
    }
    if (nr) {
        out.render_bind.resize(nr);
        for (size_t r = 0; r < nr; ++r)
            bind_normal(blends[render_map[r]], render_vertices[r].normal, &default_normal_delta[3 * render_map[r]], out.render_bind[r].xyz);
        if (nt) {
            out.render_morph_deltas.resize(nt * nr);
            for (size_t t = 0; t < nt; ++t)
                for (size_t r = 0; r < nr; ++r)
                    std::copy(out.morph_deltas[t * nv + render_map[r]].normal, out.morph_deltas[t * nv + render_map[r]].normal + 3,
                              out.render_morph_deltas[t * nr + r].xyz);
        }
    }
    return out;
}

}  // namespace inkbake
