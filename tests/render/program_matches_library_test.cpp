// inkview is a thin program on the render library: its PNG and the library's picture drawn
// in-process from the same words are the same pixels. This is what lets the other render tests
// call the library instead of launching the program.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "in_process.h"
#include "inkfin/render.h"
#include "render_harness.h"

namespace inkfin_test {
namespace {

void expect_same_pixels(const std::string& mesh, const std::vector<std::string>& look, const std::string& name) {
    SCOPED_TRACE(name);
    const std::string out = scratch_dir() + name;
    std::vector<std::string> args = {mesh, "--headless", "-o", out};
    args.insert(args.end(), look.begin(), look.end());
    const RunResult run = run_inkview(args);
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    const Picture program = read_png(out);
    const Picture library = draw_in_process(mesh, look);
    ASSERT_GT(program.width, 0);
    ASSERT_EQ(program.width, library.width);
    ASSERT_EQ(program.height, library.height);
    EXPECT_EQ(count_differing(program, library, 0), 0);
}

TEST(ProgramMatchesLibrary, DefaultLook) {
    expect_same_pixels(sphere_file(), {"--size", "200x150", "--view", "30,20"}, "same_default.png");
}

TEST(ProgramMatchesLibrary, EveryStrokePassRaggedAndTapered) {
    expect_same_pixels(sphere_file(),
                       {"--size", "160x160", "--passes", "fill,outline,shadow,smooth-silhouette", "--ragged",
                        "0.3,0.2", "--line-taper", "0.5", "--ortho", "--light", "1,0.5,0.2"},
                       "same_strokes.png");
}

// Soft edges: the library asks the bound framebuffer for its samples, the program sets them.
TEST(ProgramMatchesLibrary, MultisampledSoftEdges) {
    expect_same_pixels(cube_file(), {"--size", "128x128", "--view", "35,25", "--msaa", "4", "--crease-angle", "30"},
                       "same_msaa.png");
}

TEST(ProgramMatchesLibrary, EachFinMode) {
    for (const char* mode : {"paper", "pulled", "geometry"})
        expect_same_pixels(two_cubes_file(), {"--size", "96x96", "--view", "20,10", "--strokes", "segments", "--fins", mode},
                           std::string("same_fins_") + mode + ".png");
}

// A note (a pass that cannot draw on this file) goes to the embedding program's handler; inkview
// installs one that says it as its own.
TEST(ProgramMatchesLibrary, NotesGoToTheProgramsHandler) {
    std::vector<std::string> notes;
    inkfin::set_note_handler([&](const std::string& note) { notes.push_back(note); });
    draw_in_process(sphere_file(), {"--size", "64x64", "--passes", "fill,hatch"});
    inkfin::set_note_handler(nullptr);
    ASSERT_EQ(notes.size(), 1u);
    EXPECT_EQ(notes[0].rfind("hatch: the file has no FELD section", 0), 0u) << notes[0];

    const std::string out = scratch_dir() + "note.png";
    const RunResult run = run_inkview({sphere_file(), "--headless", "-o", out, "--size", "64x64", "--passes", "fill,hatch"});
    ASSERT_EQ(run.exit_code, 0) << run.stderr_text;
    EXPECT_EQ(run.stderr_text, "inkview: " + notes[0] + "\n");
}

}  // namespace
}  // namespace inkfin_test
