// The report document renders the same content as Markdown and as HTML.
#include <gtest/gtest.h>

#include "report/Document.hpp"

using namespace granclock::report;

TEST(Document, InlineMarkupToHtml) {
  EXPECT_EQ(inline_html("a **b** `c<d>` [e](f.html) *g*"),
            "a <strong>b</strong> <code>c&lt;d&gt;</code> <a href=\"f.html\">e</a> <em>g</em>");
  EXPECT_EQ(inline_html("**not reproduced**"), "<strong class=\"verdict-not-reproduced\">not reproduced</strong>");
  EXPECT_EQ(inline_html("`**x**`"), "<code>**x**</code>");  // code spans are literal
  EXPECT_EQ(html_escape("<a & \"b\">"), "&lt;a &amp; &quot;b&quot;&gt;");
}

TEST(Document, MarkdownAndHtmlCarryTheSameBlocks) {
  Document d("Title");
  d.heading(2, "Section", "sec")
      .paragraph("text with [a link](data/x.csv)")
      .list({"one", "two"})
      .table({"k", "v|w"}, {{"1", "a|b"}})
      .figure({"figures/f.png", {"figures/f.svg", "figures/f.csv", "figures/f.gp"}}, "Fig. 1. A caption.")
      .code("granclock md");
  Document e("T");
  e.figure({"figures/g.png", {}}, "Fluxes at v' = 0.65 (Eq. 2). More text.");
  EXPECT_NE(e.markdown().find("![Fluxes at v' = 0.65 (Eq. 2)](figures/g.png)"), std::string::npos) << e.markdown();
  const auto md = d.markdown();
  EXPECT_NE(md.find("# Title\n"), std::string::npos);
  EXPECT_NE(md.find("## Section\n"), std::string::npos);
  EXPECT_NE(md.find("| 1 | a\\|b |"), std::string::npos);  // a bar in a cell is escaped
  // The alt text is the caption's first sentence: "Fig." and decimals do not end it.
  EXPECT_NE(md.find("![Fig. 1](figures/f.png)"), std::string::npos);
  EXPECT_NE(md.find("[gnuplot script](figures/f.gp)"), std::string::npos);
  const auto html = d.html();
  EXPECT_NE(html.find("<h2 id=\"sec\">Section</h2>"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"figures/f.png\""), std::string::npos);
  EXPECT_NE(html.find("<td>a|b</td>"), std::string::npos);
  EXPECT_NE(html.find("data-images"), std::string::npos);  // the load check for headless browsers
  EXPECT_EQ(html.find("http"), std::string::npos);         // self-contained: nothing fetched
  const std::vector<std::string> files{"data/x.csv", "figures/f.png", "figures/f.svg", "figures/f.csv", "figures/f.gp"};
  auto refs = d.referenced_files();
  std::sort(refs.begin(), refs.end());
  auto want = files;
  std::sort(want.begin(), want.end());
  EXPECT_EQ(refs, want);
}

// A page beside the report (the 3-D viewer) is framed in the HTML, linked in the Markdown, and
// counted among the files the report refers to.
TEST(Document, EmbedsAPageBesideTheReport) {
  Document d("T");
  d.embed("figures/viewer.html", "The run in 3-D. More.");
  EXPECT_NE(d.html().find("<iframe src=\"figures/viewer.html\" title=\"The run in 3-D\""), std::string::npos)
      << d.html();
  EXPECT_NE(d.markdown().find("[open the page](figures/viewer.html)"), std::string::npos) << d.markdown();
  EXPECT_EQ(d.referenced_files(), std::vector<std::string>{"figures/viewer.html"});
}
