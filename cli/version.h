// version.h — the one text every program prints for --version.
#pragma once

#include <string>

namespace inkfin {

// What was built from: `git describe --always --dirty` of the source tree when it was built,
// or "unknown" outside a git checkout (a tarball). Generated at build time (revision.cpp).
extern const char* const kBuildRevision;

// Which side of the .emesh format a program is on, for the second line.
enum class EmeshUse { reads, writes };

// Two lines (no final line break), e.g.
//   inkbake 0.1.0 (revision 5ad1215-dirty)
//   .emesh format: writes 1.0 to 1.4 (the lowest minor a file's sections need), reads 1.x (1.4 and older in full)
std::string version_text(const char* program, EmeshUse use);

}  // namespace inkfin
