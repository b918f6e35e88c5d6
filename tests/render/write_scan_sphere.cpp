// write_scan_sphere: issue 13's test sphere (make_scan_sphere in test_meshes.h) as an OBJ with
// positions and faces only, so that inkbake computes its normals as it does for a scan.
//
//   write_scan_sphere OUT.obj [--clean]      (--clean: the same sphere without the noise)
//
// Exit codes: 0 ok, 1 usage, 2 the file cannot be written.
#include <cstdio>
#include <exception>
#include <string>

#include "test_meshes.h"

int main(int argc, char** argv) {
    const bool clean = argc == 3 && std::string(argv[2]) == "--clean";
    if (argc < 2 || argc > 3 || (argc == 3 && !clean) || std::string(argv[1]).rfind("--", 0) == 0) {
        std::fprintf(stderr, "usage: write_scan_sphere OUT.obj [--clean]\n");
        return 1;
    }
    try {
        inkfin_test::write_obj(argv[1], {inkfin_test::make_scan_sphere(!clean)});
    } catch (const std::exception& e) {
        std::fprintf(stderr, "write_scan_sphere: error: %s\n", e.what());
        return 2;
    }
    return 0;
}
