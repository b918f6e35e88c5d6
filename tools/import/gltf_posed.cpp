// gltf_posed.cpp — one mesh instance of an animated file into the soup at its rest pose, with
// each position's influences, bind position and morph deltas (gltf_rig.h).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <unordered_map>
#include <utility>

#include "file_bytes.h"
#include "gltf_rig.h"

namespace inkbake {
namespace gltf {
namespace {

using Matrix = std::array<double, 16>;

// The affine inverse of a node's global transform (its linear part inverted by cofactors).
Matrix affine_inverse(const Mat4& a) {
    const double* m = a.m;
    const double c00 = m[5] * m[10] - m[9] * m[6], c01 = m[9] * m[2] - m[1] * m[10], c02 = m[1] * m[6] - m[5] * m[2];
    const double c10 = m[8] * m[6] - m[4] * m[10], c11 = m[0] * m[10] - m[8] * m[2], c12 = m[4] * m[2] - m[0] * m[6];
    const double c20 = m[4] * m[9] - m[8] * m[5], c21 = m[8] * m[1] - m[0] * m[9], c22 = m[0] * m[5] - m[4] * m[1];
    const double det = m[0] * c00 + m[4] * c01 + m[8] * c02;
    Matrix r{};
    const double inv = det != 0 ? 1 / det : 0;
    // Column-major: r[col * 4 + row] = (M^-1)(row, col) = cof(col, row) / det.
    const double cof[3][3] = {{c00, c10, c20}, {c01, c11, c21}, {c02, c12, c22}};  // cof[row][col] of the inverse
    for (int row = 0; row < 3; ++row)
        for (int col = 0; col < 3; ++col) r[size_t(col * 4 + row)] = cof[row][col] * inv;
    for (int row = 0; row < 3; ++row)
        r[size_t(12 + row)] = -(r[size_t(row)] * m[12] + r[size_t(4 + row)] * m[13] + r[size_t(8 + row)] * m[14]);
    r[15] = 1;
    return r;
}

// SPEC's normal transform: cof(M) n, normalized (left as computed when of zero length).
Vec3f cofactor_normal(const Matrix& m, const double n[3]) {
    const double a[3] = {m[0], m[1], m[2]}, b[3] = {m[4], m[5], m[6]}, c[3] = {m[8], m[9], m[10]};
    const double bc[3] = {b[1] * c[2] - b[2] * c[1], b[2] * c[0] - b[0] * c[2], b[0] * c[1] - b[1] * c[0]};
    const double ca[3] = {c[1] * a[2] - c[2] * a[1], c[2] * a[0] - c[0] * a[2], c[0] * a[1] - c[1] * a[0]};
    const double ab[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
    double out[3], len = 0;
    for (int e = 0; e < 3; ++e) out[e] = bc[e] * n[0] + ca[e] * n[1] + ab[e] * n[2], len += out[e] * out[e];
    len = std::sqrt(len);
    if (len > 0 && std::isfinite(len))
        for (double& v : out) v /= len;
    return {narrow_to_float(out[0]), narrow_to_float(out[1]), narrow_to_float(out[2])};
}

struct Weighted {
    uint32_t joint;  // the skin's own index
    float weight;
};

// The bits of a float, for comparing positions exactly (+0 and -0 differ; both come from one
// source value here, so they never meet).
uint32_t float_bits(float value) {
    uint32_t bits;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

}  // namespace

ImportError append_posed_instance(const MeshGeometry& mesh, InstanceBinding& binding, int mesh_index,
                                  SoupAnimation& rig, PolygonSoup& soup) {
    const bool mirrored = !binding.skinned && linear_determinant(binding.node_rest_global) < 0.0;
    std::vector<Weighted> weighted;
    // One source position, one rest position, within an instance: source vertices there with
    // different weights (a seam's two sides) pose to rest a rounding apart, since the joints'
    // rest skin matrices are the identity only to float precision, and must still weld into one
    // vertex rather than split the seam into a false boundary. The first one's rest position is
    // every one's (the bake's rule gives the welded vertex the first one's data as well).
    std::unordered_map<uint64_t, std::vector<std::pair<std::array<uint32_t, 3>, Vec3f>>> rest_at_position;
    for (size_t prim = 0; prim < mesh.primitives.size(); ++prim) {
        const PrimitiveGeometry& g = mesh.primitives[prim];
        const std::string where = "mesh " + std::to_string(mesh_index) + " primitive " + std::to_string(prim);
        const auto position_base = static_cast<uint32_t>(soup.positions.size());
        const auto normal_base = static_cast<uint32_t>(soup.normals.size());
        for (size_t v = 0; v < g.positions.size(); ++v) {
            // Influences: every set's, zero weights out, the largest 8 kept, divided by their sum.
            weighted.clear();
            if (binding.skinned) {
                for (size_t k = 0; k < 4 * g.influence_sets; ++k) {
                    const uint32_t joint = g.joints[v * 4 * g.influence_sets + k];
                    const float w = g.weights[v * 4 * g.influence_sets + k];
                    if (!std::isfinite(w) || w < 0)
                        return invalid_input(where + ": vertex " + std::to_string(v) + " has a weight that is " +
                                             (std::isfinite(w) ? "negative" : "not finite"));
                    if (w == 0) continue;
                    if (joint >= binding.joint_count)
                        return invalid_input(where + ": vertex " + std::to_string(v) + " names joint " + std::to_string(joint) +
                                             ", its skin has " + std::to_string(binding.joint_count));
                    auto same = std::find_if(weighted.begin(), weighted.end(), [&](const Weighted& x) { return x.joint == joint; });
                    if (same != weighted.end()) same->weight += w;
                    else weighted.push_back({joint, w});
                }
            }
            // Equal weights by joint, so that two sources listing one skin in another order agree.
            std::sort(weighted.begin(), weighted.end(), [](const Weighted& a, const Weighted& b) {
                return a.weight != b.weight ? a.weight > b.weight : a.joint < b.joint;
            });
            if (weighted.size() > emesh::kMaxInfluences) weighted.resize(emesh::kMaxInfluences);
            double sum = 0;
            for (const Weighted& x : weighted) sum += x.weight;
            std::vector<emesh::Influence> influences;
            if (!binding.skinned) {
                influences.push_back({binding.joint_base, 1.0f});
            } else if (!(sum > 0)) {
                if (binding.zero_sum_joint == emesh::kNoIndex) {
                    // Bound to the mesh's own node, placed so that at rest it stays at its bind position.
                    const Matrix ibm = affine_inverse(binding.node_rest_global);
                    emesh::Joint joint{binding.rig_node, {}};
                    for (int k = 0; k < 16; ++k) joint.inverse_bind[k] = float(ibm[size_t(k)]);
                    binding.zero_sum_joint = uint32_t(rig.joints.size());
                    rig.joints.push_back(joint);
                    Matrix identity{};
                    identity[0] = identity[5] = identity[10] = identity[15] = 1;
                    rig.rest_skin.push_back(identity);
                }
                influences.push_back({binding.zero_sum_joint, 1.0f});
            } else {
                for (const Weighted& x : weighted) influences.push_back({binding.joint_base + x.joint, float(x.weight / sum)});
            }
            // The rest pose: M = sum of w S, applied to the morphed bind position and normal.
            Matrix m{};
            for (const emesh::Influence& in : influences)
                for (int e = 0; e < 16; ++e) m[size_t(e)] += double(in.weight) * rig.rest_skin[in.joint][size_t(e)];
            double b[3] = {g.positions[v].x, g.positions[v].y, g.positions[v].z};
            double n[3] = {0, 0, 0};
            if (!g.normals.empty()) n[0] = g.normals[v].x, n[1] = g.normals[v].y, n[2] = g.normals[v].z;
            for (uint32_t k = 0; k < binding.target_count; ++k) {
                const double w = binding.default_weights[k];
                if (!g.target_positions[k].empty())
                    b[0] += w * g.target_positions[k][v].x, b[1] += w * g.target_positions[k][v].y, b[2] += w * g.target_positions[k][v].z;
                if (!g.target_normals[k].empty())
                    n[0] += w * g.target_normals[k][v].x, n[1] += w * g.target_normals[k][v].y, n[2] += w * g.target_normals[k][v].z;
            }
            Vec3f p;
            float* out[3] = {&p.x, &p.y, &p.z};
            for (int e = 0; e < 3; ++e)
                *out[e] = narrow_to_float(m[size_t(e)] * b[0] + m[size_t(4 + e)] * b[1] + m[size_t(8 + e)] * b[2] + m[size_t(12 + e)]);
            {
                std::array<uint32_t, 3> key;
                for (int e = 0; e < 3; ++e) key[size_t(e)] = float_bits(float(b[e]));
                const uint64_t hash = (uint64_t(key[0]) * 0x9E3779B97F4A7C15ull) ^ (uint64_t(key[1]) << 21) ^ key[2];
                auto& bucket = rest_at_position[hash];
                bool found = false;
                for (const auto& [seen, rest] : bucket)
                    if (seen == key) {
                        p = rest;
                        found = true;
                        break;
                    }
                if (!found) bucket.push_back({key, p});
            }
            soup.positions.push_back(p);
            if (!g.normals.empty()) soup.normals.push_back(cofactor_normal(m, n));
            // Per-position animation data: K entries (padded later), the bind position, deltas.
            rig.influences = std::max(rig.influences, uint32_t(influences.size()));
            influences.resize(emesh::kMaxInfluences, emesh::Influence{0, 0.0f});
            rig.skin.insert(rig.skin.end(), influences.begin(), influences.end());
            rig.bind.push_back({{g.positions[v].x, g.positions[v].y, g.positions[v].z}});
            rig.first_target.push_back(binding.first_target);
            if (rig.delta_offset.empty()) rig.delta_offset.push_back(0);
            for (uint32_t k = 0; k < binding.target_count; ++k) {
                emesh::Vertex d{};
                if (!g.target_positions[k].empty())
                    d.position[0] = g.target_positions[k][v].x, d.position[1] = g.target_positions[k][v].y, d.position[2] = g.target_positions[k][v].z;
                if (!g.target_normals[k].empty())
                    d.normal[0] = g.target_normals[k][v].x, d.normal[1] = g.target_normals[k][v].y, d.normal[2] = g.target_normals[k][v].z;
                rig.deltas.push_back(d);
            }
            rig.delta_offset.push_back(uint32_t(rig.deltas.size()));
        }
        const bool has_normals = !g.normals.empty();
        for (size_t t = 0; t + 2 < g.triangles.size(); t += 3) {
            uint32_t a = g.triangles[t], b = g.triangles[t + 1], c = g.triangles[t + 2];
            if (mirrored) std::swap(b, c);
            const uint32_t positions[3] = {position_base + a, position_base + b, position_base + c};
            const uint32_t normals[3] = {normal_base + a, normal_base + b, normal_base + c};
            soup.add_polygon(positions, has_normals ? normals : nullptr, 3);
        }
    }
    return {};
}

}  // namespace gltf
}  // namespace inkbake
