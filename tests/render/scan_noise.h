// Deterministic noise for test surfaces that look scanned (make_noisy_sphere in test_meshes.h):
// a sum of octaves of smooth value noise, each octave's bumps half the size and half the height
// of the last, from a hashed integer lattice, so a seed names one surface on every machine.
#pragma once

#include <cstdint>

namespace inkfin_test {

struct ScanNoise {
    double amplitude = 0.015;  // the largest radial displacement, in model radii (1.5%)
    double feature = 0.05;     // the coarsest bumps' lattice spacing, in model radii
    // 0.05, 0.025, 0.0125: from bumps a few edges wide down to the edge length of
    // make_scan_sphere's mesh (about 0.025) and below it, where it is a scanner's per-vertex jitter.
    int octaves = 3;
    uint32_t seed = 1;
};

// The noise at (x, y, z) (in model radii), in [-1, 1]; amplitude is not applied. Continuous with
// a continuous gradient (a cubic fade between lattice values), so the bumps are smooth, not steps.
double scan_noise(double x, double y, double z, const ScanNoise& noise);

}  // namespace inkfin_test
