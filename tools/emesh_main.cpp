// emesh — inspects and validates .emesh files.
//
//   emesh info FILE [--json]        counts, bounds and sections
//   emesh validate FILE [--json]    exit 0 when valid, 3 otherwise, naming every problem
//   emesh dump FILE KIND --json     a section's contents (vertices, render_vertices, triangles,
//                                   edges, metadata, field, marks, smoothed_normals)
//   emesh export FILE OUT.obj       the mesh as a Wavefront OBJ (positions, normals, triangles);
//     [--clip NAME|INDEX] [--time T] OUT "-" is standard output; --time: posed at T seconds of
//                                   the clip (the first by default), else the rest pose
//
// Exit codes: 0 ok, 1 usage, 2 I/O, 3 invalid file.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstring>

#include "emesh_commands.h"
#include "truncation_guard.h"
#include "version.h"

namespace {

using namespace emesh_tool;

const char* const kCommands[] = {"info", "validate", "dump", "export"};
const char* const kCommandList = "info, validate, dump, export";

// The top level takes no option with a value, so its first word that is not an option is the
// command. CLI11 would call an unknown one "The following argument was not expected".
int check_command(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        if (argv[i][0] == '-') continue;
        for (const char* command : kCommands) {
            if (std::strcmp(argv[i], command) == 0) return inkfin::kExitOk;
        }
        inkfin::fail_without_file(inkfin::kExitUsage, std::string("unknown command '") + argv[i] + "' (commands: " + kCommandList + ")");
        return inkfin::kExitUsage;
    }
    return inkfin::kExitOk;
}

// The subcommand on an already mapped file.
int run_command(const std::string& path, const emesh::MappedFile& file, bool validate, bool info,
                const std::string& kind, bool json, const std::string& export_path, const ExportPose& pose) {
    if (validate) return run_validate(path, file, json);
    emesh::View view;
    if (emesh::Error e = emesh::open(file.data(), file.size(), view))
        return fail(inkfin::kExitInvalidFile, path, std::string(emesh::error_code_name(e.code)) + ": " + e.message);
    if (info) return run_info(path, view, json);
    if (!export_path.empty()) return run_export(path, view, export_path, pose);
    return run_dump(path, view, kind);
}

}  // namespace

int main(int argc, char** argv) {
    using namespace emesh_tool;
    inkfin::set_program_name("emesh");
    CLI::App app{"emesh: inspect and validate .emesh edge-mesh files", "emesh"};
    app.require_subcommand(1);
    app.set_version_flag("--version", inkfin::version_text("emesh", inkfin::EmeshUse::reads),
                         "Print the version, the .emesh versions read and the build's revision");
    std::string path, kind;
    bool json = false;
    CLI::App* info = app.add_subcommand("info", "Print counts, bounds and the section table");
    info->add_option("file", path, "The .emesh file")->required();
    info->add_flag("--json", json, "One JSON object on stdout");
    CLI::App* validate = app.add_subcommand("validate", "Check everything: structure, indices, hashes, values");
    validate->add_option("file", path, "The .emesh file")->required();
    validate->add_flag("--json", json, "One JSON object on stdout");
    CLI::App* dump = app.add_subcommand("dump", "Print a section's contents");
    dump->add_option("file", path, "The .emesh file")->required();
    dump->add_option("kind", kind,
                     "vertices, render_vertices (RVTX with the welded vertex of each; the vertices without RVTX), "
                     "triangles, edges, metadata, field (FELD), marks (SEED) or smoothed_normals (SNRM: per level, "
                     "the drawn vertices' decoded normals)")
        ->required()
        ->check(CLI::IsMember(
            {"vertices", "render_vertices", "triangles", "edges", "metadata", "field", "marks", "smoothed_normals"}));
    dump->add_flag("--json", json, "JSON output (the only format)");
    std::string export_path;
    CLI::App* exporter = app.add_subcommand("export", "Write the mesh as a Wavefront OBJ (positions, normals, triangles), at rest or posed (--time)");
    exporter->add_option("file", path, "The .emesh file")->required();
    exporter->add_option("output", export_path, "The .obj to write (replaced atomically; a symlink is written through), or - for standard output")->required();
    ExportPose export_pose;
    std::string time_text;
    CLI::Option* time_option = exporter->add_option("--time", time_text,
                                             "Pose the mesh at T seconds of the clip (clamped to its keys); "
                                             "without it, the rest pose")->type_name("T");
    exporter->add_option("--clip", export_pose.clip, "The clip --time poses, by name or index (default: the first)")
        ->type_name("NAME|INDEX")
        ->needs(time_option);
    if (check_command(argc, argv) != inkfin::kExitOk) return inkfin::kExitUsage;
    try {
        app.parse(argc, argv);
    } catch (const CLI::Success& e) {
        return app.exit(e);
    } catch (const CLI::RequiredError& e) {
        if (app.get_subcommands().empty()) {
            inkfin::fail_without_file(inkfin::kExitUsage, std::string("name a command: ") + kCommandList + " (see --help)");
        } else {
            inkfin::fail_without_file(inkfin::kExitUsage, std::string(e.what()) + " (see emesh " +
                                                              app.get_subcommands().front()->get_name() + " --help)");
        }
        return inkfin::kExitUsage;
    } catch (const CLI::ParseError& e) {
        inkfin::fail_without_file(inkfin::kExitUsage, std::string(e.what()) + " (see --help)");
        return inkfin::kExitUsage;
    }

    // A file truncated while it is read reads as zeros instead of killing the program; the
    // check after the command turns that into an I/O error (what was printed is then not to be
    // trusted, and the exit code says so).
    emesh::install_truncation_guard();
    if (*exporter) {
        if (const int refused = check_export_output(path, export_path)) return refused;
        export_pose.posed = time_option->count() > 0;
        if (export_pose.posed)
            if (const int refused = check_export_time(path, time_text, export_pose.seconds)) return refused;
    }
    emesh::MappedFile file;
    // Validation reads every byte: map all pages at once instead of faulting them in one by one.
    const auto prefault = *validate ? emesh::MappedFile::Prefault::all : emesh::MappedFile::Prefault::lazy;
    if (emesh::Error e = file.map(path, prefault)) return fail(inkfin::kExitIo, path, e.message);
    const int status = run_command(path, file, bool(*validate), bool(*info), kind, json, export_path, export_pose);
    if (emesh::Error e = file.check_unchanged()) return fail(inkfin::kExitIo, path, e.message);
    return status;
}
