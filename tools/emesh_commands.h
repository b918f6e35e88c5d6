// emesh_commands.h — the subcommands of the `emesh` tool, one file each.
#pragma once

#include <string>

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
// Writes the mesh as an OBJ to `output` atomically, or to standard output for "-"; an error
// names `output`.
int run_export(const std::string& path, const emesh::View& view, const std::string& output);

}  // namespace emesh_tool
