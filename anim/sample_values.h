// sample_values.h: a sampler evaluated in double, the one definition both pose.h's sample() and
// evaluate() use (evaluate keeps the double values through the matrices; sample() rounds them).
#pragma once

#include <vector>

#include "pose.h"

namespace inkfin::anim::detail {

// `out` gets the sampler's `components` values at `seconds`; a rotation is slerped between the
// normalized keys the short way and the result normalized. False (and `out` empty) when the
// sampler has no key, no components, or floats outside rig.keys.
bool sample_values(const Rig& rig, const emesh::Sampler& sampler, bool rotation, double seconds,
                   std::vector<double>& out);

}  // namespace inkfin::anim::detail
