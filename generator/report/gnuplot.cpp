#include "error/error.hpp"

#include <cstdlib>
#include <fstream>

#include <stdexcept>

#include "report/gnuplot.hpp"

namespace kinsynth {
namespace {

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

}  // namespace

void plot_svg(const std::filesystem::path& svg, const std::string& script) {
  std::filesystem::path gp = svg;
  gp.replace_extension(".gp");
  {
    std::ofstream out(gp, std::ios::binary);
    out << "set terminal svg size 720,480 dynamic enhanced font 'sans,12' background rgb 'white'\n"
        << "set output '" << svg.filename().string() << "'\n"
        << script;
    if (!out) throw Error("cannot write " + gp.string(), {.file = gp.string()});
  }
  const std::string dir = svg.parent_path().empty() ? "." : svg.parent_path().string();
  const std::string command = "cd " + quoted(dir) + " && gnuplot " + quoted(gp.filename().string()) + " 2>&1";
  const int status = std::system(command.c_str());
  if (status != 0)
    throw Error("gnuplot failed on " + gp.string() + " (exit " + std::to_string(status) +
                    "); is gnuplot installed? (Debian: gnuplot-nox; .ci/install-deps installs it)",
                {.file = gp.string()});
}

}  // namespace kinsynth
