// What the render tests share: running the programs, reading their PNGs, the test meshes as
// files, and the view arithmetic of docs/conventions.md written out independently of the runtime.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "picture.h"      // Picture, read_png
#include "run_command.h"  // file_exists, read_file, write_file: the tests' shared helpers

namespace inkfin_test {

struct RunResult {
    int exit_code = -1;
    std::string stderr_text;
    std::string stdout_text;
};

// While alive, inkview (in-process and the programs the test runs) inks the whole brush
// (INKFIN_TEST_SOLID_BRUSH): for tests of where lines are that compare pictures whose chained
// strokes carry different histories (a window's frames, a turntable's, a clip's) or come from
// different GL contexts, where the brush texture's phase along a stroke may differ.
struct SolidBrush {
    SolidBrush();
    ~SolidBrush();
    SolidBrush(const SolidBrush&) = delete;
    SolidBrush& operator=(const SolidBrush&) = delete;
};

// Runs `program args...` (each argument quoted), optionally behind `wrapper` (e.g. xvfb-run).
RunResult run_program(const std::string& program, const std::vector<std::string>& args,
                      const std::string& wrapper = "");
RunResult run_inkview(const std::vector<std::string>& args);
// A command line's words as a POSIX shell splits them, for the lines inkview prints
// (--print-settings): plain words, single-quoted ones, a backslash before a character.
std::vector<std::string> shell_words(const std::string& line);
std::string inkview_path();
std::string inkbake_path();
bool program_on_path(const std::string& name);

// A folder for this test process's files (removed by nobody: the system's temp dir).
const std::string& scratch_dir();
// The test meshes as .emesh files, made once per process.
const std::string& sphere_file();  // unit sphere, 128 segments x 64 rings (16128 triangles)
const std::string& cube_file();    // [-1, 1]^3
const std::string& flat_cube_file();  // the same with hard edges: make_flat_cube(), a 1.2 file
const std::string& two_cubes_file();  // make_cube_hiding_a_cube()

// The program: inkview `mesh` --headless at 256x256 with `extra` into scratch_dir() + name;
// expects exit 0, hands back stderr when asked, and reads the PNG.
Picture render_program_256(const std::string& mesh, const std::vector<std::string>& extra, const std::string& name,
                           std::string* stderr_text = nullptr);
// The library in-process (in_process.h): the same picture as render_program_256 without a
// process or a PNG; `stderr_text` gets what the library printed (a pass's note).
Picture draw_256(const std::string& mesh, const std::vector<std::string>& extra, std::string* stderr_text = nullptr);
// Pixels differing by more than `level` in any channel; -1 when the sizes differ.
long count_differing(const Picture& a, const Picture& b, int level);
// Ink pixels (darker than 128) of `a` with no ink of `b` within `reach` pixels, and of `b`
// without `a`'s: where two pictures' lines are, not how the brush inks them.
long ink_without_partner(const Picture& a, const Picture& b, int reach);
long count_ink(const Picture& p);

}  // namespace inkfin_test
