// ply.cpp — Stanford PLY, ASCII and binary (little- and big-endian).
//
// Read: `vertex` (x, y, z of any scalar type; nx, ny, nz when all three are there), `face`
// (list `vertex_indices` or `vertex_index`) and `tristrips` (strips with -1 restarts, turned
// into triangles). Every other element and property is read past, which the header makes
// possible in all three encodings.
//
// Trust boundary: the header's counts are the attacker's numbers. Each element's count is
// checked against the bytes left before anything is reserved, each list's length before its
// items are read, and every index against the vertex count.
#include <cstring>
#include <vector>

#include "file_bytes.h"
#include "importers.h"
#include "text_scan.h"

namespace inkbake {
namespace {

using text::at_line;
using text::quoted;

constexpr uint64_t kMaxIndex = 0xFFFFFFFEull;  // kNoNormal (2^32 - 1) is taken

// ---------------------------------------------------------------------------------------------
// Header

enum class Encoding { ascii, binary_little_endian, binary_big_endian };
enum class Scalar : uint8_t { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

size_t size_of(Scalar type) {
    switch (type) {
        case Scalar::int8:
        case Scalar::uint8: return 1;
        case Scalar::int16:
        case Scalar::uint16: return 2;
        case Scalar::int32:
        case Scalar::uint32:
        case Scalar::float32: return 4;
        case Scalar::float64: return 8;
    }
    return 0;
}

bool is_integer(Scalar type) { return type != Scalar::float32 && type != Scalar::float64; }

// Both spellings of the PLY type names are in use ("uchar" from the original tools, "uint8"
// from later writers).
bool scalar_from_name(std::string_view name, Scalar& type) {
    struct Name {
        const char* text;
        Scalar type;
    };
    static const Name kNames[] = {
        {"char", Scalar::int8},       {"int8", Scalar::int8},       {"uchar", Scalar::uint8},
        {"uint8", Scalar::uint8},     {"short", Scalar::int16},     {"int16", Scalar::int16},
        {"ushort", Scalar::uint16},   {"uint16", Scalar::uint16},   {"int", Scalar::int32},
        {"int32", Scalar::int32},     {"uint", Scalar::uint32},     {"uint32", Scalar::uint32},
        {"float", Scalar::float32},   {"float32", Scalar::float32}, {"double", Scalar::float64},
        {"float64", Scalar::float64},
    };
    for (const Name& candidate : kNames) {
        if (name == candidate.text) {
            type = candidate.type;
            return true;
        }
    }
    return false;
}

struct Property {
    std::string name;
    bool is_list = false;
    Scalar type = Scalar::float32;      // of the value, or of a list's items
    Scalar count_type = Scalar::uint8;  // lists only
};

struct Element {
    std::string name;
    uint64_t count = 0;
    size_t line = 0;  // header line that declared it
    std::vector<Property> properties;
};

struct Header {
    Encoding encoding = Encoding::ascii;
    std::vector<Element> elements;
    size_t data_offset = 0;  // first byte after "end_header" and its line break
    size_t data_line = 0;    // line number of the first data line (ASCII)
};

ImportError parse_property(text::WordReader& words, size_t line, Property& property) {
    std::string_view word;
    if (!words.next(word)) return invalid_input(at_line(line) + "property without a type");
    if (word == "list") {
        property.is_list = true;
        std::string_view count_name, item_name;
        if (!words.next(count_name) || !words.next(item_name)) {
            return invalid_input(at_line(line) + "list property needs a count and an item type");
        }
        if (!scalar_from_name(count_name, property.count_type)) {
            return invalid_input(at_line(line) + "unknown type " + quoted(count_name));
        }
        if (!is_integer(property.count_type)) {
            return invalid_input(at_line(line) + "list count type " + quoted(count_name) +
                                 " is not an integer type");
        }
        word = item_name;
    }
    if (!scalar_from_name(word, property.type)) {
        return invalid_input(at_line(line) + "unknown type " + quoted(word));
    }
    std::string_view name;
    if (!words.next(name)) return invalid_input(at_line(line) + "property without a name");
    property.name = std::string(name);
    return {};
}

ImportError parse_header(std::string_view bytes, Header& header) {
    text::LineReader lines(bytes.data(), bytes.data() + bytes.size());
    std::string_view line;
    if (!lines.next(line) || line.substr(0, 3) != "ply" ||
        !text::WordReader(line.substr(3)).at_end()) {
        return invalid_input("not a PLY file (the first line is not 'ply')");
    }
    bool have_format = false;
    while (lines.next(line)) {
        const size_t number = lines.line_number();
        text::WordReader words(line);
        std::string_view keyword;
        if (!words.next(keyword)) continue;
        if (keyword == "comment" || keyword == "obj_info") continue;
        if (keyword == "end_header") {
            if (!have_format) return invalid_input(at_line(number) + "no 'format' line");
            header.data_offset = static_cast<size_t>(lines.position() - bytes.data());
            header.data_line = number + 1;
            return {};
        }
        if (keyword == "format") {
            std::string_view encoding, version;
            if (!words.next(encoding) || !words.next(version)) {
                return invalid_input(at_line(number) +
                                     "format needs an encoding and a version ('format ascii 1.0')");
            }
            if (encoding == "ascii") {
                header.encoding = Encoding::ascii;
            } else if (encoding == "binary_little_endian") {
                header.encoding = Encoding::binary_little_endian;
            } else if (encoding == "binary_big_endian") {
                header.encoding = Encoding::binary_big_endian;
            } else {
                return invalid_input(at_line(number) + "unknown format " + quoted(encoding));
            }
            float version_number = 0;
            if (!text::parse_float(version, version_number) || version_number != 1.0f) {
                return invalid_input(at_line(number) + "unsupported PLY version " +
                                     quoted(version) + " (1.0 is supported)");
            }
            have_format = true;
        } else if (keyword == "element") {
            Element element;
            std::string_view name, count;
            int64_t value = 0;
            if (!words.next(name) || !words.next(count)) {
                return invalid_input(at_line(number) + "element needs a name and a count");
            }
            if (!text::parse_int64(count, value) || value < 0) {
                return invalid_input(at_line(number) + "bad element count " + quoted(count));
            }
            for (const Element& seen : header.elements) {
                if (seen.name == name) {
                    return invalid_input(at_line(number) + "second element " + quoted(name) +
                                         " (the first is on line " + std::to_string(seen.line) +
                                         ")");
                }
            }
            element.name = std::string(name);
            element.count = static_cast<uint64_t>(value);
            element.line = number;
            header.elements.push_back(std::move(element));
        } else if (keyword == "property") {
            if (header.elements.empty()) {
                return invalid_input(at_line(number) + "property before any element");
            }
            Property property;
            if (ImportError error = parse_property(words, number, property)) return error;
            header.elements.back().properties.push_back(std::move(property));
        } else {
            return invalid_input(at_line(number) + "unknown header line " + quoted(line));
        }
    }
    return invalid_input("the header has no 'end_header' line");
}

// ---------------------------------------------------------------------------------------------
// Values, in either encoding. Both sources answer the same three questions (a coordinate, an
// integer, skip one) so the element readers below are written once.

enum class Got { value, end_of_data, malformed };

class AsciiValues {
public:
    AsciiValues(const char* begin, const char* end, size_t first_line)
        : words_(begin, end, first_line) {}

    Got coordinate(Scalar, float& value) {
        if (!words_.next(word_)) return Got::end_of_data;
        return text::parse_float(word_, value) ? Got::value : Got::malformed;
    }
    Got integer(Scalar, int64_t& value) {
        if (!words_.next(word_)) return Got::end_of_data;
        return text::parse_int64(word_, value) ? Got::value : Got::malformed;
    }
    Got skip(Scalar) { return words_.next(word_) ? Got::value : Got::end_of_data; }
    Got skip_items(Scalar type, uint64_t count) {
        for (uint64_t i = 0; i < count; ++i) {
            if (skip(type) != Got::value) return Got::end_of_data;
        }
        return Got::value;
    }

    // A value takes at least one character and a separator (the file's last value needs no
    // separator: see kSlack). A bound that stops a count reserving more than the file backs.
    static uint64_t min_bytes(Scalar, uint64_t items) { return 2 * items; }
    static constexpr uint64_t kSlack = 1;
    uint64_t bytes_left() const { return words_.bytes_left(); }
    std::string where() const { return at_line(words_.line()); }
    std::string position_for_count() const {
        return std::to_string(bytes_left()) + " left after line " + std::to_string(words_.line());
    }
    std::string last_word() const { return quoted(word_); }
    static constexpr const char* kNeeds = " needs at least ";

private:
    text::StreamReader words_;
    std::string_view word_;
};

template <bool kBigEndian>
class BinaryValues {
public:
    BinaryValues(const char* file_begin, size_t offset, size_t size)
        : begin_(reinterpret_cast<const unsigned char*>(file_begin)),
          cursor_(begin_ + offset),
          end_(begin_ + size) {}

    Got coordinate(Scalar type, float& value) {
        if (!has(size_of(type))) return Got::end_of_data;
        switch (type) {
            case Scalar::float32: value = as<float, uint32_t>(); break;
            case Scalar::float64: value = static_cast<float>(as<double, uint64_t>()); break;
            default: {
                int64_t integer = 0;
                read_integer(type, integer);
                value = static_cast<float>(integer);
            }
        }
        return Got::value;
    }
    Got integer(Scalar type, int64_t& value) {
        if (!has(size_of(type))) return Got::end_of_data;
        read_integer(type, value);  // the header guaranteed an integer type here
        return Got::value;
    }
    Got skip(Scalar type) { return skip_items(type, 1); }
    Got skip_items(Scalar type, uint64_t count) {
        const size_t size = size_of(type);
        if (count > bytes_left() / size) return Got::end_of_data;
        cursor_ += count * size;
        return Got::value;
    }

    static uint64_t min_bytes(Scalar type, uint64_t items) { return size_of(type) * items; }
    uint64_t bytes_left() const { return static_cast<uint64_t>(end_ - cursor_); }
    std::string where() const { return "byte " + std::to_string(cursor_ - begin_) + ": "; }
    std::string position_for_count() const {
        return std::to_string(bytes_left()) + " from byte " + std::to_string(cursor_ - begin_);
    }
    std::string last_word() const { return ""; }
    static constexpr uint64_t kSlack = 0;
    static constexpr const char* kNeeds = " needs ";

private:
    bool has(size_t n) const { return n <= bytes_left(); }

    template <class Unsigned>
    Unsigned load() {
        Unsigned bits = 0;
        for (size_t i = 0; i < sizeof(Unsigned); ++i) {
            const size_t shift = kBigEndian ? 8 * (sizeof(Unsigned) - 1 - i) : 8 * i;
            bits |= static_cast<Unsigned>(static_cast<Unsigned>(cursor_[i]) << shift);
        }
        cursor_ += sizeof(Unsigned);
        return bits;
    }
    template <class Value, class Unsigned>
    Value as() {
        const Unsigned bits = load<Unsigned>();
        Value value;
        std::memcpy(&value, &bits, sizeof value);
        return value;
    }
    void read_integer(Scalar type, int64_t& value) {
        switch (type) {
            case Scalar::int8: value = as<int8_t, uint8_t>(); break;
            case Scalar::uint8: value = load<uint8_t>(); break;
            case Scalar::int16: value = as<int16_t, uint16_t>(); break;
            case Scalar::uint16: value = load<uint16_t>(); break;
            case Scalar::int32: value = as<int32_t, uint32_t>(); break;
            case Scalar::uint32: value = load<uint32_t>(); break;
            default: value = 0;
        }
    }

    const unsigned char* begin_;
    const unsigned char* cursor_;
    const unsigned char* end_;
};

// ---------------------------------------------------------------------------------------------
// Elements

template <class Values>
class PlyReader {
public:
    PlyReader(const Header& header, Values& values, uint64_t file_size, PolygonSoup& out)
        : header_(header),
          values_(values),
          file_size_(file_size),
          out_(out),
          position_base_(out.positions.size()),
          normal_base_(out.normals.size()) {}

    ImportError read() {
        if (ImportError error = plan()) return error;
        for (const Element& element : header_.elements) {
            if (ImportError error = check_count(element)) return error;
            ImportError error;
            if (&element == vertex_) {
                error = read_vertices(element);
            } else if (&element == face_ || &element == tristrips_) {
                error = read_faces(element, &element == tristrips_);
            } else {
                error = skip_element(element);
            }
            if (error) return error;
        }
        warn();
        return {};
    }

private:
    // Finds the elements and properties that matter, and refuses the ones that cannot work.
    ImportError plan() {
        for (const Element& element : header_.elements) {
            if (element.name == "vertex") {
                vertex_ = &element;
            } else if (element.name == "face") {
                face_ = &element;
                if (ImportError error = find_index_list(element, face_list_)) return error;
            } else if (element.name == "tristrips") {
                tristrips_ = &element;
                if (ImportError error = find_index_list(element, strip_list_)) return error;
            } else if (element.name == "edge") {
                skipped_edges_ = element.count;
            }
        }
        if (vertex_ == nullptr) return {};
        const char* kSlotNames[6] = {"x", "y", "z", "nx", "ny", "nz"};
        vertex_slots_.assign(vertex_->properties.size(), -1);
        int found[6] = {-1, -1, -1, -1, -1, -1};
        for (size_t p = 0; p < vertex_->properties.size(); ++p) {
            for (int slot = 0; slot < 6; ++slot) {
                if (vertex_->properties[p].name != kSlotNames[slot]) continue;
                if (vertex_->properties[p].is_list) {
                    return invalid_input(at_line(vertex_->line) + "vertex property " +
                                         quoted(kSlotNames[slot]) + " is a list");
                }
                if (found[slot] >= 0) {
                    return invalid_input(at_line(vertex_->line) + "vertex property " +
                                         quoted(kSlotNames[slot]) + " appears twice");
                }
                found[slot] = static_cast<int>(p);
                vertex_slots_[p] = static_cast<int8_t>(slot);
            }
        }
        for (int slot = 0; slot < 3; ++slot) {
            if (found[slot] < 0) {
                return invalid_input(at_line(vertex_->line) + "vertex element has no " +
                                     quoted(kSlotNames[slot]) + " property");
            }
        }
        has_normals_ = found[3] >= 0 && found[4] >= 0 && found[5] >= 0;
        if (!has_normals_) {  // a partial normal is no normal; read past nx alone
            for (int8_t& slot : vertex_slots_) {
                if (slot >= 3) slot = -1;
            }
        }
        return {};
    }

    ImportError find_index_list(const Element& element, size_t& list) {
        for (size_t p = 0; p < element.properties.size(); ++p) {
            const Property& property = element.properties[p];
            if (property.name != "vertex_indices" && property.name != "vertex_index") continue;
            if (!property.is_list) {
                return invalid_input(at_line(element.line) + quoted(property.name) + " of " +
                                     quoted(element.name) + " is not a list");
            }
            if (!is_integer(property.type)) {
                return invalid_input(at_line(element.line) + quoted(property.name) + " of " +
                                     quoted(element.name) + " is not of an integer type");
            }
            list = p;
            return {};
        }
        return invalid_input(at_line(element.line) + "element " + quoted(element.name) +
                             " has no 'vertex_indices' list");
    }

    // Every item of an element takes at least the bytes of its scalars and list counts; a count
    // that the rest of the file cannot back is refused before anything is reserved for it.
    ImportError check_count(const Element& element) {
        uint64_t per_item = 0;
        for (const Property& property : element.properties) {
            per_item +=
                Values::min_bytes(property.is_list ? property.count_type : property.type, 1);
        }
        const uint64_t left = values_.bytes_left();
        if (per_item == 0 || element.count <= (left + Values::kSlack) / per_item) return {};
        const std::string needs = element.count > UINT64_MAX / per_item
                                      ? "more than 2^64"
                                      : std::to_string(element.count * per_item - Values::kSlack);
        return invalid_input(element.name + " count " + std::to_string(element.count) +
                             Values::kNeeds + needs + " bytes, file has " +
                             std::to_string(file_size_) + " (" + values_.position_for_count() +
                             ")");
    }

    ImportError value_error(Got got, const Element& element, uint64_t item,
                            const char* expected = "number") {
        const std::string which = element.name + " " + std::to_string(item);
        if (got == Got::end_of_data) {
            return invalid_input(values_.where() + "file ends inside " + which + " of " +
                                 std::to_string(element.count));
        }
        return invalid_input(values_.where() + "bad " + expected + " " + values_.last_word() +
                             " in " + which);
    }

    // A list's length, checked against the bytes left before its items are read.
    ImportError list_length(const Property& property, const Element& element, uint64_t item,
                            uint64_t& length) {
        int64_t value = 0;
        Got got = values_.integer(property.count_type, value);
        if (got != Got::value) return value_error(got, element, item, "list length");
        if (value < 0) {
            return invalid_input(values_.where() + element.name + " " + std::to_string(item) +
                                 ": negative list length " + std::to_string(value));
        }
        length = static_cast<uint64_t>(value);
        // `length` is at most 2^62 (the parser's limit) or 2^32 - 1 (a binary count): the
        // product cannot overflow once length <= bytes_left.
        if (length > values_.bytes_left() ||
            Values::min_bytes(property.type, length) > values_.bytes_left() + Values::kSlack) {
            return invalid_input(values_.where() + element.name + " " + std::to_string(item) +
                                 ": list of " + std::to_string(length) +
                                 " items runs past the end of the file");
        }
        return {};
    }

    ImportError skip_property(const Property& property, const Element& element, uint64_t item) {
        if (!property.is_list) {
            Got got = values_.skip(property.type);
            return got == Got::value ? ImportError{} : value_error(got, element, item);
        }
        uint64_t length = 0;
        if (ImportError error = list_length(property, element, item, length)) return error;
        Got got = values_.skip_items(property.type, length);
        return got == Got::value ? ImportError{} : value_error(got, element, item);
    }

    ImportError skip_element(const Element& element) {
        if (element.properties.empty()) return {};  // nothing to read, whatever the count
        for (uint64_t item = 0; item < element.count; ++item) {
            for (const Property& property : element.properties) {
                if (ImportError error = skip_property(property, element, item)) return error;
            }
        }
        return {};
    }

    ImportError read_vertices(const Element& element) {
        if (element.count > kMaxIndex) {  // only a file of over 12 GiB gets here
            return invalid_input(at_line(element.line) + "vertex count " +
                                 std::to_string(element.count) + " is over 2^32 - 2");
        }
        out_.positions.reserve(position_base_ + element.count);  // count checked above
        if (has_normals_) out_.normals.reserve(normal_base_ + element.count);
        for (uint64_t item = 0; item < element.count; ++item) {
            float slots[6] = {0, 0, 0, 0, 0, 0};
            for (size_t p = 0; p < element.properties.size(); ++p) {
                const Property& property = element.properties[p];
                if (vertex_slots_[p] < 0) {
                    if (ImportError error = skip_property(property, element, item)) return error;
                    continue;
                }
                Got got = values_.coordinate(property.type, slots[vertex_slots_[p]]);
                if (got != Got::value) return value_error(got, element, item);
            }
            out_.positions.push_back({slots[0], slots[1], slots[2]});
            if (has_normals_) out_.normals.push_back({slots[3], slots[4], slots[5]});
        }
        return {};
    }

    ImportError read_faces(const Element& element, bool strips) {
        const size_t list = strips ? strip_list_ : face_list_;
        const uint64_t vertex_count = vertex_ ? vertex_->count : 0;
        out_.face_offsets.reserve(out_.face_offsets.size() + element.count);
        for (uint64_t item = 0; item < element.count; ++item) {
            for (size_t p = 0; p < element.properties.size(); ++p) {
                const Property& property = element.properties[p];
                if (p != list) {
                    if (ImportError error = skip_property(property, element, item)) return error;
                    continue;
                }
                uint64_t length = 0;
                if (ImportError error = list_length(property, element, item, length)) return error;
                indices_.clear();
                for (uint64_t i = 0; i < length; ++i) {
                    int64_t index = 0;
                    Got got = values_.integer(property.type, index);
                    if (got != Got::value) return value_error(got, element, item, "vertex index");
                    const bool restart = strips && is_restart(index, property.type, vertex_count);
                    if (!restart && (index < 0 || static_cast<uint64_t>(index) >= vertex_count)) {
                        return invalid_input(values_.where() + element.name + " " +
                                             std::to_string(item) + ": vertex index " +
                                             std::to_string(index) + " out of range (" +
                                             std::to_string(vertex_count) + " vertices)");
                    }
                    indices_.push_back(restart ? kRestart : static_cast<uint32_t>(index));
                }
                ImportError error = strips ? add_strips(element)
                                           : add_face(indices_.data(), indices_.size(), element);
                if (error) return error;
            }
        }
        return {};
    }

    // -1 ends a strip; writers that store strips as unsigned write it as the type's largest
    // value (which is a real index only if there are that many vertices).
    static bool is_restart(int64_t index, Scalar type, uint64_t vertex_count) {
        if (index == -1) return true;
        int64_t all_ones = -1;
        if (type == Scalar::uint8) all_ones = 0xFF;
        if (type == Scalar::uint16) all_ones = 0xFFFF;
        if (type == Scalar::uint32) all_ones = 0xFFFFFFFF;
        return index == all_ones && static_cast<uint64_t>(index) >= vertex_count;
    }

    ImportError add_face(const uint32_t* corners, size_t n, const Element& element) {
        if (n < 3) {
            ++skipped_short_faces_;
            return {};
        }
        if (out_.corner_position.size() + n > kMaxIndex) {
            return invalid_input(values_.where() + element.name +
                                 ": more than 2^32 - 2 face corners");
        }
        positions_.clear();
        normals_.clear();
        for (size_t i = 0; i < n; ++i) {
            const uint32_t corner = corners[i];
            positions_.push_back(static_cast<uint32_t>(position_base_ + corner));
            if (has_normals_) normals_.push_back(static_cast<uint32_t>(normal_base_ + corner));
        }
        out_.add_polygon(positions_.data(), has_normals_ ? normals_.data() : nullptr,
                         positions_.size());
        return {};
    }

    // A strip a b c d e gives a b c, then c b d (every second triangle flips to keep the
    // winding), then c d e; -1 starts a new strip.
    ImportError add_strips(const Element& element) {
        uint32_t triangle[3];
        size_t in_strip = 0;
        for (size_t i = 0; i < indices_.size(); ++i) {
            if (indices_[i] == kRestart) {
                in_strip = 0;
                continue;
            }
            if (++in_strip < 3) continue;
            const bool flip = (in_strip - 3) % 2 == 1;
            triangle[0] = indices_[flip ? i - 1 : i - 2];
            triangle[1] = indices_[flip ? i - 2 : i - 1];
            triangle[2] = indices_[i];
            if (ImportError error = add_face(triangle, 3, element)) return error;
        }
        return {};
    }

    void warn() {
        if (skipped_short_faces_ > 0) {
            out_.warnings.push_back("skipped " + std::to_string(skipped_short_faces_) +
                                    " faces with fewer than 3 corners");
        }
        if (skipped_edges_ > 0) {
            out_.warnings.push_back("skipped " + std::to_string(skipped_edges_) +
                                    " line elements ('edge')");
        }
        if (face_ == nullptr && tristrips_ == nullptr && vertex_ != nullptr && vertex_->count > 0) {
            out_.warnings.push_back("no 'face' or 'tristrips' element: skipped " +
                                    std::to_string(vertex_->count) + " points");
        }
    }

    static constexpr uint32_t kRestart = 0xFFFFFFFFu;

    const Header& header_;
    Values& values_;
    const uint64_t file_size_;
    PolygonSoup& out_;
    const size_t position_base_;  // what `out` held before this file: PLY indices are local
    const size_t normal_base_;
    const Element* vertex_ = nullptr;
    const Element* face_ = nullptr;
    const Element* tristrips_ = nullptr;
    size_t face_list_ = 0;
    size_t strip_list_ = 0;
    std::vector<int8_t> vertex_slots_;  // per vertex property: 0..5 for x y z nx ny nz, or -1
    bool has_normals_ = false;
    std::vector<uint32_t> indices_;  // scratch, reused per face
    std::vector<uint32_t> positions_;
    std::vector<uint32_t> normals_;
    uint64_t skipped_short_faces_ = 0;
    uint64_t skipped_edges_ = 0;
};

template <class Values>
ImportError read_elements(const Header& header, Values values, uint64_t file_size,
                          PolygonSoup& out) {
    return PlyReader<Values>(header, values, file_size, out).read();
}

ImportError parse_ply(std::string_view bytes, PolygonSoup& out) {
    Header header;
    if (ImportError error = parse_header(bytes, header)) return error;
    const char* data = bytes.data();
    switch (header.encoding) {
        case Encoding::ascii:
            return read_elements(
                header,
                AsciiValues(data + header.data_offset, data + bytes.size(), header.data_line),
                bytes.size(), out);
        case Encoding::binary_little_endian:
            return read_elements(header,
                                 BinaryValues<false>(data, header.data_offset, bytes.size()),
                                 bytes.size(), out);
        case Encoding::binary_big_endian:
            return read_elements(header, BinaryValues<true>(data, header.data_offset, bytes.size()),
                                 bytes.size(), out);
    }
    return invalid_input("unknown PLY encoding");
}

}  // namespace

ImportError import_ply(const std::string& path, PolygonSoup& out) {
    return import_file(path, out, parse_ply);
}

}  // namespace inkbake
