// verify_hashes.cpp — HashCheck: the table hash and the section hashes as parallel jobs.
#include "verify_hashes.h"

#include <algorithm>
#include <cstdio>
#include <system_error>

namespace emesh {
std::string hash_hex(uint64_t value) {
    char text[24];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
    return text;
}

HashCheck::HashCheck(const View& view, unsigned threads) : file_(view.base) {
    const Header& h = *view.header;
    // The table hash is computed over a copy of the header (its own field zeroed): small, but
    // a job like the others so that the caller never waits for it.
    jobs_.push_back({nullptr, 0, h.table_hash, kTableJob, 0});
    const uint8_t* table = view.base + h.table_offset;
    for (uint32_t i = 0; i < h.section_count; ++i) {
        // entry_size may exceed 48 in a later minor: the first 48 bytes are the entry (as open() reads it).
        const SectionEntry& e = *reinterpret_cast<const SectionEntry*>(table + uint64_t(i) * h.entry_size);
        jobs_.push_back({view.base + e.offset, size_t(e.size), e.hash, i, e.tag});
    }
    std::stable_sort(jobs_.begin(), jobs_.end(), [](const Job& a, const Job& b) { return a.size > b.size; });

    const unsigned cores = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
    // Each thread takes whole sections, so more threads than sections would only wait.
    const size_t wanted = std::min<size_t>(cores, jobs_.size());
    for (size_t t = 0; t < wanted; ++t) {
        try {
            threads_.emplace_back([this] { work(); });
        } catch (const std::system_error&) {
            break;  // no more threads: wait() hashes what is left on the caller's thread
        }
    }
}

HashCheck::~HashCheck() {
    for (std::thread& thread : threads_)
        if (thread.joinable()) thread.join();
}

void HashCheck::work() {
    for (size_t j; (j = next_.fetch_add(1)) < jobs_.size();) {
        Job& job = jobs_[j];
        job.actual = job.index == kTableJob ? header_table_hash(file_) : xxh64(job.data, job.size);
    }
}

Error HashCheck::wait() {
    if (waited_) return {ErrorCode::io, "HashCheck::wait() called twice"};
    waited_ = true;
    work();  // the caller helps with whatever is still unclaimed
    for (std::thread& thread : threads_) thread.join();

    const Job* first = nullptr;
    size_t differing = 0;
    for (const Job& job : jobs_) {
        if (job.actual == job.expected) continue;
        if (job.index == kTableJob)
            return {ErrorCode::hash_mismatch, "the header and section table hash to " + hash_hex(job.actual) +
                                                  ", header.table_hash says " + hash_hex(job.expected)};
        ++differing;
        if (!first || job.index < first->index) first = &job;
    }
    if (!first) return {};
    std::string message = "section " + std::to_string(first->index) + " (" + tag_name(first->tag) +
                          "): payload hash " + hash_hex(first->actual) + ", the table says " + hash_hex(first->expected);
    if (differing == 2) message += " (and 1 more section)";
    if (differing > 2) message += " (and " + std::to_string(differing - 1) + " more sections)";
    return {ErrorCode::hash_mismatch, message};
}

Error verify_hashes(const View& view, unsigned threads) {
    HashCheck check(view, threads);
    return check.wait();
}

}  // namespace emesh
