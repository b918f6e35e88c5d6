// fuzz_<kind> — an importer and the whole bake pipeline on arbitrary bytes given the file name
// extension FUZZ_EXTENSION. Any outcome but a crash, a sanitizer report or a hang is fine; a
// successful bake must also produce a file the validator accepts.
#include <fcntl.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <string>

#include "bake.h"
#include "importers.h"

namespace {

const std::string& scratch_path() {
    // tmpfs when there is one: each input is written once and read back by the importer.
    static const std::string path = std::string(access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp") +
                                    "/inkfin_fuzz_" + std::to_string(getpid()) + FUZZ_EXTENSION;
    return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const std::string& path = scratch_path();
    int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fd < 0) return 0;
    for (size_t done = 0; done < size;) {
        ssize_t n = write(fd, data + done, size - done);
        if (n <= 0) break;
        done += size_t(n);
    }
    close(fd);
    inkbake::PolygonSoup soup;
    const bool failed = bool(inkbake::import_any(path, soup));
    unlink(path.c_str());  // read: nothing is left behind in /dev/shm when the run ends
    if (failed) return 0;
    // Keep inputs that expand into huge meshes from dominating the run.
    if (soup.corner_position.size() > 4'000'000) return 0;
    inkbake::BakedMesh mesh;
    if (inkbake::bake(std::move(soup), {}, mesh)) return 0;
    const std::string out = path + ".emesh";
    if (inkbake::write_baked(out, mesh, "{}")) return 0;
    emesh::MappedFile file;
    if (file.map(out)) abort();
    if (!emesh::validate(file.data(), file.size()).empty()) abort();  // a bake must always validate
    unlink(out.c_str());
    return 0;
}
