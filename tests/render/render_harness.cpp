#include "render_harness.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "in_process.h"
#include "test_meshes.h"

namespace inkfin_test {

SolidBrush::SolidBrush() { setenv("INKFIN_TEST_SOLID_BRUSH", "1", 1); }
SolidBrush::~SolidBrush() { unsetenv("INKFIN_TEST_SOLID_BRUSH"); }

namespace {

std::string quote(const std::string& text) {
    std::string quoted = "'";
    for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return quoted + "'";
}

std::string read_text(const std::string& path) {
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace

RunResult run_program(const std::string& program, const std::vector<std::string>& args,
                      const std::string& wrapper) {
    static int counter = 0;
    const std::string err_path = scratch_dir() + "stderr_" + std::to_string(counter) + ".txt";
    const std::string out_path = scratch_dir() + "stdout_" + std::to_string(counter++) + ".txt";
    std::string command = wrapper.empty() ? "" : wrapper + " ";
    command += quote(program);
    for (const std::string& arg : args) command += " " + quote(arg);
    command += " >" + quote(out_path) + " 2>" + quote(err_path);
    RunResult result;
    const int status = std::system(command.c_str());
    result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
    result.stderr_text = read_text(err_path);
    result.stdout_text = read_text(out_path);
    return result;
}

std::string inkview_path() { return std::string(INKFIN_BIN_DIR) + "/inkview"; }
std::string inkbake_path() { return std::string(INKFIN_BIN_DIR) + "/inkbake"; }

RunResult run_inkview(const std::vector<std::string>& args) { return run_program(inkview_path(), args); }

std::vector<std::string> shell_words(const std::string& line) {
    std::vector<std::string> words;
    std::string word;
    bool in_word = false, quoted = false;
    for (size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '\'') quoted = false;
            else word += c;
        } else if (c == '\'') {
            quoted = in_word = true;
        } else if (c == '\\' && i + 1 < line.size()) {
            word += line[++i];  // the next character as it is: \' is a quote
            in_word = true;
        } else if (c == ' ') {
            if (in_word) words.push_back(word);
            word.clear();
            in_word = false;
        } else {
            word += c;
            in_word = true;
        }
    }
    if (in_word) words.push_back(word);
    return words;
}

bool program_on_path(const std::string& name) {
    return std::system(("command -v " + quote(name) + " >/dev/null 2>&1").c_str()) == 0;
}

namespace {

bool scratch_made = false;

std::string scratch_path() {
    return ::testing::TempDir() + "inkfin_render_" + std::to_string(::getpid()) + "/";
}

// Removes the scratch folder after a run that passed; after a failure it stays, so the
// pictures named in the failure messages can be looked at.
class ScratchCleanup : public ::testing::Environment {
public:
    void TearDown() override {
        if (!scratch_made) return;
        if (::testing::UnitTest::GetInstance()->Passed())
            std::filesystem::remove_all(scratch_path());
        else
            std::fprintf(stderr, "render test files kept in %s\n", scratch_path().c_str());
    }
};
const ::testing::Environment* const kScratchCleanup = ::testing::AddGlobalTestEnvironment(new ScratchCleanup);

}  // namespace

const std::string& scratch_dir() {
    static const std::string dir = [] {
        std::string path = scratch_path();
        ::mkdir(path.c_str(), 0755);
        scratch_made = true;
        return path;
    }();
    return dir;
}

const std::string& sphere_file() {
    static const std::string path = [] {
        std::string file = scratch_dir() + "sphere.emesh";
        write_emesh(file, make_uv_sphere(128, 64));
        return file;
    }();
    return path;
}

const std::string& cube_file() {
    static const std::string path = [] {
        std::string file = scratch_dir() + "cube.emesh";
        write_emesh(file, make_cube());
        return file;
    }();
    return path;
}

const std::string& flat_cube_file() {
    static const std::string path = [] {
        std::string file = scratch_dir() + "flat_cube.emesh";
        write_emesh(file, make_flat_cube());
        return file;
    }();
    return path;
}

const std::string& two_cubes_file() {
    static const std::string path = [] {
        std::string file = scratch_dir() + "two_cubes.emesh";
        write_emesh(file, make_cube_hiding_a_cube());
        return file;
    }();
    return path;
}

long count_differing(const Picture& a, const Picture& b, int level) {
    if (a.width != b.width || a.height != b.height) return -1;
    long count = 0;
    for (size_t i = 0; i < a.rgba.size(); i += 4) {
        bool differs = false;
        for (int c = 0; c < 3; ++c) differs = differs || std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])) > level;
        count += differs;
    }
    return count;
}

long ink_without_partner(const Picture& a, const Picture& b, int reach) {
    long missing = 0;
    for (const auto& [from, to] : {std::pair<const Picture*, const Picture*>{&a, &b}, {&b, &a}})
        for (int y = 0; y < from->height; ++y)
            for (int x = 0; x < from->width; ++x) {
                if (!from->is_ink(x, y, 128)) continue;
                bool found = false;
                for (int dy = -reach; dy <= reach && !found; ++dy)
                    for (int dx = -reach; dx <= reach && !found; ++dx) found = to->is_ink(x + dx, y + dy, 128);
                missing += !found;
            }
    return missing;
}

long count_ink(const Picture& p) {
    long n = 0;
    for (int y = 0; y < p.height; ++y)
        for (int x = 0; x < p.width; ++x) n += p.is_ink(x, y, 128);
    return n;
}

Picture render_program_256(const std::string& mesh, const std::vector<std::string>& extra, const std::string& name,
                           std::string* stderr_text) {
    const std::string out = scratch_dir() + name;
    std::vector<std::string> args = {mesh, "--headless", "-o", out, "--size", "256x256"};
    args.insert(args.end(), extra.begin(), extra.end());
    RunResult run = run_inkview(args);
    EXPECT_EQ(run.exit_code, 0) << run.stderr_text;
    if (stderr_text) *stderr_text = run.stderr_text;
    return read_png(out);
}

Picture draw_256(const std::string& mesh, const std::vector<std::string>& extra, std::string* stderr_text) {
    std::vector<std::string> look = {"--size", "256x256"};
    look.insert(look.end(), extra.begin(), extra.end());
    if (stderr_text) ::testing::internal::CaptureStderr();
    Picture picture = draw_in_process(mesh, look);
    if (stderr_text) *stderr_text = ::testing::internal::GetCapturedStderr();
    return picture;
}

}  // namespace inkfin_test
