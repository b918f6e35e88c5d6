// version.cpp — the --version text, from the project version, the format's and the revision.
#include "version.h"

#include "emesh.h"

namespace inkfin {

std::string version_text(const char* program, EmeshUse use) {
    const std::string major = std::to_string(emesh::kMajorVersion);
    const std::string newest = major + "." + std::to_string(emesh::kMinorVersion);
    // SPEC.md: a reader of major 1 reads every minor of it (later minors' new sections are
    // skipped), and the writer stamps the lowest minor the file's sections need.
    std::string text = std::string(program) + " " INKFIN_VERSION " (revision " + kBuildRevision + ")\n";
    text += ".emesh format: ";
    if (use == EmeshUse::writes) text += "writes " + major + ".0 to " + newest + " (the lowest minor a file's sections need), ";
    text += "reads " + major + ".x (" + newest + " and older in full)";
    return text;
}

}  // namespace inkfin
