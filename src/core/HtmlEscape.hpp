#pragma once
// Text for HTML: the five characters that could end an element or an attribute, escaped. Shared by
// the report (report/Document) and the 3-D viewer page (render/ViewerPage).
#include <string>
#include <string_view>

namespace granclock {

[[nodiscard]] inline std::string html_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace granclock
