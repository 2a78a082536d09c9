# Qt Test suites, one executable per concern, all headless.
function(wmr_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  set_target_properties(${name} PROPERTIES AUTOMOC ON)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE wmr_core Qt6::Test ${T_LIBS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen;WMR_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    TIMEOUT 600)
endfunction()

wmr_add_test(test_model SOURCES test_model.cpp)
wmr_add_test(test_reference SOURCES test_reference.cpp)
wmr_add_test(test_stability SOURCES test_stability.cpp)
wmr_add_test(test_scenario_io SOURCES test_scenario_io.cpp)
wmr_add_test(test_widgets_stability SOURCES test_widgets_stability.cpp LIBS wmr_widgets)
wmr_add_test(test_nmpc SOURCES test_nmpc.cpp)
wmr_add_test(test_closed_loop SOURCES test_closed_loop.cpp)
wmr_add_test(test_simulation SOURCES test_simulation.cpp)
wmr_add_test(test_reproduce SOURCES test_reproduce.cpp LIBS wmr_widgets)
