// pose_mesh.cpp: the mesh posed on the CPU with SPEC.md's formulas, the reference the GPU's pose
// stage and `emesh export --time` are held to: per welded vertex the morphs in bind space, then
// linear blend skinning of the position, and of the normal by the cofactor of the blended 3x3
// (the map of a surface normal under a general linear map, so a non-uniform scale keeps normals
// perpendicular to the posed surface and consistent with the posed triangles' windings). Render
// vertices take their welded vertex's influences. Sums in double, results rounded to float.
#include <cmath>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>
#include <glm/mat4x4.hpp>

#include "pose.h"

namespace inkfin::anim {
namespace {

struct ActiveTarget {
    size_t index;
    double weight;
};

// The spans pose_mesh reads, sized as SPEC.md says. emesh::open() checks these counts; a View
// built by hand might not be, and a wrong count would read past an array.
void check_counts(const emesh::View& view, const Pose& pose) {
    auto refuse = [](const std::string& what) { throw std::invalid_argument("pose_mesh: " + what); };
    const size_t v = view.vertices.size, r = view.render_vertices.size, t = view.morph_targets.size;
    const size_t k = view.influences_per_vertex;
    if (view.bind.size != v) refuse("BIND has " + std::to_string(view.bind.size) + " vertices, VERT " + std::to_string(v));
    if (k < 1 || k > emesh::kMaxInfluences || view.skin.size != v * k)
        refuse("SKIN has " + std::to_string(view.skin.size) + " influences for " + std::to_string(v) + " vertices of " +
               std::to_string(k));
    if (!view.morph_deltas.empty() && view.morph_deltas.size != t * v)
        refuse("MRPH has " + std::to_string(view.morph_deltas.size) + " deltas, not targets x vertices");
    if (pose.morph_weights.size() != t)
        refuse("the pose has " + std::to_string(pose.morph_weights.size()) + " morph weights for " +
               std::to_string(t) + " targets");
    if (r == 0) return;
    if (view.render_map.size != r || view.render_bind_normals.size != r)
        refuse("RMAP or RBND is not as long as RVTX");
    if (!view.render_morph_deltas.empty() && view.render_morph_deltas.size != t * r)
        refuse("RMPH has " + std::to_string(view.render_morph_deltas.size) + " deltas, not targets x render vertices");
    for (size_t i = 0; i < r; ++i) {
        if (view.render_map[i] >= v) refuse("RMAP entry " + std::to_string(i) + " is past VERT");
    }
}

// The targets whose weight is not 0: most of a clip's frames drive few of them.
std::vector<ActiveTarget> active_targets(const Pose& pose) {
    std::vector<ActiveTarget> active;
    for (size_t k = 0; k < pose.morph_weights.size(); ++k) {
        if (pose.morph_weights[k] != 0.0f) active.push_back({k, pose.morph_weights[k]});
    }
    return active;
}

glm::dvec3 vec(const float xyz[3]) { return glm::dvec3(xyz[0], xyz[1], xyz[2]); }

// cof(M) · n for M's upper 3x3 with columns a, b, c: cof(M) = det(M) · M^-T has the columns
// b × c, c × a, a × b (no inverse, so a singular M, a joint scaled to 0, needs no special case).
glm::dvec3 cofactor_times(const glm::dmat4& m, const glm::dvec3& n) {
    const glm::dvec3 a(m[0]), b(m[1]), c(m[2]);
    return glm::cross(b, c) * n.x + glm::cross(c, a) * n.y + glm::cross(a, b) * n.z;
}

// A posed normal at unit length. A joint scaled to 0 (glTF's way to hide a part) leaves no
// normal to transform: then the unskinned direction, which is as good as any on a point.
void store_normal(const glm::dvec3& posed, const glm::dvec3& unskinned, float out[3]) {
    const double length = glm::length(posed);
    glm::dvec3 n = posed;
    if (length > 0 && std::isfinite(length)) {
        n /= length;
    } else {
        const double fallback = glm::length(unskinned);
        n = fallback > 0 ? unskinned / fallback : unskinned;
    }
    for (int i = 0; i < 3; ++i) out[i] = float(n[i]);
}

class Skinner {
public:
    Skinner(const emesh::View& view, const Pose& pose) : view_(view) {
        skin_.reserve(pose.skin.size());
        for (const glm::mat4& m : pose.skin) skin_.push_back(glm::dmat4(m));
    }
    // Σ_i w_i · S_{j_i} over welded vertex v's influences.
    glm::dmat4 blended(size_t v) const {
        glm::dmat4 m(0.0);
        const size_t k = view_.influences_per_vertex;
        for (size_t i = 0; i < k; ++i) {
            const emesh::Influence& influence = view_.skin[v * k + i];
            if (influence.weight == 0.0f) continue;  // SKIN's unused pairs are (0, 0.0)
            if (influence.joint >= skin_.size())
                throw std::invalid_argument("pose_mesh: vertex " + std::to_string(v) + " names joint " +
                                            std::to_string(influence.joint) + " of " + std::to_string(skin_.size()));
            m += double(influence.weight) * skin_[influence.joint];
        }
        return m;
    }

private:
    const emesh::View& view_;
    std::vector<glm::dmat4> skin_;
};

}  // namespace

PosedMesh pose_mesh(const emesh::View& view, const Pose& pose) {
    PosedMesh out;
    if (!view.animated()) {  // a still file: its rest pose is all there is
        out.vertices.assign(view.vertices.begin(), view.vertices.end());
        out.render_vertices.assign(view.render_vertices.begin(), view.render_vertices.end());
        return out;
    }
    check_counts(view, pose);
    const size_t v_count = view.vertices.size, r_count = view.render_vertices.size;
    const std::vector<ActiveTarget> targets = active_targets(pose);
    const Skinner skinner(view, pose);

    out.vertices.resize(v_count);
    for (size_t v = 0; v < v_count; ++v) {
        glm::dvec3 b = vec(view.bind[v].position), nb = vec(view.bind[v].normal);
        if (!view.morph_deltas.empty()) {
            for (const ActiveTarget& t : targets) {
                const emesh::Vertex& delta = view.morph_deltas[t.index * v_count + v];
                b += t.weight * vec(delta.position);
                nb += t.weight * vec(delta.normal);
            }
        }
        const glm::dmat4 m = skinner.blended(v);
        const glm::dvec3 p(m * glm::dvec4(b, 1.0));  // skin matrices are affine: w stays 1
        for (int i = 0; i < 3; ++i) out.vertices[v].position[i] = float(p[i]);
        store_normal(cofactor_times(m, nb), nb, out.vertices[v].normal);
    }

    out.render_vertices.resize(r_count);
    size_t blended_for = size_t(-1);  // RMAP is in order: a welded vertex's render vertices follow each other
    glm::dmat4 m(1.0);
    for (size_t r = 0; r < r_count; ++r) {
        const size_t v = view.render_map[r];
        if (v != blended_for) {
            m = skinner.blended(v);
            blended_for = v;
        }
        glm::dvec3 nb = vec(view.render_bind_normals[r].xyz);
        if (!view.render_morph_deltas.empty()) {
            for (const ActiveTarget& t : targets) nb += t.weight * vec(view.render_morph_deltas[t.index * r_count + r].xyz);
        }
        emesh::Vertex& posed = out.render_vertices[r];
        // Bit for bit its welded vertex's position, as RVTX is VERT's (SPEC.md).
        for (int i = 0; i < 3; ++i) posed.position[i] = out.vertices[v].position[i];
        store_normal(cofactor_times(m, nb), nb, posed.normal);
    }
    return out;
}

}  // namespace inkfin::anim
