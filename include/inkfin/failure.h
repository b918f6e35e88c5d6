// inkfin/failure.h: how inkfin says something went wrong, in the three programs and in the render
// library. Every failure carries the exit code of the command-line contract (docs/conventions.md)
// and the file it is about, so any layer can throw and only the program's main() decides what
// reaches stderr (cli/fail.h writes the one line). A program embedding the renderer catches
// Failure like any std::runtime_error and reads code() to tell its own mistake (usage), an
// unreadable file (io), a refused file (invalid_file) and a GL problem (internal) apart.
#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace inkfin {

enum ExitCode : int {
    kExitOk = 0,
    kExitUsage = 1,
    kExitIo = 2,
    kExitInvalidFile = 3,
    kExitInternal = 4,  // GL and everything else that is not the user's or the file's fault
};

class Failure : public std::runtime_error {
public:
    // `subject` is the file the message is about (input mesh, output PNG); it leads the line.
    Failure(ExitCode code, std::string subject, const std::string& what)
        : std::runtime_error(what), code_(code), subject_(std::move(subject)) {}
    ExitCode code() const { return code_; }
    const std::string& subject() const { return subject_; }
    void set_subject_if_empty(const std::string& subject) {
        if (subject_.empty()) subject_ = subject;
    }

private:
    ExitCode code_;
    std::string subject_;
};

// A file whose section or table hashes differ from its bytes (kExitInvalidFile): damaged or
// edited. Model::open(path, false) draws it anyway (inkview: --ignore-hashes).
class HashMismatch : public Failure {
public:
    HashMismatch(std::string subject, const std::string& what) : Failure(kExitInvalidFile, std::move(subject), what) {}
};

// A GL, context or build problem; the subject is filled in by whoever knows the file.
class InternalError : public Failure {
public:
    explicit InternalError(const std::string& what) : Failure(kExitInternal, "", what) {}
};

}  // namespace inkfin
