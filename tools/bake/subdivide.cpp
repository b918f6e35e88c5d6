// subdivide.cpp — OpenSubdiv's Far API: a TopologyDescriptor of the welded polygons with sharp
// creases, uniform refinement, and primvar interpolation of the positions level by level.
#include "subdivide.h"

#include <opensubdiv/far/error.h>
#include <opensubdiv/far/primvarRefiner.h>
#include <opensubdiv/far/topologyDescriptor.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "crease_runs.h"
#include "triangulate.h"
#include "vec3d.h"

namespace inkbake {
namespace {

using namespace OpenSubdiv;

// The primvar type PrimvarRefiner interpolates: a position, in double so deep levels do not
// drift.
struct RefinedPoint {
    double p[3];
    void Clear(void* = nullptr) { p[0] = p[1] = p[2] = 0; }
    void AddWithWeight(const RefinedPoint& src, float weight) {
        for (int k = 0; k < 3; ++k) p[k] += double(weight) * src.p[k];
    }
};

// OpenSubdiv reports topology problems through global callbacks, printing to stdout by default;
// the bake collects them as warnings instead (a bake runs on one thread).
std::vector<std::string>* g_osd_messages = nullptr;
void collect_osd_error(Far::ErrorType, const char* message) {
    if (g_osd_messages) g_osd_messages->push_back(std::string("OpenSubdiv: ") + message);
}
void collect_osd_warning(const char* message) {
    if (g_osd_messages) g_osd_messages->push_back(std::string("OpenSubdiv: ") + message);
}

inline bool finite(const Vec3f& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// The welded polygons OpenSubdiv is given, over compact vertex ids (used welded positions only).
struct CoarseMesh {
    std::vector<Vec3f> positions;
    std::vector<int> face_sizes;
    std::vector<Far::Index> corners;
};

// Corners welded, consecutive repeats merged; a polygon that still repeats a vertex, and every
// polygon under loop, is triangulated (degenerate triangles dropped), since OpenSubdiv needs
// simple faces and loop needs triangles.
CoarseMesh coarse_mesh(const PolygonSoup& soup, const WeldResult& weld, bool triangles_only, BakeStats& stats) {
    CoarseMesh m;
    std::vector<uint32_t> compact(weld.positions.size(), emesh::kNoIndex);
    auto corner = [&](uint32_t welded) {
        if (compact[welded] == emesh::kNoIndex) {
            compact[welded] = uint32_t(m.positions.size());
            m.positions.push_back(weld.positions[welded]);
        }
        return Far::Index(compact[welded]);
    };
    std::vector<uint32_t> ring;
    std::vector<SoupTriangle> tris;
    TriangulateScratch scratch;
    for (size_t f = 0; f < soup.polygon_count(); ++f) {
        ring.clear();
        bool ok = true;
        for (uint32_t c = soup.face_offsets[f]; c < soup.face_offsets[f + 1] && ok; ++c) {
            const uint32_t p = soup.corner_position[c];
            ok = p < soup.positions.size() && finite(soup.positions[p]);
            if (ok && (ring.empty() || ring.back() != weld.remap[p])) ring.push_back(weld.remap[p]);
        }
        if (!ok) {
            ++stats.nonfinite_faces_dropped;
            continue;
        }
        while (ring.size() > 1 && ring.back() == ring.front()) ring.pop_back();
        if (ring.size() < 3) continue;
        std::vector<uint32_t> sorted(ring);
        std::sort(sorted.begin(), sorted.end());
        const bool simple = std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
        if (simple && (!triangles_only || ring.size() == 3)) {
            m.face_sizes.push_back(int(ring.size()));
            for (uint32_t v : ring) m.corners.push_back(corner(v));
            continue;
        }
        tris.clear();
        triangulate_polygon(uint32_t(f), ring.data(), nullptr, ring.size(), weld.positions, tris, scratch);
        for (const SoupTriangle& t : tris) {
            if (t.v[0] == t.v[1] || t.v[1] == t.v[2] || t.v[2] == t.v[0]) continue;
            m.face_sizes.push_back(3);
            for (uint32_t v : t.v) m.corners.push_back(corner(v));
        }
    }
    return m;
}

// Edges to keep infinitely sharp: the creases of the coarse mesh by the bake's rule (b) (their
// two faces meet at a dihedral angle above the crease angle, on the polygons' Newell normals, and
// they lie on a long enough run, crease_runs.h) and non-manifold edges. Boundary edges are left
// to the boundary interpolation rule.
std::vector<Far::Index> sharp_edges(const CoarseMesh& m, const BakeOptions& options) {
    std::vector<Vec3d> normals(m.face_sizes.size());
    std::vector<size_t> first(m.face_sizes.size() + 1, 0);
    for (size_t f = 0; f < m.face_sizes.size(); ++f) first[f + 1] = first[f] + size_t(m.face_sizes[f]);
    struct Side {
        Far::Index lo, hi;
        uint32_t face;
        bool forward;  // the face runs lo -> hi
    };
    std::vector<Side> sides;
    sides.reserve(m.corners.size());
    for (size_t f = 0; f < m.face_sizes.size(); ++f) {
        const size_t n = size_t(m.face_sizes[f]);
        Vec3d normal;
        for (size_t k = 0; k < n; ++k) {
            const Far::Index a = m.corners[first[f] + k], b = m.corners[first[f] + (k + 1) % n];
            const Vec3f& p = m.positions[size_t(a)];
            const Vec3f& q = m.positions[size_t(b)];
            normal += Vec3d{(double(p.y) - q.y) * (double(p.z) + q.z), (double(p.z) - q.z) * (double(p.x) + q.x),
                            (double(p.x) - q.x) * (double(p.y) + q.y)};
            sides.push_back({std::min(a, b), std::max(a, b), uint32_t(f), a < b});
        }
        normals[f] = normalized(normal);
    }
    std::sort(sides.begin(), sides.end(), [](const Side& a, const Side& b) {
        return a.lo != b.lo ? a.lo < b.lo : a.hi != b.hi ? a.hi < b.hi : a.face < b.face;
    });
    const double cos_crease = std::cos(double(options.crease_angle_deg) * M_PI / 180.0);
    auto position = [&](Far::Index v) {
        const Vec3f& p = m.positions[size_t(v)];
        return Vec3d{p.x, p.y, p.z};
    };
    auto centroid = [&](uint32_t f) {
        Vec3d c;
        for (size_t k = first[f]; k < first[f + 1]; ++k) c += position(m.corners[k]);
        return (1.0 / double(first[f + 1] - first[f])) * c;
    };
    std::vector<Far::Index> pairs;
    std::vector<CreaseCandidate> candidates;
    for (size_t i = 0; i < sides.size();) {
        size_t j = i;
        while (j < sides.size() && sides[j].lo == sides[i].lo && sides[j].hi == sides[i].hi) ++j;
        if (j - i > 2) {
            pairs.push_back(sides[i].lo);
            pairs.push_back(sides[i].hi);
        } else if (j - i == 2) {
            const Side& a = sides[i];
            const Side& b = sides[i + 1];
            double c = dot(normals[a.face], normals[b.face]);
            if (a.forward == b.forward) c = -c;  // windings disagree
            if (c < cos_crease) {
                // A ridge when the other face lies below this one's plane, as build_edges' records say.
                const Vec3d p0 = position(a.lo), p1 = position(a.hi);
                const bool ridge = dot(normals[a.face], centroid(b.face) - p0) < 0;
                candidates.push_back({uint32_t(a.lo), uint32_t(a.hi), p0, p1, ridge});
            }
        }
        i = j;
    }
    // Measured in the coarse mesh's radius, as the file's header measures the baked one.
    Vec3d lo{HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi{-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (const Vec3f& p : m.positions) {
        lo = {std::min(lo.x, double(p.x)), std::min(lo.y, double(p.y)), std::min(lo.z, double(p.z))};
        hi = {std::max(hi.x, double(p.x)), std::max(hi.y, double(p.y)), std::max(hi.z, double(p.z))};
    }
    const Vec3d center = 0.5 * (lo + hi);
    double radius = 0;
    for (const Vec3f& p : m.positions) radius = std::max(radius, length(Vec3d{p.x, p.y, p.z} - center));
    const std::vector<uint8_t> kept = select_crease_runs(candidates, double(options.crease_min_run) * radius);
    for (size_t i = 0; i < candidates.size(); ++i)
        if (kept[i]) {
            pairs.push_back(Far::Index(candidates[i].v0));
            pairs.push_back(Far::Index(candidates[i].v1));
        }
    return pairs;
}

Sdc::SchemeType osd_scheme(SubdivisionScheme s) {
    switch (s) {
        case SubdivisionScheme::loop: return Sdc::SCHEME_LOOP;
        case SubdivisionScheme::bilinear: return Sdc::SCHEME_BILINEAR;
        case SubdivisionScheme::catmark: break;
    }
    return Sdc::SCHEME_CATMARK;
}

uint64_t saturating_mul(uint64_t a, uint64_t b) { return b && a > UINT64_MAX / b ? UINT64_MAX : a * b; }

}  // namespace

uint64_t predicted_subdivided_triangles(const std::vector<uint32_t>& face_offsets, int levels, SubdivisionScheme scheme) {
    // Catmull-Clark and bilinear split an n-gon into n quads, then every quad into 4; loop splits
    // every triangle into 4 (an n-gon is first triangulated into n - 2).
    uint64_t faces = 0;
    for (size_t f = 0; f + 1 < face_offsets.size(); ++f) {
        const uint64_t n = face_offsets[f + 1] - face_offsets[f];
        if (n < 3) continue;
        faces += scheme == SubdivisionScheme::loop ? (levels > 0 ? 4 * (n - 2) : n - 2) : (levels > 0 ? n : 1);
    }
    for (int l = 1; l < levels; ++l) faces = saturating_mul(faces, 4);
    return scheme == SubdivisionScheme::loop ? faces : saturating_mul(faces, 2);
}

std::string subdivide_soup(PolygonSoup& soup, const WeldResult& weld, const BakeOptions& options, BakeStats& stats) {
    const int levels = options.subdivide_levels;
    const uint64_t predicted = predicted_subdivided_triangles(soup.face_offsets, levels, options.scheme);
    if (predicted > kMaxSubdividedTriangles)
        return "--subdivide " + std::to_string(levels) + " would make about " +
               (predicted == UINT64_MAX ? std::string("more than 2^64") : std::to_string(predicted)) +
               " triangles from " + std::to_string(soup.polygon_count()) + " polygons; the limit is " +
               std::to_string(kMaxSubdividedTriangles) + " (use fewer levels)";

    const bool loop = options.scheme == SubdivisionScheme::loop;
    CoarseMesh coarse = coarse_mesh(soup, weld, loop, stats);
    if (coarse.face_sizes.empty()) return {};  // nothing to refine: the bake reports "no triangles"
    const std::vector<Far::Index> creases = sharp_edges(coarse, options);
    const std::vector<float> crease_weights(creases.size() / 2, Sdc::Crease::SHARPNESS_INFINITE);
    stats.sharp_edges = creases.size() / 2;
    stats.subdivision_input_faces = coarse.face_sizes.size();

    Far::TopologyDescriptor desc;
    desc.numVertices = int(coarse.positions.size());
    desc.numFaces = int(coarse.face_sizes.size());
    desc.numVertsPerFace = coarse.face_sizes.data();
    desc.vertIndicesPerFace = coarse.corners.data();
    desc.numCreases = int(crease_weights.size());
    desc.creaseVertexIndexPairs = creases.data();
    desc.creaseWeights = crease_weights.data();

    Sdc::Options sdc;
    // Boundary edges and corners interpolate: an open grid keeps its outline and its corners.
    sdc.SetVtxBoundaryInterpolation(Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
    using Factory = Far::TopologyRefinerFactory<Far::TopologyDescriptor>;
    std::vector<std::string> messages;
    g_osd_messages = &messages;
    Far::SetErrorCallback(collect_osd_error);
    Far::SetWarningCallback(collect_osd_warning);
    std::unique_ptr<Far::TopologyRefiner> refiner(
        Factory::Create(desc, Factory::Options(osd_scheme(options.scheme), sdc)));
    if (refiner) refiner->RefineUniform(Far::TopologyRefiner::UniformOptions(levels));
    Far::SetErrorCallback(nullptr);
    Far::SetWarningCallback(nullptr);
    g_osd_messages = nullptr;
    constexpr size_t kMaxMessages = 5;  // a broken mesh can make thousands; the first few say enough
    for (size_t i = 0; i < messages.size() && i < kMaxMessages; ++i) soup.warnings.push_back(messages[i]);
    if (!refiner) return "OpenSubdiv could not build the mesh's topology for subdivision";

    // Positions of every level, coarse first, each level after the one it refines.
    std::vector<RefinedPoint> points(size_t(refiner->GetNumVerticesTotal()));
    for (size_t i = 0; i < coarse.positions.size(); ++i)
        points[i] = {{coarse.positions[i].x, coarse.positions[i].y, coarse.positions[i].z}};
    Far::PrimvarRefiner primvars(*refiner);
    RefinedPoint* src = points.data();
    for (int level = 1; level <= levels; ++level) {
        RefinedPoint* dst = src + refiner->GetLevel(level - 1).GetNumVertices();
        primvars.Interpolate(level, src, dst);
        src = dst;
    }

    const Far::TopologyLevel& finest = refiner->GetLevel(levels);
    PolygonSoup refined;
    refined.warnings = std::move(soup.warnings);
    refined.positions.resize(size_t(finest.GetNumVertices()));
    for (size_t i = 0; i < refined.positions.size(); ++i)
        refined.positions[i] = {float(src[i].p[0]), float(src[i].p[1]), float(src[i].p[2])};
    std::vector<uint32_t> face;
    for (int f = 0; f < finest.GetNumFaces(); ++f) {
        const Far::ConstIndexArray fv = finest.GetFaceVertices(f);
        face.assign(fv.begin(), fv.end());
        refined.add_polygon(face.data(), nullptr, face.size());
    }
    stats.subdivision_output_faces = uint64_t(finest.GetNumFaces());
    for (uint32_t n : soup.corner_normal) stats.dropped_given_normals += n != kNoNormal;
    soup = std::move(refined);
    return {};
}

}  // namespace inkbake
