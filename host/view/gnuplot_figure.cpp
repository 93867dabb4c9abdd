#include "view/gnuplot_figure.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/input_error.hpp"
#include "common/scratch_dir.hpp"

namespace kingpin::host::view {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// noenhanced: no text is markup (a file name's underscores are not
// subscripts, its braces and @ nothing).
const char* terminal_for(const std::string& file) {
  if (ends_with(file, ".png")) return "pngcairo noenhanced size 1400,900 font ',10'";
  if (ends_with(file, ".svg")) return "svg noenhanced size 1400,900 dynamic font ',10'";
  throw InputError(file + ": --plot: the file must end in .png or .svg");
}

bool stands_for_itself(unsigned char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
         std::strchr(" .,:/-_+=()%", c) != nullptr;
}

// Runs `gnuplot SCRIPT` without a shell.
void run_gnuplot(const std::string& script, const std::string& output) {
  std::string program = "gnuplot";
  std::string argument = script;
  char* argv[] = {program.data(), argument.data(), nullptr};
  pid_t pid = 0;
  int status = 0;
  const int spawned = posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv, environ);
  if (spawned == ENOENT)
    throw std::runtime_error("cannot draw " + output +
                             ": gnuplot is not installed (apt-get install gnuplot-nox)");
  if (spawned != 0)
    throw std::runtime_error("cannot draw " + output +
                             ": cannot start gnuplot: " + std::strerror(spawned));
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw std::runtime_error("gnuplot failed to draw " + output + " (its message is above)");
}

const char* legend_command(Legend legend) {
  switch (legend) {
    case Legend::none:
      return "set key off";
    case Legend::top_left:
      return "set key top left";
    case Legend::outside_right:
      return "set key outside right";
  }
  return "set key off";
}

void write_curve(std::ostream& gp, const Figure& f, const Curve& c) {
  gp << gnuplot_string(c.data);
  if (f.header_lines > 0) gp << " skip " << f.header_lines;
  gp << " using " << c.x_column << ":";
  if (c.negate_y)
    gp << "(-$" << c.y_column << ")";
  else
    gp << c.y_column;
  gp << (f.marks == Marks::points ? " with points pt 7 ps 0.3" : " with lines lw 2");
  if (c.legend.empty())
    gp << " notitle";
  else
    gp << " title " << gnuplot_string(c.legend);
}

}  // namespace

void check_plot_file(const std::string& file) { (void)terminal_for(file); }

std::string gnuplot_string(std::string_view s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == 0) continue;  // gnuplot's strings end there
    if (stands_for_itself(c)) {
      out += ch;
      continue;
    }
    const char octal[] = {'\\', static_cast<char>('0' + (c >> 6)),
                          static_cast<char>('0' + ((c >> 3) & 7)),
                          static_cast<char>('0' + (c & 7))};
    out.append(octal, sizeof octal);
  }
  return out + "\"";
}

void draw_with_gnuplot(const Figure& f, OutputFile& out) {
  const char* terminal = terminal_for(out.path());
  if (f.rows.empty()) throw std::runtime_error(out.path() + ": --plot: nothing to draw");
  size_t columns = 1;
  for (const std::vector<Panel>& row : f.rows) columns = std::max(columns, row.size());
  ScratchDir dir;
  const std::string image = dir.file(ends_with(out.path(), ".png") ? "plot.png" : "plot.svg");
  const std::string script = dir.file("plot.gp");
  {
    std::ofstream gp(script);
    gp << "set terminal " << terminal << "\n"
       << "set output " << gnuplot_string(image) << "\n";
    if (f.separator == Separator::comma) gp << "set datafile separator ','\n";
    gp << legend_command(f.legend) << "\nset grid\n"
       << "set multiplot layout " << f.rows.size() << "," << columns << " title "
       << gnuplot_string(f.title) << "\n";
    for (const std::vector<Panel>& row : f.rows) {
      for (const Panel& p : row) {
        gp << "set xlabel " << gnuplot_string(p.x_label) << "\nset ylabel "
           << gnuplot_string(p.y_label) << "\nplot ";
        for (size_t i = 0; i < p.curves.size(); ++i) {
          if (i > 0) gp << ", ";
          write_curve(gp, f, p.curves[i]);
        }
        gp << "\n";
      }
      for (size_t i = row.size(); i < columns; ++i) gp << "set multiplot next\n";
    }
    gp << "unset multiplot\n";
    gp.close();
    if (!gp) throw std::runtime_error(script + ": write failed");
  }
  run_gnuplot(script, out.path());
  std::ifstream drawn(image, std::ios::binary);
  if (!drawn || drawn.peek() == std::ifstream::traits_type::eof())
    throw std::runtime_error("gnuplot drew nothing for " + out.path());
  out.stream() << drawn.rdbuf();
}

}  // namespace kingpin::host::view
