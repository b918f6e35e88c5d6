// bench_floor — the floors the benchmark compares inkfin against, each timed in-process so that
// process start-up does not blur them:
//
//   bench_floor read FILE RUNS      read(2) the whole file from the page cache into memory
//   bench_floor tinyobj FILE RUNS   Debian's tinyobjloader parsing the OBJ (no triangulation):
//                                   the least any OBJ converter must spend
//
// Prints one line: "<what> median_ms <m> min_ms <m> runs <n> bytes <n>" (and triangles for
// tinyobj), for scripts/bench.py to read.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#ifdef INKFIN_HAVE_TINYOBJLOADER
#include <tiny_obj_loader.h>
#endif

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Reads the file once; returns the bytes read (0 on failure).
size_t read_whole_file(const char* path, std::vector<char>& buffer) {
    const int fd = open(path, O_RDONLY | O_CLOEXEC);
    if (fd < 0) return 0;
    const off_t size = lseek(fd, 0, SEEK_END);
    buffer.resize(size_t(size));
    size_t done = 0;
    while (done < buffer.size()) {
        const ssize_t n = pread(fd, buffer.data() + done, buffer.size() - done, off_t(done));
        if (n <= 0) break;
        done += size_t(n);
    }
    close(fd);
    return done;
}

void report(const char* what, std::vector<double> times, size_t bytes, size_t triangles) {
    std::sort(times.begin(), times.end());
    std::printf("%s median_ms %.3f min_ms %.3f runs %zu bytes %zu triangles %zu\n", what, times[times.size() / 2],
                times.front(), times.size(), bytes, triangles);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::fprintf(stderr, "usage: bench_floor read|tinyobj FILE RUNS\n");
        return 1;
    }
    const std::string what = argv[1];
    const char* path = argv[2];
    const int runs = std::max(1, std::atoi(argv[3]));
    std::vector<double> times;
    if (what == "read") {
        std::vector<char> buffer;
        size_t bytes = read_whole_file(path, buffer);  // warm the page cache
        for (int i = 0; i < runs; ++i) {
            std::vector<char> fresh;  // fresh memory each time, as a program that starts would have
            const auto start = Clock::now();
            bytes = read_whole_file(path, fresh);
            times.push_back(ms_since(start));
        }
        if (bytes == 0) {
            std::fprintf(stderr, "bench_floor: error: %s: cannot read\n", path);
            return 2;
        }
        report("read", times, bytes, 0);
        return 0;
    }
    if (what == "tinyobj") {
#ifdef INKFIN_HAVE_TINYOBJLOADER
        size_t triangles = 0;
        for (int i = 0; i < runs; ++i) {
            tinyobj::ObjReaderConfig config;
            config.triangulate = false;
            config.vertex_color = false;
            tinyobj::ObjReader reader;
            const auto start = Clock::now();
            const bool ok = reader.ParseFromFile(path, config);
            times.push_back(ms_since(start));
            if (!ok) {
                std::fprintf(stderr, "bench_floor: error: %s: %s\n", path, reader.Error().c_str());
                return 3;
            }
            triangles = 0;
            for (const tinyobj::shape_t& shape : reader.GetShapes())
                for (unsigned char corners : shape.mesh.num_face_vertices) triangles += corners >= 3 ? corners - 2 : 0;
        }
        report("tinyobj", times, 0, triangles);
        return 0;
#else
        std::fprintf(stderr, "bench_floor: error: built without tinyobjloader (Debian: libtinyobjloader-dev)\n");
        return 4;
#endif
    }
    std::fprintf(stderr, "bench_floor: error: unknown floor '%s'\n", what.c_str());
    return 1;
}
