// The error line of all three programs: `PROGRAM: error: FILE: WHAT` on stderr, and the exit code
// of the contract (inkfin/failure.h). One definition, so inkbake, emesh and inkview cannot drift.
#pragma once

#include <string>

#include "inkfin/failure.h"

namespace inkfin {

// The name that leads every error line ("inkbake", "emesh", "inkview"); main() sets it first.
void set_program_name(const char* name);
const char* program_name();

// Prints the error line about `file` and returns `code`, so a command can `return fail(...)`.
int fail(int code, const std::string& file, const std::string& what);

// The same line for a mistake that is about no file (a command line CLI11 refuses, out of
// memory): `PROGRAM: error: WHAT`.
int fail_without_file(int code, const std::string& what);

// The error line of a thrown Failure: about its subject, or `fallback_subject` (the input) when
// the layer that threw did not know the file.
int fail(const Failure& failure, const std::string& fallback_subject);

}  // namespace inkfin
