// malformed_cases.h — malformed inputs, made from small valid files of every format the tools
// read, grouped by the kind of damage (truncated, bit-flipped, bad version, huge counts,
// out-of-range indices, NaN, node cycles, empty), each with the outcomes it may have.
#pragma once

#include <string>
#include <vector>

namespace malformed {

enum class Outcome {
    clean_error,  // refused: one error line, nothing written
    repaired,     // read, with a warning saying what was dropped or fixed
    accepted,     // read without a warning (the damage left a valid file, e.g. a cut OBJ)
};
constexpr int kOutcomeCount = 3;
const char* outcome_name(Outcome outcome);

struct Case {
    std::string kind;       // one of kKinds, or "third-party bad files"
    std::string format;     // the extension the file is written with: obj, ply, stl, gltf, glb, emesh...
    std::string name;       // what was done, for failure messages
    std::string bytes;
    // Outcomes the case may have; a case whose damage must always be caught allows clean_error only.
    std::vector<Outcome> allowed;
    std::string path = {};  // when set, the file is read where it is (glTFs with external buffers)
};

// The kinds the table reports, in its row order.
extern const std::vector<std::string> kKinds;

// Every generated case (deterministic: fixed seeds for the bit flips).
std::vector<Case> generated_cases();

// Every file under `dir` (the shared test data's bad/ folder), any non-crashing outcome allowed.
std::vector<Case> files_under(const std::string& dir);

}  // namespace malformed
