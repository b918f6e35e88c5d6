#include "embedded_files.h"

#include <string>

#include "inkfin/failure.h"

namespace inkfin {

const EmbeddedFile& embedded_file(std::string_view name) {
    for (size_t i = 0; i < kEmbeddedFileCount; ++i)
        if (name == kEmbeddedFiles[i].name) return kEmbeddedFiles[i];
    throw InternalError("no embedded file named " + std::string(name));
}

}  // namespace inkfin
