#pragma once
// The replay page's template, compiled in from replay/page/ (replay.html with the markers
// @@TITLE@@, @@CSS@@, @@JS@@ and @@DATA@@; replay.css; replay.js).

#include <string>
#include <string_view>

namespace gnp::replay {

/// The text of `name` (`replay.html`, `replay.css` or `replay.js`), or empty for another name.
std::string page_template_file(std::string_view name);

}  // namespace gnp::replay
