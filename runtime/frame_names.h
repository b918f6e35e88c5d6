// The names of a multi-frame run's outputs (inkview --turntable): a printf-style frame number in
// -o ("spin_%03d.png"), or a video name. Strings only: the command line checks them, the
// sequence writer (frame_sequence.h) uses them.
#pragma once

#include <string>
#include <vector>

namespace inkfin {

// Whether `name` holds a frame number conversion (%d, %03d, ...; "%%" is a literal percent).
bool has_frame_number(const std::string& name);
// `pattern` with its one frame number conversion replaced by `index`. Throws Failure(kExitUsage)
// unless the pattern holds exactly one conversion of the form %d or %0Nd / %Nd (N up to 9) and
// otherwise only "%%".
std::string numbered_name(const std::string& pattern, int index);

// The video formats inkview encodes through ffmpeg: {".mp4", ".gif"}.
const std::vector<std::string>& video_extensions();
bool is_video_name(const std::string& output);

// Whether `name` ends in `extension` (lower case, with the dot), in any letter case.
bool has_extension(const std::string& name, const std::string& extension);

// Why `name` is not a pattern numbered_name() takes ("no frame number (like spin_%03d.png)",
// "more than one frame number", ...); empty when it is one.
std::string frame_number_problem(const std::string& name);

}  // namespace inkfin
