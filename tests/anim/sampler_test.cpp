// Samplers against values written out by hand: STEP at and between keys, LINEAR, slerp the short
// way and not a component lerp, CUBICSPLINE against a cubic it must reproduce, clamping.
#include <gtest/gtest.h>

#include "hand_rig.h"

namespace {

using namespace anim_test;
using emesh::ChannelPath;
using emesh::Interpolation;
using inkfin::anim::sample;

void expect_near(const std::vector<float>& got, const std::vector<double>& want, double tolerance, const char* what) {
    ASSERT_EQ(got.size(), want.size()) << what;
    for (size_t i = 0; i < want.size(); ++i) EXPECT_NEAR(got[i], want[i], tolerance) << what << " component " << i;
}

// The angle in degrees of the turn a unit quaternion about +z makes (its z part's sign kept).
double z_turn_degrees(const std::vector<float>& q) {
    return 2.0 * std::atan2(double(q[2]), double(q[3])) * 180.0 / kPi;
}

TEST(Sampler, StepTakesAKeysValueAtItsTimeAndHoldsItUntilTheNext) {
    Rig rig;
    const uint32_t s = add_sampler(rig, Interpolation::step, {0.0f, 1.0f, 2.5f}, {1, 0, 0, 2, 0, 0, 3, 0, 0}, 3);
    const emesh::Sampler& step = rig.samplers[s];
    expect_near(sample(rig, step, ChannelPath::translation, 0.0), {1, 0, 0}, 0, "at key 0");
    expect_near(sample(rig, step, ChannelPath::translation, 0.999), {1, 0, 0}, 0, "before key 1");
    expect_near(sample(rig, step, ChannelPath::translation, 1.0), {2, 0, 0}, 0, "exactly at key 1");
    expect_near(sample(rig, step, ChannelPath::translation, 2.4), {2, 0, 0}, 0, "before key 2");
    expect_near(sample(rig, step, ChannelPath::translation, 2.5), {3, 0, 0}, 0, "exactly at the last key");
}

// Key times are f32; a time typed in decimal (0.1, a double just below 0.1f) is at the key.
TEST(Sampler, StepAtATimeWrittenInDecimalIsAtTheKeyStoredAsFloat) {
    Rig rig;
    const uint32_t s = add_sampler(rig, Interpolation::step, {0.0f, 0.1f, 0.3f}, {10, 20, 30}, 1);
    ASSERT_LT(0.1, double(0.1f));  // the premise: the double lies below the key
    expect_near(sample(rig, rig.samplers[s], ChannelPath::weights, 0.1), {20}, 0, "0.1");
    expect_near(sample(rig, rig.samplers[s], ChannelPath::weights, 0.3), {30}, 0, "0.3");
}

TEST(Sampler, LinearLerpsTranslationsBetweenKeys) {
    Rig rig;
    // Keys at 1 s and 3 s: at 1.5 s, u = 0.25.
    const uint32_t s = add_sampler(rig, Interpolation::linear, {1.0f, 3.0f}, {0, 0, 0, 4, -2, 8}, 3);
    expect_near(sample(rig, rig.samplers[s], ChannelPath::translation, 1.5), {1, -0.5, 2}, 1e-6, "u = 0.25");
    expect_near(sample(rig, rig.samplers[s], ChannelPath::translation, 2.0), {2, -1, 4}, 1e-6, "u = 0.5");
}

TEST(Sampler, ClampsBeforeTheFirstKeyAndAfterTheLast) {
    for (Interpolation interpolation : {Interpolation::step, Interpolation::linear, Interpolation::cubic_spline}) {
        Rig rig;
        const bool cubic = interpolation == Interpolation::cubic_spline;
        // Values 5 and 7 (cubic: tangents 100 and -100 around them, which a clamp must not use).
        const std::vector<float> values = cubic ? std::vector<float>{100, 5, 100, -100, 7, -100} : std::vector<float>{5, 7};
        const uint32_t s = add_sampler(rig, interpolation, {0.5f, 2.0f}, values, 1);
        for (double t : {-3.0, 0.0, 0.5}) expect_near(sample(rig, rig.samplers[s], ChannelPath::weights, t), {5}, 0, "before");
        for (double t : {2.0, 2.01, 1e9, 1e300}) expect_near(sample(rig, rig.samplers[s], ChannelPath::weights, t), {7}, 0, "after");
    }
    // One key: its value at every time.
    Rig rig;
    const uint32_t s = add_sampler(rig, Interpolation::linear, {1.0f}, {0, 2, 0}, 3);
    for (double t : {0.0, 1.0, 4.0}) expect_near(sample(rig, rig.samplers[s], ChannelPath::scale, t), {0, 2, 0}, 0, "one key");
}

// q and -q are the same rotation. Keys 0° and -(90° about z): the short way passes 45° at the
// midpoint; the long way (no negation) would pass the other side, at -135° about z.
TEST(Sampler, SlerpTakesTheShortWayRound) {
    Rig rig;
    const std::array<float, 4> a = turn(0, 0, 1, 0), b = turn(0, 0, 1, 90);
    const uint32_t s = add_sampler(rig, Interpolation::linear, {0.0f, 1.0f},
                                   {a[0], a[1], a[2], a[3], -b[0], -b[1], -b[2], -b[3]}, 4);
    for (double u : {0.25, 0.5, 0.75}) {
        const std::vector<float> q = sample(rig, rig.samplers[s], ChannelPath::rotation, u);
        ASSERT_EQ(q.size(), 4u);
        // The expected turn, u · 90° about z, as (0, 0, sin, cos) of half of it, up to sign.
        const double half = u * 90.0 * kPi / 360.0;
        const double dot = q[2] * std::sin(half) + q[3] * std::cos(half);
        EXPECT_NEAR(std::fabs(dot), 1.0, 1e-6) << "u " << u;
        EXPECT_NEAR(q[0], 0, 1e-7);
        EXPECT_NEAR(q[1], 0, 1e-7);
    }
}

// A fast clip: 170° between two keys. Slerp turns at a constant rate (42.5° a quarter of the
// way); a normalized component lerp would give 2·atan(0.25·sin 85° / (0.75 + 0.25·cos 85°)),
// about 35.8°.
TEST(Sampler, SlerpIsNotAComponentLerpOnAFastClip) {
    Rig rig;
    const std::array<float, 4> a = turn(0, 0, 1, 0), b = turn(0, 0, 1, 170);
    const uint32_t s = add_sampler(rig, Interpolation::linear, {0.0f, 0.5f}, {a[0], a[1], a[2], a[3], b[0], b[1], b[2], b[3]}, 4);
    const std::vector<float> q = sample(rig, rig.samplers[s], ChannelPath::rotation, 0.125);
    const double nlerp = 2.0 * std::atan(0.25 * std::sin(85.0 * kPi / 180) / (0.75 + 0.25 * std::cos(85.0 * kPi / 180))) * 180 / kPi;
    EXPECT_NEAR(z_turn_degrees(q), 42.5, 1e-4);
    EXPECT_GT(std::fabs(z_turn_degrees(q) - nlerp), 6.0) << "nlerp " << nlerp;
    EXPECT_NEAR(std::hypot(std::hypot(q[0], q[1]), std::hypot(q[2], q[3])), 1.0, 1e-6);
}

// Keys of length 2 are normalized before the slerp: the result is a unit quaternion.
TEST(Sampler, RotationKeysAreNormalized) {
    Rig rig;
    const uint32_t s = add_sampler(rig, Interpolation::linear, {0.0f, 1.0f}, {0, 0, 0, 2, 0, 0, 2, 0}, 4);
    const std::vector<float> q = sample(rig, rig.samplers[s], ChannelPath::rotation, 0.5);  // 0° to 180° about z
    EXPECT_NEAR(z_turn_degrees(q), 90.0, 1e-4);
    const std::vector<float> at_key = sample(rig, rig.samplers[s], ChannelPath::rotation, 0.0);
    expect_near(at_key, {0, 0, 0, 1}, 0, "a key itself");
}

// The cubic Hermite reproduces a cubic f exactly when the keys hold f and the tangents f' (per
// second): the check of the tangents' scaling by the key interval, here 2 s and then 0.5 s.
// f(t) = (t³, 2t² − t, 5 − t), f'(t) = (3t², 4t − 1, −1).
TEST(Sampler, CubicSplineScalesTangentsByTheKeyInterval) {
    auto f = [](double t) { return std::vector<double>{t * t * t, 2 * t * t - t, 5 - t}; };
    auto df = [](double t) { return std::vector<double>{3 * t * t, 4 * t - 1, -1}; };
    const std::vector<float> times = {0.5f, 2.5f, 3.0f};
    std::vector<float> values;
    for (float t : times) {
        for (double d : df(t)) values.push_back(float(d));  // in-tangent
        for (double v : f(t)) values.push_back(float(v));   // value
        for (double d : df(t)) values.push_back(float(d));  // out-tangent
    }
    Rig rig;
    const uint32_t s = add_sampler(rig, Interpolation::cubic_spline, times, values, 3);
    for (double t : {0.5, 1.0, 1.7, 2.5, 2.6, 2.9, 3.0})
        expect_near(sample(rig, rig.samplers[s], ChannelPath::translation, t), f(t), 2e-5, ("t " + std::to_string(t)).c_str());
}

// The Hermite written out, tangents that are not a cubic's: keys 0 s (value 1, out-tangent 3) and
// 4 s (in-tangent −2, value 2); at 1 s, u = 1/4:
//   h00 = 2u³ − 3u² + 1 = 27/32, h10 = u³ − 2u² + u = 9/64, h01 = −2u³ + 3u² = 5/32,
//   h11 = u³ − u² = −3/64; p = 27/32 · 1 + 9/64 · 4 · 3 + 5/32 · 2 + (−3/64) · 4 · (−2)
//     = 0.84375 + 1.6875 + 0.3125 + 0.375 = 3.21875.
TEST(Sampler, CubicSplineMatchesTheHermiteWrittenOut) {
    Rig rig;
    const uint32_t s = add_sampler(rig, Interpolation::cubic_spline, {0.0f, 4.0f}, {9, 1, 3, -2, 2, 9}, 1);
    expect_near(sample(rig, rig.samplers[s], ChannelPath::weights, 1.0), {3.21875}, 1e-6, "u = 1/4");
}

// A CUBICSPLINE rotation is normalized: keys 0° and 90° about z, zero tangents, at the midpoint
// the sum of the two over its length, 45°.
TEST(Sampler, CubicSplineRotationIsNormalized) {
    Rig rig;
    const std::array<float, 4> a = turn(0, 0, 1, 0), b = turn(0, 0, 1, 90);
    std::vector<float> values(24, 0.0f);
    for (int i = 0; i < 4; ++i) {
        values[4 + i] = a[size_t(i)];
        values[16 + i] = b[size_t(i)];
    }
    const uint32_t s = add_sampler(rig, Interpolation::cubic_spline, {0.0f, 1.0f}, values, 4);
    const std::vector<float> q = sample(rig, rig.samplers[s], ChannelPath::rotation, 0.5);
    EXPECT_NEAR(z_turn_degrees(q), 45.0, 1e-4);
    EXPECT_NEAR(std::hypot(q[2], q[3]), 1.0, 1e-6);
}

// sample() without a path asks the rig's channels: a weights sampler of four components is
// lerped as four numbers (not normalized), a rotation's is normalized.
TEST(Sampler, ThePathComesFromTheChannelThatNamesTheSampler) {
    Rig rig;
    rig.nodes.push_back(node(emesh::kNoIndex));
    const uint32_t weights = add_sampler(rig, Interpolation::linear, {0.0f, 1.0f}, {3, 0, 0, 0, 1, 0, 0, 0}, 4);
    const uint32_t rotation = add_sampler(rig, Interpolation::linear, {0.0f, 1.0f}, {0, 0, 0, 2, 0, 0, 0, 2}, 4);
    begin_clip(rig, "c");
    add_channel(rig, 0, ChannelPath::weights, weights);
    add_channel(rig, 0, ChannelPath::rotation, rotation);
    expect_near(sample(rig, rig.samplers[weights], 0.5), {2, 0, 0, 0}, 1e-6, "weights");
    expect_near(sample(rig, rig.samplers[rotation], 0.5), {0, 0, 0, 1}, 1e-6, "rotation");
    const emesh::Sampler copy = rig.samplers[rotation];  // not in rig.samplers: found by its fields
    expect_near(sample(rig, copy, 0.5), {0, 0, 0, 1}, 1e-6, "a copy of the rotation's");
}

TEST(Sampler, ASamplerOutsideTheKeysGivesNothing) {
    Rig rig;
    add_sampler(rig, Interpolation::linear, {0.0f, 1.0f}, {0, 0, 0, 1, 1, 1}, 3);
    emesh::Sampler past = rig.samplers[0];
    past.first_float = 1;  // its last value would be one float past the keys
    EXPECT_TRUE(sample(rig, past, ChannelPath::translation, 0.5).empty());
    emesh::Sampler huge = rig.samplers[0];
    huge.key_count = 0xFFFFFFFFu;
    huge.components = 0xFFFFFFFFu;
    huge.interpolation = uint32_t(Interpolation::cubic_spline);
    EXPECT_TRUE(sample(rig, huge, ChannelPath::weights, 0.5).empty());
    emesh::Sampler none = rig.samplers[0];
    none.key_count = 0;
    EXPECT_TRUE(sample(rig, none, ChannelPath::translation, 0.5).empty());
    // A rotation sampler must have four components.
    EXPECT_TRUE(sample(rig, rig.samplers[0], ChannelPath::rotation, 0.5).empty());
}

}  // namespace
