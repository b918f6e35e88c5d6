// The window's clip clock and the choice of clip, GL-free: a clip loops over its duration, Space
// pauses where it is, a step pauses and moves a frame, K goes to the next clip from its start; a
// test run steps 1/30 s per frame whatever the wall clock says. --clip by name or number, the
// defaults, and the errors naming the file's clips.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "clip_choice.h"
#include "clip_playback.h"
#include "inkfin/failure.h"
#include "options.h"

namespace inkfin_test {
namespace {

inkfin::ModelInfo two_clips() {
    inkfin::ModelInfo info;
    info.clips = {{"Walk", 1.0}, {"Run", 0.5}};
    return info;
}

TEST(ClipPlayback, LoopsPausesStepsAndGoesToTheNextClip) {
    inkfin::ClipPlayback p(two_clips(), 0, 0.25, /*fixed_steps=*/false);
    EXPECT_TRUE(p.playing());
    EXPECT_DOUBLE_EQ(p.time(), 0.25);
    p.advance(10.0);  // the first frame shows the start
    EXPECT_DOUBLE_EQ(p.time(), 0.25);
    p.advance(10.5);
    EXPECT_NEAR(p.time(), 0.75, 1e-6);
    p.advance(11.0);  // past the end: around again
    EXPECT_NEAR(p.time(), 0.25, 1e-6);
    p.toggle(11.0);
    p.advance(20.0);
    EXPECT_NEAR(p.time(), 0.25, 1e-6) << "paused: the time stays";
    p.toggle(20.0);
    p.advance(20.1);
    EXPECT_NEAR(p.time(), 0.35, 1e-6) << "playing again goes on from the pause, not from the wall clock's jump";
    p.step(-3);
    EXPECT_FALSE(p.playing());
    EXPECT_NEAR(p.time(), 0.35 - 3.0 / 30.0, 1e-6);
    p.step(-30);  // before the start: the end of the loop
    EXPECT_NEAR(p.time(), 1.0 + 0.35 - 33.0 / 30.0, 1e-6);
    p.next_clip();
    EXPECT_EQ(p.clip(), 1);
    EXPECT_EQ(p.clip_name(), "Run");
    EXPECT_EQ(p.time(), 0.0);
    p.next_clip();
    EXPECT_EQ(p.clip(), 0) << "K wraps to the first clip";
    EXPECT_EQ(p.status(), "Walk 0.00 / 1.00 s, paused");
}

TEST(ClipPlayback, ATestRunStepsAFrameAtATimeAndAStillFileNeverPlays) {
    inkfin::ClipPlayback p(two_clips(), 1, 0.0, /*fixed_steps=*/true);
    p.advance(0.0);
    p.advance(100.0);  // whatever the clock: one frame
    EXPECT_NEAR(p.time(), 1.0 / 30.0, 1e-7);
    EXPECT_EQ(p.time(), double(float(p.time()))) << "a time the command line can print exactly";
    inkfin::ClipPlayback still(inkfin::ModelInfo{}, -1, 0.0, false);
    EXPECT_FALSE(still.playing());
    still.advance(0.0);
    still.advance(1.0);
    still.step(1);
    EXPECT_EQ(still.time(), 0.0);
    EXPECT_EQ(still.status(), "");
}

TEST(ClipChoice, ByNameOrNumberWithDefaultsAndErrorsThatNameTheClips) {
    inkfin::Options o;
    o.headless = true;
    const inkfin::ModelInfo info = two_clips();
    EXPECT_EQ(inkfin::choose_clip(o, info, "m.emesh"), -1) << "headless, nothing asked: the rest pose";
    o.time_given = true;
    EXPECT_EQ(inkfin::choose_clip(o, info, "m.emesh"), 0) << "--time asks for a clip: the first";
    o.render.clip_text = "Run";
    EXPECT_EQ(inkfin::choose_clip(o, info, "m.emesh"), 1);
    o.render.clip_text = "1";
    EXPECT_EQ(inkfin::choose_clip(o, info, "m.emesh"), 1);
    o.render.clip_text = "Jump";
    try {
        inkfin::choose_clip(o, info, "m.emesh");
        ADD_FAILURE() << "an unknown clip was taken";
    } catch (const inkfin::Failure& f) {
        EXPECT_EQ(f.code(), inkfin::kExitUsage);
        EXPECT_EQ(f.subject(), "m.emesh");
        EXPECT_EQ(std::string(f.what()), "has no clip 'Jump' (its clips: 0 'Walk', 1 'Run')");
    }
    o.render.clip_text = "2";
    EXPECT_THROW(inkfin::choose_clip(o, info, "m.emesh"), inkfin::Failure);
    inkfin::Options window;
    EXPECT_EQ(inkfin::choose_clip(window, info, "m.emesh"), 0) << "the window plays the first clip";
    EXPECT_EQ(inkfin::choose_clip(window, inkfin::ModelInfo{}, "still.emesh"), -1);
    window.render.clip_text = "Walk";
    EXPECT_THROW(inkfin::choose_clip(window, inkfin::ModelInfo{}, "still.emesh"), inkfin::Failure)
        << "--clip on a still file";
    EXPECT_NEAR(inkfin::clip_frame_time(0.9, 3, 30.0, 1.0), 0.0, 1e-12) << "frames wrap around the loop";
    EXPECT_DOUBLE_EQ(inkfin::clip_frame_time(0.5, 2, 4.0, 0.0), 1.0) << "no duration: no wrap";
}

}  // namespace
}  // namespace inkfin_test
