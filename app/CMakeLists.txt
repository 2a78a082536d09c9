# app: executables, wiring and threads.

# wmr-nmpc-cli: the headless front end. It needs no Qt: the figures of `reproduce` are drawn
# behind cli/figures.hpp, by widgets/report when the GUI is built and by nobody otherwise.
add_executable(wmr-nmpc-cli
  cli/main.cpp cli/args.cpp cli/verbs.cpp cli/verb_catalogue.cpp
  cli/common.cpp cli/verb_run.cpp cli/verb_reproduce.cpp cli/verb_bench.cpp cli/verb_sweep.cpp)
target_include_directories(wmr-nmpc-cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(wmr-nmpc-cli PRIVATE wmr_core)
if(WMR_BUILD_GUI)
  target_sources(wmr-nmpc-cli PRIVATE cli/figures_qt.cpp)
  target_link_libraries(wmr-nmpc-cli PRIVATE wmr_widgets)
else()
  target_sources(wmr-nmpc-cli PRIVATE cli/figures_none.cpp)
endif()

# pioneer-emu: the Pioneer protocol over the embedded simulator (core/robot/emulator.*).
add_executable(pioneer-emu emu/main.cpp)
target_include_directories(pioneer-emu PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(pioneer-emu PRIVATE wmr_robot)

if(NOT WMR_BUILD_GUI)
  return()
endif()

# wmr-nmpc: the desktop app. Its wiring (window, run session, plant factory, exports) is a
# library so that the GUI tests drive the same code as the executable.
add_library(wmr_gui_lib STATIC
  gui/main_window.cpp gui/main_window_actions.cpp gui/main_window_run.cpp gui/main_window_robot.cpp
  gui/run_session.cpp gui/plant_factory.cpp
  gui/robot_connection.cpp gui/robot_link.cpp gui/robot_dialog.cpp gui/robot_status_line.cpp
  gui/preview.cpp gui/run_export.cpp gui/help.cpp gui/study_dock.cpp gui/study_session.cpp
  ${PROJECT_SOURCE_DIR}/resources/wmr-nmpc.qrc)
set_target_properties(wmr_gui_lib PROPERTIES AUTOMOC ON AUTORCC ON)
target_include_directories(wmr_gui_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(wmr_gui_lib PRIVATE WMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(wmr_gui_lib PUBLIC wmr_widgets)
add_executable(wmr-nmpc gui/main.cpp)
target_compile_definitions(wmr-nmpc PRIVATE WMR_VERSION="${PROJECT_VERSION}")
target_link_libraries(wmr-nmpc PRIVATE wmr_gui_lib)
