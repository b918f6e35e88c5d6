// measure_shapes: the shape figures of picture_shapes.h for one model's renders, as one JSON
// line, for scripts/measure_simplify.sh (issue 13: does --simplify turn a noisy scan's specks and
// scraps into large simple shapes and clean lines?).
//
//   measure_shapes --fill FILL.png --lines LINES.png [--reference-fill REF.png] [--background RRGGBB]
//
// FILL is a fill-only render (inkview --passes fill), LINES a lines-only one (--passes outline or
// outline,shadow,smooth-silhouette), both with the --background given here (default ff0000, a
// colour the drawing never takes). large_iou compares FILL's large black shapes with REF's
// (null without REF). Exit codes: 0 ok, 1 usage, 2 a picture that cannot be read.
#include <cstdio>
#include <cstring>
#include <string>

#include "picture.h"
#include "picture_shapes.h"

namespace {

using namespace inkfin_test;

int usage(const char* why) {
    std::fprintf(stderr,
                 "measure_shapes: error: %s\n"
                 "usage: measure_shapes --fill FILL.png --lines LINES.png [--reference-fill REF.png] "
                 "[--background RRGGBB]\n",
                 why);
    return 1;
}

bool read_picture(const std::string& path, Picture& out) {
    out = read_png(path);
    if (out.width > 0) return true;
    std::fprintf(stderr, "measure_shapes: error: %s: cannot read as a PNG\n", path.c_str());
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    std::string fill_path, lines_path, reference_path, background_text = "ff0000";
    for (int i = 1; i < argc; ++i) {
        const std::string option = argv[i];
        std::string* value = option == "--fill"             ? &fill_path
                             : option == "--lines"          ? &lines_path
                             : option == "--reference-fill" ? &reference_path
                             : option == "--background"     ? &background_text
                                                            : nullptr;
        if (!value) return usage(("unknown option '" + option + "'").c_str());
        if (i + 1 == argc) return usage((option + " needs a value").c_str());
        *value = argv[++i];
    }
    if (fill_path.empty() || lines_path.empty()) return usage("--fill and --lines are required");
    Rgb background;
    if (!parse_rgb_hex(background_text, background))
        return usage(("--background: expected RRGGBB, got '" + background_text + "'").c_str());

    Picture fill, lines, reference;
    if (!read_picture(fill_path, fill) || !read_picture(lines_path, lines)) return 2;
    if (!reference_path.empty() && !read_picture(reference_path, reference)) return 2;
    if (!reference_path.empty() && (reference.width != fill.width || reference.height != fill.height))
        return usage("--reference-fill must be the size of --fill");

    const IslandCount islands = count_black_islands(fill, background);
    const PieceCount pieces = count_ink_pieces(lines);
    char iou[32] = "null";
    if (!reference_path.empty())
        std::snprintf(iou, sizeof iou, "%.4f",
                      intersection_over_union(large_black_shapes(fill, background),
                                              large_black_shapes(reference, background)));
    std::printf("{\"small_islands\": %ld, \"islands\": %ld, \"short_pieces\": %ld, \"pieces\": %ld, \"large_iou\": %s}\n",
                islands.small, islands.all, pieces.short_pieces, pieces.all, iou);
    return 0;
}
