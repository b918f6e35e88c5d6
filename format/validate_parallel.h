// validate_parallel.h — runs independent validation tasks on several threads. Internal.
//
// The checks that only read (hashes, EVOs against vertices) split into tasks whose results the
// caller merges in task order, so what is reported, and which offender is named first, does not
// depend on the number of threads or on their timing.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <system_error>
#include <thread>
#include <vector>

namespace emesh::detail {

// Calls run(i) once for every i in [0, tasks), from at most 8 threads (one per core), or on the
// calling thread alone when `bytes`, the work in all, is too little to pay for starting threads.
// When a thread cannot be started, the calling thread does its share: validation never fails
// for it.
template <class Run>
void run_tasks(size_t tasks, uint64_t bytes, const Run& run) {
    constexpr uint64_t kBytesWorthAThread = uint64_t(16) << 20;
    const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
    const size_t threads = std::min<size_t>({tasks, cores, 8, size_t(bytes / kBytesWorthAThread) + 1});
    std::atomic<size_t> next{0};
    auto worker = [&] {
        for (size_t i; (i = next.fetch_add(1)) < tasks;) run(i);
    };
    std::vector<std::thread> pool;
    for (size_t t = 1; t < threads; ++t) {
        try {
            pool.emplace_back(worker);
        } catch (const std::system_error&) {
            break;
        }
    }
    worker();
    for (std::thread& t : pool) t.join();
}

}  // namespace emesh::detail
