// emesh_commands.h — the subcommands of the `emesh` tool, one file each.
#pragma once

#include <string>
#include <vector>

#include "emesh.h"
#include "fail.h"

namespace emesh_tool {


// The error line and the exit codes are the three programs' own (cli/fail.h).
using inkfin::fail;

int run_info(const std::string& path, const emesh::View& view, bool json);
// Validation reads the bytes itself: a file that open() refuses still gets every problem named.
int run_validate(const std::string& path, const emesh::MappedFile& file, bool json);
int run_dump(const std::string& path, const emesh::View& view, const std::string& kind);
// Refuses an output `emesh export` must not write (output_path.h) with the error line; inkfin::kExitOk
// when it may. Runs before `path` is mapped.
int check_export_output(const std::string& path, const std::string& output);
// `emesh export --time T [--clip NAME|INDEX]`: pose the mesh at T of the clip (the first when
// `clip` is empty), or, when !posed, the rest pose (VERT as it is).
struct ExportPose {
    bool posed = false;
    std::string clip;
    double seconds = 0;
};
// Reads --time's text into `seconds`; refuses (usage, naming `path`) what is not a finite number.
// Runs before `path` is mapped.
int check_export_time(const std::string& path, const std::string& text, double& seconds);
// The welded vertices posed as `request` says; refuses (usage, naming `path`) a still file and a
// clip the file does not have, listing its clips.
int posed_vertices(const std::string& path, const emesh::View& view, const ExportPose& request,
                   std::vector<emesh::Vertex>& vertices);
// Writes the mesh (posed as `request` says) as an OBJ to `output` atomically, or to standard
// output for "-"; an error names `output`. A refused pose writes nothing.
int run_export(const std::string& path, const emesh::View& view, const std::string& output,
               const ExportPose& request);

}  // namespace emesh_tool
