// Outputs never destroy what a user owns: for inkbake, inkview --headless and `emesh export`, an
// output that is an input (by name, symlink or hard link), a folder, a device, a FIFO or a
// socket is refused and left as it was; a symlink is written through and stays a link; a
// replaced file keeps its mode; "-" is standard output (refused by inkbake); a name the program
// cannot write is refused with the list of what it writes. Inputs are compared byte for byte.
#include <fcntl.h>
#include <signal.h>
#include <grp.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/sysmacros.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>
#include <sstream>
#include <thread>

#include "emesh.h"
#include "output_path.h"
#include "run_command.h"
#include "test_meshes_obj.h"

#ifdef INKFIN_TEST_HAVE_INKVIEW
#include <stb_image.h>
#endif

extern char** environ;

namespace {

using inkfin_test::file_exists;
using inkfin_test::fresh_dir;
using inkfin_test::read_file;
using inkfin_test::write_file;

struct Outcome {
    int exit_code = -1;
    bool timed_out = false;  // still running at the deadline (then killed)
    std::string out, err;
};

// Runs argv in `cwd` (so a stray file named "-" would land there), stdin from /dev/null, stdout
// to a file (or appended to `stdout_append` when given), as the user `as_uid` when root asks for
// one, with a deadline: a program blocked on a FIFO fails the test instead of hanging it.
Outcome run_in(const std::string& cwd, const std::vector<std::string>& argv, int seconds = 60,
               const std::string& stdout_append = "", uid_t as_uid = uid_t(-1)) {
    const std::string dir = fresh_dir("run");
    const std::string out_path = stdout_append.empty() ? dir + "/stdout" : stdout_append;
    const std::string err_path = dir + "/stderr";
    // Opened here, so that a child running as another user need not be allowed to create them.
    const int in = open("/dev/null", O_RDONLY | O_CLOEXEC);
    const int out = open(out_path.c_str(),
                         O_CLOEXEC | (stdout_append.empty() ? O_WRONLY | O_CREAT | O_TRUNC : O_WRONLY | O_APPEND), 0644);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    std::vector<char*> args;
    for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
    args.push_back(nullptr);
    Outcome run;
    const pid_t pid = fork();
    if (pid == 0) {  // only async-signal-safe calls until exec
        if (dup2(in, 0) < 0 || dup2(out, 1) < 0 || dup2(err, 2) < 0 || chdir(cwd.c_str()) != 0) _exit(126);
        if (as_uid != uid_t(-1) && (setgroups(0, nullptr) != 0 || setresgid(as_uid, as_uid, as_uid) != 0 ||
                                    setresuid(as_uid, as_uid, as_uid) != 0))
            _exit(126);
        execve(args[0], args.data(), environ);
        _exit(127);
    }
    close(in);
    close(out);
    close(err);
    if (pid < 0) {
        ADD_FAILURE() << "cannot start " << argv[0] << ": " << std::strerror(errno);
        return run;
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(seconds);
    int status = 0;
    while (waitpid(pid, &status, WNOHANG) == 0) {
        if (std::chrono::steady_clock::now() > deadline) {
            kill(pid, SIGKILL);
            waitpid(pid, &status, 0);
            run.timed_out = true;
            break;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    if (!run.timed_out && WIFEXITED(status)) run.exit_code = WEXITSTATUS(status);
    if (stdout_append.empty()) run.out = read_file(out_path);
    run.err = read_file(err_path);
    unlink(err_path.c_str());
    if (stdout_append.empty()) unlink(out_path.c_str());
    rmdir(dir.c_str());
    return run;
}

mode_t mode_of(const std::string& path) {
    struct stat s {};
    return lstat(path.c_str(), &s) == 0 ? s.st_mode : 0;
}

std::string link_text(const std::string& path) {
    char buffer[4096];
    const ssize_t n = readlink(path.c_str(), buffer, sizeof buffer);
    return n < 0 ? "" : std::string(buffer, size_t(n));
}

int lines(const std::string& text) { return int(std::count(text.begin(), text.end(), '\n')); }

// One of the three programs, with an input of its own in `dir`.
struct Tool {
    std::string name;       // as it prints itself: "inkbake", "inkview", "emesh"
    std::string input;      // what it reads
    std::string extension;  // what it writes
    std::function<std::vector<std::string>(const std::string& output)> command;
};

bool have_inkview() { return file_exists(inkfin_test::program("inkview")); }

// The three tools, each reading a file in `dir` (a cube: its OBJ, and its bake).
std::vector<Tool> tools_in(const std::string& dir) {
    const std::string obj = dir + "/cube.obj", baked = dir + "/cube.emesh";
    write_file(obj, inkfin_test::kCubeObj);
    // Smooth (no hard edges at 95 degrees): its shadow line crosses the faces, so inkview's
    // segment dump below has segments to write.
    const Outcome bake = run_in(dir, {inkfin_test::program("inkbake"), obj, "-o", baked, "--quiet", "--crease-angle", "95"});
    EXPECT_EQ(bake.exit_code, 0) << bake.err;
    std::vector<Tool> tools;
    tools.push_back({"inkbake", obj, ".emesh", [obj](const std::string& out) {
                         return std::vector<std::string>{inkfin_test::program("inkbake"), obj, "-o", out, "--quiet"};
                     }});
    if (have_inkview())
        tools.push_back({"inkview", baked, ".png", [baked](const std::string& out) {
                             return std::vector<std::string>{inkfin_test::program("inkview"), baked, "--headless",
                                                             "-o", out, "--size", "32x24"};
                         }});
    else
        std::fprintf(stderr, "note: inkview is not built; its output cases are not run\n");
    tools.push_back({"emesh", baked, ".obj", [baked](const std::string& out) {
                         return std::vector<std::string>{inkfin_test::program("emesh"), "export", baked, out};
                     }});
    return tools;
}

// What `tool` writes to a plain new file: the bytes a written-through output must hold.
std::string reference_output(const Tool& tool, const std::string& dir) {
    const std::string out = dir + "/reference" + tool.extension;
    const Outcome run = run_in(dir, tool.command(out));
    EXPECT_EQ(run.exit_code, 0) << tool.name << ": " << run.err;
    return read_file(out);
}

// Runs `tool` onto `output` and expects a one-line refusal naming it, with `exit_code` and
// `needle` in the message, the input unchanged and nothing on stdout.
void expect_refused(const Tool& tool, const std::string& dir, const std::string& output, int exit_code,
                    const std::string& needle) {
    SCOPED_TRACE(tool.name + " -> " + output);
    const std::string input_before = read_file(tool.input);
    const Outcome run = run_in(dir, tool.command(output), 20);
    EXPECT_FALSE(run.timed_out) << "blocked on the output";
    EXPECT_EQ(run.exit_code, exit_code) << run.err;
    EXPECT_EQ(run.err.rfind(tool.name + ": error: " + output + ": ", 0), 0u) << run.err;
    EXPECT_NE(run.err.find(needle), std::string::npos) << run.err;
    EXPECT_EQ(lines(run.err), 1) << run.err;
    EXPECT_EQ(run.out, "");
    EXPECT_EQ(read_file(tool.input), input_before) << "the input changed";
    EXPECT_FALSE(file_exists(dir + "/-"));
}

// No temporary left beside the outputs: only the names the test made.
void expect_no_temporaries(const std::string& dir) {
    for (const std::string& name : inkfin_test::list_dir(dir)) EXPECT_EQ(name.find(".tmp."), std::string::npos) << name;
}

TEST(CliOutputSafety, AnOutputThatIsTheInputIsRefused) {
    const std::string dir = fresh_dir("same");
    for (const Tool& tool : tools_in(dir)) {
        expect_refused(tool, dir, tool.input, 1, "is the same file as the input");
        // The same input by another name: through a symlink, and through a hard link.
        const std::string symlinked = dir + "/via_symlink_" + tool.name + tool.extension;
        ASSERT_EQ(symlink(tool.input.c_str(), symlinked.c_str()), 0);
        expect_refused(tool, dir, symlinked, 1, "is the same file as the input");
        EXPECT_TRUE(S_ISLNK(mode_of(symlinked)));
        const std::string hard = dir + "/via_hard_link_" + tool.name + tool.extension;
        ASSERT_EQ(link(tool.input.c_str(), hard.c_str()), 0);
        expect_refused(tool, dir, hard, 1, "is the same file as the input");
    }
    expect_no_temporaries(dir);
}

// Standard output appended onto the input (`emesh export a.emesh - >> a.emesh`) is the input too.
TEST(CliOutputSafety, StandardOutputOntoTheInputIsRefused) {
    const std::string dir = fresh_dir("stdout_same");
    for (const Tool& tool : tools_in(dir)) {
        if (tool.name == "inkbake") continue;  // refuses "-" always (below)
        SCOPED_TRACE(tool.name);
        const std::string before = read_file(tool.input);
        const Outcome run = run_in(dir, tool.command("-"), 20, tool.input);
        EXPECT_EQ(run.exit_code, 1) << run.err;
        EXPECT_NE(run.err.find("standard output is the input"), std::string::npos) << run.err;
        EXPECT_EQ(read_file(tool.input), before);
    }
}

TEST(CliOutputSafety, AFolderIsRefused) {
    const std::string dir = fresh_dir("folder");
    for (const Tool& tool : tools_in(dir)) {
        const std::string folder = dir + "/folder_" + tool.name + tool.extension;
        ASSERT_EQ(mkdir(folder.c_str(), 0755), 0);
        expect_refused(tool, dir, folder, 2, "is a directory");
        EXPECT_TRUE(S_ISDIR(mode_of(folder)));
        EXPECT_TRUE(inkfin_test::list_dir(folder).empty());
    }
}

// A device like /dev/null (made here, never the system's) must stay a device.
TEST(CliOutputSafety, ADeviceIsRefusedAndStaysADevice) {
    const std::string dir = fresh_dir("device");
    const std::string probe = dir + "/probe";
    if (mknod(probe.c_str(), S_IFCHR | 0666, makedev(1, 3)) != 0)
        GTEST_SKIP() << "cannot make a device node here (" << std::strerror(errno) << "; needs root)";
    for (const Tool& tool : tools_in(dir)) {
        const std::string device = dir + "/null_" + tool.name + tool.extension;
        ASSERT_EQ(mknod(device.c_str(), S_IFCHR | 0666, makedev(1, 3)), 0);
        expect_refused(tool, dir, device, 2, "is a character device");
        EXPECT_TRUE(S_ISCHR(mode_of(device)));
    }
    expect_no_temporaries(dir);
}

// Refused without being opened: opening a FIFO with no reader blocks, which the deadline catches.
TEST(CliOutputSafety, AFifoIsRefusedWithoutBlocking) {
    const std::string dir = fresh_dir("fifo");
    for (const Tool& tool : tools_in(dir)) {
        const std::string fifo = dir + "/fifo_" + tool.name + tool.extension;
        ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
        expect_refused(tool, dir, fifo, 2, "is a FIFO");
        EXPECT_TRUE(S_ISFIFO(mode_of(fifo)));
    }
    expect_no_temporaries(dir);
}

TEST(CliOutputSafety, ASocketIsRefused) {
    const std::string dir = fresh_dir("socket");
    for (const Tool& tool : tools_in(dir)) {
        const std::string path = dir + "/sock_" + tool.name + tool.extension;
        sockaddr_un address{};
        address.sun_family = AF_UNIX;
        ASSERT_LT(path.size(), sizeof address.sun_path) << "TMPDIR too long for a socket name";
        std::strcpy(address.sun_path, path.c_str());
        const int fd = socket(AF_UNIX, SOCK_STREAM, 0);
        ASSERT_GE(fd, 0);
        ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0) << std::strerror(errno);
        expect_refused(tool, dir, path, 2, "is a socket");
        EXPECT_TRUE(S_ISSOCK(mode_of(path)));
        close(fd);
    }
}

// Written through, as editors do: the target gets exactly what a plain output gets, the link
// stays a link pointing where it pointed.
TEST(CliOutputSafety, ASymlinkIsWrittenThroughAndStaysALink) {
    const std::string dir = fresh_dir("symlink");
    ASSERT_EQ(mkdir((dir + "/elsewhere").c_str(), 0755), 0);
    for (const Tool& tool : tools_in(dir)) {
        SCOPED_TRACE(tool.name);
        const std::string expected = reference_output(tool, dir);
        ASSERT_FALSE(expected.empty());
        const std::string target = dir + "/elsewhere/target_" + tool.name + tool.extension;
        write_file(target, "old contents");
        const std::string link = dir + "/link_" + tool.name + tool.extension;
        const std::string relative = "elsewhere/target_" + tool.name + tool.extension;
        ASSERT_EQ(symlink(relative.c_str(), link.c_str()), 0);
        const Outcome run = run_in(dir, tool.command(link));
        EXPECT_EQ(run.exit_code, 0) << run.err;
        EXPECT_TRUE(S_ISLNK(mode_of(link)));
        EXPECT_EQ(link_text(link), relative);
        EXPECT_EQ(read_file(target), expected);
        expect_no_temporaries(dir);
        expect_no_temporaries(dir + "/elsewhere");
    }
}

// A dangling symlink is refused (documented): its target is not created.
TEST(CliOutputSafety, ADanglingSymlinkIsRefused) {
    const std::string dir = fresh_dir("dangling");
    for (const Tool& tool : tools_in(dir)) {
        const std::string link = dir + "/dangling_" + tool.name + tool.extension;
        ASSERT_EQ(symlink("nowhere/missing", link.c_str()), 0);
        expect_refused(tool, dir, link, 2, "which does not exist");
        EXPECT_TRUE(S_ISLNK(mode_of(link)));
    }
}

// A replaced file keeps its permission bits (0640 stays 0640, not the 0644 of a new file); a
// read-only file is replaced only by root (who may write it), and stays 0444.
TEST(CliOutputSafety, AReplacedFileKeepsItsMode) {
    const std::string dir = fresh_dir("mode");
    const mode_t mask = umask(0);
    umask(mask);
    for (const Tool& tool : tools_in(dir)) {
        SCOPED_TRACE(tool.name);
        const std::string expected = reference_output(tool, dir);
        EXPECT_EQ(mode_of(dir + "/reference" + tool.extension) & 07777, 0666 & ~mask) << "a new file";

        const std::string shared = dir + "/shared_" + tool.name + tool.extension;
        write_file(shared, "old");
        ASSERT_EQ(chmod(shared.c_str(), 0604), 0);
        Outcome run = run_in(dir, tool.command(shared));
        EXPECT_EQ(run.exit_code, 0) << run.err;
        EXPECT_EQ(read_file(shared), expected);
        EXPECT_EQ(mode_of(shared) & 07777, 0604u);

        const std::string read_only = dir + "/read_only_" + tool.name + tool.extension;
        write_file(read_only, "old");
        ASSERT_EQ(chmod(read_only.c_str(), 0444), 0);
        if (geteuid() == 0) {
            run = run_in(dir, tool.command(read_only));
            EXPECT_EQ(run.exit_code, 0) << run.err;
            EXPECT_EQ(read_file(read_only), expected);
        } else {
            expect_refused(tool, dir, read_only, 2, "read-only");
            EXPECT_EQ(read_file(read_only), "old");
        }
        EXPECT_EQ(mode_of(read_only) & 07777, 0444u);
    }
    expect_no_temporaries(dir);
}

// Someone who may not write a file does not get it replaced either (the folder would allow the
// rename). Run as that someone: `nobody` when the tests run as root, else the tests' own user.
TEST(CliOutputSafety, AReadOnlyFileIsNotReplacedForAUserWhoMayNotWriteIt) {
    const std::string dir = fresh_dir("read_only");
    ASSERT_EQ(chmod(dir.c_str(), 0777), 0);  // anyone may create and rename here
    const uid_t user = geteuid() == 0 ? uid_t(65534) : uid_t(-1);
    const std::vector<Tool> tools = tools_in(dir);
    if (user != uid_t(-1)) {  // a private TMPDIR (0700) keeps that user out: nothing to learn then
        const Outcome probe = run_in(dir, {inkfin_test::program("emesh"), "info", tools.back().input}, 20, "", user);
        if (probe.exit_code != 0) GTEST_SKIP() << "user " << user << " cannot read the test folder: " << probe.err;
    }
    for (const Tool& tool : tools) {
        SCOPED_TRACE(tool.name);
        const std::string read_only = dir + "/read_only_" + tool.name + tool.extension;
        write_file(read_only, "old");
        ASSERT_EQ(chmod(read_only.c_str(), 0444), 0);
        const std::string input_before = read_file(tool.input);
        const Outcome run = run_in(dir, tool.command(read_only), 20, "", user);
        if (run.exit_code == 126 || run.exit_code == 127)
            GTEST_SKIP() << "cannot run the programs as user " << user << " here";
        EXPECT_EQ(run.exit_code, 2) << run.err;
        EXPECT_EQ(run.err.rfind(tool.name + ": error: " + read_only + ": is not writable", 0), 0u) << run.err;
        EXPECT_NE(run.err.find("read-only"), std::string::npos) << run.err;
        EXPECT_EQ(read_file(read_only), "old");
        EXPECT_EQ(mode_of(read_only) & 07777, 0444u);
        EXPECT_EQ(read_file(tool.input), input_before);
    }
    expect_no_temporaries(dir);
}

TEST(CliOutputSafety, InkbakeRefusesStandardOutput) {
    const std::string dir = fresh_dir("inkbake_stdout");
    const Tool tool = tools_in(dir).front();
    expect_refused(tool, dir, "-", 1, "standard output");
}

TEST(CliOutputSafety, EmeshExportToStandardOutputIsTheObj) {
    const std::string dir = fresh_dir("export_stdout");
    const Tool tool = tools_in(dir).back();
    const std::string expected = reference_output(tool, dir);
    const Outcome run = run_in(dir, tool.command("-"));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err, "");
    EXPECT_EQ(run.out, expected);
    EXPECT_FALSE(file_exists(dir + "/-"));
    // The cube: 8 positions with their normals, 12 triangles of three in-range corners.
    std::istringstream text(run.out);
    std::string line;
    int v = 0, vn = 0, f = 0;
    while (std::getline(text, line)) {
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        v += keyword == "v";
        vn += keyword == "vn";
        if (keyword == "f") {
            ++f;
            int corners = 0;
            for (std::string corner; words >> corner; ++corners) {
                const int index = std::stoi(corner);
                EXPECT_TRUE(index >= 1 && index <= 8) << line;
            }
            EXPECT_EQ(corners, 3) << line;
        }
    }
    EXPECT_EQ(v, 8);
    EXPECT_EQ(vn, 8);
    EXPECT_EQ(f, 12);
}

#ifdef INKFIN_TEST_HAVE_INKVIEW
TEST(CliOutputSafety, InkviewToStandardOutputIsThePng) {
    const std::string dir = fresh_dir("inkview_stdout");
    const std::vector<Tool> tools = tools_in(dir);
    ASSERT_EQ(tools[1].name, "inkview");
    const Tool& tool = tools[1];
    const std::string expected = reference_output(tool, dir);
    const Outcome run = run_in(dir, tool.command("-"));
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_EQ(run.err, "");
    ASSERT_GE(run.out.size(), 8u);
    EXPECT_EQ(run.out.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
    int width = 0, height = 0, channels = 0;
    stbi_uc* pixels = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(run.out.data()), int(run.out.size()),
                                            &width, &height, &channels, 4);
    ASSERT_NE(pixels, nullptr) << stbi_failure_reason();
    stbi_image_free(pixels);
    EXPECT_EQ(width, 32);
    EXPECT_EQ(height, 24);
    EXPECT_EQ(run.out, expected) << "standard output differs from the file written for the same picture";
    EXPECT_FALSE(file_exists(dir + "/-"));
}

// inkview's other outputs follow the same rules: the headless --dump-segments text (.txt) and the
// window's --screenshot (.png, the window under Xvfb), checked before the mesh is read.
TEST(CliOutputSafety, InkviewsSegmentDumpAndScreenshotFollowTheSameRules) {
    const std::string dir = fresh_dir("inkview_other_outputs");
    const std::vector<Tool> tools = tools_in(dir);
    ASSERT_EQ(tools[1].name, "inkview");
    const std::string baked = tools[1].input, png = dir + "/picture.png";
    const Tool dump{"inkview", baked, ".txt", [baked, png](const std::string& out) {
                        return std::vector<std::string>{inkfin_test::program("inkview"), baked, "--headless", "-o", png,
                                                        "--size", "32x24", "--passes", "fill,shadow",
                                                        "--dump-segments", out};
                    }};
    expect_refused(dump, dir, baked, 1, "is the same file as the input");
    const std::string fifo = dir + "/segments_fifo.txt";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
    expect_refused(dump, dir, fifo, 2, "is a FIFO");
    EXPECT_TRUE(S_ISFIFO(mode_of(fifo)));
    expect_refused(dump, dir, dir + "/segments.png", 1, ".txt");
    EXPECT_FALSE(file_exists(png)) << "refused before the picture was drawn";
    // The dump may not replace the picture the same run writes either.
    write_file(png, "an older picture");
    expect_refused(dump, dir, png, 1, "is the same file as the input");
    EXPECT_EQ(read_file(png), "an older picture");
    const Outcome fine = run_in(dir, dump.command(dir + "/segments.txt"));
    EXPECT_EQ(fine.exit_code, 0) << fine.err;
    EXPECT_NE(read_file(dir + "/segments.txt").find("shadow "), std::string::npos) << "the dump holds the segments";

    const std::string xvfb = "/usr/bin/xvfb-run";
    ASSERT_TRUE(file_exists(xvfb)) << "xvfb-run is part of the test build's dependencies";
    const Tool screenshot{"inkview", baked, ".png", [baked, xvfb](const std::string& out) {
                              return std::vector<std::string>{xvfb, "-a", inkfin_test::program("inkview"), baked,
                                                              "--size", "32x24", "--screenshot", out, "--frames", "1"};
                          }};
    expect_refused(screenshot, dir, baked, 1, "is the same file as the input");
    expect_refused(screenshot, dir, dir + "/shot.jpg", 1, ".png");
    const std::string shot_fifo = dir + "/shot_fifo.png";
    ASSERT_EQ(mkfifo(shot_fifo.c_str(), 0644), 0);
    expect_refused(screenshot, dir, shot_fifo, 2, "is a FIFO");
    expect_no_temporaries(dir);
}

// PNG bytes are never sprayed on a terminal: with standard output on a pseudo-terminal, "-" is
// refused before any work.
TEST(CliOutputSafety, InkviewRefusesAPngOnATerminal) {
    const std::string dir = fresh_dir("inkview_tty");
    const std::vector<Tool> tools = tools_in(dir);
    ASSERT_EQ(tools[1].name, "inkview");
    const int master = posix_openpt(O_RDWR | O_NOCTTY);
    if (master < 0 || grantpt(master) != 0 || unlockpt(master) != 0)
        GTEST_SKIP() << "no pseudo-terminal here: " << std::strerror(errno);
    const std::string terminal = ptsname(master);
    const Outcome run = run_in(dir, tools[1].command("-"), 20, terminal);
    close(master);
    EXPECT_EQ(run.exit_code, 1) << run.err;
    EXPECT_NE(run.err.find("standard output is a terminal"), std::string::npos) << run.err;
}
#endif

// Refused with the list of what the program writes; the extension's letter case does not matter
// (as for inputs): OUT.PNG is written as a PNG.
TEST(CliOutputSafety, ANameThatIsNotWhatTheProgramWritesIsRefused) {
    const std::string dir = fresh_dir("extension");
    for (const Tool& tool : tools_in(dir)) {
        SCOPED_TRACE(tool.name);
        for (const char* name : {"/out.jpg", "/out.png.tmp", "/out", "/x.ply", "/x.emesh.bak"}) {
            const std::string output = dir + name;
            expect_refused(tool, dir, output, 1, "the output must end in " + tool.extension);
            EXPECT_FALSE(file_exists(output));
        }
        std::string upper = tool.extension;
        for (char& c : upper) c = char(std::toupper(static_cast<unsigned char>(c)));
        const std::string expected = reference_output(tool, dir);
        const Outcome run = run_in(dir, tool.command(dir + "/OUT" + upper));
        EXPECT_EQ(run.exit_code, 0) << run.err;
        EXPECT_EQ(read_file(dir + "/OUT" + upper), expected);
    }
    expect_no_temporaries(dir);
}

// A glTF's external buffer is an input too: an output naming it (here a buffer whose URI,
// percent-encoded, ends in .emesh), or a symlink to it, is refused and the buffer kept.
TEST(CliOutputSafety, InkbakeRefusesToReplaceAGltfBuffer) {
    const std::string dir = fresh_dir("gltf_buffer");
    const float triangle[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
    const std::string buffer(reinterpret_cast<const char*>(triangle), sizeof triangle);
    const std::string buffer_path = dir + "/weights data.emesh";
    write_file(buffer_path, buffer);
    write_file(dir + "/tri.gltf", R"({"asset": {"version": "2.0"},
        "buffers": [{"uri": "weights%20data.emesh", "byteLength": 36}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0})");
    const Tool inkbake{"inkbake", dir + "/tri.gltf", ".emesh", [dir](const std::string& out) {
                           return std::vector<std::string>{inkfin_test::program("inkbake"), dir + "/tri.gltf", "-o",
                                                           out, "--quiet"};
                       }};
    // The asset bakes (so the refusals below are about the buffer, not a broken file).
    const Outcome plain = run_in(dir, inkbake.command(dir + "/tri.emesh"));
    ASSERT_EQ(plain.exit_code, 0) << plain.err;
    expect_refused(inkbake, dir, buffer_path, 1, "is the same file as the input '" + buffer_path + "'");
    const std::string link = dir + "/out.emesh";
    ASSERT_EQ(symlink("weights data.emesh", link.c_str()), 0);
    expect_refused(inkbake, dir, link, 1, "is the same file as the input '" + buffer_path + "'");
    // The key spelled with a JSON escape is still "uri" to tinygltf, and to the check.
    std::string escaped = read_file(dir + "/tri.gltf");
    escaped.replace(escaped.find("\"uri\""), 5, "\"\\u0075ri\"");
    write_file(dir + "/escaped.gltf", escaped);
    Tool escaped_tool = inkbake;
    escaped_tool.input = dir + "/escaped.gltf";
    escaped_tool.command = [dir](const std::string& out) {
        return std::vector<std::string>{inkfin_test::program("inkbake"), dir + "/escaped.gltf", "-o", out, "--quiet"};
    };
    const Outcome escaped_plain = run_in(dir, escaped_tool.command(dir + "/escaped.emesh"));
    ASSERT_EQ(escaped_plain.exit_code, 0) << escaped_plain.err;
    expect_refused(escaped_tool, dir, buffer_path, 1, "is the same file as the input '" + buffer_path + "'");
    EXPECT_EQ(read_file(buffer_path), buffer);
}

// The output is checked before anything is read (and so before any bake or GL context): with a
// missing input, the refusal of the output is what is reported.
TEST(CliOutputSafety, TheOutputIsCheckedBeforeTheInputIsRead) {
    const std::string dir = fresh_dir("first");
    for (Tool tool : tools_in(dir)) {
        const std::string missing = dir + "/missing" + (tool.name == "inkbake" ? ".obj" : ".emesh");
        const std::string output = dir + "/out.jpg";
        std::vector<std::string> command = tool.command(output);
        std::replace(command.begin(), command.end(), tool.input, missing);
        const Outcome run = run_in(dir, command, 20);
        EXPECT_EQ(run.exit_code, 1) << run.err;
        EXPECT_EQ(run.err.rfind(tool.name + ": error: " + output + ": cannot write '.jpg' files", 0), 0u) << run.err;
    }
}

// The library call under all three programs (and the window's screenshot, which runs no check
// first): it never renames over anything but a regular file, and follows a chain of symlinks.
TEST(CliOutputSafety, WriteAtomicallyReplacesOnlyRegularFilesAndFollowsLinks) {
    const std::string dir = fresh_dir("write_atomically");
    auto write_hello = [](const std::string& path) {
        return emesh::write_atomically(path, [](int fd) { return emesh::write_stream(fd, "hello", 5); });
    };
    const std::string fifo = dir + "/fifo", folder = dir + "/folder";
    ASSERT_EQ(mkfifo(fifo.c_str(), 0644), 0);
    ASSERT_EQ(mkdir(folder.c_str(), 0755), 0);
    for (const std::string& special : {fifo, folder}) {
        const mode_t before = mode_of(special);
        const emesh::Error error = write_hello(special);
        EXPECT_EQ(error.code, emesh::ErrorCode::io) << special;
        EXPECT_NE(error.message.find("not a regular file"), std::string::npos) << error.message;
        EXPECT_EQ(mode_of(special), before) << special;
    }
    // link_a -> sub/link_b -> ../target: the target is replaced, both links stay.
    ASSERT_EQ(mkdir((dir + "/sub").c_str(), 0755), 0);
    write_file(dir + "/target", "old");
    ASSERT_EQ(chmod((dir + "/target").c_str(), 0640), 0);
    ASSERT_EQ(symlink("../target", (dir + "/sub/link_b").c_str()), 0);
    ASSERT_EQ(symlink("sub/link_b", (dir + "/link_a").c_str()), 0);
    EXPECT_FALSE(write_hello(dir + "/link_a"));
    EXPECT_EQ(read_file(dir + "/target"), "hello");
    EXPECT_EQ(mode_of(dir + "/target") & 07777, 0640u);
    EXPECT_EQ(link_text(dir + "/link_a"), "sub/link_b");
    EXPECT_EQ(link_text(dir + "/sub/link_b"), "../target");
    // A loop is an error, not a hang, and its links stay.
    ASSERT_EQ(symlink("loop_b", (dir + "/loop_a").c_str()), 0);
    ASSERT_EQ(symlink("loop_a", (dir + "/loop_b").c_str()), 0);
    EXPECT_EQ(write_hello(dir + "/loop_a").code, emesh::ErrorCode::io);
    ASSERT_EQ(symlink("loop.png", (dir + "/loop.png").c_str()), 0);
    const emesh::OutputRefusal refusal = emesh::check_output(dir + "/loop.png", {}, {".png"});
    EXPECT_EQ(refusal.kind, emesh::OutputRefusal::io);
    EXPECT_NE(refusal.message.find("too many levels of symlinks"), std::string::npos) << refusal.message;
    EXPECT_TRUE(S_ISLNK(mode_of(dir + "/loop_a")));
    expect_no_temporaries(dir);
    expect_no_temporaries(dir + "/sub");
}

}  // namespace
