// verify_hashes.h — the file's hashes checked on every core while the caller does other work.
//
// emesh::open() leaves hashes to validate(), which checks them one after another with everything
// else. A viewer wants only the hashes, and wants them for free: it starts a HashCheck right
// after open(), hands the sections to the GPU meanwhile, and asks for the answer after. XXH64 is
// sequential within one stream, so the parallelism is across sections (the biggest first); the
// section table's own hash is one of the jobs.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

#include "emesh.h"

namespace emesh {

// A hash as every message and `emesh info` show it: 16 lower-case hex digits.
std::string hash_hex(uint64_t value);

class HashCheck {
public:
    // Starts hashing the header and section table and every section's payload (unknown tags
    // included) of a view that open() accepted, on up to `threads` threads (0: one per core).
    // The view's bytes must stay alive and mapped until wait() returns or the object is gone.
    explicit HashCheck(const View& view, unsigned threads = 0);
    ~HashCheck();  // waits for the threads (the bytes may be unmapped right after)
    HashCheck(const HashCheck&) = delete;
    HashCheck& operator=(const HashCheck&) = delete;

    // Hashes what no thread has taken yet on the calling thread, waits for the rest, and returns
    // ok or a hash_mismatch naming what differs: the header and table when their hash does (the
    // entries' own hashes are then not to be trusted), else the first section in table order,
    // with how many more differ. Call once.
    Error wait();

private:
    struct Job {
        const uint8_t* data;
        size_t size;
        uint64_t expected;
        uint32_t index;  // in the table; kTableJob for the header and table
        uint32_t tag;
        uint64_t actual = 0;
    };
    static constexpr uint32_t kTableJob = 0xFFFFFFFFu;
    void work();

    const uint8_t* file_ = nullptr;
    std::vector<Job> jobs_;  // the biggest first, so the longest one starts at once
    std::atomic<size_t> next_{0};
    std::vector<std::thread> threads_;
    bool waited_ = false;
};

// The same check on the calling thread and its helpers, start to end (tools, tests).
Error verify_hashes(const View& view, unsigned threads = 0);

}  // namespace emesh
