// A self-contained HTML report that opens offline: headings, paragraphs,
// tables and figures, written with its JSON twin (report.json) and its
// figures (SVG by gnuplot, with their data and scripts) into one directory.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace kinsynth {

struct ReportTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

struct ReportFigure {
  std::string name;      // file stem: name.svg, name.gp, name.dat
  std::string caption;
  std::string data;      // whitespace-separated columns, one record per line
  std::string script;    // gnuplot commands after the terminal lines; the data file is 'name.dat'
};

class HtmlReport {
 public:
  explicit HtmlReport(std::string title) : title_(std::move(title)) {}
  void heading(std::string text);
  void paragraph(std::string text);
  void table(ReportTable t);
  void figure(ReportFigure f);
  // Makes `document` the report's JSON twin (report.json) instead of the
  // items' JSON: for a command that already has a JSON form of its result.
  void use_json(std::string document) { json_ = std::move(document); }

  // Creates `dir`, runs gnuplot for every figure, and writes index.html and
  // report.json. Throws kinsynth::Error (naming the file) when a file cannot be written or
  // gnuplot fails; existing report files in `dir` are replaced.
  void write(const std::filesystem::path& dir) const;

  std::string html() const;
  std::string json() const;

 private:
  struct Item {
    enum class Kind { Heading, Paragraph, Table, Figure } kind;
    std::string text;
    ReportTable table;
    ReportFigure figure;
  };
  std::string title_;
  std::vector<Item> items_;
  std::string json_;  // when set, written as report.json
};

// "1.5e-07" etc.: a number for a table cell or a data file.
std::string report_number(double v);

}  // namespace kinsynth
