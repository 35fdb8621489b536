# The explore stage: a motion's snapshot tree (the explorer) or a library's
# trees (the catalog page) as one self-contained HTML page to explore the
# dynamic comic in a browser (docs/explorer.md, docs/catalog.md). The pages'
# files (page/) are compiled in (embed_page.cmake).
set(page_files
  ${CMAKE_CURRENT_SOURCE_DIR}/page/explorer.html
  ${CMAKE_CURRENT_SOURCE_DIR}/page/explorer.css
  ${CMAKE_CURRENT_SOURCE_DIR}/page/explorer.js
  ${CMAKE_CURRENT_SOURCE_DIR}/page/draw.js
  ${CMAKE_CURRENT_SOURCE_DIR}/page/catalog.html
  ${CMAKE_CURRENT_SOURCE_DIR}/page/catalog.css
  ${CMAKE_CURRENT_SOURCE_DIR}/page/catalog.js)
set(assets ${CMAKE_CURRENT_BINARY_DIR}/page_assets.cpp)
add_custom_command(
  OUTPUT ${assets}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${assets} -DPAGE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/page
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  DEPENDS ${page_files} ${CMAKE_CURRENT_SOURCE_DIR}/embed_page.cmake
  COMMENT "Embedding the explorer and catalog pages")
dyncomic_stage(explore
  SOURCES catalog_page.cpp explorer_page.cpp page_data.cpp ${assets}
  DEPENDS dyncomic::compose dyncomic::layout
  HEADER_LIBS nlohmann_json::nlohmann_json)
