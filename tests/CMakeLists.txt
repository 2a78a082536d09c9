# Qt Test suites, one executable per concern, all headless. Each links the layers it tests
# (LIBS), not the whole of core, so that a suite states what it depends on, and carries one
# or more CTest LABELS, so that a part of the suite runs alone (`ctest -L unit`):
#   unit         one layer's functions and objects, no closed loop, seconds in all
#   integration  closed loops, several layers, the CLI run as a process, the fuzzers
#   realtime     sockets, threads and the wall clock: the robot link against the emulator
#   gui          the widgets and the desktop app (off screen)
#   threads      suites whose objects cross threads (the runner's stop and pause, the lock
#                step, the studies' pool, the robot link, the GUI's run and study sessions):
#                the ones scripts/test.sh --tsan runs under ThreadSanitizer
#   bench        benchmarks (bench-*), registered only with -DWMR_BENCHMARKS_IN_CTEST=ON
# A label's executables build alone as the target tests-LABEL (`--target tests-unit`), so that
# CI runs the unit suites seconds after they compile, before the rest is built; tests-all
# builds every suite and the programs they start, without the benchmarks (the sanitizer
# stage's target).
# The suites' precompiled header (cmake/PrecompiledHeaders.cmake), made here so that Qt
# Test's QT_TESTCASE_BUILDDIR is the same for the owner and every suite.
if(TARGET wmr_pch_qt)
  add_library(wmr_pch_qt_test STATIC ${PROJECT_SOURCE_DIR}/cmake/pch_qt.cpp)
  target_link_libraries(wmr_pch_qt_test PRIVATE Qt6::Test Qt6::Widgets Qt6::PrintSupport
    QCustomPlotQt6::QCustomPlotQt6 Eigen3::Eigen)
  target_precompile_headers(wmr_pch_qt_test PRIVATE <QtTest> ${WMR_PCH_HEADERS})
endif()

function(wmr_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  if(NOT T_LABELS)
    message(FATAL_ERROR "wmr_add_test(${name}): give it LABELS (unit, integration, realtime, gui)")
  endif()
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  # Qt's widget libraries for every suite: the precompiled header is made with their
  # definitions, and a suite with others could not use it (the linker drops what is unused).
  target_link_libraries(${name} PRIVATE Qt6::Test Qt6::Widgets Qt6::PrintSupport
    QCustomPlotQt6::QCustomPlotQt6 ${T_LIBS})
  wmr_use_pch(${name} wmr_pch_qt_test)
  # Every suite includes its own .moc, so AUTOMOC's mocs_compilation.cpp is empty: without
  # the precompiled header it compiles in a blink instead of loading 400 MB for nothing.
  set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/${name}_autogen/mocs_compilation.cpp
    PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;WMR_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 600 LABELS "${T_LABELS}")
  foreach(label all ${T_LABELS})
    if(NOT TARGET tests-${label})
      add_custom_target(tests-${label})
    endif()
    add_dependencies(tests-${label} ${name})
  endforeach()
endfunction()

wmr_add_test(test_model SOURCES test_model.cpp LIBS wmr_model LABELS unit)
wmr_add_test(test_reference SOURCES test_reference.cpp LIBS wmr_reference wmr_scenario wmr_settings LABELS unit)
wmr_add_test(test_stability SOURCES test_stability.cpp LIBS wmr_stability wmr_scenario wmr_settings LABELS unit)
wmr_add_test(test_scenario_io SOURCES test_scenario_io.cpp LIBS wmr_scenario wmr_settings LABELS unit)
wmr_add_test(test_lesson SOURCES test_lesson.cpp LIBS wmr_lesson LABELS unit)
wmr_add_test(test_scenario_document SOURCES test_scenario_document.cpp LIBS wmr_experiment LABELS unit)
wmr_add_test(test_fuzz_scenario SOURCES test_fuzz_scenario.cpp LIBS wmr_experiment LABELS integration)
wmr_add_test(test_widgets_stability SOURCES test_widgets_stability.cpp LIBS wmr_widgets LABELS gui)
wmr_add_test(test_nmpc SOURCES test_nmpc.cpp LIBS wmr_experiment PkgConfig::IPOPT LABELS unit)
wmr_add_test(test_ocp_derivatives SOURCES test_ocp_derivatives.cpp LIBS wmr_experiment PkgConfig::IPOPT LABELS unit)
wmr_add_test(test_catalogue_matrix SOURCES test_catalogue_matrix.cpp LIBS wmr_experiment LABELS integration)
wmr_add_test(test_ocp_as_data SOURCES test_ocp_as_data.cpp terminal_penalty.cpp LIBS wmr_experiment PkgConfig::IPOPT LABELS unit)
wmr_add_test(test_kkt_ldl SOURCES test_kkt_ldl.cpp LIBS wmr_nmpc PkgConfig::IPOPT LABELS unit)
wmr_add_test(test_csv_log SOURCES test_csv_log.cpp LIBS wmr_experiment LABELS unit)
wmr_add_test(test_closed_loop SOURCES test_closed_loop.cpp LIBS wmr_experiment LABELS integration)
wmr_add_test(test_link_prediction SOURCES test_link_prediction.cpp LIBS wmr_experiment LABELS integration)
wmr_add_test(test_run_edits SOURCES test_run_edits.cpp LIBS wmr_experiment LABELS integration;threads)
wmr_add_test(test_determinism SOURCES test_determinism.cpp LIBS wmr_experiment LABELS integration;threads)
wmr_add_test(test_manual_controller SOURCES test_manual_controller.cpp LIBS wmr_experiment LABELS unit;threads)
wmr_add_test(test_simulation SOURCES test_simulation.cpp LIBS wmr_experiment LABELS unit;threads)
wmr_add_test(test_lockstep SOURCES test_lockstep.cpp LIBS wmr_experiment LABELS integration;threads)
# Lessons: the shipped ones from the build tree's copy (build/lessons), the CLI as a process.
wmr_add_test(test_lessons_shipped SOURCES test_lessons_shipped.cpp LIBS wmr_lesson LABELS integration)
target_compile_definitions(test_lessons_shipped PRIVATE WMR_CLI="$<TARGET_FILE:wmr-nmpc-cli>"
  WMR_LESSON_DIR="${PROJECT_BINARY_DIR}/lessons")
add_dependencies(test_lessons_shipped wmr-nmpc-cli wmr-lesson-files)
wmr_add_test(test_study SOURCES test_study.cpp LIBS wmr_experiment LABELS integration;threads)
wmr_add_test(test_study_points SOURCES test_study_points.cpp LIBS wmr_experiment LABELS integration;threads)
wmr_add_test(test_reproduce SOURCES test_reproduce.cpp LIBS wmr_widgets LABELS integration;gui)
wmr_add_test(test_robot_codec SOURCES test_robot_codec.cpp LIBS wmr_robot LABELS unit)
wmr_add_test(test_robot_sip SOURCES test_robot_sip.cpp LIBS wmr_robot LABELS unit)
wmr_add_test(test_robot_link SOURCES test_robot_link.cpp LIBS wmr_robot LABELS realtime;threads)
wmr_add_test(test_widgets_views SOURCES test_widgets_views.cpp LIBS wmr_widgets LABELS gui)
wmr_add_test(test_robot_faults SOURCES test_robot_faults.cpp LIBS wmr_robot LABELS realtime;threads)
wmr_add_test(test_fuzz_protocol SOURCES test_fuzz_protocol.cpp LIBS wmr_robot LABELS integration)
wmr_add_test(test_robot_link_timing SOURCES test_robot_link_timing.cpp LIBS wmr_robot wmr_experiment LABELS realtime;integration)
wmr_add_test(test_robot_closed_loop SOURCES test_robot_closed_loop.cpp LIBS wmr_robot wmr_experiment LABELS realtime;integration;threads)

# The CLI's signal watch in-process: signals reach it from threads that predate it.
wmr_add_test(test_interrupt_watch SOURCES test_interrupt_watch.cpp ${PROJECT_SOURCE_DIR}/app/cli/interrupt.cpp
  LABELS unit;threads)

# The command-line tool, run as a user runs it.
wmr_add_test(test_cli SOURCES test_cli.cpp ${PROJECT_SOURCE_DIR}/app/cli/out_dir.cpp
  LIBS Boost::headers Threads::Threads LABELS integration)
target_compile_definitions(test_cli PRIVATE WMR_CLI="$<TARGET_FILE:wmr-nmpc-cli>"
  WMR_EMU="$<TARGET_FILE:pioneer-emu>" WMR_MAN_DIR="${WMR_MAN_DIR}" WMR_PROJECT_VERSION="${PROJECT_VERSION}"
  WMR_DOCS_DIR="${PROJECT_SOURCE_DIR}/docs")
add_dependencies(test_cli wmr-nmpc-cli pioneer-emu wmr-nmpc-cli-man pioneer-emu-man)
if(TARGET wmr-nmpc)
  target_compile_definitions(test_cli PRIVATE WMR_GUI="$<TARGET_FILE:wmr-nmpc>")
  add_dependencies(test_cli wmr-nmpc wmr-nmpc-man)
endif()
wmr_add_test(test_cli_signals SOURCES test_cli_signals.cpp LIBS wmr_robot wmr_experiment LABELS realtime;integration;threads)
target_compile_definitions(test_cli_signals PRIVATE WMR_CLI="$<TARGET_FILE:wmr-nmpc-cli>")
add_dependencies(test_cli_signals wmr-nmpc-cli)
wmr_add_test(test_cli_sweep SOURCES test_cli_sweep.cpp LABELS integration)
target_compile_definitions(test_cli_sweep PRIVATE WMR_CLI="$<TARGET_FILE:wmr-nmpc-cli>"
  WMR_CLI_DRAWS=$<BOOL:${WMR_BUILD_GUI}>)
add_dependencies(test_cli_sweep wmr-nmpc-cli)
wmr_add_test(test_cli_studies SOURCES test_cli_studies.cpp LABELS integration)
target_compile_definitions(test_cli_studies PRIVATE WMR_CLI="$<TARGET_FILE:wmr-nmpc-cli>"
  WMR_CLI_DRAWS=$<BOOL:${WMR_BUILD_GUI}> WMR_CLI_MPI=$<BOOL:${WMR_CLI_MPI}>)
add_dependencies(test_cli_studies wmr-nmpc-cli)
wmr_add_test(test_cli_ipopt_options SOURCES test_cli_ipopt_options.cpp LABELS integration)
target_compile_definitions(test_cli_ipopt_options PRIVATE WMR_CLI="$<TARGET_FILE:wmr-nmpc-cli>")
add_dependencies(test_cli_ipopt_options wmr-nmpc-cli)

# The desktop app's suites, when it is built (WMR_BUILD_GUI).
if(TARGET wmr_gui_lib)
  # A weight added as one row (new_weight.cpp) and a terminal design added as one class
  # (terminal_penalty.cpp), seen by the files, the log, the studies and the Controller panel
  # in the suites, and by the flags of a second CLI linked with both.
  add_executable(wmr-nmpc-cli-extended ${PROJECT_SOURCE_DIR}/app/cli/main.cpp new_weight.cpp terminal_penalty.cpp)
  target_link_libraries(wmr-nmpc-cli-extended PRIVATE wmr_cli)
  wmr_add_test(test_parameters SOURCES test_parameters.cpp new_weight.cpp LIBS wmr_widgets wmr_experiment LABELS unit;gui)
  target_compile_definitions(test_parameters PRIVATE WMR_CLI="$<TARGET_FILE:wmr-nmpc-cli>"
    WMR_CLI_EXTENDED="$<TARGET_FILE:wmr-nmpc-cli-extended>" WMR_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  add_dependencies(test_parameters wmr-nmpc-cli wmr-nmpc-cli-extended)
  wmr_add_test(test_terminal_designs SOURCES test_terminal_designs.cpp terminal_penalty.cpp new_weight.cpp LIBS wmr_gui_lib LABELS gui;integration)
  target_compile_definitions(test_terminal_designs PRIVATE WMR_CLI="$<TARGET_FILE:wmr-nmpc-cli>"
    WMR_CLI_EXTENDED="$<TARGET_FILE:wmr-nmpc-cli-extended>")
  add_dependencies(test_terminal_designs wmr-nmpc-cli wmr-nmpc-cli-extended)
  wmr_add_test(test_gui_controller SOURCES test_gui_controller.cpp LIBS wmr_gui_lib LABELS gui)
  wmr_add_test(test_gui_run SOURCES test_gui_run.cpp LIBS wmr_gui_lib LABELS gui;integration;threads)
  target_compile_definitions(test_gui_run PRIVATE WMR_CLI="$<TARGET_FILE:wmr-nmpc-cli>")
  add_dependencies(test_gui_run wmr-nmpc-cli)
  wmr_add_test(test_gui_consistency SOURCES test_gui_consistency.cpp LIBS wmr_gui_lib LABELS gui)
  wmr_add_test(test_gui_robot SOURCES test_gui_robot.cpp LIBS wmr_gui_lib LABELS gui;realtime;threads)
  wmr_add_test(test_gui_settings SOURCES test_gui_settings.cpp LIBS wmr_gui_lib LABELS gui)
  wmr_add_test(test_gui_scrub SOURCES test_gui_scrub.cpp LIBS wmr_gui_lib LABELS gui;threads)
  wmr_add_test(test_gui_files SOURCES test_gui_files.cpp LIBS wmr_gui_lib LABELS gui)
  target_compile_definitions(test_gui_files PRIVATE WMR_SOURCE_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}")
  wmr_add_test(test_gui_study SOURCES test_gui_study.cpp LIBS wmr_gui_lib LABELS gui;threads)
  wmr_add_test(test_gui_editing SOURCES test_gui_editing.cpp LIBS wmr_gui_lib LABELS gui;integration)
  wmr_add_test(test_gui_lessons SOURCES test_gui_lessons.cpp LIBS wmr_gui_lib LABELS gui;threads)
  wmr_add_test(test_gui_geometry SOURCES test_gui_geometry.cpp LIBS wmr_gui_lib LABELS gui)
  wmr_add_test(test_gui_locale SOURCES test_gui_locale.cpp LIBS wmr_gui_lib LABELS gui)
  wmr_add_test(test_gui_help SOURCES test_gui_help.cpp LIBS wmr_gui_lib LABELS gui)
  target_compile_definitions(test_gui_help PRIVATE WMR_SOURCE_DIR_FOR_TESTS="${PROJECT_SOURCE_DIR}")
endif()

# The sanitizer build's own check: the options that scripts/test-sanitized.sh sets reach the
# processes that CTest starts, and the runtime applies them.
if(WMR_SANITIZER)
  wmr_add_test(test_sanitizer_options SOURCES test_sanitizer_options.cpp LABELS unit;threads)
  target_compile_definitions(test_sanitizer_options PRIVATE WMR_SANITIZER_${WMR_SANITIZER})
endif()

# The structured Riccati interior point solver (core/riccati), against dense KKT solves and Ipopt.
wmr_add_test(test_riccati SOURCES test_riccati.cpp LIBS wmr_experiment wmr_riccati LABELS integration)

# Benchmarks, not tests: they print figures and assert nothing about time
# (docs/performance.md). bench-riccati: the per-step solve times of both solvers;
# bench-metadata: the time to read a log of many metadata lines;
# bench-logs: the time to read a run log of 10^6 rows;
# bench-gui: the desktop app fed by closed loops at full speed, frames per second and
# event-loop stalls. CI never runs them; -DWMR_BENCHMARKS_IN_CTEST=ON registers them under
# the label bench, for `ctest -L bench` on a quiet machine.
option(WMR_BENCHMARKS_IN_CTEST "Register the benchmarks as CTest tests labelled bench" OFF)
add_executable(bench-riccati bench_riccati.cpp)
target_include_directories(bench-riccati PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench-riccati PRIVATE wmr_experiment wmr_riccati CLI11::CLI11)
add_executable(bench-metadata bench_metadata.cpp)
target_include_directories(bench-metadata PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench-metadata PRIVATE wmr_experiment)
add_executable(bench-logs bench_logs.cpp)
target_include_directories(bench-logs PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench-logs PRIVATE wmr_experiment CLI11::CLI11)
# bench-link: closed loops on a lagging Pioneer link, each part of its handling on and off
# (docs/robot.md, "Timing of the link").
add_executable(bench-link bench_link.cpp)
target_include_directories(bench-link PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(bench-link PRIVATE wmr_experiment wmr_robot CLI11::CLI11)
set(wmr_benchmarks bench-riccati bench-metadata bench-logs bench-link)
if(TARGET wmr_gui_lib)
  add_executable(bench-gui bench_gui.cpp)
  set_target_properties(bench-gui PROPERTIES AUTOMOC ON)
  wmr_use_pch(bench-gui wmr_pch_qt_test)
  target_include_directories(bench-gui PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(bench-gui PRIVATE Qt6::Test wmr_gui_lib)
  list(APPEND wmr_benchmarks bench-gui)
endif()
if(WMR_BENCHMARKS_IN_CTEST)
  foreach(bench ${wmr_benchmarks})
    add_test(NAME ${bench} COMMAND ${bench})
    set_tests_properties(${bench} PROPERTIES LABELS bench TIMEOUT 3600 RUN_SERIAL ON
      ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
  endforeach()
endif()
