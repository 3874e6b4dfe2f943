#include "report/html_report.hpp"

#include <fstream>
#include <stdexcept>

#include <fmt/format.h>

#include "error/error.hpp"
#include "report/gnuplot.hpp"
#include "report/json_writer.hpp"

namespace kinsynth {
namespace {

// The entity HTML needs in place of `c`, or none.
std::string_view html_entity(char c) {
  switch (c) {
    case '&': return "&amp;";
    case '<': return "&lt;";
    case '>': return "&gt;";
    case '"': return "&quot;";
    default: return {};
  }
}

std::string escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    const std::string_view entity = html_entity(c);
    if (entity.empty())
      out += c;
    else
      out += entity;
  }
  return out;
}

void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw Error("cannot write " + path.string(), {.file = path.string()});
}

constexpr const char* style =
    "body{font-family:sans-serif;max-width:960px;margin:2em auto;color:#222}"
    "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:3px 8px;text-align:right}"
    "th{background:#eee}td:first-child{text-align:left}figure{margin:1.5em 0}img{max-width:100%;border:1px solid #ddd}"
    "figcaption{font-size:90%;color:#555}";

}  // namespace

std::string report_number(double v) { return fmt::format("{:.6g}", v); }

void HtmlReport::heading(std::string text) { items_.push_back({Item::Kind::Heading, std::move(text), {}, {}}); }
void HtmlReport::paragraph(std::string text) { items_.push_back({Item::Kind::Paragraph, std::move(text), {}, {}}); }
void HtmlReport::table(ReportTable t) { items_.push_back({Item::Kind::Table, {}, std::move(t), {}}); }
void HtmlReport::figure(ReportFigure f) { items_.push_back({Item::Kind::Figure, {}, {}, std::move(f)}); }

std::string HtmlReport::html() const {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + escaped(title_) +
                    "</title><style>" + style + "</style></head><body>\n<h1>" + escaped(title_) + "</h1>\n";
  for (const Item& item : items_) {
    switch (item.kind) {
      case Item::Kind::Heading: out += "<h2>" + escaped(item.text) + "</h2>\n"; break;
      case Item::Kind::Paragraph: out += "<p>" + escaped(item.text) + "</p>\n"; break;
      case Item::Kind::Table: {
        out += "<table><tr>";
        for (const std::string& h : item.table.header) out += "<th>" + escaped(h) + "</th>";
        out += "</tr>\n";
        for (const auto& row : item.table.rows) {
          out += "<tr>";
          for (const std::string& c : row) out += "<td>" + escaped(c) + "</td>";
          out += "</tr>\n";
        }
        out += "</table>\n";
        break;
      }
      case Item::Kind::Figure:
        out += "<figure><img src=\"" + escaped(item.figure.name) + ".svg\" alt=\"" + escaped(item.figure.caption) +
               "\"><figcaption>" + escaped(item.figure.caption) + "</figcaption></figure>\n";
        break;
    }
  }
  return out + "<p><small>Written by kinsynth; report.json holds the same data.</small></p>\n</body></html>\n";
}

std::string HtmlReport::json() const {
  JsonWriter w;
  w.begin_object().key("title").value(title_).key("items").begin_array();
  for (const Item& item : items_) {
    w.begin_object();
    switch (item.kind) {
      case Item::Kind::Heading: w.key("heading").value(item.text); break;
      case Item::Kind::Paragraph: w.key("paragraph").value(item.text); break;
      case Item::Kind::Table:
        w.key("table").begin_object().key("header").value(item.table.header).key("rows").begin_array();
        for (const auto& row : item.table.rows) w.value(row);
        w.end_array().end_object();
        break;
      case Item::Kind::Figure:
        w.key("figure").begin_object().key("image").value(item.figure.name + ".svg").key("caption").value(item.figure.caption)
            .key("data").value(item.figure.name + ".dat").end_object();
        break;
    }
    w.end_object();
  }
  w.end_array().end_object();
  return w.str();
}

void HtmlReport::write(const std::filesystem::path& dir) const {
  std::error_code error;
  std::filesystem::create_directories(dir, error);
  if (error)
    throw Error("cannot create the report directory '" + dir.string() + "': " + error.message(), {.file = dir.string()});
  for (const Item& item : items_) {
    if (item.kind != Item::Kind::Figure) continue;
    write_text(dir / (item.figure.name + ".dat"), item.figure.data);
    plot_svg(dir / (item.figure.name + ".svg"), item.figure.script);
  }
  write_text(dir / "report.json", json_.empty() ? json() + "\n" : json_);
  write_text(dir / "index.html", html());
}

}  // namespace kinsynth
