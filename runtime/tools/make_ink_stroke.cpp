// Generates samples/ink_stroke.png, the texture of every outline: a brush stroke running along
// x (it tiles in x), ink where the gray is high. Procedural and deterministic (fixed seed), so
// the committed PNG can be remade byte for byte:  inkfin_make_ink_stroke samples/ink_stroke.png
//
// The stroke is a band around the middle row whose two edges wander (slow swell of the brush
// and a fine ragged fringe), with dry-brush streaks that break the ink near the edges only: the
// middle 40% is always solid, so even a thin line never breaks apart.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include <stb_image_write.h>

namespace {

constexpr int kWidth = 1024;  // along the stroke; must tile
constexpr int kHeight = 64;   // across the stroke
constexpr double kPi = 3.14159265358979323846;

// A small deterministic generator (64-bit LCG), so the output does not depend on the C library.
struct Random {
    uint64_t state;
    double next() {
        state = state * 6364136223846793005ull + 1442695040888963407ull;
        return double(state >> 11) / double(1ull << 53);
    }
};

// Periodic noise in x: a sum of sines of whole frequencies (so it tiles) with random phases.
struct PeriodicNoise {
    std::vector<double> frequency, amplitude, phase;
    PeriodicNoise(Random& random, int lowest, int highest, double falloff) {
        for (int f = lowest; f <= highest; ++f) {
            frequency.push_back(f);
            amplitude.push_back(std::pow(double(f), -falloff) * (0.5 + random.next()));
            phase.push_back(2.0 * kPi * random.next());
        }
        double total = 0;
        for (double a : amplitude) total += a;
        for (double& a : amplitude) a /= total;  // |noise| <= 1
    }
    double operator()(double u) const {  // u in [0, 1)
        double sum = 0;
        for (size_t i = 0; i < frequency.size(); ++i)
            sum += amplitude[i] * std::sin(2.0 * kPi * frequency[i] * u + phase[i]);
        return sum;
    }
};

double smoothstep(double edge0, double edge1, double x) {
    double t = std::fmin(std::fmax((x - edge0) / (edge1 - edge0), 0.0), 1.0);
    return t * t * (3.0 - 2.0 * t);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: inkfin_make_ink_stroke OUT.png\n");
        return 1;
    }
    Random random{20240607};
    PeriodicNoise swell(random, 1, 6, 1.0);      // the brush pressing harder and lighter
    PeriodicNoise fringe_top(random, 20, 160, 0.6);
    PeriodicNoise fringe_bottom(random, 20, 160, 0.6);
    // Dry-brush streaks: each streak is a row band with its own periodic on/off pattern.
    constexpr int kStreaks = 14;
    std::vector<PeriodicNoise> streak_pattern;
    std::vector<double> streak_row;
    for (int i = 0; i < kStreaks; ++i) {
        streak_pattern.emplace_back(random, 3, 40, 0.8);
        double side = i % 2 ? 1.0 : -1.0;
        streak_row.push_back(0.5 + side * (0.24 + 0.2 * random.next()));
    }

    std::vector<uint8_t> pixels(size_t(kWidth) * kHeight);
    for (int y = 0; y < kHeight; ++y) {
        const double v = (y + 0.5) / kHeight;
        for (int x = 0; x < kWidth; ++x) {
            const double u = (x + 0.5) / kWidth;
            const double half = 0.38 + 0.10 * swell(u);
            const double top = 0.5 - half + 0.16 * fringe_top(u);
            const double bottom = 0.5 + half + 0.16 * fringe_bottom(u);
            // About one texel of soft edge, so mipmaps stay smooth.
            const double soft = 1.0 / kHeight;
            double ink = smoothstep(top - soft, top + soft, v) * (1.0 - smoothstep(bottom - soft, bottom + soft, v));
            for (int i = 0; i < kStreaks; ++i) {
                const double distance = std::fabs(v - streak_row[i]) * kHeight;  // texels
                const double gap = smoothstep(0.05, 0.3, streak_pattern[i](u));  // where the brush ran dry
                ink *= 1.0 - gap * (1.0 - smoothstep(0.8, 2.2, distance));
            }
            if (std::fabs(v - 0.5) < 0.2) ink = 1.0;
            pixels[size_t(y) * kWidth + x] = uint8_t(std::lround(255.0 * ink));
        }
    }
    if (!stbi_write_png(argv[1], kWidth, kHeight, 1, pixels.data(), kWidth)) {
        std::fprintf(stderr, "inkfin_make_ink_stroke: error: %s: cannot write\n", argv[1]);
        return 2;
    }
    return 0;
}
