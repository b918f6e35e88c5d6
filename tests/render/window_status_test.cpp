// What the window says, apart from GL: its title (the status line included), the note on what a
// failed frame went back to, and the key names the key script and GLFW map through.
#include <gtest/gtest.h>

#include "options.h"
#include "window_controls.h"

namespace inkfin_test {
namespace {

using inkfin::ControlKey;
using inkfin::FinMode;

TEST(InkviewWindowStatus, TheTitleCarriesTheStatusWhileThereIsOne) {
    EXPECT_EQ(inkfin::window_title("spot.emesh", 20.0, FinMode::geometry, ""),
              "inkview - spot.emesh - 20.0 ms/frame (50 fps) - geometry fins");
    EXPECT_EQ(inkfin::window_title("spot.emesh", 20.0, FinMode::geometry, "error: too_large: x; kept geometry fins"),
              "inkview - spot.emesh - 20.0 ms/frame (50 fps) - geometry fins - error: too_large: x; kept geometry fins");
}

TEST(InkviewWindowStatus, TheNoteSaysWhatWasKept) {
    inkfin::RenderSettings failed, kept;
    failed.fins = FinMode::paper;
    kept.fins = FinMode::pulled;
    EXPECT_EQ(inkfin::kept_settings_note(failed, kept), "kept pulled fins");
    kept.fins = FinMode::paper;
    kept.passes.shadow = true;
    EXPECT_EQ(inkfin::kept_settings_note(failed, kept), "kept the previous settings");
}

// Every key the help lists has its name (letters in either case); nothing else does.
TEST(InkviewWindowStatus, KeyNamesAreTheHelpsKeys) {
    EXPECT_EQ(inkfin::control_key_named("F"), ControlKey::next_fin_mode);
    EXPECT_EQ(inkfin::control_key_named("f"), ControlKey::next_fin_mode);
    EXPECT_EQ(inkfin::control_key_named("R"), ControlKey::reload);
    EXPECT_EQ(inkfin::control_key_named("Esc"), ControlKey::quit);
    EXPECT_EQ(inkfin::control_key_named("["), ControlKey::alpha_down);
    EXPECT_EQ(inkfin::control_key_named("Home"), ControlKey::reset_view);
    EXPECT_EQ(inkfin::control_key_named("Left"), ControlKey::light_left);
    for (const char* word : {"", "FF", "X", "home", "wait:x"}) EXPECT_FALSE(inkfin::control_key_named(word)) << word;
    for (const char* key : {"1", "2", "3", "4", "5", "6", "G", "]", "-", "=", "Right", "Up", "Down", "C", "O", "S", "H", "Q"})
        EXPECT_TRUE(inkfin::control_key_named(key)) << key;
}

}  // namespace
}  // namespace inkfin_test
