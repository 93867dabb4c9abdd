// A number (a length, an angle...) in a message, to a fixed number of decimals,
// never cut short: the string is as long as the number needs. Magnitudes
// from 1e9 up are written in exponent form ("1.00e+20"), so that a typo's
// 300 digits do not swamp the message.
#pragma once

#include <string>

namespace kingpin::host {

std::string format_fixed(double v, int decimals);

// `v` as printf's %g writes it (six significant digits, exponent form for
// large and small magnitudes), with -0 written as 0: the one short form
// for numbers in messages, titles and summaries.
std::string format_g(double v);

// `s` in a column `width` wide, as printf's %*s: right-aligned, or for a
// negative width left-aligned; longer text is kept whole.
std::string padded(const std::string& s, int width);

}  // namespace kingpin::host
