// text_scan.h — the scanning pieces the text formats share (OBJ, ASCII PLY, OFF, ASCII STL).
//
// Everything here works on spans of a buffer that the caller keeps alive and never allocates;
// it is all inline because it runs once per number of a file that may hold millions of them.
// Line breaks are LF, CR LF or a lone CR (old Mac exporters), and the last line needs none.
#pragma once

#include <charconv>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

namespace inkbake::text {

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }
inline bool is_line_break(char c) { return c == '\n' || c == '\r'; }
inline bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Physical lines of a buffer, numbered from 1.
class LineReader {
public:
    LineReader(const char* begin, const char* end) : cursor_(begin), end_(end) {}

    // The next line without its line break; false after the last one.
    bool next(std::string_view& line) {
        if (cursor_ == end_) return false;
        const char* start = cursor_;
        while (cursor_ != end_ && !is_line_break(*cursor_)) ++cursor_;
        line = std::string_view(start, static_cast<size_t>(cursor_ - start));
        if (cursor_ != end_) {
            if (*cursor_ == '\r' && cursor_ + 1 != end_ && cursor_[1] == '\n') ++cursor_;
            ++cursor_;
        }
        ++line_number_;
        return true;
    }
    size_t line_number() const { return line_number_; }  // of the line last returned
    const char* position() const { return cursor_; }     // start of the next line

private:
    const char* cursor_;
    const char* end_;
    size_t line_number_ = 0;
};

// Blank-separated words of one line.
class WordReader {
public:
    explicit WordReader(std::string_view line)
        : cursor_(line.data()), end_(line.data() + line.size()) {}

    bool next(std::string_view& word) {
        while (cursor_ != end_ && is_blank(*cursor_)) ++cursor_;
        if (cursor_ == end_) return false;
        const char* start = cursor_;
        while (cursor_ != end_ && !is_blank(*cursor_)) ++cursor_;
        word = std::string_view(start, static_cast<size_t>(cursor_ - start));
        return true;
    }
    bool at_end() {
        while (cursor_ != end_ && is_blank(*cursor_)) ++cursor_;
        return cursor_ == end_;
    }

private:
    const char* cursor_;
    const char* end_;
};

// Whitespace-separated words across lines (ASCII PLY and STL treat line breaks as blanks),
// keeping count of the line each word is on for error messages.
class StreamReader {
public:
    StreamReader(const char* begin, const char* end, size_t first_line = 1)
        : cursor_(begin), end_(end), line_(first_line), word_line_(first_line) {}

    bool next(std::string_view& word) {
        skip_whitespace();
        if (cursor_ == end_) return false;
        const char* start = cursor_;
        while (cursor_ != end_ && !is_blank(*cursor_) && !is_line_break(*cursor_)) ++cursor_;
        word = std::string_view(start, static_cast<size_t>(cursor_ - start));
        word_line_ = line_;
        return true;
    }
    // Drops what is left of the current line (a name after STL's "solid").
    void skip_rest_of_line() {
        while (cursor_ != end_ && !is_line_break(*cursor_)) ++cursor_;
    }
    // The line of the last word returned: where a value was bad, or after which the data ended.
    size_t line() const { return word_line_; }
    size_t bytes_left() const { return static_cast<size_t>(end_ - cursor_); }

private:
    void skip_whitespace() {
        while (cursor_ != end_) {
            char c = *cursor_;
            if (c == '\n' || (c == '\r' && (cursor_ + 1 == end_ || cursor_[1] != '\n'))) {
                ++line_;
            } else if (!is_blank(c) && c != '\r') {
                break;
            }
            ++cursor_;
        }
    }

    const char* cursor_;
    const char* end_;
    size_t line_;       // where the cursor is
    size_t word_line_;  // where the last word was
};

// from_chars reports a value beyond float's range instead of rounding it; the formats mean the
// rounded value (what strtof gives: ±inf or ±0). The position of the first significant digit
// plus the exponent says which side it fell off. `begin` points past any '+'.
inline float out_of_range_value(const char* begin, const char* end) {
    const bool negative = begin != end && *begin == '-';
    const char* p = negative ? begin + 1 : begin;
    long long magnitude = 0;  // decimal position of the first significant digit, roughly
    bool seen_point = false, seen_significant = false;
    for (; p != end && (is_digit(*p) || *p == '.'); ++p) {
        if (*p == '.') {
            seen_point = true;
        } else if (!seen_significant && *p == '0') {
            if (seen_point) --magnitude;
        } else {
            seen_significant = true;
            if (!seen_point) ++magnitude;
        }
    }
    long long exponent = 0;
    if (p != end && (*p == 'e' || *p == 'E')) {
        ++p;
        const bool negative_exponent = p != end && *p == '-';
        if (p != end && (*p == '-' || *p == '+')) ++p;
        for (; p != end && is_digit(*p); ++p) {
            if (exponent < 1000000) exponent = exponent * 10 + (*p - '0');
        }
        if (negative_exponent) exponent = -exponent;
    }
    const float huge = magnitude + exponent > 0 ? std::numeric_limits<float>::infinity() : 0.0f;
    return negative ? -huge : huge;
}

// Older Microsoft C runtimes print infinities and NaNs as 1.#INF, -1.#IND, 1.#QNAN (sometimes
// with trailing zeros), and OBJ files written with them are around. `hash` points at the '#'.
inline bool parse_msvc_special(const char* begin, const char* hash, const char* end, float& value) {
    if (hash - begin < 2 || hash[-1] != '.' || !is_digit(hash[-2])) return false;
    std::string_view name(hash + 1, static_cast<size_t>(end - hash - 1));
    while (!name.empty() && is_digit(name.back())) name.remove_suffix(1);
    const bool negative = *begin == '-';
    if (name == "INF") {
        value = negative ? -std::numeric_limits<float>::infinity()
                         : std::numeric_limits<float>::infinity();
        return true;
    }
    if (name == "IND" || name == "QNAN" || name == "SNAN" || name == "NAN") {
        value = negative ? -std::numeric_limits<float>::quiet_NaN()
                         : std::numeric_limits<float>::quiet_NaN();
        return true;
    }
    return false;
}

// A whole word as a float: the forms of C's strtof (".5", "1.", "1e-05", "1E+2", "+3", "-0",
// "inf", "nan"), and MSVC's "1.#INF", without hex and without trailing characters.
inline bool parse_float(std::string_view word, float& value) {
    const char* begin = word.data();
    const char* end = begin + word.size();
    if (begin != end && *begin == '+') {  // from_chars takes no '+'; "+-1" stays an error
        ++begin;
        if (begin != end && (*begin == '-' || *begin == '+')) return false;
    }
    auto result = std::from_chars(begin, end, value);
    if (result.ptr != end) {
        return result.ec == std::errc() && *result.ptr == '#' &&
               parse_msvc_special(begin, result.ptr, end, value);
    }
    if (result.ec == std::errc()) return true;
    if (result.ec != std::errc::result_out_of_range) return false;
    value = out_of_range_value(begin, end);
    return true;
}

// A whole word as a signed decimal integer ("+" allowed); false beyond ±2^62, which is far
// beyond any count or index a file can back with bytes.
inline bool parse_int64(std::string_view word, int64_t& value) {
    constexpr uint64_t kLimit = uint64_t{1} << 62;
    const char* p = word.data();
    const char* end = p + word.size();
    bool negative = false;
    if (p != end && (*p == '-' || *p == '+')) negative = *p++ == '-';
    if (p == end) return false;
    uint64_t magnitude = 0;
    for (; p != end; ++p) {
        if (!is_digit(*p)) return false;
        if (magnitude > kLimit / 10) return false;
        magnitude = magnitude * 10 + static_cast<uint64_t>(*p - '0');
    }
    if (magnitude > kLimit) return false;
    value = negative ? -static_cast<int64_t>(magnitude) : static_cast<int64_t>(magnitude);
    return true;
}

inline char lower_ascii(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c + 32) : c; }

inline bool equals_ignore_case(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i) {
        if (lower_ascii(a[i]) != lower_ascii(b[i])) return false;
    }
    return true;
}

// A word as it appears in an error message: quoted, cut short, control bytes shown as '?'
// (a message goes to a terminal; the word came from an untrusted file).
inline std::string quoted(std::string_view word) {
    constexpr size_t kMaxShown = 40;
    std::string shown = "'";
    for (size_t i = 0; i < word.size() && i < kMaxShown; ++i) {
        const auto c = static_cast<unsigned char>(word[i]);
        shown += (c < 0x20 || c == 0x7F) ? '?' : static_cast<char>(c);
    }
    if (word.size() > kMaxShown) shown += "...";
    shown += "'";
    return shown;
}

// "line 12: " — the prefix of every text-format error message.
inline std::string at_line(size_t line) { return "line " + std::to_string(line) + ": "; }

}  // namespace inkbake::text
