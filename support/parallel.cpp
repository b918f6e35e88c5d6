// parallel.cpp — see parallel.h. Plain std::thread: the pieces are few and large (a stage of a
// bake), so a pool would save nothing measurable.
#include "parallel.h"

#include "thread_count.h"

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <thread>
#include <vector>

namespace inkbake {

unsigned bake_threads() { return emesh::thread_count(16); }

void run_concurrently(const std::function<void()>& first, const std::function<void()>& second) {
    if (bake_threads() < 2) {
        first();
        second();
        return;
    }
    std::exception_ptr failure;
    std::thread helper([&] {
        try {
            second();
        } catch (...) {
            failure = std::current_exception();
        }
    });
    try {
        first();
    } catch (...) {
        helper.join();
        throw;
    }
    helper.join();
    if (failure) std::rethrow_exception(failure);
}

void parallel_chunks(size_t count, size_t min_chunk, const std::function<void(size_t begin, size_t end)>& work) {
    const size_t threads = std::min<size_t>(bake_threads(), std::max<size_t>(1, count / std::max<size_t>(min_chunk, 1)));
    if (threads <= 1) {
        if (count > 0) work(0, count);
        return;
    }
    std::vector<std::exception_ptr> failures(threads);
    std::vector<std::thread> helpers;
    auto chunk = [&](size_t i) {
        try {
            work(count * i / threads, count * (i + 1) / threads);
        } catch (...) {
            failures[i] = std::current_exception();
        }
    };
    for (size_t i = 1; i < threads; ++i) helpers.emplace_back(chunk, i);
    chunk(0);
    for (std::thread& helper : helpers) helper.join();
    for (const std::exception_ptr& failure : failures)
        if (failure) std::rethrow_exception(failure);
}

}  // namespace inkbake
