// The gnuplot back end (Debian's gnuplot-nox): the one place in kingpin
// where text becomes gnuplot code. Strings reach the script only through
// gnuplot_string(), and the output file's name never reaches it at all
// (gnuplot draws into a scratch file that is copied into the OutputFile).
#pragma once

#include <string>
#include <string_view>

#include "common/output_file.hpp"
#include "view/figure.hpp"

namespace kingpin::host::view {

// InputError unless FILE ends in .png or .svg: for commands to check --plot
// before they write anything.
void check_plot_file(const std::string& file);

// `s` as a gnuplot double-quoted string literal that gnuplot reads back as
// exactly `s` (NUL bytes aside): letters, digits, blanks and . , : / - _ + =
// ( ) % stand for themselves, every other byte is an octal escape \ooo, so
// no quote, newline, backquote (command substitution) or @ (macro) can end
// the string or reach gnuplot's command line.
std::string gnuplot_string(std::string_view s);

// Draws `figure` into `out` (its name's extension, .png or .svg, picks the
// format). std::runtime_error when gnuplot cannot start or fails, or the
// figure has no panel.
void draw_with_gnuplot(const Figure& figure, OutputFile& out);

}  // namespace kingpin::host::view
