// emesh_commands.h — the subcommands of the `emesh` tool, one file each.
#pragma once

#include <string>

#include "emesh.h"

namespace emesh_tool {

enum Exit { kOk = 0, kUsage = 1, kIo = 2, kInvalid = 3 };

// Prints "emesh: error: <file>: <what>" and returns `code`.
int fail(int code, const std::string& file, const std::string& what);

int run_info(const std::string& path, const emesh::View& view, bool json);
// Validation reads the bytes itself: a file that open() refuses still gets every problem named.
int run_validate(const std::string& path, const emesh::MappedFile& file, bool json);
int run_dump(const std::string& path, const emesh::View& view, const std::string& kind);
// Refuses an output `emesh export` must not write (output_path.h) with the error line; kOk when
// it may. Runs before `path` is mapped.
int check_export_output(const std::string& path, const std::string& output);
// Writes the mesh as an OBJ to `output` atomically, or to standard output for "-"; an error
// names `output`.
int run_export(const std::string& path, const emesh::View& view, const std::string& output);

}  // namespace emesh_tool
