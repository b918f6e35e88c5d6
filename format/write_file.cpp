// write_file.cpp — write_file_atomic(): the sections written to disk in pieces, on every core,
// hashed on the way, then the header and table.
//
// A big bake's write is bounded by memory traffic, not by the disk: copying into the page cache,
// hashing, and (for generated sections) building the bytes at all. So the file is cut into
// pieces of a few MiB that threads take in order; each piece is built (if generated), written,
// handed to the kernel's writeback at once (so the final fsync has little left to wait for), and
// then added to its section's hash. A section's hash must see its pieces in order, so a thread
// whose piece is next in line hashes it and the others wait their turn: hashing runs at several
// GB/s, far faster than the rest, so the turn is short.
//
// The threads stay here, in the file contract, and not with the programs' plumbing (support/):
// the pieces' hashing order is what makes a section's hash, so scheduling them is part of
// writing the file. The library reads no environment: how many threads is WriteInput::threads
// (inkbake fills it from INKFIN_THREADS, support/thread_count.h); 0 means one per core, at most 8.
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <condition_variable>
#include <cstring>
#include <memory>
#include <mutex>
#include <new>
#include <thread>

#include "write_layout.h"

namespace emesh {
namespace {

constexpr size_t kPieceBytes = size_t(4) << 20;

struct Piece {
    size_t section;
    uint64_t first, count;  // elements of the section
    uint64_t file_offset;
    size_t index;           // the piece's place within its section, for the hash order
};

std::vector<Piece> cut_into_pieces(const WriteInput& input, const Layout& layout) {
    std::vector<Piece> pieces;
    for (size_t s = 0; s < input.sections.size(); ++s) {
        const SectionSource& source = input.sections[s];
        if (source.count == 0 || source.stride == 0) continue;
        const uint64_t per_piece = std::max<uint64_t>(1, kPieceBytes / source.stride);
        size_t index = 0;
        for (uint64_t first = 0; first < source.count; first += per_piece)
            pieces.push_back({s, first, std::min(per_piece, source.count - first),
                              layout.entries[s].offset + first * source.stride, index++});
    }
    return pieces;
}

// Starts writeback of a range just written, without waiting for it. Advisory: where the call
// is missing or refused, the final fsync simply does all the work.
void start_writeback(int fd, uint64_t offset, size_t size) {
#if defined(__linux__)
    (void)sync_file_range(fd, off_t(offset), off_t(size), SYNC_FILE_RANGE_WRITE);
#else
    (void)fd, (void)offset, (void)size;
#endif
}

class PieceWriter {
public:
    PieceWriter(int fd, const WriteInput& input, std::vector<Piece> pieces)
        : fd_(fd), input_(input), pieces_(std::move(pieces)), hashes_(input.sections.size()),
          next_to_hash_(input.sections.size(), 0) {}

    // Runs on `threads` threads (this one included) until every piece is written or one fails.
    Error run(unsigned threads) {
        std::vector<Error> errors(threads);
        std::vector<std::thread> helpers;
        try {
            for (unsigned t = 1; t < threads; ++t) helpers.emplace_back([this, &errors, t] { errors[t] = drain(); });
        } catch (const std::exception&) {
            // No more threads to be had: the pieces come from a shared counter, so the threads
            // already started (or this one alone) still write them all.
        }
        errors[0] = drain();
        for (std::thread& helper : helpers) helper.join();
        for (const Error& e : errors)
            if (e) return e;
        return {};
    }

    std::vector<uint64_t> section_hashes() const {
        std::vector<uint64_t> out;
        for (const Xxh64& h : hashes_) out.push_back(h.digest());
        return out;
    }

private:
    Error drain() {
        try {
            Scratch scratch;  // for generated pieces; one per thread
            for (size_t i = next_piece_++; i < pieces_.size(); i = next_piece_++) {
                if (Error e = write_piece(pieces_[i], scratch)) return fail(e);
                if (failed_) return {};
            }
            return {};
        } catch (const std::bad_alloc&) {
            return fail({ErrorCode::io, "out of memory"});
        } catch (const std::exception& e) {  // a generator that broke its contract
            return fail({ErrorCode::io, std::string("cannot build a section: ") + e.what()});
        }
    }

    struct Scratch {
        std::unique_ptr<uint8_t[]> bytes;
        size_t capacity = 0;
    };

    Error write_piece(const Piece& piece, Scratch& scratch) {
        const SectionSource& source = input_.sections[piece.section];
        const size_t size = size_t(piece.count * source.stride);
        const uint8_t* bytes;
        if (source.data) {
            bytes = static_cast<const uint8_t*>(source.data) + piece.first * source.stride;
        } else {
            if (scratch.capacity < size) {
                scratch.bytes.reset(new uint8_t[size]);
                scratch.capacity = size;
            }
            source.generate(piece.first, piece.count, scratch.bytes.get());
            bytes = scratch.bytes.get();
        }
        if (Error e = write_all(fd_, bytes, size, piece.file_offset)) return e;
        start_writeback(fd_, piece.file_offset, size);
        // Wait for this piece's turn in its section's hash.
        std::unique_lock<std::mutex> lock(mutex_);
        turn_.wait(lock, [&] { return failed_ || next_to_hash_[piece.section] == piece.index; });
        if (failed_) return {};
        lock.unlock();
        hashes_[piece.section].update(bytes, size);  // only the piece whose turn it is gets here
        lock.lock();
        ++next_to_hash_[piece.section];
        turn_.notify_all();
        return {};
    }

    Error fail(const Error& e) {
        std::lock_guard<std::mutex> lock(mutex_);
        failed_ = true;
        turn_.notify_all();
        return e;
    }

    int fd_;
    const WriteInput& input_;
    const std::vector<Piece> pieces_;
    std::vector<Xxh64> hashes_;
    std::atomic<size_t> next_piece_{0};
    std::mutex mutex_;
    std::condition_variable turn_;
    std::vector<size_t> next_to_hash_;  // per section: index of the piece to hash next
    std::atomic<bool> failed_{false};   // set under mutex_, so waiters cannot miss it
};

unsigned writer_threads(const WriteInput& input, size_t pieces) {
    const unsigned wanted = input.threads ? input.threads : std::thread::hardware_concurrency();
    return unsigned(std::min<size_t>(std::max(1u, std::min(8u, wanted)), std::max<size_t>(1, pieces)));
}

}  // namespace

Error write_file_atomic(const std::string& path, const WriteInput& given) {
    if (Error e = check_animation_input(given)) return {e.code, "cannot write the animation sections: " + e.message};
    if (Error e = check_render_input(given)) return {e.code, "cannot write the render sections: " + e.message};
    const WriteInput input = with_render_sections(given);
    if (const SectionSource* s = section_without_payload(input))
        return {ErrorCode::io, "cannot write section " + tag_name(s->tag) + ": it has neither data nor a generator"};
    Layout layout = plan_layout(input);
    return write_atomically(path, [&](int fd) -> Error {
        if (ftruncate(fd, off_t(layout.header.file_size)) != 0)  // zero padding for free
            return {ErrorCode::io, std::string("cannot size the file: ") + std::strerror(errno)};
        std::vector<Piece> pieces = cut_into_pieces(input, layout);
        const unsigned threads = writer_threads(input, pieces.size());
        PieceWriter writer(fd, input, std::move(pieces));
        if (Error e = writer.run(threads)) return e;
        seal_layout(layout, writer.section_hashes());
        if (Error e = write_all(fd, &layout.header, sizeof(Header), 0)) return e;
        return write_all(fd, layout.entries.data(), layout.entries.size() * sizeof(SectionEntry),
                         layout.header.table_offset);
    });
}

}  // namespace emesh
