// import_timing.cpp — how long import_any takes on each file given: the best of N runs.
// Not a test (timings depend on the machine); run it by hand:
//   import_timing [-n RUNS] FILE...
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "importers.h"

int main(int argc, char** argv) {
    int runs = 10;
    int first = 1;
    if (argc > 2 && std::strcmp(argv[1], "-n") == 0) {
        runs = std::max(1, std::atoi(argv[2]));
        first = 3;
    }
    if (first >= argc) {
        std::fprintf(stderr, "usage: import_timing [-n RUNS] FILE...\n");
        return 1;
    }
    for (int i = first; i < argc; ++i) {
        double best_ms = 1e300, total_ms = 0;
        size_t positions = 0, polygons = 0;
        for (int run = 0; run < runs; ++run) {
            inkbake::PolygonSoup soup;
            const auto start = std::chrono::steady_clock::now();
            const inkbake::ImportError error = inkbake::import_any(argv[i], soup);
            const double ms =
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start)
                    .count();
            if (error) {
                std::fprintf(stderr, "%s: error: %s\n", argv[i], error.message.c_str());
                return 3;
            }
            best_ms = std::min(best_ms, ms);
            total_ms += ms;
            positions = soup.positions.size();
            polygons = soup.polygon_count();
        }
        std::printf("%s: %zu positions, %zu polygons: best %.2f ms, mean %.2f ms (%d runs)\n",
                    argv[i], positions, polygons, best_ms, total_ms / runs, runs);
    }
    return 0;
}
