// file_bytes.h — how an importer gets at its input: the whole file as one buffer, read once.
//
// Every importer parses from memory: one read is faster than streaming, and a parser that sees
// the total size can check a header's counts against the bytes that are really there before it
// reserves anything.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "emesh.h"
#include "polygon_soup.h"

namespace inkbake {

// A whole file in memory. A regular file of 1 MiB or more is mapped, not read: its bytes are
// already in the page cache, and reading them would first make the kernel zero as much fresh
// memory and then copy into it (for a 500 MB OBJ that was a fifth of the whole bake). Anything
// else (small files, pipes) is read into a buffer that, unlike a std::string, is not zero-filled
// first.
class FileBytes {
public:
    std::string_view view() const {
        if (mapped_.data()) return {reinterpret_cast<const char*>(mapped_.data()), mapped_.size()};
        return {data_.get(), size_};
    }
    // For a mapped file: whether it was truncated or rewritten while it was parsed (what was
    // parsed is then not the file). Programs install emesh::install_truncation_guard() (support/) so a
    // truncation reads zeros and is reported here, instead of killing the process.
    ImportError check_unchanged() const;

private:
    friend ImportError read_file_bytes(const std::string& path, FileBytes& bytes);
    emesh::MappedFile mapped_;
    std::unique_ptr<char[]> data_;
    size_t size_ = 0;
};

// Reads or maps all of `path` into `bytes`. Failures are ImportError::io, e.g. "cannot open: No
// such file or directory", "cannot read: Is a directory".
ImportError read_file_bytes(const std::string& path, FileBytes& bytes);
ImportError read_file_bytes(const std::string& path, std::string& bytes);

// Reads at most `max_bytes` from the start of `path`, and its total size (what a format sniffer
// needs; a binary STL is recognised by its size).
ImportError read_file_head(const std::string& path, size_t max_bytes, std::string& head,
                           uint64_t& file_size);

// Text formats sometimes arrive with a byte-order mark. Sets `text` to `bytes` without a UTF-8
// BOM, or, for UTF-16 LE or BE text (with its BOM), to its UTF-8 conversion kept in `converted`,
// so the parsers only ever see bytes. Fails (invalid) on UTF-16 with an odd number of bytes,
// and on a NUL byte: text never holds one, so a binary file was given a text format's name.
ImportError decode_text(std::string_view bytes, std::string& converted, std::string_view& text);

// The frame every importer runs in: reads `path`, runs `parse` on its bytes, and turns
// exceptions, std::bad_alloc above all, into error values. On failure `out` is put back as it
// was, so a failed import never leaves half a file in the soup.
using ParseBytes = ImportError (*)(std::string_view bytes, PolygonSoup& out);
ImportError import_file(const std::string& path, PolygonSoup& out, ParseBytes parse);

inline ImportError invalid_input(std::string message) {
    return ImportError{ImportError::invalid, std::move(message)};
}

}  // namespace inkbake
