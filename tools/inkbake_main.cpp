// inkbake — converts OBJ, PLY, OFF, STL, glTF and GLB into an .emesh edge-mesh file.
//
// Exit codes (the command-line contract): 0 ok, 1 usage, 2 I/O, 3 invalid input, 4 internal.
// Errors go to stderr as "inkbake: error: <file>: <what>". On failure the output file is not
// created and an existing one is left untouched (the writer replaces it atomically).
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "bake.h"
#include "smoothed_normals.h"
#include "depfile.h"
#include "fail.h"
#include "gltf_buffer_inputs.h"
#include "importers.h"
#include "number_check.h"
#include "progress.h"
#include "huge_pages.h"
#include "output_path.h"
#include "truncation_guard.h"
#include "version.h"

namespace {

using inkfin::fail;

std::string base_name(const std::string& path) {
    size_t slash = path.rfind('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
}

double ms_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

void print_stats(const std::string& output, const inkbake::BakedMesh& m, double import_ms, double bake_ms,
                 double write_ms) {
    const inkbake::BakeStats& s = m.stats;
    printf("%s\n", output.c_str());
    printf("  input       %llu positions, %llu polygons\n", (unsigned long long)s.input_positions,
           (unsigned long long)s.input_polygons);
    printf("  vertices    %zu (welded from %llu)\n", m.vertices.size(), (unsigned long long)s.welded_positions);
    printf("  triangles   %zu (%llu degenerate dropped, %llu quads re-split to keep diagonals apart)\n",
           m.triangles.size(), (unsigned long long)s.degenerate_dropped, (unsigned long long)s.resplit_quads);
    printf("  edges       %zu: %llu boundary, %llu non-manifold, %llu crease, %llu diagonal\n", m.edges.size(),
           (unsigned long long)s.boundary_edges, (unsigned long long)s.nonmanifold_edges,
           (unsigned long long)s.crease_edges, (unsigned long long)s.diagonal_edges);
    printf("  orientation %llu components, %llu inconsistent edges found, %llu triangles flipped, %llu remain\n",
           (unsigned long long)s.components, (unsigned long long)s.inconsistent_edges_found,
           (unsigned long long)s.flipped_triangles, (unsigned long long)s.inconsistent_edges);
    printf("  normals     %llu given, %llu computed, %llu fallback\n", (unsigned long long)s.given_normals_used,
           (unsigned long long)s.computed_normals, (unsigned long long)s.fallback_normals);
    printf("  creases     %llu above the angle, %llu of them on long runs, %llu hard normal edges\n",
           (unsigned long long)s.angle_crease_edges, (unsigned long long)s.run_crease_edges,
           (unsigned long long)s.hard_normal_edges);
    if (!m.smoothed_normals.empty()) {
        const size_t levels = m.smoothed_normals.size() / (m.render_vertices.empty() ? m.vertices.size() : m.render_vertices.size());
        printf("  simplify    smoothed normals at %zu scale%s (SNRM)\n", levels, levels == 1 ? "" : "s");
    }
    if (m.render_vertices.empty())
        printf("  render      none: every vertex has one normal (%s)\n",
               m.smoothed_normals.empty() ? "CREASE is the plain angle rule" : "CREASE is the run rule: a 1.3 file");
    else
        printf("  render      %zu vertices: %llu welded vertices have more than one normal\n", m.render_vertices.size(),
               (unsigned long long)s.split_vertices);
    if (s.subdivision_input_faces)
        printf("  subdivision %llu faces -> %llu faces, %llu edges kept sharp (creases, non-manifold) besides the "
               "boundary; %llu given normals dropped (recomputed on the refined surface)\n",
               (unsigned long long)s.subdivision_input_faces, (unsigned long long)s.subdivision_output_faces,
               (unsigned long long)s.sharp_edges, (unsigned long long)s.dropped_given_normals);
    if (!m.field.empty())
        printf("  field       %zu samples, %llu vertices without a solved direction (given their k1 direction)\n",
               m.field.size(), (unsigned long long)s.field_undirected_vertices);
    if (!m.seeds.empty())
        printf("  seeds       %zu, closest two %.6g apart\n", m.seeds.size(), s.seed_spacing);
    if (!m.animation.empty())
        printf("  animation   %zu joints (%u influences a vertex), %zu morph targets, %zu clips; %llu source vertices "
               "welded with other skin or morph data (the first kept)\n",
               m.animation.joints.size(), m.animation.influences, m.animation.targets.size(), m.animation.clips.size(),
               (unsigned long long)s.animation_differing_sources);
    printf("  time        import %.1f ms, bake %.1f ms, write %.1f ms\n", import_ms, bake_ms, write_ms);
    printf("  stages     ");
    for (const inkbake::StageTime& t : m.stage_times) printf(" %s %.1f ms", t.stage, t.ms);
    printf("\n");
}

int run(int argc, char** argv) {
    CLI::App app{"inkbake: bake a mesh (OBJ, PLY, OFF, STL, glTF, GLB with Draco) into an .emesh edge-mesh file",
                 "inkbake"};
    std::string input, output, depfile;
    inkbake::BakeOptions options;
    std::string up = "y";
    bool keep_orientation = false, verbose = false, quiet = false;
    app.add_option("input", input, "Mesh to read: .obj .ply .off .stl .gltf .glb")->required()->group("Basics");
    app.add_option("-o,--output", output, "The .emesh file to write (replaced atomically)")->required()->group("Basics");
    app.add_option("--depfile", depfile,
                   "Also write FILE.d: the files the bake read (the input, a glTF's buffers) as a Makefile rule, "
                   "for build systems (Ninja, Make, CMake's inkfin_bake)")
        ->type_name("FILE.d")
        ->group("Basics");
    app.add_flag("-v,--verbose", verbose, "Print statistics and timings to stdout")->group("Basics");
    app.add_flag("-q,--quiet", quiet, "No warnings, no progress bar")->group("Basics");
    app.set_version_flag("--version", inkfin::version_text("inkbake", inkfin::EmeshUse::writes),
                         "Print the version, the .emesh versions written and read, and the build's revision");
    app.add_option("--weld", options.weld_epsilon,
                   "Weld positions closer than EPS (default: 0, bit-identical positions only)")
        ->check(inkfin::cli::number_at_least(0))
        ->type_name("EPS")
        ->group("Geometry");
    app.add_option("--up", up, "Up axis of the input; z turns a Z-up model to inkfin's Y-up (default: y)")
        ->check(CLI::IsMember({"y", "z"}))
        ->group("Geometry");
    app.add_option("--crease-angle", options.crease_angle_deg,
                   "Edges with a dihedral angle above DEG may be creases (default: 40, range 0 to 180): hard "
                   "edges of the shading, sharp under --subdivide")
        ->check(inkfin::cli::number_from(0, 180))
        ->type_name("DEG")
        ->group("Geometry");
    app.add_option("--crease-min-run", options.crease_min_run,
                   "...if they lie on a roughly straight run of such edges at least R model radii long "
                   "(default: 0.2; 0: every edge above the angle), which keeps scan noise smooth")
        ->check(inkfin::cli::number_at_least(0))
        ->type_name("R")
        ->group("Geometry");
    app.add_flag("--keep-orientation", keep_orientation,
                 "Keep the input's triangle winding (default: make it consistent, outward when closed)")
        ->group("Geometry");
    std::string scheme = "catmark";
    app.add_option("--subdivide", options.subdivide_levels,
                   "Subdivide the mesh N times with OpenSubdiv before building edges (default: 0, range 0 to 8; "
                   "creases above --crease-angle and boundaries stay sharp)")
        ->check(inkfin::cli::whole_from(0, 8))
        ->type_name("N")
        ->group("Subdivision");
    app.add_option("--scheme", scheme, "Subdivision scheme: catmark (Catmull-Clark), loop (triangles) or bilinear "
                                       "(default: catmark)")
        ->check(CLI::IsMember({"catmark", "loop", "bilinear"}))
        ->group("Subdivision");
    app.add_flag("--field", options.field,
                 "Bake principal curvatures and a smooth direction field aligned to them (FELD section)")
        ->group("Surface analysis");
    app.add_option("--field-symmetry", options.field_symmetry,
                   "2: a line field (for strokes), 4: a cross field (for hatching) (default: 2)")
        ->check(inkfin::cli::whole_one_of({2, 4}))
        ->type_name("N")
        ->group("Surface analysis");
    app.add_option("--field-smoothing", options.field_smoothing,
                   "Smoothing length of the field as a fraction of sqrt(surface area) (default: 0.1, range 0.001 to 10)")
        ->check(inkfin::cli::number_from(0.001, 10))
        ->type_name("F")
        ->group("Surface analysis");
    app.add_option("--marks", options.marks,
                   "Bake COUNT blue-noise seed points for marks (SEED section) (default: 0, range 0 to 1000000)")
        ->check(inkfin::cli::whole_from(0, 1000000))
        ->type_name("COUNT")
        ->group("Surface analysis");
    bool simplify = false;
    std::string simplify_scales_text;
    app.add_flag("--simplify", simplify,
                 "Bake normals smoothed over the surface (SNRM section), for inkview --simplify: large, simple "
                 "black shapes on noisy scans; hard edges stay hard (default scales: 0.02,0.05,0.12 model radii)")
        ->group("Surface analysis");
    app.add_option("--simplify-scales", simplify_scales_text,
                   "Comma-separated smoothing scales in model radii, increasing, 1 to 8 of them, each above 0 and "
                   "at most 10 (implies --simplify)")
        ->type_name("S1,S2,...")
        ->group("Surface analysis");
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        inkfin::fail_without_file(inkfin::kExitUsage, std::string(e.what()) + " (see --help)");
        return inkfin::kExitUsage;
    }
    if (app.count("--simplify-scales") > 0) {
        std::string problem;
        if (!inkbake::parse_simplify_scales(simplify_scales_text, options.simplify_scales, problem)) {
            inkfin::fail_without_file(inkfin::kExitUsage, "--simplify-scales " + simplify_scales_text + ": " + problem +
                                                              " (see --help)");
            return inkfin::kExitUsage;
        }
    } else if (simplify) {
        options.simplify_scales = inkbake::kDefaultSimplifyScales;
    }
    options.up = up == "z" ? inkbake::UpAxis::z : inkbake::UpAxis::y;
    options.fix_orientation = !keep_orientation;
    options.scheme = scheme == "loop"       ? inkbake::SubdivisionScheme::loop
                     : scheme == "bilinear" ? inkbake::SubdivisionScheme::bilinear
                                            : inkbake::SubdivisionScheme::catmark;

    // The output is checked before anything is read or baked (output_path.h): never an input,
    // never a device, FIFO or folder, always a .emesh; a symlink is written through.
    if (emesh::is_standard_output(output))
        return fail(inkfin::kExitUsage, output, "a .emesh file cannot be written to standard output (it is meant to be mapped); "
                                    "name a file with -o");
    std::vector<std::string> inputs = inkbake::gltf_buffer_inputs(input);  // a glTF's .bin files
    inputs.insert(inputs.begin(), input);
    if (const emesh::OutputRefusal refusal = emesh::check_output(output, inputs, {".emesh"}))
        return fail(refusal.exit_code(), output, refusal.message);
    if (!depfile.empty()) {
        if (emesh::is_standard_output(depfile))
            return fail(inkfin::kExitUsage, depfile, "--depfile needs a file name (a build system reads it back)");
        std::vector<std::string> read_or_written = inputs;
        read_or_written.push_back(output);
        if (const emesh::OutputRefusal refusal = emesh::check_output(depfile, read_or_written, {".d"}))
            return fail(refusal.exit_code(), depfile, refusal.message);
    }

    inkfin::Progress progress(!quiet);
    auto t0 = std::chrono::steady_clock::now();
    progress.update("read", 0.0);
    inkbake::PolygonSoup soup;
    if (inkbake::ImportError e = inkbake::import_any(input, soup)) {
        progress.finish();
        return fail(e.kind == inkbake::ImportError::io ? inkfin::kExitIo : inkfin::kExitInvalidFile, input, e.message);
    }
    const double import_ms = ms_since(t0);

    auto t1 = std::chrono::steady_clock::now();
    inkbake::BakedMesh mesh;
    inkbake::BakeError be =
        inkbake::bake(std::move(soup), options, mesh, [&](const char* s, double f) { progress.update(s, 0.1 + 0.8 * f); });
    progress.finish();
    if (!quiet)
        for (const std::string& w : mesh.warnings) fprintf(stderr, "inkbake: warning: %s: %s\n", input.c_str(), w.c_str());
    if (be) return fail(inkfin::kExitInvalidFile, input, be.message);
    const double bake_ms = ms_since(t1);

    auto t2 = std::chrono::steady_clock::now();
    const std::string meta = inkbake::bake_metadata(base_name(input), options, mesh);
    if (emesh::Error e = inkbake::write_baked(output, mesh, meta)) return fail(inkfin::kExitIo, output, e.message);
    // After the .emesh: a build that sees the rule also finds the file it names.
    if (!depfile.empty()) {
        const std::string rule = inkbake::depfile_rule(output, inputs);
        if (emesh::Error e = emesh::write_atomically(
                depfile, [&](int fd) { return emesh::write_stream(fd, rule.data(), rule.size()); }))
            return fail(inkfin::kExitIo, depfile, e.message);
    }
    if (verbose) print_stats(output, mesh, import_ms, bake_ms, ms_since(t2));
    return inkfin::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
    inkfin::set_program_name("inkbake");
    inkfin::reexec_with_huge_pages(argv);  // big meshes: far fewer page faults (huge_pages.h)
    emesh::install_truncation_guard();      // big inputs are mapped: a truncation is an error, not SIGBUS
    try {
        return run(argc, argv);
    } catch (const std::bad_alloc&) {
        return inkfin::fail_without_file(inkfin::kExitInternal, "out of memory");
    } catch (const std::exception& e) {
        return inkfin::fail_without_file(inkfin::kExitInternal, std::string("internal: ") + e.what());
    }
}
