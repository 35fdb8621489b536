#The page stage : lengths with units, page sizes and page geometry, which
#both the page planner(compose /) and the layout files(layout /) speak.
dyncomic_stage(page SOURCES length.cpp page_geometry.cpp DEPENDS dyncomic::common HEADER_LIBS
                   FastFloat::fast_float)
