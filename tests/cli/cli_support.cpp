#include "cli_support.h"

#include <gtest/gtest.h>

#include <sstream>

namespace cli_test {

inkfin_test::CommandResult inkbake(const std::vector<std::string>& args) {
    std::vector<std::string> argv{inkfin_test::program("inkbake")};
    argv.insert(argv.end(), args.begin(), args.end());
    return inkfin_test::run_command(argv);
}

inkfin_test::CommandResult emesh(const std::vector<std::string>& args) {
    std::vector<std::string> argv{inkfin_test::program("emesh")};
    argv.insert(argv.end(), args.begin(), args.end());
    return inkfin_test::run_command(argv);
}

nlohmann::json info_json(const std::string& path) {
    inkfin_test::CommandResult r = emesh({"info", path, "--json"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return nlohmann::json::parse(r.out, nullptr, false);
}

int count_lines_with(const std::string& text, const std::string& needle) {
    std::istringstream s(text);
    std::string line;
    int n = 0;
    while (std::getline(s, line)) n += line.find(needle) != std::string::npos;
    return n;
}

std::string testdata(const std::string& relative) {
    const std::string root = INKFIN_TESTDATA_DIR;
    if (!inkfin_test::file_exists(root)) return "";
    return root + "/" + relative;
}

}  // namespace cli_test
