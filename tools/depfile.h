// depfile.h — `inkbake --depfile FILE`: the files a bake read, in the Makefile rule syntax that
// Ninja, Make and CMake's add_custom_command(DEPFILE) read, so a build re-bakes an asset when
// any file it is made from changes (a glTF's .bin as well as the .gltf).
#pragma once

#include <string>
#include <vector>

namespace inkbake {

// `target: input input ...` and a newline, each path escaped for Make: a space or a '#' takes a
// backslash, '$' is doubled ("$$"), and a backslash before either takes another.
std::string depfile_rule(const std::string& target, const std::vector<std::string>& inputs);

// The path as Make reads it back (one word of a rule).
std::string make_escaped(const std::string& path);

}  // namespace inkbake
