// Opens each baked file with both installed libraries: the format library validates it, the
// render library (no GL needed to open) reports its counts.
#include <cstdio>
#include <exception>

#include <inkfin/format/emesh.h>
#include <inkfin/render.h>

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        emesh::MappedFile file;
        if (emesh::Error e = file.map(argv[i])) {
            std::fprintf(stderr, "%s: %s\n", argv[i], e.message.c_str());
            return 2;
        }
        const std::vector<emesh::Error> problems = emesh::validate(file.data(), file.size());
        try {
            const inkfin::ModelInfo info = inkfin::Model::open(argv[i]).info();
            std::printf("%s: %s, %u vertices, %u triangles, %u edges, field %s, marks %s\n", argv[i],
                        problems.empty() ? "valid" : "INVALID", info.vertices, info.triangles, info.edges,
                        info.has_field ? "yes" : "no", info.has_marks ? "yes" : "no");
        } catch (const std::exception& error) {
            std::fprintf(stderr, "%s: %s\n", argv[i], error.what());
            return 3;
        }
    }
    return 0;
}
