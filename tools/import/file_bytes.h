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

#include "polygon_soup.h"

namespace inkbake {

// A whole file in memory. Unlike a std::string it is not zero-filled before the file is read
// into it: touching fresh memory twice costs more than parsing it (measured on a 2.4 MB OBJ).
class FileBytes {
public:
    std::string_view view() const { return {data_.get(), size_}; }

private:
    friend ImportError read_file_bytes(const std::string& path, FileBytes& bytes);
    std::unique_ptr<char[]> data_;
    size_t size_ = 0;
};

// Reads all of `path` into `bytes`. Failures are ImportError::io, e.g. "cannot open: No such
// file or directory", "cannot read: Is a directory".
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
