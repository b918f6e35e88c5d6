#include "drop_bake.h"

#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <utility>
#include <vector>

#include "child_process.h"
#include "emesh.h"
#include "ffmpeg_encoder.h"
#include "version.h"

namespace inkfin {

namespace {

// What shapes the baked file besides the source: a default bake by this build's inkbake (its
// version and revision) writing this minor. A change of any gives other names, so an old cache
// is never shown as new.
std::string bake_key() {
    return std::string("inkbake ") + INKFIN_VERSION + " " + kBuildRevision + " minor " +
           std::to_string(emesh::kMinorVersion) + " default options";
}

std::string lower_extension(const std::string& path) {
    std::string e = std::filesystem::path(path).extension().string();
    for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
    return e;
}

// inkbake beside this program (the build's bin/, an install's bin/), else on $PATH.
std::string inkbake_program() {
    std::error_code error;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
    if (!error) {
        const std::filesystem::path beside = self.parent_path() / "inkbake";
        if (access(beside.c_str(), X_OK) == 0) return beside.string();
    }
    return find_on_path("inkbake");
}

// The first line of `path` that says what went wrong (inkbake's "inkbake: error: ..."), else
// the first line.
std::string first_error_line(const std::string& path) {
    std::ifstream in(path);
    std::string line, first;
    while (std::getline(in, line)) {
        if (first.empty()) first = line;
        if (line.find("error:") != std::string::npos) return line;
    }
    return first.empty() ? std::string("inkbake failed without a message") : first;
}

}  // namespace

std::string bake_cache_dir() {
    if (const char* dir = std::getenv("INKFIN_CACHE_DIR"); dir && *dir) return dir;
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::string(xdg) + "/inkfin";
    if (const char* home = std::getenv("HOME"); home && *home) return std::string(home) + "/.cache/inkfin";
    return "/tmp/inkfin-cache";
}

DropBake::~DropBake() { stop(); }

void DropBake::stop() {
    if (pid_ <= 0) return;
    stop_child(pid_);
    pid_ = -1;
    if (!log_.empty()) std::remove(log_.c_str());
    // A bake stopped midway leaves its temporary (".NAME.tmp.XXXXXX", the atomic writer's, beside
    // the output): the cache keeps only finished files.
    const std::filesystem::path output(output_);
    const std::string prefix = "." + output.filename().string() + ".tmp.";
    std::error_code error;
    for (const auto& entry : std::filesystem::directory_iterator(output.parent_path(), error))
        if (entry.path().filename().string().rfind(prefix, 0) == 0) std::filesystem::remove(entry.path(), error);
}

void DropBake::start(const std::string& source) {
    stop();
    source_ = source;
    pending_ = {};
    auto fail = [&](const std::string& why) { pending_ = {Result::failed, "", source, why}; };
    const std::string extension = lower_extension(source);
    if (extension == ".emesh") {
        pending_ = {Result::ready, source, source, ""};
        return;
    }
    static const char* const kSources[] = {".obj", ".ply", ".off", ".stl", ".gltf", ".glb"};
    bool known = false;
    for (const char* e : kSources) known = known || extension == e;
    if (!known) return fail("cannot show a '" + extension + "' file: drop an .emesh or a model (.obj .ply .off .stl .gltf .glb)");

    // The name: the source's bytes and the bake's key. A .gltf may name buffer files beside it,
    // which its bytes do not cover: it is baked every time, into a name of its own path.
    std::ifstream in(source, std::ios::binary);
    if (!in) return fail(std::string("cannot read it: ") + std::strerror(errno));
    const std::vector<char> bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    const std::string key_text = bake_key();
    const uint64_t key_seed = emesh::xxh64(key_text.data(), key_text.size());
    const bool cacheable = extension != ".gltf";
    const uint64_t key = cacheable ? emesh::xxh64(bytes.data(), bytes.size(), key_seed)
                                   : emesh::xxh64(source.data(), source.size(), key_seed);
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)key);
    const std::string dir = bake_cache_dir();
    std::error_code made;
    std::filesystem::create_directories(dir, made);
    if (made) return fail("cannot make the bake cache " + dir + ": " + made.message());
    output_ = dir + "/" + std::filesystem::path(source).stem().string() + "-" + hex + ".emesh";
    struct stat st;
    if (cacheable && stat(output_.c_str(), &st) == 0 && S_ISREG(st.st_mode)) {
        pending_ = {Result::ready, output_, source, ""};
        return;
    }

    const std::string inkbake = inkbake_program();
    if (inkbake.empty()) return fail("inkbake is not beside inkview nor on the PATH: cannot bake a dropped model");
    log_ = output_ + ".log";
    int error = 0;
    pid_ = spawn_quiet({inkbake, source, "-o", output_, "-q"}, -1, log_, error);
    if (pid_ < 0) return fail("cannot start " + inkbake + ": " + std::strerror(error));
}

DropBake::Result DropBake::poll() {
    if (pending_.kind != Result::nothing) return std::exchange(pending_, Result{});
    if (pid_ <= 0) return {};
    int status = 0;
    const pid_t done = waitpid(pid_, &status, WNOHANG);
    if (done == 0 || (done < 0 && errno == EINTR)) return {};
    pid_ = -1;
    Result result;
    result.source = source_;
    if (done > 0 && WIFEXITED(status) && WEXITSTATUS(status) == 0) {
        result.kind = Result::ready;
        result.path = output_;
    } else {
        result.kind = Result::failed;
        // "inkbake: error: SOURCE: what" says the source again; the window names it itself.
        std::string line = first_error_line(log_);
        for (const std::string& prefix : {std::string("inkbake: error: "), source_ + ": "})
            if (line.rfind(prefix, 0) == 0) line = line.substr(prefix.size());
        result.message = line;
    }
    std::remove(log_.c_str());
    return result;
}

}  // namespace inkfin
