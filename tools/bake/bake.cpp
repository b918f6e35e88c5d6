// bake.cpp — the pipeline's order of work; each step lives in its own file.
#include "bake.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>

#include "animation_bake.h"
#include "creases.h"
#include "curvature.h"
#include "diagonals.h"
#include "direction_field.h"
#include "smoothed_normals.h"
#include "evo.h"
#include "normals.h"
#include "orientation.h"
#include "parallel.h"
#include "poisson_seeds.h"
#include "subdivide.h"
#include "topology.h"
#include "triangulate.h"
#include "weld.h"
#include "soup_animation.h"

namespace inkbake {
namespace {

// Frees a vector's memory now rather than when its owner goes away.
template <class T>
void release(std::vector<T>& v) {
    std::vector<T>().swap(v);
}

inline bool finite(const Vec3f& p) { return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z); }

// Z-up to Y-up: a rotation of -90 degrees about X, (x, y, z) -> (x, z, -y). Exact in floats.
void turn_z_up_to_y_up(std::vector<Vec3f>& vs) {
    for (Vec3f& v : vs) v = Vec3f{v.x, v.z, -v.y};
}

std::string plural(uint64_t n, const char* one, const char* many) {
    return std::to_string(n) + " " + (n == 1 ? one : many);
}

void to_floats(const Vec3d& v, float out[3]) {
    out[0] = float(v.x), out[1] = float(v.y), out[2] = float(v.z);
}

// Curvature and the direction field, as the FELD section stores them.
std::vector<emesh::FieldSample> field_samples(const BakedMesh& mesh, const BakeOptions& options, BakeStats& stats,
                                              const std::function<void(const char*)>& stage) {
    stage("curvature");
    const std::vector<PrincipalCurvature> curvature = principal_curvatures(mesh.vertices, mesh.triangles);
    stage("field");
    DirectionFieldOptions field_options;
    field_options.symmetry = options.field_symmetry;
    field_options.smoothing = options.field_smoothing;
    const DirectionField field = smooth_direction_field(mesh.vertices, mesh.triangles, curvature, field_options);
    stats.field_undirected_vertices = field.undirected;
    std::vector<emesh::FieldSample> samples(mesh.vertices.size());
    for (size_t i = 0; i < samples.size(); ++i) {
        to_floats(field.directions[i], samples[i].direction);
        to_floats(curvature[i].d1, samples[i].principal);
        samples[i].k1 = float(curvature[i].k1);
        samples[i].k2 = float(curvature[i].k2);
    }
    return samples;
}

}  // namespace

BakeError bake(PolygonSoup&& soup, const BakeOptions& options, BakedMesh& out, const ProgressFn& progress) {
    out = BakedMesh();
    // Each call ends the running stage's timer and starts the named one; repeated names add up.
    using Clock = std::chrono::steady_clock;
    Clock::time_point stage_start = Clock::now();
    const char* running = nullptr;
    auto stage = [&](const char* name, double f) {
        if (progress) progress(name, f);
        const Clock::time_point now = Clock::now();
        if (running) {
            const double ms = std::chrono::duration<double, std::milli>(now - stage_start).count();
            bool merged = false;
            for (StageTime& s : out.stage_times)
                if (std::strcmp(s.stage, running) == 0) s.ms += ms, merged = true;
            if (!merged) out.stage_times.push_back({running, ms});
        }
        running = name;
        stage_start = now;
    };
    BakeStats& st = out.stats;
    out.warnings = std::move(soup.warnings);
    st.input_positions = soup.positions.size();
    st.input_polygons = soup.polygon_count();

    std::shared_ptr<SoupAnimation> animation = std::move(soup.animation);
    if (animation && options.subdivide_levels > 0) {
        out.warnings.push_back("animation dropped: --subdivide makes new vertices, which have no skin or morph data");
        animation.reset();
    }
    if (options.up == UpAxis::z) {
        turn_z_up_to_y_up(soup.positions);
        turn_z_up_to_y_up(soup.normals);
        if (animation) turn_rig_z_up_to_y_up(*animation);
    }

    stage("weld", 0.1);
    WeldResult weld = weld_positions(soup.positions, options.weld_epsilon);
    st.welded_positions = weld.positions.size();
    // The first source position of each welded one gives it its animation data.
    std::vector<uint32_t> first_source;
    if (animation) {
        first_source.assign(weld.positions.size(), emesh::kNoIndex);
        for (size_t i = weld.remap.size(); i-- > 0;) first_source[weld.remap[i]] = uint32_t(i);
        st.animation_differing_sources = count_differing_sources(*animation, weld.remap, first_source);
    }
    for (const Vec3f& p : soup.positions)
        if (!finite(p)) ++st.nonfinite_positions;

    if (options.subdivide_levels > 0) {
        // The refined mesh replaces the input; its positions are distinct by construction, so
        // the weld below only renumbers them (and keeps every later step unchanged).
        stage("subdivide", 0.15);
        if (std::string e = subdivide_soup(soup, weld, options, st); !e.empty()) return {e};
        weld = weld_positions(soup.positions, 0.0f);
    }

    stage("triangulate", 0.25);
    std::vector<SoupTriangle> tris;
    tris.reserve(soup.corner_position.size());
    {
        TriangulateScratch scratch;
        std::vector<uint32_t> welded_corners;
        const bool has_normals = !soup.corner_normal.empty();
        for (size_t f = 0; f < soup.polygon_count(); ++f) {
            const uint32_t begin = soup.face_offsets[f], end = soup.face_offsets[f + 1];
            welded_corners.clear();
            bool ok = true;
            for (uint32_t c = begin; c < end; ++c) {
                const uint32_t p = soup.corner_position[c];
                if (p >= soup.positions.size() || !finite(soup.positions[p])) {
                    ok = false;
                    break;
                }
                welded_corners.push_back(weld.remap[p]);
            }
            if (!ok) {
                ++st.nonfinite_faces_dropped;
                continue;
            }
            triangulate_polygon(uint32_t(f), welded_corners.data(), has_normals ? soup.corner_normal.data() + begin : nullptr,
                                welded_corners.size(), weld.positions, tris, scratch);
        }
    }
    // The polygons are triangles now: give their memory back before the big arrays below are
    // made (only the given normals are still needed). On a big mesh this is a few hundred MB
    // that the topology arrays then reuse instead of faulting in fresh pages.
    release(soup.positions);
    release(soup.face_offsets);
    release(soup.corner_position);
    release(soup.corner_normal);
    if (st.nonfinite_positions)
        out.warnings.push_back("dropped " + plural(st.nonfinite_positions, "position", "positions") +
                               " with NaN or infinite coordinates and the " +
                               plural(st.nonfinite_faces_dropped, "polygon", "polygons") + " using them");

    // Degenerate triangles (a repeated welded vertex) go; the rest keep input order.
    size_t kept = 0;
    for (const SoupTriangle& t : tris) {
        if (t.v[0] == t.v[1] || t.v[1] == t.v[2] || t.v[2] == t.v[0]) {
            ++st.degenerate_dropped;
            continue;
        }
        tris[kept++] = t;
    }
    tris.resize(kept);
    if (st.degenerate_dropped)
        out.warnings.push_back("dropped " + plural(st.degenerate_dropped, "degenerate triangle", "degenerate triangles") +
                               " (a vertex repeated after welding)");
    if (tris.empty()) {
        if (st.input_polygons == 0) return {"no triangles: the file holds no faces"};
        return {"no triangles: all " + plural(st.input_polygons, "polygon is", "polygons are") +
                " degenerate or use non-finite positions"};
    }
    if (tris.size() > emesh::kNoIndex / 3) return {"too many triangles for 32-bit indices"};

    // Vertices: welded positions used by a kept triangle, in welded (input) order.
    std::vector<uint32_t> compact(weld.positions.size(), emesh::kNoIndex);
    for (const SoupTriangle& t : tris)
        for (uint32_t v : t.v) compact[v] = 0;
    out.vertices.reserve(size_t(std::count(compact.begin(), compact.end(), 0u)));
    std::vector<uint32_t> source_of_vertex;
    for (size_t i = 0; i < compact.size(); ++i) {
        if (compact[i] == emesh::kNoIndex) continue;
        compact[i] = uint32_t(out.vertices.size());
        if (animation) source_of_vertex.push_back(first_source[i]);
        emesh::Vertex v{};
        v.position[0] = weld.positions[i].x;
        v.position[1] = weld.positions[i].y;
        v.position[2] = weld.positions[i].z;
        out.vertices.push_back(v);
    }
    release(weld.positions);
    release(weld.remap);
    // The model's radius, as the header stores it: the crease runs are measured in it. A model
    // whose radius overflows floats (coordinates near 3.4e38) could only be written with an
    // infinity, which never is.
    float radius;
    {
        float lo[3], hi[3];
        emesh::compute_bounds({out.vertices.data(), out.vertices.size()}, lo, hi, radius);
        if (!std::isfinite(radius)) return {"coordinates too large: the model's radius overflows 32-bit floats"};
    }
    out.triangles.resize(tris.size());
    std::vector<uint8_t> input_edges(tris.size());
    std::vector<uint32_t> polygon_of(tris.size());
    for (size_t t = 0; t < tris.size(); ++t) {
        for (int k = 0; k < 3; ++k) tris[t].v[k] = compact[tris[t].v[k]];
        for (int k = 0; k < 3; ++k) out.triangles[t].v[k] = tris[t].v[k];
        input_edges[t] = tris[t].input_edge_mask;
        polygon_of[t] = tris[t].polygon;
    }
    release(compact);

    stage("edges", 0.45);
    EdgeGroups groups = group_edges(out.triangles, out.vertices.size());
    st.resplit_quads = resolve_diagonal_collisions(out.triangles, input_edges, polygon_of, out.vertices, groups);
    stage("orient", 0.55);
    OrientationResult orient = orient_triangles(groups, out.triangles, input_edges, out.vertices, options.fix_orientation);
    st.inconsistent_edges_found = orient.inconsistent_edges;
    st.flipped_triangles = orient.flipped;
    st.components = orient.components;
    if (orient.flipped) groups = group_edges(out.triangles, out.vertices.size());  // sides moved

    // Normals and edge records need only positions and the triangles, so they are built at the
    // same time. (The two write disjoint things: vertex normals and their own BakeStats fields
    // on one side, the edge list and the edge counts on the other.)
    stage("normals+edges", 0.65);
    run_concurrently(
        [&] { compute_vertex_normals(out.vertices, out.triangles, tris, soup.normals, st); },
        [&] { out.edges = build_edges(groups, out.triangles, input_edges, out.vertices, options.crease_angle_deg, st); });

    // Creases and the render vertices they split (creases.h). Needs the edges' angle flags.
    stage("creases", 0.75);
    {
        RenderVertices render = decide_creases(out.edges, groups, out.vertices, out.triangles, orient.reversed,
                                               input_edges, tris, soup.normals, options.crease_angle_deg,
                                               double(options.crease_min_run) * double(radius),
                                               /*later_minor=*/!options.simplify_scales.empty(), st);
        out.render_vertices = std::move(render.vertices);
        out.render_map = std::move(render.map);
        out.render_triangles = std::move(render.triangles);
    }

    if (st.inconsistent_edges_found) {
        std::string what = plural(st.inconsistent_edges_found, "edge joins", "edges join") +
                           " triangles of opposite winding";
        if (options.fix_orientation)
            what += ": reversed " + plural(st.flipped_triangles, "triangle", "triangles") +
                    (st.inconsistent_edges ? ", " + std::to_string(st.inconsistent_edges) +
                                                 " remain (the surface is not orientable)"
                                           : std::string());
        out.warnings.push_back(what);
    }
    if (st.unusable_given_normals)
        out.warnings.push_back("ignored " + plural(st.unusable_given_normals, "given normal", "given normals") +
                               " that are zero, NaN or infinite (computed from the faces instead)");
    if (st.fallback_normals)
        out.warnings.push_back(plural(st.fallback_normals, "vertex has", "vertices have") +
                               " no usable normal (only zero-area triangles): set to +Y");
    if (options.field)
        out.field = field_samples(out, options, st, [&](const char* name) { stage(name, 0.85); });
    if (options.marks) {
        stage("seeds", 0.9);
        SeedPlacement placed = place_seeds(out.vertices, out.triangles, options.marks);
        st.seed_spacing = placed.min_distance;
        out.seeds = std::move(placed.seeds);
        if (out.seeds.empty()) out.warnings.push_back("no mark seeds: the surface has no area");
    }
    if (!options.simplify_scales.empty()) {
        stage("simplify", 0.95);
        const bool split = !out.render_vertices.empty();
        out.smoothed_normals = smoothed_normals(split ? out.render_vertices : out.vertices,
                                                split ? out.render_triangles : out.triangles, options.simplify_scales,
                                                double(radius));
    }
    if (animation) {
        stage("animation", 0.97);
        out.animation = bake_animation(*animation, source_of_vertex, out.vertices, out.render_vertices, out.render_map);
        if (st.animation_differing_sources)
            out.warnings.push_back(plural(st.animation_differing_sources, "source vertex", "source vertices") +
                                   " welded into a vertex with other skin or morph data: the first in source order kept");
    }
    stage("done", 1.0);
    return {};
}

emesh::Error write_baked(const std::string& path, const BakedMesh& mesh, const std::string& metadata) {
    emesh::WriteInput input;
    input.sections = {
        {emesh::kTagVertices, sizeof(emesh::Vertex), mesh.vertices.size(), mesh.vertices.data()},
        {emesh::kTagTriangles, sizeof(emesh::Triangle), mesh.triangles.size(), mesh.triangles.data()},
        {emesh::kTagEdges, sizeof(emesh::Edge), mesh.edges.size(), mesh.edges.data()},
        // Built piece by piece while the file is written, never held whole (evo.h).
        {emesh::kTagEvos, sizeof(emesh::Evo), mesh.edges.size(), nullptr,
         [&mesh](uint64_t first, uint64_t n, void* out) {
             write_evos(mesh.edges, mesh.vertices, size_t(first), size_t(n), static_cast<emesh::Evo*>(out));
         }},
        {emesh::kTagMetadata, 1, metadata.size(), metadata.data()},
    };
    // Optional sections only when baked: a plain bake of a smooth mesh stays a 1.0 file.
    if (!mesh.field.empty())
        input.sections.push_back({emesh::kTagField, sizeof(emesh::FieldSample), mesh.field.size(), mesh.field.data()});
    if (!mesh.seeds.empty())
        input.sections.push_back({emesh::kTagSeeds, sizeof(emesh::Seed), mesh.seeds.size(), mesh.seeds.data()});
    if (!mesh.smoothed_normals.empty())
        input.sections.push_back({emesh::kTagSmoothedNormals, sizeof(uint32_t), mesh.smoothed_normals.size(),
                                  mesh.smoothed_normals.data()});
    // Skins, morph targets and clips make a 1.4 file; a still source has none of them.
    const BakedAnimation& a = mesh.animation;
    if (!a.empty()) {
        auto add = [&](uint32_t tag, uint32_t stride, uint64_t count, const void* data) {
            input.sections.push_back({tag, stride, count, data});
        };
        add(emesh::kTagNodes, sizeof(emesh::Node), a.nodes.size(), a.nodes.data());
        add(emesh::kTagJoints, sizeof(emesh::Joint), a.joints.size(), a.joints.data());
        add(emesh::kTagSkin, uint32_t(sizeof(emesh::Influence)) * a.influences, mesh.vertices.size(), a.skin.data());
        add(emesh::kTagBind, sizeof(emesh::Vertex), a.bind.size(), a.bind.data());
        if (!mesh.render_vertices.empty())
            add(emesh::kTagRenderBind, sizeof(emesh::Vec3), a.render_bind.size(), a.render_bind.data());
        if (!a.targets.empty()) {
            add(emesh::kTagMorphTargets, sizeof(emesh::MorphTarget), a.targets.size(), a.targets.data());
            add(emesh::kTagMorphDeltas, sizeof(emesh::Vertex), a.morph_deltas.size(), a.morph_deltas.data());
            if (!mesh.render_vertices.empty())
                add(emesh::kTagRenderMorphDeltas, sizeof(emesh::Vec3), a.render_morph_deltas.size(), a.render_morph_deltas.data());
        }
        if (!a.clips.empty()) {
            add(emesh::kTagClips, sizeof(emesh::Clip), a.clips.size(), a.clips.data());
            add(emesh::kTagChannels, sizeof(emesh::Channel), a.channels.size(), a.channels.data());
            add(emesh::kTagSamplers, sizeof(emesh::Sampler), a.samplers.size(), a.samplers.data());
            add(emesh::kTagKeys, sizeof(float), a.keys.size(), a.keys.data());
        }
    }
    // A smooth mesh has none, and stays a 1.0 or 1.1 file byte for byte; with them it is 1.2.
    input.render_vertices = {mesh.render_vertices.data(), mesh.render_vertices.size()};
    input.render_map = {mesh.render_map.data(), mesh.render_map.size()};
    input.render_triangles = {mesh.render_triangles.data(), mesh.render_triangles.size()};
    emesh::compute_bounds({mesh.vertices.data(), mesh.vertices.size()}, input.bbox_min, input.bbox_max, input.radius);
    input.threads = bake_threads();  // INKFIN_THREADS holds for the write too
    return emesh::write_file_atomic(path, input);
}

}  // namespace inkbake
