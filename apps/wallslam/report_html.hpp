#pragma once
// A self-contained HTML page (its style, script and pictures inline; no
// network needed to view it) assembled from sections, for `wallslam report`.
//
// The page's script sorts any table of class "sortable" when its header is
// clicked (numerically where the column is numbers), sorts on load when the
// address ends in #sort=COLUMN (or #sort=-COLUMN, descending), records any
// script error in the body's data-errors attribute, and sets data-ready="1"
// once done, so that a test in a real browser can tell that it ran.

#include <filesystem>
#include <string>
#include <vector>

namespace wallslam::app {

class HtmlPage {
 public:
  HtmlPage(std::string title, std::string subtitle);
  void section(const std::string& heading, const std::string& html, const std::string& id = "");
  // A table (no header row if `header` is empty; a sortable one needs one);
  // numeric cells are right-aligned. Cells are text (escaped)
  // unless `html_cells` (already markup, e.g. links).
  static std::string table(const std::vector<std::string>& header, const std::vector<std::vector<std::string>>& rows,
                           const std::string& id = "", bool sortable = false, bool html_cells = false);
  // A PNG embedded as data (so the page stands alone), with its caption.
  static std::string png_figure(const std::filesystem::path& png, const std::string& caption);
  static std::string svg_figure(const std::string& svg, const std::string& caption);
  std::string html() const;

 private:
  std::string title_, subtitle_, body_;
};

std::string html_escaped(const std::string& text);

}  // namespace wallslam::app
