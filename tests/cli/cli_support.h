// cli_support.h — baking and inspecting through the real programs.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "run_command.h"

namespace cli_test {

inkfin_test::CommandResult inkbake(const std::vector<std::string>& args);
inkfin_test::CommandResult emesh(const std::vector<std::string>& args);

// `emesh info FILE --json`, parsed; fails the test when the command fails.
nlohmann::json info_json(const std::string& emesh_path);

// Lines of `text` that contain `needle`.
int count_lines_with(const std::string& text, const std::string& needle);

std::string testdata(const std::string& relative);  // "" when ../shared/testdata is absent

}  // namespace cli_test
