#include "file_watch.h"

#include <sys/stat.h>

#include <utility>

namespace inkfin {

FileWatch::FileWatch(std::string path) : path_(std::move(path)), last_(stamp()) {}

FileWatch::Stamp FileWatch::stamp() const {
    Stamp s;
    struct stat st;
    if (stat(path_.c_str(), &st) != 0) return s;
    s.exists = true;
    s.device = st.st_dev;
    s.inode = st.st_ino;
    s.size = (unsigned long long)st.st_size;
    s.modified_ns = (long long)st.st_mtim.tv_sec * 1000000000LL + st.st_mtim.tv_nsec;
    return s;
}

bool FileWatch::changed() {
    const Stamp now = stamp();
    if (!now.exists) {
        last_.exists = false;  // its return will differ
        return false;
    }
    if (now == last_) return false;
    last_ = now;
    return true;
}

}  // namespace inkfin
