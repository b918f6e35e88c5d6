// usage_messages_test.cpp — clear answers to mistakes on inkbake's and emesh's command lines:
// short one-line range and number messages, unknown commands named with the list, --version's
// shape, and the input format told by content (the extension only breaking a tie).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "cli_support.h"
#include "test_meshes_obj.h"

using cli_test::emesh;
using cli_test::inkbake;
using inkfin_test::fresh_dir;
using inkfin_test::kCubeObj;
using inkfin_test::write_file;

namespace {

// The whole of stderr for `inkbake cube.obj -o out.emesh OPTION VALUE`.
inkfin_test::CommandResult bake_with(const std::string& option, const std::string& value) {
    static const std::string dir = fresh_dir("usage");
    write_file(dir + "/cube.obj", kCubeObj);
    return inkbake({dir + "/cube.obj", "-o", dir + "/out.emesh", option, value});
}

TEST(InkbakeUsage, BadNumbersGetShortOneLineMessages) {
    const std::tuple<const char*, const char*, const char*> cases[] = {
        {"--weld", "-1", "--weld: must be >= 0, got -1"},
        {"--weld", "1e39", "--weld: expected a number, got '1e39'"},  // infinite as a float
        {"--crease-angle", "abc", "--crease-angle: expected a number, got 'abc'"},
        {"--crease-angle", "181", "--crease-angle: must be from 0 to 180, got 181"},
        {"--crease-angle", "nan", "--crease-angle: expected a number, got 'nan'"},
        {"--crease-min-run", "-1", "--crease-min-run: must be >= 0, got -1"},
        {"--crease-min-run", "abc", "--crease-min-run: expected a number, got 'abc'"},
        {"--subdivide", "1.5", "--subdivide: expected a whole number, got '1.5'"},
        {"--subdivide", "9", "--subdivide: must be from 0 to 8, got 9"},
        {"--field-symmetry", "3", "--field-symmetry: must be 2 or 4, got 3"},
        {"--field-smoothing", "0", "--field-smoothing: must be from 0.001 to 10, got 0"},
        {"--marks", "-1", "--marks: must be from 0 to 1000000, got -1"},
        {"--marks", "2000000", "--marks: must be from 0 to 1000000, got 2000000"},
    };
    for (const auto& [option, value, message] : cases) {
        auto r = bake_with(option, value);
        EXPECT_EQ(r.exit_code, 1) << option << " " << value;
        EXPECT_EQ(r.err, std::string("inkbake: error: ") + message + " (see --help)\n");
    }
    // The limits themselves are accepted.
    for (const auto& [option, value] : {std::pair<const char*, const char*>{"--weld", "0"},
                                        {"--crease-angle", "180"}, {"--crease-min-run", "0"}, {"--subdivide", "0"},
                                        {"--field-symmetry", "4"}, {"--marks", "0"}}) {
        auto r = bake_with(option, value);
        EXPECT_EQ(r.exit_code, 0) << option << " " << value << ": " << r.err;
    }
}

TEST(EmeshUsage, AnUnknownCommandIsNamedWithTheList) {
    auto r = emesh({"frob", "x.emesh"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "emesh: error: unknown command 'frob' (commands: info, validate, dump, export)\n");
    r = emesh({});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "emesh: error: name a command: info, validate, dump, export (see --help)\n");
    r = emesh({"info"});
    EXPECT_EQ(r.exit_code, 1);
    EXPECT_EQ(r.err, "emesh: error: file is required (see emesh info --help)\n");
}

// "inkbake 0.1.0 (revision v0.1-3-gabc1234-dirty)" then the format line.
void expect_version_shape(const std::string& program, const std::string& out, bool writes) {
    const std::string format_line =
        writes ? R"(\.emesh format: writes 1\.0 to 1\.4 \(the lowest minor a file's sections need\), reads 1\.x \(1\.4 and older in full\))"
               : R"(\.emesh format: reads 1\.x \(1\.4 and older in full\))";
    const std::regex shape(program + R"( [0-9]+\.[0-9]+\.[0-9]+ \(revision ([^ ()]+)\)\n)" + format_line + "\n");
    std::smatch match;
    ASSERT_TRUE(std::regex_match(out, match, shape)) << out;
    // The revision is the checkout's when the sources are a git checkout of their own (a
    // tarball unpacked inside another repository is not), else "unknown".
    const std::string root = std::filesystem::canonical(std::string(INKFIN_TESTS_DIR) + "/..").string();
    const std::string git = INKFIN_GIT;  // the build's git, if it had one
    auto top = git.empty() ? inkfin_test::CommandResult{}
                           : inkfin_test::run_command({git, "-C", root, "rev-parse", "--show-toplevel"});
    if (top.exit_code == 0 && top.out == root + "\n") {
        // A commit of this repository, as git itself reads describe's output (not necessarily
        // HEAD: the programs may have been built before the last commit).
        std::string revision = match[1].str();
        if (revision.size() > 6 && revision.compare(revision.size() - 6, 6, "-dirty") == 0)
            revision.resize(revision.size() - 6);
        auto commit = inkfin_test::run_command(
            {git, "-C", root, "rev-parse", "--verify", "--quiet", revision + "^{commit}"});
        EXPECT_EQ(commit.exit_code, 0) << "revision " << match[1] << " is no commit of " << root;
    } else {
        EXPECT_EQ(match[1].str(), "unknown");
    }
}

TEST(VersionFlag, InkbakeAndEmeshSayVersionFormatAndRevision) {
    auto r = inkbake({"--version"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "");
    expect_version_shape("inkbake", r.out, true);
    r = emesh({"--version"});
    EXPECT_EQ(r.exit_code, 0);
    EXPECT_EQ(r.err, "");
    expect_version_shape("emesh", r.out, false);
}

TEST(InkbakeSniffing, AnObjNamedStlBakesAsAnObj) {
    const std::string dir = fresh_dir("sniff");
    write_file(dir + "/cube.stl", kCubeObj);
    auto r = inkbake({dir + "/cube.stl", "-o", dir + "/cube.emesh"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    nlohmann::json info = cli_test::info_json(dir + "/cube.emesh");
    // The quad cube of the OBJ (as a binary STL it was refused: "942681648 triangles").
    EXPECT_EQ(info["vertices"], 8);
    EXPECT_EQ(info["triangles"], 12);
}

TEST(InkbakeSniffing, ABadGlbMagicAndNoFormatAreSaidPlainly) {
    const std::string dir = fresh_dir("sniff_bad");
    write_file(dir + "/model.glb", std::string("glTX\x02\0\0\0\x14\0\0\0\0\0\0\0JSON", 20));
    auto r = inkbake({dir + "/model.glb", "-o", dir + "/out.emesh"});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_EQ(r.err, "inkbake: error: " + dir +
                         "/model.glb: not a GLB: bad magic \"glTX\" (a GLB starts with \"glTF\")\n");
    write_file(dir + "/notes", "shopping list\n");
    r = inkbake({dir + "/notes", "-o", dir + "/out.emesh"});
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_EQ(r.err.rfind("inkbake: error: " + dir + "/notes: unrecognised file format: looked for glTF", 0), 0u)
        << r.err;
    EXPECT_EQ(cli_test::count_lines_with(r.err, "inkbake: error:"), 1);
    EXPECT_FALSE(inkfin_test::file_exists(dir + "/out.emesh"));
}

}  // namespace
