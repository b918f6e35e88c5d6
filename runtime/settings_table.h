// inkview's picture settings, one row each. A row is the one place that says what a setting is
// called on the command line and what its help says, its range (the option's check and message,
// the panel's limits, where its keys stop), the keys that step it, the panel's widget, and how
// --print-settings writes it so that the same option reads it back exactly. The defaults are not
// in the table: they are RenderSettings' (and InkSettings') own initializers, read from a
// default-made RenderSettings wherever a default is shown.
//
// options.cpp makes the CLI11 options from it, window_controls.cpp steps its numbers,
// settings_panel.cpp draws its widgets, print_settings_command() writes it.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "options.h"

namespace inkfin {

// An interval of allowed values; an infinite bound is no bound, an open one leaves itself out.
struct NumberRange {
    double low;
    double high;
    bool open_low = false;
    bool open_high = false;
    bool contains(double value) const;
    std::string rule() const;  // "must be from -1 to 1", "must be > 0 and <= 256"
};

enum class SettingKind {
    number,  // one number (get / set): a check from `range` or `allowed`, a slider
    flag,    // present or not (get / set as 0 / 1): --ortho
    text,    // anything else (format / parse): --view AZ,EL, --passes LIST, --fins MODE
};

// How the panel shows a setting. The composite ones have widgets of their own.
enum class Widget { none, slider, checkbox, combo, color, passes, light, view, pan, ragged, clip };

struct Setting {
    const char* flag;        // "--alpha": the option, --print-settings' word, the panel's tooltip
    const char* value_name;  // --help's name for the value ("A"; "" for a flag)
    const char* group;       // --help's group and the panel's section: "Output", "View", "Look"
    const char* label;       // the panel's name for it
    const char* help;        // --help's text; the default and the range are added after it
    SettingKind kind;
    Widget widget;

    // Numbers and flags. An optional setting (crease angle, simplification) may be unset: it then
    // follows the file (see InkSettings), and `unset_text` says so in --help.
    std::optional<float> (*get)(const RenderSettings&) = nullptr;
    void (*set)(RenderSettings&, std::optional<float>) = nullptr;
    NumberRange range{0.0, 0.0};
    bool whole = false;                 // whole numbers only
    std::vector<long long> allowed = {};  // whole numbers: only these (range unused)
    const char* unset_text = nullptr;
    float unset_value = 0.0f;           // where the keys and the panel start from while unset
    // The panel's slider, within the range (an open-ended range needs a span to slide over);
    // logarithmic for sizes that matter by ratio.
    float slider_low = 0.0f, slider_high = 0.0f;
    bool log_slider = false;
    // The window's keys: `keys` lowers / raises the value by `key_step`, on the step's grid,
    // stopping at the range's ends. The same words as kWindowKeysHelp and control_key_named().
    const char* key_down = nullptr;
    const char* key_up = nullptr;
    float key_step = 0.0f;

    // Text settings: the value as the option writes it, and the option's parse (the error
    // message, "" when it took). `choices` lists the words of a one-of-these setting.
    std::string (*format)(const RenderSettings&) = nullptr;
    std::string (*parse)(const std::string& text, RenderSettings& settings) = nullptr;
    std::vector<const char*> choices = {};
    const char* default_text = nullptr;  // --help's default, where the value's words are not it
};

const std::vector<Setting>& settings_table();
// The row of `flag` ("--alpha"); a name not in the table is a programming error (std::logic_error).
const Setting& setting_named(const std::string& flag);

// The value as the option takes it back exactly ("0.35", "-1,1,1", "fill,outline"; a flag "on"
// or "off"; an unset optional number "").
std::string setting_value(const Setting& setting, const RenderSettings& settings);
bool is_default(const Setting& setting, const RenderSettings& settings);
// --help's text: the row's help, then "(default: D; RULE)".
std::string setting_help(const Setting& setting);

// The keys: one step of `setting` down (-1) or up (+1), on the step's grid and within its range.
void step_setting(const Setting& setting, RenderSettings& settings, int direction);

// The command line that draws `settings` headless into `output`: `inkview FILE --headless -o
// OUT` (with --ignore-hashes when the run had it) and every setting that is not its default,
// quoted for a POSIX shell where needed. With creases off, no crease angle (the options refuse
// the pair).
std::string print_settings_command(const std::string& input, const std::string& output,
                                   const RenderSettings& settings, bool ignore_hashes = false);

// The shortest decimal text that reads back as exactly `value` (printf %g at 6 to 9 digits);
// "0" for -0 as well.
std::string exact_float_text(float value);

// --ragged's parts' ranges, shared by its parse and the panel's two sliders.
inline constexpr NumberRange kRaggedAmountRange{0.0, 4.0};
inline constexpr NumberRange kRaggedScaleRange{0.0, std::numeric_limits<double>::infinity(), true, false};

}  // namespace inkfin
