#include "notes.h"

#include <cstdio>

#include "inkfin/render.h"

namespace inkfin {

namespace {
NoteHandler& handler() {
    static NoteHandler installed;
    return installed;
}
}  // namespace

void set_note_handler(NoteHandler handler_to_use) { handler() = std::move(handler_to_use); }

void note(const std::string& text) {
    if (handler()) {
        handler()(text);
        return;
    }
    std::fprintf(stderr, "inkfin: %s\n", text.c_str());
}

}  // namespace inkfin
