#include "report_html.hpp"

#include <fstream>
#include <sstream>

#include "wallslam/strings.hpp"

namespace wallslam::app {

namespace {

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em auto; max-width: 1200px; color: #222; padding: 0 1em; }
h1 { margin-bottom: 0.1em; } .subtitle { color: #555; margin-top: 0; }
h2 { border-bottom: 1px solid #ccc; padding-bottom: 0.2em; margin-top: 1.6em; }
table { border-collapse: collapse; font-size: 0.9em; margin: 0.5em 0; }
th, td { border: 1px solid #ddd; padding: 0.25em 0.6em; text-align: left; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
th { background: #f2f2f2; } table.sortable th { cursor: pointer; }
th.sorted-up::after { content: " \25B2"; } th.sorted-down::after { content: " \25BC"; }
.verdict { padding: 0.6em 1em; border-radius: 4px; display: inline-block; }
.ok { background: #e3f4ea; } .bad { background: #fbe3e1; }
figure { margin: 1em 0; } figure img, figure svg { max-width: 100%; height: auto; border: 1px solid #eee; }
figcaption { color: #555; font-size: 0.9em; }
.plots { display: flex; flex-wrap: wrap; gap: 1em; }
.bar { background: #0072b2; height: 0.8em; display: inline-block; }
)";

// Plain ES2017, no library: it has to run from a file with no network.
constexpr const char* kScript = R"(
window.addEventListener('error', function (e) {
  document.body.dataset.errors = (document.body.dataset.errors || '') + e.message + ';';
});
function cellValue(row, i) {
  var t = row.cells[i] ? row.cells[i].textContent.trim() : '';
  var n = Number(t);
  return { text: t, num: (t !== '' && isFinite(n)) ? n : null };
}
function sortTable(table, i, descending) {
  var body = table.tBodies[0];
  var rows = Array.prototype.slice.call(body.rows);
  rows.sort(function (a, b) {
    var x = cellValue(a, i), y = cellValue(b, i), r;
    if (x.num !== null && y.num !== null) r = x.num - y.num;
    else if (x.num !== null) r = -1;
    else if (y.num !== null) r = 1;
    else r = x.text.localeCompare(y.text);
    return descending ? -r : r;
  });
  rows.forEach(function (r) { body.appendChild(r); });
  Array.prototype.forEach.call(table.tHead.rows[0].cells, function (th, k) {
    th.classList.remove('sorted-up', 'sorted-down');
    if (k === i) th.classList.add(descending ? 'sorted-down' : 'sorted-up');
  });
  table.dataset.sortedBy = table.tHead.rows[0].cells[i].textContent + (descending ? ':down' : ':up');
}
document.addEventListener('DOMContentLoaded', function () {
  var tables = document.querySelectorAll('table.sortable');
  Array.prototype.forEach.call(tables, function (table) {
    Array.prototype.forEach.call(table.tHead.rows[0].cells, function (th, i) {
      th.addEventListener('click', function () {
        sortTable(table, i, th.classList.contains('sorted-up'));
      });
    });
  });
  var m = /#sort=(-?)(.+)$/.exec(decodeURIComponent(window.location.hash));
  if (m) {
    Array.prototype.forEach.call(tables, function (table) {
      Array.prototype.forEach.call(table.tHead.rows[0].cells, function (th, i) {
        if (th.textContent === m[2]) sortTable(table, i, m[1] === '-');
      });
    });
  }
  document.body.dataset.ready = '1';
});
)";

bool looks_numeric(const std::string& s) {
  if (s.empty()) return false;
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end && *end == '\0';
}

}  // namespace

std::string html_escaped(const std::string& text) { return core::xml_escaped(text); }

HtmlPage::HtmlPage(std::string title, std::string subtitle) : title_(std::move(title)), subtitle_(std::move(subtitle)) {}

void HtmlPage::section(const std::string& heading, const std::string& html, const std::string& id) {
  body_ += "<section" + (id.empty() ? std::string() : " id=\"" + id + "\"") + "><h2>" + html_escaped(heading) + "</h2>\n" +
           html + "</section>\n";
}

std::string HtmlPage::table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                            const std::string& id, bool sortable, bool html_cells) {
  std::ostringstream out;
  out << "<table" << (id.empty() ? "" : " id=\"" + id + "\"") << (sortable ? " class=\"sortable\"" : "") << ">";
  if (!header.empty()) {
    out << "<thead><tr>";
    for (const auto& h : header) out << "<th>" << html_escaped(h) << "</th>";
    out << "</tr></thead>";
  }
  out << "<tbody>\n";
  for (const auto& row : rows) {
    out << "<tr>";
    for (const auto& cell : row)
      out << (looks_numeric(cell) ? "<td class=\"num\">" : "<td>") << (html_cells ? cell : html_escaped(cell)) << "</td>";
    out << "</tr>\n";
  }
  out << "</tbody></table>\n";
  return out.str();
}

std::string HtmlPage::png_figure(const std::filesystem::path& png, const std::string& caption) {
  std::ifstream in(png, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return "<figure><img alt=\"" + html_escaped(caption) + "\" src=\"data:image/png;base64," + core::base64(bytes) +
         "\"><figcaption>" + html_escaped(caption) + "</figcaption></figure>\n";
}

std::string HtmlPage::svg_figure(const std::string& svg, const std::string& caption) {
  return "<figure>" + svg + "<figcaption>" + html_escaped(caption) + "</figcaption></figure>\n";
}

std::string HtmlPage::html() const {
  return "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" + html_escaped(title_) +
         "</title>\n<style>" + kStyle + "</style>\n<script>" + kScript + "</script></head>\n<body>\n<h1>" +
         html_escaped(title_) + "</h1><p class=\"subtitle\">" + html_escaped(subtitle_) + "</p>\n" + body_ +
         "</body></html>\n";
}

}  // namespace wallslam::app
