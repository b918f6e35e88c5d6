#include "scan_noise.h"

#include <cmath>

namespace inkfin_test {

namespace {

// A well-mixed 32-bit value for a lattice point: each coordinate is folded in with a different
// odd multiplier (constants known to mix well, from MurmurHash3's and xxHash's finalizers), then
// the bits are spread by xor-shifts and multiplications, so neighbouring points (and seeds) get
// unrelated values.
uint32_t lattice_hash(int32_t x, int32_t y, int32_t z, uint32_t seed) {
    uint32_t h = seed * 0x9e3779b9u;
    h ^= uint32_t(x) * 0x85ebca6bu;
    h = (h << 13) | (h >> 19);
    h ^= uint32_t(y) * 0xc2b2ae35u;
    h = (h << 13) | (h >> 19);
    h ^= uint32_t(z) * 0x27d4eb2fu;
    for (int round = 0; round < 2; ++round) {
        h ^= h >> 16;
        h *= 0x7feb352du;
        h ^= h >> 15;
    }
    return h;
}

// The lattice value at a point, in [-1, 1].
double lattice_value(int32_t x, int32_t y, int32_t z, uint32_t seed) {
    return double(lattice_hash(x, y, z, seed)) / 2147483647.5 - 1.0;
}

// 3t^2 - 2t^3: zero slope at both ends, so neighbouring cells meet with the same gradient.
double fade(double t) { return t * t * (3.0 - 2.0 * t); }

// One octave: the lattice values at the 8 corners of the cell around (x, y, z), blended.
double value_noise(double x, double y, double z, uint32_t seed) {
    const double fx = std::floor(x), fy = std::floor(y), fz = std::floor(z);
    const int32_t ix = int32_t(fx), iy = int32_t(fy), iz = int32_t(fz);
    const double tx = fade(x - fx), ty = fade(y - fy), tz = fade(z - fz);
    auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
    double plane[2];
    for (int dz = 0; dz < 2; ++dz) {
        double row[2];
        for (int dy = 0; dy < 2; ++dy)
            row[dy] = lerp(lattice_value(ix, iy + dy, iz + dz, seed), lattice_value(ix + 1, iy + dy, iz + dz, seed), tx);
        plane[dz] = lerp(row[0], row[1], ty);
    }
    return lerp(plane[0], plane[1], tz);
}

}  // namespace

double scan_noise(double x, double y, double z, const ScanNoise& noise) {
    double sum = 0, weights = 0, weight = 1, frequency = 1.0 / noise.feature;
    for (int octave = 0; octave < noise.octaves; ++octave) {
        // Each octave its own seed, so that the finer lattices do not repeat the coarse one's values.
        sum += weight * value_noise(x * frequency, y * frequency, z * frequency, noise.seed + uint32_t(octave) * 7919u);
        weights += weight;
        weight *= 0.5;
        frequency *= 2.0;
    }
    // Each octave is in [-1, 1], so their weighted mean is too.
    return weights > 0 ? sum / weights : 0.0;
}

}  // namespace inkfin_test
