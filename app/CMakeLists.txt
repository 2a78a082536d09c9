# app: executables, wiring and threads.
add_executable(wmr-nmpc-cli
  cli/main.cpp cli/args.cpp cli/verbs.cpp cli/verb_catalogue.cpp
  cli/common.cpp cli/verb_run.cpp cli/verb_reproduce.cpp cli/verb_bench.cpp)
target_include_directories(wmr-nmpc-cli PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(wmr-nmpc-cli PRIVATE wmr_core wmr_widgets)
