// Strict parsing of command-line text: a number is the whole string or an
// error, never a silent prefix.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace nasdqn_app {

bool parse_u64(const std::string& text, std::uint64_t* out);
bool parse_u32(const std::string& text, std::uint32_t* out);
bool parse_f32(const std::string& text, float* out);  // finite or not: caller validates
bool parse_bool(const std::string& text, bool* out);  // true/false/1/0/yes/no/on/off

// Splits on ',' ; an empty item makes the list malformed.
bool split_list(const std::string& text, std::vector<std::string>* out);

// The numbers of a line of values (an observation): separated by spaces,
// tabs or commas; decimal or hexadecimal floats (%a), "nan" and "inf"
// included (the caller checks them). False for anything that is not a
// number.
bool parse_number_line(const std::string& line, std::vector<float>* out);

// %.9g: nine significant digits, which read back as v for every float.
std::string format_float(float v);
// The fewest significant digits that read back as v ("9.8" for 9.8f): for
// people; files keep format_float's fixed nine.
std::string format_float_short(float v);

}  // namespace nasdqn_app
