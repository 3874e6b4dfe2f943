// Plots by gnuplot (Debian's gnuplot-nox): a script and its data files are
// written next to the plot, so that the figure can be re-made or edited.
#pragma once

#include <filesystem>
#include <string>

namespace kinsynth {

// Writes `script` to `<svg without extension>.gp`, prefixed with the SVG
// terminal and output lines, and runs gnuplot on it in the svg's directory.
// Throws kinsynth::Error (naming the script) when gnuplot is missing or fails.
void plot_svg(const std::filesystem::path& svg, const std::string& script);

}  // namespace kinsynth
