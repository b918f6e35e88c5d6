// truncation_guard.h — a program's defence against a mapped file truncated under it.
//
// A read past the new end of a truncated file's map raises SIGBUS, which kills the process. The
// guard is a SIGBUS handler plus a table of the live emesh::MappedFile maps (it is their
// emesh::MappingWatcher): a fault inside one maps zero-filled pages over the rest of that map
// and marks it damaged, so the reader carries on over zeros and MappedFile::check_unchanged()
// reports the file as changed. Faults at other addresses go to the handler that was there before.
//
// Process plumbing, not the file contract: the format library never installs a signal handler,
// so this lives with the programs. (The name stays in namespace emesh beside the MappedFile it
// guards, as its callers know it.)
#pragma once

namespace emesh {

// Installs the handler and the watcher (once; later calls do nothing). Programs call it at
// start, before their first map.
void install_truncation_guard();

}  // namespace emesh
