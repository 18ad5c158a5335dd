#pragma once
// "0.1.0 (git describe)": the project version and the commit the executable was built from
// (written at build time by cmake/GitDescribe.cmake).
namespace granclock {
[[nodiscard]] const char* version_text();
}  // namespace granclock
