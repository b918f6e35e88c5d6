// file_bytes.cpp — reading input files whole, text encodings, and the importers' common frame.
#include "file_bytes.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <new>

namespace inkbake {
namespace {

ImportError io_error(const char* what, int error_number) {
    return ImportError{ImportError::io, std::string(what) + ": " + std::strerror(error_number)};
}

class FileDescriptor {
public:
    explicit FileDescriptor(int fd) : fd_(fd) {}
    ~FileDescriptor() {
        if (fd_ >= 0) ::close(fd_);
    }
    FileDescriptor(const FileDescriptor&) = delete;
    FileDescriptor& operator=(const FileDescriptor&) = delete;

private:
    int fd_;
};

ImportError open_regular_or_stream(const std::string& path, int& fd, struct stat& info) {
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) return io_error("cannot open", errno);
    if (::fstat(fd, &info) != 0) return io_error("cannot read", errno);
    // A directory opens fine on Linux and only fails at read(); say so up front.
    if (S_ISDIR(info.st_mode)) return io_error("cannot read", EISDIR);
    return {};
}

// The two kinds of buffer read_up_to() fills.
struct StringBuffer {
    std::string& bytes;
    char* data() { return &bytes[0]; }
    size_t capacity() const { return bytes.size(); }
    void grow(size_t capacity, size_t) { bytes.resize(capacity); }
    void finish(size_t size) { bytes.resize(size); }
};

struct UninitializedBuffer {
    std::unique_ptr<char[]>& bytes;
    size_t& size;
    size_t allocated = 0;
    char* data() { return bytes.get(); }
    size_t capacity() const { return allocated; }
    void grow(size_t capacity, size_t used) {
        std::unique_ptr<char[]> grown(new char[capacity]);  // not value-initialised: no memset
        if (used > 0) std::memcpy(grown.get(), bytes.get(), used);
        bytes = std::move(grown);
        allocated = capacity;
    }
    void finish(size_t used) { size = used; }
};

// Reads until end of file or until `buffer` holds `limit` bytes. `expected` is a size hint (the
// file may change while it is read, so the loop trusts read(), not the hint).
template <class Buffer>
ImportError read_up_to(int fd, size_t expected, size_t limit, Buffer buffer) {
    size_t used = 0;
    size_t capacity = expected < limit ? expected + 1 : limit;  // +1 sees EOF without a regrow
    buffer.grow(capacity == 0 ? 1 : capacity, 0);
    for (;;) {
        if (used == buffer.capacity()) {
            if (used >= limit) break;
            const size_t doubled = used < limit / 2 ? used * 2 : limit;
            buffer.grow(std::min(limit, std::max<size_t>(doubled, 65536)), used);
        }
        ssize_t got = ::read(fd, buffer.data() + used, buffer.capacity() - used);
        if (got < 0) {
            if (errno == EINTR) continue;
            return io_error("cannot read", errno);
        }
        if (got == 0) break;
        used += static_cast<size_t>(got);
    }
    buffer.finish(used < limit ? used : limit);
    return {};
}

void append_utf8(uint32_t code_point, std::string& out) {
    if (code_point < 0x80) {
        out += static_cast<char>(code_point);
    } else if (code_point < 0x800) {
        out += static_cast<char>(0xC0 | (code_point >> 6));
        out += static_cast<char>(0x80 | (code_point & 0x3F));
    } else if (code_point < 0x10000) {
        out += static_cast<char>(0xE0 | (code_point >> 12));
        out += static_cast<char>(0x80 | ((code_point >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (code_point & 0x3F));
    } else {
        out += static_cast<char>(0xF0 | (code_point >> 18));
        out += static_cast<char>(0x80 | ((code_point >> 12) & 0x3F));
        out += static_cast<char>(0x80 | ((code_point >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (code_point & 0x3F));
    }
}

ImportError utf16_to_utf8(std::string_view bytes, bool big_endian, std::string& text) {
    if (bytes.size() % 2 != 0) {
        return invalid_input("UTF-16 text has an odd number of bytes (" +
                             std::to_string(bytes.size()) + ")");
    }
    auto unit_at = [&](size_t i) -> uint32_t {
        const auto b0 = static_cast<unsigned char>(bytes[i]);
        const auto b1 = static_cast<unsigned char>(bytes[i + 1]);
        return big_endian ? (b0 << 8 | b1) : (b1 << 8 | b0);
    };
    text.clear();
    text.reserve(bytes.size() / 2);
    for (size_t i = 2; i < bytes.size(); i += 2) {  // 2: past the BOM
        uint32_t unit = unit_at(i);
        if (unit >= 0xD800 && unit < 0xDC00 && i + 3 < bytes.size()) {
            uint32_t low = unit_at(i + 2);
            if (low >= 0xDC00 && low < 0xE000) {
                append_utf8(0x10000 + ((unit - 0xD800) << 10) + (low - 0xDC00), text);
                i += 2;
                continue;
            }
        }
        // An unpaired surrogate can only sit in a name or comment; keep the text parseable.
        if (unit >= 0xD800 && unit < 0xE000) unit = 0xFFFD;
        append_utf8(unit, text);
    }
    return {};
}

struct SoupSizes {
    size_t positions, normals, face_offsets, corner_position, corner_normal, warnings;
};

SoupSizes sizes_of(const PolygonSoup& soup) {
    return {soup.positions.size(),       soup.normals.size(),       soup.face_offsets.size(),
            soup.corner_position.size(), soup.corner_normal.size(), soup.warnings.size()};
}

// Shrinking never allocates, so this cannot fail even after std::bad_alloc.
void restore_sizes(PolygonSoup& soup, const SoupSizes& sizes) {
    soup.positions.resize(sizes.positions);
    soup.normals.resize(sizes.normals);
    soup.face_offsets.resize(sizes.face_offsets);
    soup.corner_position.resize(sizes.corner_position);
    soup.corner_normal.resize(sizes.corner_normal);
    soup.warnings.resize(sizes.warnings);
}

}  // namespace

ImportError read_file_bytes(const std::string& path, FileBytes& bytes) {
    int fd = -1;
    struct stat info {};
    ImportError error = open_regular_or_stream(path, fd, info);
    FileDescriptor closer(fd);
    if (error) return error;
    size_t expected = S_ISREG(info.st_mode) ? static_cast<size_t>(info.st_size) : 0;
    bytes.size_ = 0;  // stays 0 if reading fails half-way
    constexpr size_t kMapAtLeast = size_t(1) << 20;
    if (S_ISREG(info.st_mode) && expected >= kMapAtLeast) {
        // Every byte is parsed, so map them all at once rather than fault page by page. If the
        // map fails (a file system without mmap), fall back to reading.
        if (!bytes.mapped_.map(path, emesh::MappedFile::Prefault::all)) {
            // map() opened the path again: a file replaced or cut in between is not this one.
            if (bytes.mapped_.size() == expected) return {};
            bytes.mapped_ = emesh::MappedFile();
            return ImportError{ImportError::io, "changed while being read: " + std::to_string(expected) +
                                                    " bytes when opened, a different file when mapped"};
        }
    }
    return read_up_to(fd, expected, static_cast<size_t>(-1),
                      UninitializedBuffer{bytes.data_, bytes.size_});
}

ImportError FileBytes::check_unchanged() const {
    if (emesh::Error e = mapped_.check_unchanged()) return ImportError{ImportError::io, e.message};
    return {};
}

ImportError read_file_bytes(const std::string& path, std::string& bytes) {
    int fd = -1;
    struct stat info {};
    ImportError error = open_regular_or_stream(path, fd, info);
    FileDescriptor closer(fd);
    if (error) return error;
    size_t expected = S_ISREG(info.st_mode) ? static_cast<size_t>(info.st_size) : 0;
    return read_up_to(fd, expected, static_cast<size_t>(-1), StringBuffer{bytes});
}

ImportError read_file_head(const std::string& path, size_t max_bytes, std::string& head,
                           uint64_t& file_size) {
    int fd = -1;
    struct stat info {};
    ImportError error = open_regular_or_stream(path, fd, info);
    FileDescriptor closer(fd);
    if (error) return error;
    error = read_up_to(fd, max_bytes, max_bytes, StringBuffer{head});
    file_size = S_ISREG(info.st_mode) ? static_cast<uint64_t>(info.st_size) : head.size();
    return error;
}

ImportError decode_text(std::string_view bytes, std::string& converted, std::string_view& text) {
    text = bytes;
    const bool little = bytes.substr(0, 2) == "\xFF\xFE";
    if (bytes.substr(0, 3) == "\xEF\xBB\xBF") {
        text.remove_prefix(3);
    } else if (little || bytes.substr(0, 2) == "\xFE\xFF") {
        if (ImportError error = utf16_to_utf8(bytes, !little, converted)) return error;
        text = converted;
    }
    if (const void* nul = std::memchr(text.data(), '\0', text.size())) {
        const auto offset = static_cast<const char*>(nul) - text.data();
        return invalid_input("not a text file (NUL byte at offset " + std::to_string(offset) + ")");
    }
    return {};
}

ImportError import_file(const std::string& path, PolygonSoup& out, ParseBytes parse) {
    const SoupSizes before = sizes_of(out);
    ImportError error;
    FileBytes bytes;
    try {
        error = read_file_bytes(path, bytes);
        if (!error) error = parse(bytes.view(), out);
    } catch (const std::bad_alloc&) {
        error = ImportError{ImportError::io, "out of memory"};
    } catch (const std::exception& e) {
        error = invalid_input(std::string("unexpected failure: ") + e.what());
    } catch (...) {
        error = invalid_input("unexpected failure");
    }
    // A file changed under its map was not the file that was parsed, whatever parse() said (or
    // threw: zeros where text was can trip a parser).
    if (ImportError changed = bytes.check_unchanged()) error = changed;
    if (error) restore_sizes(out, before);
    return error;
}

}  // namespace inkbake
