#pragma once
// The HTML/JS of the viewer page (ViewerTemplate.cpp) with its placeholders @@TITLE@@,
// @@THREE_JS@@, @@ORBIT_CONTROLS_JS@@, @@META_JSON@@ and @@POSITIONS_B64@@, filled by ViewerPage.cpp.
#include <string_view>

namespace granclock::render {

[[nodiscard]] std::string_view viewer_template();

}  // namespace granclock::render
