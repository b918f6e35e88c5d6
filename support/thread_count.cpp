#include "thread_count.h"

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace emesh {

unsigned thread_count(unsigned cap) {
    if (const char* forced = std::getenv("INKFIN_THREADS")) {
        const long n = std::strtol(forced, nullptr, 10);
        if (n >= 1) return unsigned(std::min(n, long(cap)));
    }
    return std::max(1u, std::min(std::thread::hardware_concurrency(), cap));
}

}  // namespace emesh
