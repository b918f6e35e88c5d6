// emesh_export.cpp — `emesh export FILE OUT.obj`: the baked mesh back out as a Wavefront OBJ
// (positions, the baked normals, triangles), e.g. to hand a subdivided and cleaned mesh to
// another tool; with --time, the mesh posed at that time of a clip (emesh_export_pose.cpp).
// Written atomically, in 1 MiB chunks, floats in their shortest exact form; "-" writes it to
// standard output. The output name is checked before the file is mapped.
#include <charconv>
#include <cstdio>
#include <string>

#include "emesh_commands.h"
#include "output_path.h"

namespace emesh_tool {
namespace {

// Text accumulated in a fixed buffer and flushed in order (a pipe has no offsets).
class ChunkedWriter {
public:
    explicit ChunkedWriter(int fd) : fd_(fd) { buffer_.reserve(kChunk + 256); }
    void text(const char* s) { buffer_ += s; }
    void number(float value) {
        char digits[32];
        const auto result = std::to_chars(digits, digits + sizeof digits, value);
        buffer_.append(digits, result.ptr);
    }
    void number(uint32_t value) {
        char digits[16];
        const auto result = std::to_chars(digits, digits + sizeof digits, value);
        buffer_.append(digits, result.ptr);
    }
    // "keyword x y z\n"
    void line(const char* keyword, const float xyz[3]) {
        text(keyword);
        for (int i = 0; i < 3; ++i) {
            text(" ");
            number(xyz[i]);
        }
        text("\n");
    }
    // Writes out the buffer once it holds a chunk (or always, when `force`).
    emesh::Error flush(bool force = false) {
        if (error_ || (!force && buffer_.size() < kChunk)) return error_;
        error_ = emesh::write_stream(fd_, buffer_.data(), buffer_.size());
        buffer_.clear();
        return error_;
    }

private:
    static constexpr size_t kChunk = size_t(1) << 20;
    int fd_;
    std::string buffer_;
    emesh::Error error_;
};

}  // namespace

int check_export_output(const std::string& path, const std::string& output) {
    const emesh::OutputRefusal refusal = emesh::check_output(output, {path}, {".obj"});
    if (!refusal) return inkfin::kExitOk;
    return fail(refusal.exit_code(), output, refusal.message);
}

int run_export(const std::string& path, const emesh::View& view, const std::string& output,
               const ExportPose& request) {
    // Posed before the output is opened: a refused pose leaves nothing behind.
    std::vector<emesh::Vertex> posed;
    if (request.posed) {
        if (const int refused = posed_vertices(path, view, request, posed)) return refused;
    }
    const emesh::Span<emesh::Vertex> vertices = request.posed ? emesh::Span<emesh::Vertex>{posed.data(), posed.size()}
                                                              : view.vertices;
    const emesh::Error error = emesh::write_output(output, [&](int fd) -> emesh::Error {
        ChunkedWriter out(fd);
        out.text("# exported by emesh from ");
        out.text(path.c_str());
        out.text("\n");
        for (const emesh::Vertex& v : vertices) {
            out.line("v", v.position);
            out.line("vn", v.normal);
            if (emesh::Error e = out.flush()) return e;
        }
        for (const emesh::Triangle& t : view.triangles) {
            out.text("f");
            for (uint32_t corner : t.v) {  // OBJ counts from 1; the normal has the vertex's index
                out.text(" ");
                out.number(corner + 1);
                out.text("//");
                out.number(corner + 1);
            }
            out.text("\n");
            if (emesh::Error e = out.flush()) return e;
        }
        return out.flush(true);
    });
    if (error) return fail(inkfin::kExitIo, output, error.message);
    return inkfin::kExitOk;
}

}  // namespace emesh_tool
