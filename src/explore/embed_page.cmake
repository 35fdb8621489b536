# cmake -DOUTPUT=FILE.cpp -DPAGE_DIR=DIR -P embed_page.cmake: writes the
# pages' files (page/) as byte arrays behind the functions of
# page_assets.h. Bytes, not string literals: any content (quotes,
# backslashes, long lines) compiles as it is.
# FUNCTION=FILE, one per file of page/.
set(assets
  explorer_page_template=explorer.html explorer_page_style=explorer.css
  explorer_page_script=explorer.js page_draw_script=draw.js
  catalog_page_template=catalog.html catalog_page_style=catalog.css
  catalog_page_script=catalog.js)
set(text "// Generated from src/explore/page/ by embed_page.cmake; do not edit.\n")
string(APPEND text "#include \"dyncomic/explore/page_assets.h\"\n\nnamespace dyncomic {\nnamespace {\n")
foreach(asset ${assets})
  string(REPLACE "=" ";" pair "${asset}")
  list(GET pair 0 name)
  list(GET pair 1 file)
  file(READ ${PAGE_DIR}/${file} hex HEX)
  string(LENGTH "${hex}" digits)
  math(EXPR size "${digits} / 2")
  string(REGEX REPLACE "([0-9a-f][0-9a-f])" "'\\\\x\\1'," bytes "${hex}")
  string(APPEND text "constexpr char k_${name}[] = {${bytes} '\\0'};\n")
  string(APPEND text "constexpr std::size_t k_${name}_size = ${size};\n")
endforeach()
string(APPEND text "}  // namespace\n\n")
foreach(asset ${assets})
  string(REGEX REPLACE "=.*" "" name "${asset}")
  string(APPEND text "std::string_view ${name}() { return {k_${name}, k_${name}_size}; }\n")
endforeach()
string(APPEND text "\n}  // namespace dyncomic\n")
file(WRITE ${OUTPUT}.tmp "${text}")
file(RENAME ${OUTPUT}.tmp ${OUTPUT})
