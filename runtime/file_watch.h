// inkview --watch: whether the file shown has changed on disk since it was last looked at, by
// its identity and stamp (device, inode, size, modification time), so that a re-bake in another
// terminal (inkbake replaces the file by a rename: a new inode) or an edit in place is noticed.
#pragma once

#include <string>

namespace inkfin {

class FileWatch {
public:
    explicit FileWatch(std::string path);  // takes the file's stamp as it is now
    // True once for each change seen since the last call; false while the file is missing (a
    // rename in progress, a file deleted to be written again): its return counts as the change.
    bool changed();

private:
    struct Stamp {
        bool exists = false;
        unsigned long long device = 0, inode = 0, size = 0;
        long long modified_ns = 0;
        bool operator==(const Stamp& o) const {
            return exists == o.exists && device == o.device && inode == o.inode && size == o.size &&
                   modified_ns == o.modified_ns;
        }
    };
    Stamp stamp() const;

    std::string path_;
    Stamp last_;
};

}  // namespace inkfin
