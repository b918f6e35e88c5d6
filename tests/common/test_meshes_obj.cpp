#include "test_meshes_obj.h"

#include <cmath>
#include <cstdio>

namespace inkfin_test {

const char* const kCubeObj =
    "v -1 -1 -1\nv 1 -1 -1\nv -1 1 -1\nv 1 1 -1\nv -1 -1 1\nv 1 -1 1\nv -1 1 1\nv 1 1 1\n"
    "f 1 3 4 2\nf 5 6 8 7\nf 1 2 6 5\nf 3 7 8 4\nf 1 5 7 3\nf 2 4 8 6\n";

void write_torus_obj(const std::string& path, int nu, int nv) {
    FILE* f = fopen(path.c_str(), "w");
    if (!f) return;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
            fprintf(f, "v %.6f %.6f %.6f\n", (1 + 0.35 * cos(v)) * cos(u), 0.35 * sin(v), (1 + 0.35 * cos(v)) * sin(u));
        }
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const int a = i * nv + j + 1, b = (i + 1) % nu * nv + j + 1, c = (i + 1) % nu * nv + (j + 1) % nv + 1,
                      d = i * nv + (j + 1) % nv + 1;
            fprintf(f, "f %d %d %d\nf %d %d %d\n", a, b, c, a, c, d);
        }
    fclose(f);
}

}  // namespace inkfin_test
