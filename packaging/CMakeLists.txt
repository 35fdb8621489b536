# Installing dyncomic (cmake --install BUILD --prefix P) and packaging it
# (cpack -G DEB): the command, its data, a man page and bash completion
# (component runtime); the libraries, headers, CMake package and pkg-config
# file (component development). docs/install.md says what goes where.
include(CMakePackageConfigHelpers)

set(DYNCOMIC_DATA_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/dyncomic)

# The data the command looks for beside itself (cli/data_folders.h).
install(DIRECTORY ${PROJECT_SOURCE_DIR}/layouts ${PROJECT_SOURCE_DIR}/templates
                  ${PROJECT_SOURCE_DIR}/fonts
        DESTINATION ${DYNCOMIC_DATA_INSTALL_DIR} COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/examples/walk_and_wave.bvh
        DESTINATION ${DYNCOMIC_DATA_INSTALL_DIR}/examples COMPONENT runtime)
install(FILES dyncomic.bash-completion RENAME dyncomic
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions COMPONENT runtime)

# The man page, from the command's own --help (help2man), every command's
# --help in its COMMANDS section.
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(man ${CMAKE_CURRENT_BINARY_DIR}/dyncomic.1)
  add_custom_command(
    OUTPUT ${man}
    COMMAND ${CMAKE_COMMAND} -DDYNCOMIC=$<TARGET_FILE:dyncomic> -DHELP2MAN=${HELP2MAN}
            -DOUTPUT=${man} -P ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
    DEPENDS dyncomic ${CMAKE_CURRENT_SOURCE_DIR}/man_page.cmake
    COMMENT "Writing the man page dyncomic.1")
  add_custom_target(dyncomic_man_page ALL DEPENDS ${man})
  install(FILES ${man} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
else()
  message(STATUS "help2man not found: no man page (Debian package help2man)")
endif()

# find_package(dyncomic) → dyncomic::pipeline (and dyncomic::<stage>).
install(EXPORT dyncomicTargets NAMESPACE dyncomic::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dyncomic COMPONENT development)
configure_package_config_file(
  dyncomicConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/dyncomicConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dyncomic
  PATH_VARS DYNCOMIC_DATA_INSTALL_DIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/dyncomicConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dyncomicConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/dyncomicConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/dyncomic COMPONENT development)

# pkg-config: the static libraries in link order, their dependencies public
# (a static library's users link them). The stages are declared in the
# pipeline's order (src/CMakeLists.txt), each after what it uses, so the link
# order is that list reversed: every library before the ones it needs.
set(pc_stages ${DYNCOMIC_STAGES})
list(REVERSE pc_stages)
set(pc_libs "")
foreach(stage IN LISTS pc_stages)
  string(APPEND pc_libs " -ldyncomic_${stage}")
endforeach()
# The catalog's libraries without a pkg-config module of their own (libcsv)
# or whose module Debian's -dev package may lack.
string(APPEND pc_libs " -lxxhash -lcsv -pthread")
# Relocatable: the prefix is found from the file's own place.
file(RELATIVE_PATH pc_to_prefix ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
string(REGEX REPLACE "/$" "" pc_to_prefix "${pc_to_prefix}")
configure_file(dyncomic.pc.in ${CMAKE_CURRENT_BINARY_DIR}/dyncomic.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/dyncomic.pc
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT development)

# cpack -G DEB: dyncomic (the command and its data; dpkg-shlibdeps finds
# the shared libraries it needs) and dyncomic-dev (the library).
set(CPACK_PACKAGE_NAME dyncomic)
set(CPACK_PACKAGE_VENDOR "dyncomic")
set(CPACK_PACKAGE_CONTACT "dyncomic maintainers <dyncomic@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "${PROJECT_DESCRIPTION}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime development)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME dyncomic)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
# Titles in Japanese, Chinese or Korean take their glyphs from a system font.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_RECOMMENDS "fonts-noto-cjk")
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_NAME dyncomic-dev)
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_SECTION libdevel)
# The headers use Eigen, pugixml, Cairo, HarfBuzz, FreeType (and one motion
# reader header nlohmann-json); the static libraries link Assimp, libzip,
# Poppler, qpdf, fontconfig, libxxhash and libcsv.
set(CPACK_DEBIAN_DEVELOPMENT_PACKAGE_DEPENDS
    "dyncomic (= ${PROJECT_VERSION}), libeigen3-dev, libpugixml-dev, libcairo2-dev, libharfbuzz-dev, libfreetype-dev, libfontconfig-dev, libpoppler-glib-dev, libassimp-dev, libzip-dev, libqpdf-dev, libpng-dev, nlohmann-json3-dev, libxxhash-dev, libcsv-dev, pkg-config")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION "${PROJECT_DESCRIPTION}: the dyncomic command")
set(CPACK_COMPONENT_DEVELOPMENT_DESCRIPTION
    "${PROJECT_DESCRIPTION}: the pipeline as a C++ library (static, headers, CMake package)")
include(CPack)
