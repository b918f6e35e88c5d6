// inkview: draws a baked .emesh as an ink drawing, in a window or headless into a PNG.
// Every failure leaves as one line, `inkview: error: <file>: <what>`, and the contract's exit
// code (1 usage, 2 I/O, 3 invalid file, 4 GL or internal).
#include <cstdio>
#include <exception>
#include <new>
#include <string>

#include "apps.h"
#include "emesh.h"
#include "fail.h"
#include "inkfin/render.h"
#include "options.h"
#include "huge_pages.h"
#include "truncation_guard.h"

int main(int argc, char** argv) {
    inkfin::reexec_with_huge_pages(argv);  // big meshes: far fewer page faults (huge_pages.h)
    const auto start = inkfin::Clock::now();
    inkfin::ParseResult parsed = inkfin::parse_options(argc, argv);
    if (parsed.exit_code) return *parsed.exit_code;
    const inkfin::Options& options = parsed.options;
    // The render library's notes are inkview's to say.
    inkfin::set_note_handler([](const std::string& note) { std::fprintf(stderr, "inkview: %s\n", note.c_str()); });
    // A file truncated while it is mapped reads as zeros and is then reported (see
    // emesh::MappedFile::check_unchanged), instead of a SIGBUS.
    emesh::install_truncation_guard();
    try {
        return options.headless ? inkfin::run_headless(options, start) : inkfin::run_window(options, start);
    } catch (const inkfin::HashMismatch& failure) {
        return inkfin::fail(failure.code(), failure.subject(), std::string(failure.what()) + "; --ignore-hashes draws it anyway");
    } catch (const inkfin::Failure& failure) {
        return inkfin::fail(failure, options.input);
    } catch (const std::bad_alloc&) {
        return inkfin::fail(inkfin::kExitInternal, options.input, "out of memory");
    } catch (const std::exception& error) {
        return inkfin::fail(inkfin::kExitInternal, options.input, error.what());
    }
}
