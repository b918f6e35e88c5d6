// The library's notes (inkfin/render.h, set_note_handler): what a pass says once when it draws
// nothing for a reason the user should hear.
#pragma once

#include <string>

namespace inkfin {

// Hands `note` to the program's handler, or prints `inkfin: NOTE` on stderr.
void note(const std::string& text);

}  // namespace inkfin
