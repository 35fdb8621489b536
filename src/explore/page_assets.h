// The page's HTML template, style and script (src/explore/page/), compiled
// into the library at build time (embed_page.cmake), so the command needs
// no data folder to write a page.
#pragma once

#include <string_view>

namespace dyncomic {

// explorer.html: the page, with the markers @TITLE@, @STYLE@, @SCRIPT@ and
// @DATA@ where explorer_html puts them.
std::string_view explorer_page_template();
std::string_view explorer_page_style();   // explorer.css
std::string_view explorer_page_script();  // explorer.js

}  // namespace dyncomic
