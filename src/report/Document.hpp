#pragma once
// A report written once and rendered twice: as Markdown (report.md) and as a self-contained HTML
// page (index.html: styles inline, figures as files beside it, no network). The content is a list
// of blocks; inline text may use **bold**, `code` and [text](link), which both renderers translate.
#include <string>
#include <vector>

#include "core/HtmlEscape.hpp"

namespace granclock::report {

struct FigureFiles {
  std::string png;                // shown in the page (path relative to the report)
  std::vector<std::string> more;  // the same figure as SVG, its data (CSV) and the script that drew it
};

struct Block {
  enum class Kind { Heading, Paragraph, List, Table, Figure, Code, Embed };
  Kind kind = Kind::Paragraph;
  int level = 2;                               // Heading: 1 .. 3
  std::string text;                            // Heading, Paragraph, Code; Figure: the caption
  std::string anchor;                          // Heading: id for links (optional)
  std::vector<std::string> items;              // List items; Table header
  std::vector<std::vector<std::string>> rows;  // Table rows
  FigureFiles figure;                          // Embed: figure.png is the page shown
};

class Document {
 public:
  explicit Document(std::string title) : title_(std::move(title)) {}
  Document& heading(int level, std::string text, std::string anchor = {});
  Document& paragraph(std::string text);
  Document& list(std::vector<std::string> items);
  Document& table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows);
  Document& figure(FigureFiles files, std::string caption);
  Document& code(std::string text);
  // A page beside the report (e.g. the 3-D viewer) shown in a frame of the HTML, linked in Markdown.
  Document& embed(std::string page, std::string caption);

  [[nodiscard]] const std::string& title() const { return title_; }
  [[nodiscard]] const std::vector<Block>& blocks() const { return blocks_; }
  // Every file the document refers to (figures and their companions, relative links), for checks.
  [[nodiscard]] std::vector<std::string> referenced_files() const;

  [[nodiscard]] std::string markdown() const;
  // The page carries a small script that, once the page has loaded, sets the attribute
  // data-images on <body> to "ok N" (N images, all decoded) or "broken: src ..." so a headless
  // browser can tell whether every figure loaded.
  [[nodiscard]] std::string html() const;

 private:
  std::string title_;
  std::vector<Block> blocks_;
};

// Inline markup to HTML (escaped): **bold**, `code`, [text](href).
[[nodiscard]] std::string inline_html(const std::string& text);
using granclock::html_escape;

}  // namespace granclock::report
