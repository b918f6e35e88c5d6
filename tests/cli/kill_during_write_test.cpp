// inkbake killed with SIGKILL at any moment leaves either the old output or the complete new
// one, never a partial file: it writes a temporary beside the output, syncs, and renames.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <thread>

#include "cli_support.h"
#include "test_meshes_obj.h"

extern char** environ;

TEST(KillDuringWrite, OutputIsAlwaysTheOldFileOrTheCompleteNewOne) {
    const std::string dir = inkfin_test::fresh_dir("kill");
    const std::string input = dir + "/torus.obj", out = dir + "/torus.emesh";
    inkfin_test::write_torus_obj(input);  // 100,000 triangles: a bake takes a while
    // How long a whole bake takes here, to spread the kill points over it.
    auto t0 = std::chrono::steady_clock::now();
    ASSERT_EQ(cli_test::inkbake({input, "-o", dir + "/reference.emesh", "--quiet"}).exit_code, 0);
    const double bake_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    const std::string reference = inkfin_test::read_file(dir + "/reference.emesh");
    const std::string old_contents = "the previous output, which must survive any kill";

    const int kKillPoints = 40;
    int old_seen = 0, new_seen = 0;
    for (int k = 0; k < kKillPoints; ++k) {
        inkfin_test::write_file(out, old_contents);
        const std::string program = inkfin_test::program("inkbake");
        std::vector<char*> argv = {const_cast<char*>(program.c_str()), const_cast<char*>(input.c_str()),
                                   const_cast<char*>("-o"), const_cast<char*>(out.c_str()),
                                   const_cast<char*>("--quiet"), nullptr};
        pid_t pid;
        ASSERT_EQ(posix_spawn(&pid, program.c_str(), nullptr, nullptr, argv.data(), environ), 0);
        // Kill points from the start to a little past the typical end of a bake.
        std::this_thread::sleep_for(std::chrono::microseconds(int64_t(1000 * bake_ms * 1.2 * k / kKillPoints)));
        kill(pid, SIGKILL);
        int status;
        waitpid(pid, &status, 0);
        const std::string now = inkfin_test::read_file(out);
        if (now == old_contents) {
            ++old_seen;
        } else {
            ++new_seen;
            ASSERT_EQ(now.size(), reference.size()) << "kill point " << k << ": a partial file";
            ASSERT_TRUE(now == reference) << "kill point " << k << ": the output differs from a complete bake";
        }
        // A killed run may leave its temporary (.torus.emesh.tmp.*) behind; never the output.
        for (const std::string& name : inkfin_test::list_dir(dir))
            if (name.find(".tmp.") != std::string::npos) unlink((dir + "/" + name).c_str());
    }
    printf("kill points: %d, old output kept: %d, complete new output: %d (bake takes %.0f ms)\n", kKillPoints,
           old_seen, new_seen, bake_ms);
    EXPECT_GT(old_seen, 0);  // some kills landed before the rename
}
