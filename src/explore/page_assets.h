// The pages' HTML templates, styles and scripts (src/explore/page/),
// compiled into the library at build time (embed_page.cmake), so the
// commands need no data folder to write a page.
#pragma once

#include <string_view>

namespace dyncomic {

// explorer.html: the explorer page, with the markers @TITLE@, @STYLE@,
// @SCRIPT@ and @DATA@ where explorer_html puts them.
std::string_view explorer_page_template();
std::string_view explorer_page_style();   // explorer.css
std::string_view explorer_page_script();  // explorer.js
// draw.js: what both pages' scripts share (drawing a node's scene in the
// template's look, reading packed integers, the comic of k panels); it
// comes first in each page's script.
std::string_view page_draw_script();
// catalog.html: the catalog page, with the markers @TITLE@, @STYLE@,
// @SCRIPT@, @DATA@ and @ROWS@ where catalog_html puts them.
std::string_view catalog_page_template();
std::string_view catalog_page_style();   // catalog.css
std::string_view catalog_page_script();  // catalog.js

}  // namespace dyncomic
