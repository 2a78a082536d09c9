# Install rules (GNUInstallDirs): the three programs, the desktop integration (entry, AppStream
# metadata, icons, the scenario files' MIME type), the example scenarios and the docs. An
# installed program needs nothing from the source or build tree: the app's resources are
# compiled in (resources/wmr-nmpc.qrc) and it finds the user guide relative to its own
# binary (WMR_DOCDIR_FROM_BINDIR below). cmake/Packaging.cmake makes the .deb from these rules.

# The docs' folder is named after the package, as Debian has it (share/doc/wmr-nmpc-lab),
# not after the CMake project; a folder given on the command line is kept.
if("$CACHE{CMAKE_INSTALL_DOCDIR}" STREQUAL "")
  set(CMAKE_INSTALL_DOCDIR "share/doc/wmr-nmpc-lab" CACHE PATH
      "Documentation root (DATAROOTDIR/doc/wmr-nmpc-lab)" FORCE)
  unset(CMAKE_INSTALL_DOCDIR)  # a value GNUInstallDirs set earlier, now from the cache
endif()
include(GNUInstallDirs)

# Where the repository is published: the package's Homepage, the AppStream homepage and the
# screenshots' URLs (AppStream accepts only web URLs for screenshots; software centres
# download them from WMR_PUBLIC_URL/docs/screenshots/). Empty by default, because the project
# has no public address yet: the package then has no Homepage and the metadata no homepage
# and no screenshots, which is true, rather than an address nobody serves. A placeholder is
# refused (docs/packaging.md).
set(WMR_PUBLIC_URL "" CACHE STRING
    "Web address of the published repository (https://...), for the homepage and screenshots")
# A build folder configured before there was no default keeps the old placeholder in its
# cache: that value was ours, not the user's, so it goes.
if(WMR_PUBLIC_URL STREQUAL "https://example.org/wmr-nmpc-lab")
  set_property(CACHE WMR_PUBLIC_URL PROPERTY VALUE "")
  set(WMR_PUBLIC_URL "")
endif()
include(${CMAKE_CURRENT_LIST_DIR}/Placeholders.cmake)
if(NOT WMR_PUBLIC_URL STREQUAL "")
  if(NOT WMR_PUBLIC_URL MATCHES "^https?://[^/]+")
    message(FATAL_ERROR "WMR_PUBLIC_URL='${WMR_PUBLIC_URL}' is no web address (https://HOST/...)")
  endif()
  wmr_refuse_placeholder(WMR_PUBLIC_URL "${WMR_PUBLIC_URL}")
  string(REGEX REPLACE "/+$" "" WMR_PUBLIC_URL "${WMR_PUBLIC_URL}")
endif()
set(WMR_RELEASE_DATE "2026-12-16" CACHE STRING "Date of release ${PROJECT_VERSION} (AppStream)")
set(WMR_APP_ID "org.wmrnmpclab.WmrNmpcLab")  # AppStream id and desktop file name
set(WMR_SCENARIO_DIR "${CMAKE_INSTALL_DATADIR}/wmr-nmpc/scenarios")
set(WMR_LESSON_DIR "${CMAKE_INSTALL_DATADIR}/wmr-nmpc-lab/lessons")

install(TARGETS wmr-nmpc-cli pioneer-emu RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# What the help and the man pages point to (app/common/command_line.cpp): the installed docs
# and example scenarios, not the source tree's.
target_compile_definitions(wmr_command_line PRIVATE
  WMR_INSTALL_DOCDIR="${CMAKE_INSTALL_FULL_DOCDIR}"
  WMR_INSTALL_SCENARIO_DIR="${CMAKE_INSTALL_PREFIX}/${WMR_SCENARIO_DIR}"
  WMR_INSTALL_LESSON_DIR="${CMAKE_INSTALL_PREFIX}/${WMR_LESSON_DIR}")

# Example scenario files (docs/scenario-format.md), named NAME.wmr.json for the MIME type:
# the catalogue's, written at build time from its code by a build tool
# (app/tools/export_scenarios.cpp), and those in resources/scenarios.
add_executable(wmr-export-scenarios ${PROJECT_SOURCE_DIR}/app/tools/export_scenarios.cpp)
target_include_directories(wmr-export-scenarios PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(wmr-export-scenarios PRIVATE wmr_settings)
set(wmr_catalogue_dir ${PROJECT_BINARY_DIR}/install/scenarios)
add_custom_command(OUTPUT ${wmr_catalogue_dir}/.written
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${wmr_catalogue_dir}
  COMMAND wmr-export-scenarios ${wmr_catalogue_dir}
  COMMAND ${CMAKE_COMMAND} -E touch ${wmr_catalogue_dir}/.written
  DEPENDS wmr-export-scenarios
  COMMENT "Writing the catalogue's scenario files")
add_custom_target(wmr-catalogue-files ALL DEPENDS ${wmr_catalogue_dir}/.written)
install(DIRECTORY ${wmr_catalogue_dir}/ ${PROJECT_SOURCE_DIR}/resources/scenarios/
        DESTINATION ${WMR_SCENARIO_DIR} FILES_MATCHING PATTERN "*.wmr.json")

# The guided lessons (docs/lessons-format.md): a folder each, installed as they are in
# resources/lessons, and copied into the build tree (build/lessons) at every build, where the
# uninstalled programs and the tests find them.
file(GLOB_RECURSE wmr_lesson_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/lessons/*)
add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/lessons/.copied
  COMMAND ${CMAKE_COMMAND} -E rm -rf ${PROJECT_BINARY_DIR}/lessons
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${PROJECT_SOURCE_DIR}/resources/lessons ${PROJECT_BINARY_DIR}/lessons
  COMMAND ${CMAKE_COMMAND} -E touch ${PROJECT_BINARY_DIR}/lessons/.copied
  DEPENDS ${wmr_lesson_sources}
  COMMENT "Copying the lessons into the build tree")
add_custom_target(wmr-lesson-files ALL DEPENDS ${PROJECT_BINARY_DIR}/lessons/.copied)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/lessons/ DESTINATION ${WMR_LESSON_DIR}
        FILES_MATCHING PATTERN "*.json" PATTERN "*.md" PATTERN "*.png")

# The docs with their screenshots and figures, as in docs/ (their links are relative), and
# the README with its links to docs/ made relative to the folder they now share.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}
        FILES_MATCHING PATTERN "*.md" PATTERN "*.png")
file(READ ${PROJECT_SOURCE_DIR}/README.md wmr_readme)
string(REPLACE "](docs/" "](" wmr_readme "${wmr_readme}")
file(WRITE ${PROJECT_BINARY_DIR}/install/README.md "${wmr_readme}")
install(FILES ${PROJECT_BINARY_DIR}/install/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})

if(NOT TARGET wmr-nmpc)
  return()  # a headless build: no desktop app, no desktop integration
endif()

install(TARGETS wmr-nmpc RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The user guide, found from the installed binary whatever the prefix (app/gui/help.cpp).
file(RELATIVE_PATH wmr_docdir_from_bindir ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DOCDIR})
target_compile_definitions(wmr_gui_lib PRIVATE WMR_DOCDIR_FROM_BINDIR="${wmr_docdir_from_bindir}")

install(FILES ${PROJECT_SOURCE_DIR}/resources/linux/${WMR_APP_ID}.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
# The metadata's web part, only when there is a public address (WMR_PUBLIC_URL above).
set(WMR_METAINFO_WEB "")
if(NOT WMR_PUBLIC_URL STREQUAL "")
  set(wmr_shot "      <image type=\"source\" width=\"1600\" height=\"1000\">${WMR_PUBLIC_URL}/docs/screenshots")
  string(CONCAT WMR_METAINFO_WEB
    "<url type=\"homepage\">${WMR_PUBLIC_URL}</url>\n"
    "  <screenshots>\n"
    "    <screenshot type=\"default\">\n"
    "      <caption>Forward parking with the two designs side by side</caption>\n"
    "${wmr_shot}/compare-forward-90.png</image>\n"
    "    </screenshot>\n"
    "    <screenshot>\n"
    "      <caption>Tracking the figure eight with the terminal region</caption>\n"
    "${wmr_shot}/tracking-eight.png</image>\n"
    "    </screenshot>\n"
    "    <screenshot>\n"
    "      <caption>A stability condition that fails, and why</caption>\n"
    "${wmr_shot}/stability-circle-17b-fails.png</image>\n"
    "    </screenshot>\n"
    "  </screenshots>")
endif()
configure_file(${PROJECT_SOURCE_DIR}/resources/linux/${WMR_APP_ID}.metainfo.xml.in
               ${PROJECT_BINARY_DIR}/install/${WMR_APP_ID}.metainfo.xml @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/install/${WMR_APP_ID}.metainfo.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
install(FILES ${PROJECT_SOURCE_DIR}/resources/linux/wmr-nmpc-scenario.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages)
# The icon: PNGs rendered from the SVG (scripts/render-icons.sh) and the SVG itself.
foreach(size 16 22 24 32 48 64 128 256)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/hicolor/${size}x${size}/wmr-nmpc.png
          DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps)
endforeach()
install(FILES ${PROJECT_SOURCE_DIR}/resources/icons/wmr-nmpc.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
