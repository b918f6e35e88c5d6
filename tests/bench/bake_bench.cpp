// bench_bake — the stages of a bake on a generated 100k-triangle torus OBJ (the size the
// foundation issue names), and on any OBJ given with --input=PATH.
//
//   build/bin/bench_bake [--input=model.obj] [--benchmark_repetitions=5]
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string>

#include "bake.h"
#include "importers.h"
#include "test_meshes_obj.h"

namespace {

std::string g_input;

std::string make_torus_obj() {
    const std::string path = "/tmp/inkfin_bench_torus_" + std::to_string(getpid()) + ".obj";
    inkfin_test::write_torus_obj(path);  // 100,000 triangles
    return path;
}

const std::string& input() {
    static const std::string path = g_input.empty() ? make_torus_obj() : g_input;
    return path;
}

void BM_ImportObj(benchmark::State& state) {
    size_t polygons = 0;
    for (auto _ : state) {
        inkbake::PolygonSoup soup;
        if (inkbake::import_any(input(), soup)) state.SkipWithError("import failed");
        polygons = soup.polygon_count();
    }
    state.counters["polygons/s"] = benchmark::Counter(double(polygons), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_BakePipeline(benchmark::State& state) {
    inkbake::PolygonSoup original;
    inkbake::import_any(input(), original);
    size_t triangles = 0;
    for (auto _ : state) {
        state.PauseTiming();
        inkbake::PolygonSoup soup = original;
        state.ResumeTiming();
        inkbake::BakedMesh mesh;
        inkbake::bake(std::move(soup), {}, mesh);
        triangles = mesh.triangles.size();
    }
    state.counters["triangles/s"] = benchmark::Counter(double(triangles), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_WriteFile(benchmark::State& state) {
    inkbake::PolygonSoup soup;
    inkbake::import_any(input(), soup);
    inkbake::BakedMesh mesh;
    inkbake::bake(std::move(soup), {}, mesh);
    const std::string out = "/tmp/inkfin_bench_" + std::to_string(getpid()) + ".emesh";
    for (auto _ : state) inkbake::write_baked(out, mesh, "{}");
    unlink(out.c_str());
}

void BM_WholeBake(benchmark::State& state) {
    const std::string out = "/tmp/inkfin_bench_whole_" + std::to_string(getpid()) + ".emesh";
    for (auto _ : state) {
        inkbake::PolygonSoup soup;
        inkbake::import_any(input(), soup);
        inkbake::BakedMesh mesh;
        inkbake::bake(std::move(soup), {}, mesh);
        inkbake::write_baked(out, mesh, inkbake::bake_metadata("bench.obj", {}, mesh));
    }
    unlink(out.c_str());
}

BENCHMARK(BM_ImportObj)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BakePipeline)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteFile)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WholeBake)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        if (std::strncmp(argv[i], "--input=", 8) == 0) g_input = argv[i] + 8;
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    if (g_input.empty()) unlink(input().c_str());
    return 0;
}
