// Every malformed input of malformed_cases.cpp, and every file of the shared test data's bad/
// folder, run through what inkbake and emesh do with a file: an importer and the bake (then the
// written file must validate), or emesh::open() and emesh::validate(). Each case runs in a child
// process, so a crash, a sanitizer report or a hang is counted instead of ending the test.
// The table of outcomes by kind is printed and written to malformed-inputs.md in the build
// folder (scripts/test.sh shows it).
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <csignal>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include "bake.h"
#include "emesh.h"
#include "importers.h"
#include "malformed_cases.h"

namespace {

using malformed::Case;
using malformed::Outcome;

// Child exit codes. Anything else (a signal, ASan's abort, exit 1) counts as a crash.
constexpr int kExitFor[malformed::kOutcomeCount] = {10, 11, 12};
constexpr int kExitBadMessage = 20;    // refused, but without a usable one-line message
constexpr int kExitInvalidOutput = 21; // a bake succeeded and wrote a file validate() refuses
constexpr unsigned kChildSeconds = 30;

std::string scratch_folder() {
    static const std::string folder = [] {
        // TMPDIR when the run names one (the suite's own folder under ctest), else memory:
        // 1530 small files are written and read back.
        const char* tmpdir = getenv("TMPDIR");
        std::string base = tmpdir && *tmpdir ? tmpdir : access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
        std::string path = base + "/inkfin_malformed_" + std::to_string(getpid());
        mkdir(path.c_str(), 0700);
        return path;
    }();
    return folder;
}

bool one_line(const std::string& message) {
    return !message.empty() && message.find('\n') == std::string::npos;
}

int run_emesh_case(const Case& c) {
    // 8-byte aligned, as a mapping would be.
    std::vector<uint64_t> storage(c.bytes.size() / 8 + 1);
    std::memcpy(storage.data(), c.bytes.data(), c.bytes.size());
    emesh::View view;
    if (emesh::Error error = emesh::open(storage.data(), c.bytes.size(), view))
        return one_line(error.message) ? kExitFor[0] : kExitBadMessage;
    const std::vector<emesh::Error> problems = emesh::validate(storage.data(), c.bytes.size());
    if (!problems.empty()) return one_line(problems.front().message) ? kExitFor[0] : kExitBadMessage;
    return kExitFor[int(Outcome::accepted)];
}

int run_import_case(const Case& c, const std::string& folder) {
    std::string input = c.path;
    if (input.empty()) {
        input = folder + "/input." + c.format;
        std::ofstream(input, std::ios::binary | std::ios::trunc).write(c.bytes.data(), std::streamsize(c.bytes.size()));
    }
    inkbake::PolygonSoup soup;
    if (inkbake::ImportError error = inkbake::import_any(input, soup))
        return one_line(error.message) ? kExitFor[0] : kExitBadMessage;
    bool warned = !soup.warnings.empty();
    inkbake::BakedMesh mesh;
    if (inkbake::BakeError error = inkbake::bake(std::move(soup), {}, mesh))
        return one_line(error.message) ? kExitFor[0] : kExitBadMessage;
    warned = warned || !mesh.warnings.empty();
    const std::string output = folder + "/output.emesh";
    if (emesh::Error error = inkbake::write_baked(output, mesh, "{}")) return kExitBadMessage;
    emesh::MappedFile file;
    if (file.map(output) || !emesh::validate(file.data(), file.size()).empty()) return kExitInvalidOutput;
    unlink(output.c_str());
    return kExitFor[int(warned ? Outcome::repaired : Outcome::accepted)];
}

struct Result {
    bool finished = false;  // exited with one of the outcome codes
    Outcome outcome = Outcome::clean_error;
    std::string problem;    // what went wrong otherwise: "crashed (signal 11)", "hung", ...
};

Result run_in_child(const Case& c) {
    std::fflush(nullptr);
    const pid_t pid = fork();
    if (pid == 0) {
        alarm(kChildSeconds);
        const std::string folder = scratch_folder() + "/" + std::to_string(getpid());
        mkdir(folder.c_str(), 0700);
        const int code = c.format == "emesh" && c.path.empty() ? run_emesh_case(c) : run_import_case(c, folder);
        unlink((folder + "/input." + c.format).c_str());
        unlink((folder + "/output.emesh").c_str());
        rmdir(folder.c_str());
        _exit(code);  // no gtest teardown, no atexit handlers in the child
    }
    Result result;
    int status = 0;
    if (pid < 0 || waitpid(pid, &status, 0) != pid) {
        result.problem = "could not run";
        return result;
    }
    if (WIFSIGNALED(status)) {
        result.problem = WTERMSIG(status) == SIGALRM ? "hung (over " + std::to_string(kChildSeconds) + " s)"
                                                     : "crashed (signal " + std::to_string(WTERMSIG(status)) + ")";
        return result;
    }
    const int code = WEXITSTATUS(status);
    for (int i = 0; i < malformed::kOutcomeCount; ++i)
        if (code == kExitFor[i]) {
            result.finished = true;
            result.outcome = Outcome(i);
            return result;
        }
    result.problem = code == kExitBadMessage     ? "refused without a one-line message"
                     : code == kExitInvalidOutput ? "baked a file that does not validate"
                                                  : "crashed or a sanitizer report (exit " + std::to_string(code) + ")";
    return result;
}

struct Row {
    std::map<std::string, int> formats;  // inputs per format
    std::array<int, malformed::kOutcomeCount> outcomes{};
    int failures = 0;  // crashes, hangs, sanitizer reports, bad messages, invalid output
};

std::string table(const std::vector<std::string>& kinds, const std::map<std::string, Row>& rows) {
    std::ostringstream out;
    out << "| kind | inputs (by format) | clean error | repaired with a warning | accepted | crash, hang or sanitizer report |\n"
        << "|---|---|---:|---:|---:|---:|\n";
    Row total;
    for (const std::string& kind : kinds) {
        auto found = rows.find(kind);
        if (found == rows.end()) continue;
        const Row& row = found->second;
        int inputs = 0;
        std::string formats;
        for (const auto& [format, count] : row.formats) {
            inputs += count;
            formats += (formats.empty() ? "" : ", ") + format + " " + std::to_string(count);
        }
        out << "| " << kind << " | " << inputs << " (" << formats << ") | " << row.outcomes[0] << " | "
            << row.outcomes[1] << " | " << row.outcomes[2] << " | " << row.failures << " |\n";
        for (int i = 0; i < malformed::kOutcomeCount; ++i) total.outcomes[i] += row.outcomes[i];
        total.failures += row.failures;
        total.formats["all"] += inputs;
    }
    out << "| **all** | " << total.formats["all"] << " | " << total.outcomes[0] << " | " << total.outcomes[1]
        << " | " << total.outcomes[2] << " | " << total.failures << " |\n";
    return out.str();
}

TEST(MalformedInputs, EveryKindEndsInACleanErrorOrARepairNeverACrash) {
    std::vector<Case> cases = malformed::generated_cases();
    const std::vector<Case> third_party = malformed::files_under(std::string(INKFIN_TESTDATA_DIR) + "/bad");
    cases.insert(cases.end(), third_party.begin(), third_party.end());
    std::vector<std::string> kinds = malformed::kKinds;
    kinds.push_back("third-party bad files");

    // Made here, before any fork, so that every child works under this process's folder.
    const std::string scratch = scratch_folder();
    std::map<std::string, Row> rows;
    for (const Case& c : cases) {
        Row& row = rows[c.kind];
        row.formats[c.format] += 1;
        const Result result = run_in_child(c);
        if (!result.finished) {
            row.failures += 1;
            ADD_FAILURE() << c.kind << ", " << c.format << ", " << c.name << ": " << result.problem;
            continue;
        }
        row.outcomes[int(result.outcome)] += 1;
        const bool allowed = std::find(c.allowed.begin(), c.allowed.end(), result.outcome) != c.allowed.end();
        EXPECT_TRUE(allowed) << c.kind << ", " << c.format << ", " << c.name << ": "
                             << malformed::outcome_name(result.outcome);
    }
    std::error_code ignored;
    std::filesystem::remove_all(scratch, ignored);  // also what a crashed child left

    const std::string report = "Malformed inputs (tests/malformed): " + std::to_string(cases.size()) +
                               " inputs, each in its own process.\n\n" + table(kinds, rows);
    std::printf("\n%s\n", report.c_str());
    std::ofstream(INKFIN_MALFORMED_REPORT) << report;
    // Every kind the issue names was tried.
    for (const std::string& kind : malformed::kKinds) EXPECT_GT(rows[kind].formats.size(), 0u) << kind;
}

}  // namespace
