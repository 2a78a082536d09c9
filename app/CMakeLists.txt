# app: executables, wiring and threads.

# What the three programs' command lines share (CLI11): the help's layout, --version, usage
# errors, the man pages, the exit codes (common/exit_codes.hpp). Qt-free.
add_library(wmr_command_line STATIC common/command_line.cpp)
target_include_directories(wmr_command_line PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wmr_command_line PUBLIC CLI11::CLI11 wmr_util)

# Each program's man page, made at build time by the program itself (the hidden
# --write-man FILE) from the CLI11 definitions its --help prints: they cannot drift.
# WMR_MAN_DIR: ${PROJECT_BINARY_DIR}/man, set in the top-level CMakeLists.txt for the tests.
find_program(WMR_GZIP gzip REQUIRED)
# In the AddressSanitizer build the program runs here under LeakSanitizer, with the
# project's suppressions (scripts/sanitizer.supp): Open MPI 5's libraries (Debian 13) leak
# as they load, before main, and the build failed on that.
set(WMR_RUN_BUILT_PROGRAM "")
if(WMR_SANITIZER STREQUAL "address")
  set(WMR_RUN_BUILT_PROGRAM ${CMAKE_COMMAND} -E env
    "LSAN_OPTIONS=suppressions=${PROJECT_SOURCE_DIR}/scripts/sanitizer.supp:print_suppressions=0")
endif()
function(wmr_man_page program)
  set(page ${WMR_MAN_DIR}/${program}.1)
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${WMR_MAN_DIR}
    COMMAND ${WMR_RUN_BUILT_PROGRAM} $<TARGET_FILE:${program}> --write-man ${page}
    # Installed compressed, as Debian's policy wants (lintian: manpage-not-compressed); -n:
    # no name or time stamp in the header, so the same page gives the same bytes.
    COMMAND ${WMR_GZIP} -9 -n -k -f ${page}
    DEPENDS ${program}
    BYPRODUCTS ${page}.gz
    COMMENT "Man page ${program}.1"
    VERBATIM)
  add_custom_target(${program}-man ALL DEPENDS ${page})
  install(FILES ${page}.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endfunction()

# wmr-nmpc-cli: the headless front end. It needs no Qt: the figures of `reproduce` are drawn
# behind cli/figures.hpp, by widgets/report when the GUI is built and by nobody otherwise.
# Its verbs are a library, so that a test build can link a second executable from the same
# objects with a row of its own in the table of parameters (tests/new_weight.cpp).
add_library(wmr_cli STATIC
  cli/verbs.cpp cli/verb_catalogue.cpp
  cli/common.cpp cli/interrupt.cpp cli/verb_run.cpp cli/verb_reproduce.cpp cli/out_dir.cpp cli/verb_bench.cpp cli/verb_sweep.cpp
  cli/verb_robustness.cpp cli/verb_lesson.cpp cli/lesson_paths.cpp cli/progress_line.cpp cli/study_run.cpp cli/transport_common.cpp)
target_include_directories(wmr_cli PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wmr_cli PUBLIC wmr_core wmr_command_line)
add_executable(wmr-nmpc-cli cli/main.cpp)
target_link_libraries(wmr-nmpc-cli PRIVATE wmr_cli)
# sweep and robustness over MPI's ranks (cli/transport_mpi.cpp) when Open MPI is found:
# Debian's libopenmpi-dev (scripts/install-deps.sh). Core stays free of MPI.
option(WMR_WITH_MPI "Build the MPI path of sweep and robustness when MPI is found" ON)
if(WMR_WITH_MPI)
  # The C API from C++ (the project enables no C): no deprecated C++ bindings.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
endif()
if(WMR_WITH_MPI AND MPI_CXX_FOUND)
  target_sources(wmr_cli PRIVATE cli/transport_mpi.cpp)
  target_link_libraries(wmr_cli PUBLIC MPI::MPI_CXX)
  set(WMR_CLI_MPI ON PARENT_SCOPE)
else()
  target_sources(wmr_cli PRIVATE cli/transport_none.cpp)
  set(WMR_CLI_MPI OFF PARENT_SCOPE)
endif()
if(WMR_BUILD_GUI)
  target_sources(wmr_cli PRIVATE cli/figures_qt.cpp)
  target_link_libraries(wmr_cli PUBLIC wmr_widgets)
else()
  target_sources(wmr_cli PRIVATE cli/figures_none.cpp)
endif()

# pioneer-emu: the Pioneer protocol over the embedded simulator (core/robot/emulator.*).
add_executable(pioneer-emu emu/main.cpp)
target_include_directories(pioneer-emu PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pioneer-emu PRIVATE wmr_robot wmr_command_line)
wmr_man_page(wmr-nmpc-cli)
wmr_man_page(pioneer-emu)

if(NOT WMR_BUILD_GUI)
  return()
endif()

# wmr-nmpc: the desktop app. Its wiring (window, run session, plant factory, exports) is a
# library so that the GUI tests drive the same code as the executable.
# The help's pages and screenshots (6 MB) as a resource object written by rcc itself: as a
# C++ array, one translation unit took 39 s of every build and every edit of the docs.
qt_add_big_resources(wmr_gui_resources ${PROJECT_SOURCE_DIR}/resources/wmr-nmpc.qrc)
add_library(wmr_gui_lib STATIC
  gui/main_window_view.cpp
  gui/main_window.cpp gui/main_window_actions.cpp gui/main_window_run.cpp gui/main_window_robot.cpp
  gui/main_window_settings.cpp
  gui/run_session.cpp gui/record_mailbox.cpp gui/plant_factory.cpp
  gui/robot_connection.cpp gui/robot_link.cpp gui/robot_dialog.cpp gui/robot_status_line.cpp
  gui/preview.cpp gui/run_export.cpp gui/help.cpp gui/scenario_summary.cpp gui/settings_json.cpp
  gui/help_browser.cpp gui/main_window_files.cpp gui/main_window_run_files.cpp gui/run_files.cpp gui/scrubber.cpp gui/recent_files.cpp
  gui/settings_undo.cpp gui/run_loader.cpp
  gui/study_dock.cpp gui/study_session.cpp
  gui/help_pages.cpp
  gui/hand_drive.cpp gui/lesson_dock.cpp gui/lesson_library.cpp gui/main_window_lessons.cpp
  ${wmr_gui_resources})
set_target_properties(wmr_gui_lib PROPERTIES AUTOMOC ON)
target_include_directories(wmr_gui_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(wmr_gui_lib PRIVATE WMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(wmr_gui_lib PUBLIC wmr_widgets)
wmr_use_pch(wmr_gui_lib wmr_pch_qt)
add_executable(wmr-nmpc gui/main.cpp)
target_link_libraries(wmr-nmpc PRIVATE wmr_gui_lib wmr_command_line)
wmr_use_pch(wmr-nmpc wmr_pch_qt)
wmr_man_page(wmr-nmpc)
