#include "report/Document.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <regex>

namespace granclock::report {

namespace {

// A caption's first sentence (up to a ". " that ends no abbreviation, so that "Fig. 1(a)" and
// decimals such as v' = 0.65 stay whole): the alt text.
std::string first_sentence(const std::string& text) {
  for (auto end = text.find(". "); end != std::string::npos; end = text.find(". ", end + 1)) {
    const auto start = text.find_last_of(" (", end);
    const std::string word =
        text.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1));
    if (word != "Fig" && word != "Eq" && word != "Eqs" && word != "e.g" && word != "i.e") return text.substr(0, end);
  }
  return text.substr(0, text.find_last_not_of('.') + 1);
}

std::string file_label(const std::string& path) {
  const auto dot = path.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : path.substr(dot + 1);
  if (ext == "svg") return "SVG";
  if (ext == "csv" || ext == "dat") return "data";
  if (ext == "gp") return "gnuplot script";
  if (ext == "pov") return "POV-Ray scene";
  if (ext == "xyz") return "snapshot";
  if (ext == "json") return "JSON";
  return path.substr(path.rfind('/') + 1);
}

std::string md_cell(const std::string& s) {
  std::string out;
  for (char c : s) out += c == '|' ? std::string("\\|") : std::string(1, c);
  return out;
}

// Relative links of inline markup ([text](href) with no scheme and no fragment-only href).
void inline_links(const std::string& text, std::vector<std::string>& out) {
  static const std::regex link(R"(\[[^\]]*\]\(([^)\s]+)\))");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), link); it != std::sregex_iterator(); ++it) {
    const std::string href = (*it)[1];
    if (href.find("://") == std::string::npos && href.rfind('#', 0) != 0 && href.rfind("mailto:", 0) != 0)
      out.push_back(href.substr(0, href.find('#')));
  }
}

constexpr const char* kStyle = R"(
body { font-family: "DejaVu Sans", Helvetica, Arial, sans-serif; max-width: 1150px; margin: 2em auto; padding: 0 1em;
       color: #1b1b1b; line-height: 1.45; }
h1 { font-size: 1.7em; border-bottom: 2px solid #444; padding-bottom: .2em; }
h2 { font-size: 1.35em; margin-top: 2em; border-bottom: 1px solid #bbb; }
h3 { font-size: 1.1em; margin-top: 1.5em; }
table { border-collapse: collapse; margin: 1em 0; font-size: .92em; }
th, td { border: 1px solid #bbb; padding: .3em .6em; vertical-align: top; text-align: left; }
th { background: #eee; }
tr:nth-child(even) td { background: #fafafa; }
figure { margin: 1.2em 0; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figure iframe.embed { width: 100%; height: 920px; border: 1px solid #ddd; }
figcaption { font-size: .92em; color: #333; margin-top: .3em; }
figcaption .files { color: #666; }
code { background: #f2f2f2; padding: 0 .25em; border-radius: 3px; font-size: .92em; }
pre { background: #f4f4f4; padding: .7em; overflow-x: auto; }
strong.verdict-reproduced { color: #0a6b1f; }
strong.verdict-not-reproduced { color: #b00020; }
strong.verdict-not-determined { color: #8a6d00; }
)";

// Marks the page once every image has either loaded or failed (see Document::html()).
constexpr const char* kImageCheck = R"(
window.addEventListener('load', function () {
  var imgs = Array.prototype.slice.call(document.images);
  var bad = imgs.filter(function (i) { return !i.complete || i.naturalWidth === 0; });
  document.body.setAttribute('data-images', bad.length === 0 ? 'ok ' + imgs.length
      : 'broken: ' + bad.map(function (i) { return i.getAttribute('src'); }).join(' '));
});
)";

}  // namespace

std::string inline_html(const std::string& text) {
  // Code spans first (their content is literal), then links and bold in the rest.
  std::string out;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const auto tick = text.find('`', pos);
    const auto close = tick == std::string::npos ? std::string::npos : text.find('`', tick + 1);
    const std::string plain = text.substr(pos, (close == std::string::npos ? text.size() : tick) - pos);
    std::string h = html_escape(plain);
    h = std::regex_replace(h, std::regex(R"(\[([^\]]*)\]\(([^)\s]+)\))"), "<a href=\"$2\">$1</a>");
    for (const char* v : {"reproduced", "not reproduced", "not determined"}) {  // verdicts get a colour
      std::string cls = v;
      std::replace(cls.begin(), cls.end(), ' ', '-');
      h = std::regex_replace(h, std::regex(fmt::format(R"(\*\*{}\*\*)", v)),
                             fmt::format(R"(<strong class="verdict-{}">{}</strong>)", cls, v));
    }
    h = std::regex_replace(h, std::regex(R"(\*\*([^*]+)\*\*)"), "<strong>$1</strong>");
    h = std::regex_replace(h, std::regex(R"(\*([^*\s][^*]*)\*)"), "<em>$1</em>");
    out += h;
    if (close == std::string::npos) break;
    out += "<code>" + html_escape(text.substr(tick + 1, close - tick - 1)) + "</code>";
    pos = close + 1;
  }
  return out;
}

Document& Document::heading(int level, std::string text, std::string anchor) {
  Block b;
  b.kind = Block::Kind::Heading;
  b.level = level;
  b.text = std::move(text);
  b.anchor = std::move(anchor);
  blocks_.push_back(std::move(b));
  return *this;
}

Document& Document::paragraph(std::string text) {
  Block b;
  b.text = std::move(text);
  blocks_.push_back(std::move(b));
  return *this;
}

Document& Document::list(std::vector<std::string> items) {
  Block b;
  b.kind = Block::Kind::List;
  b.items = std::move(items);
  blocks_.push_back(std::move(b));
  return *this;
}

Document& Document::table(std::vector<std::string> header, std::vector<std::vector<std::string>> rows) {
  Block b;
  b.kind = Block::Kind::Table;
  b.items = std::move(header);
  b.rows = std::move(rows);
  blocks_.push_back(std::move(b));
  return *this;
}

Document& Document::figure(FigureFiles files, std::string caption) {
  Block b;
  b.kind = Block::Kind::Figure;
  b.figure = std::move(files);
  b.text = std::move(caption);
  blocks_.push_back(std::move(b));
  return *this;
}

Document& Document::embed(std::string page, std::string caption) {
  Block b;
  b.kind = Block::Kind::Embed;
  b.figure.png = std::move(page);
  b.text = std::move(caption);
  blocks_.push_back(std::move(b));
  return *this;
}

Document& Document::code(std::string text) {
  Block b;
  b.kind = Block::Kind::Code;
  b.text = std::move(text);
  blocks_.push_back(std::move(b));
  return *this;
}

std::vector<std::string> Document::referenced_files() const {
  std::vector<std::string> out;
  for (const auto& b : blocks_) {
    if (b.kind == Block::Kind::Figure || b.kind == Block::Kind::Embed) {
      out.push_back(b.figure.png);
      out.insert(out.end(), b.figure.more.begin(), b.figure.more.end());
    }
    inline_links(b.text, out);
    for (const auto& i : b.items) inline_links(i, out);
    for (const auto& r : b.rows)
      for (const auto& c : r) inline_links(c, out);
  }
  return out;
}

std::string Document::markdown() const {
  std::string md = "# " + title_ + "\n\n";
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::Heading:
        md += std::string(static_cast<std::size_t>(b.level), '#') + " " + b.text + "\n\n";
        break;
      case Block::Kind::Paragraph:
        md += b.text + "\n\n";
        break;
      case Block::Kind::List:
        for (const auto& i : b.items) md += "- " + i + "\n";
        md += "\n";
        break;
      case Block::Kind::Table: {
        std::string sep;
        md += "|";
        for (const auto& h : b.items) {
          md += " " + md_cell(h) + " |";
          sep += "---|";
        }
        md += "\n|" + sep + "\n";
        for (const auto& r : b.rows) {
          md += "|";
          for (const auto& c : r) md += " " + md_cell(c) + " |";
          md += "\n";
        }
        md += "\n";
        break;
      }
      case Block::Kind::Figure: {
        md += fmt::format("![{}]({})\n\n{}", first_sentence(b.text), b.figure.png, b.text);
        std::string files;
        for (const auto& f : b.figure.more)
          files += fmt::format("{}[{}]({})", files.empty() ? "" : " · ", file_label(f), f);
        if (!files.empty()) md += " (" + files + ")";
        md += "\n\n";
        break;
      }
      case Block::Kind::Code:
        md += "```\n" + b.text + "\n```\n\n";
        break;
      case Block::Kind::Embed:
        md += fmt::format("{} ([open the page]({}))\n\n", b.text, b.figure.png);
        break;
    }
  }
  return md;
}

std::string Document::html() const {
  std::string h = fmt::format(
      "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{}</style>\n"
      "<script>{}</script>\n</head>\n<body>\n<h1>{}</h1>\n",
      html_escape(title_), kStyle, kImageCheck, inline_html(title_));
  for (const auto& b : blocks_) {
    switch (b.kind) {
      case Block::Kind::Heading:
        h += fmt::format("<h{0}{1}>{2}</h{0}>\n", b.level,
                         b.anchor.empty() ? "" : " id=\"" + html_escape(b.anchor) + "\"", inline_html(b.text));
        break;
      case Block::Kind::Paragraph:
        h += "<p>" + inline_html(b.text) + "</p>\n";
        break;
      case Block::Kind::List:
        h += "<ul>\n";
        for (const auto& i : b.items) h += "<li>" + inline_html(i) + "</li>\n";
        h += "</ul>\n";
        break;
      case Block::Kind::Table:
        h += "<table>\n<tr>";
        for (const auto& c : b.items) h += "<th>" + inline_html(c) + "</th>";
        h += "</tr>\n";
        for (const auto& r : b.rows) {
          h += "<tr>";
          for (const auto& c : r) h += "<td>" + inline_html(c) + "</td>";
          h += "</tr>\n";
        }
        h += "</table>\n";
        break;
      case Block::Kind::Figure: {
        std::string files;
        for (const auto& f : b.figure.more)
          files += fmt::format("{}<a href=\"{}\">{}</a>", files.empty() ? "" : " · ", html_escape(f), file_label(f));
        h += fmt::format(
            "<figure>\n<a href=\"{0}\"><img src=\"{0}\" alt=\"{1}\"></a>\n<figcaption>{2}{3}</figcaption>\n</figure>\n",
            html_escape(b.figure.png), html_escape(first_sentence(b.text)), inline_html(b.text),
            files.empty() ? "" : " <span class=\"files\">(" + files + ")</span>");
        break;
      }
      case Block::Kind::Code:
        h += "<pre><code>" + html_escape(b.text) + "</code></pre>\n";
        break;
      case Block::Kind::Embed:
        h += fmt::format(
            "<figure>\n<iframe src=\"{0}\" title=\"{1}\" class=\"embed\" loading=\"lazy\"></iframe>\n"
            "<figcaption>{2} <span class=\"files\">(<a href=\"{0}\">open the page</a>)</span></figcaption>\n"
            "</figure>\n",
            html_escape(b.figure.png), html_escape(first_sentence(b.text)), inline_html(b.text));
        break;
    }
  }
  return h + "</body>\n</html>\n";
}

}  // namespace granclock::report
