# Checks of a build without Qt (WMR_BUILD_GUI=OFF, no Qt 6 found): core, the CLI and the
# emulator tested through their command lines, as a robot's PC runs them. Each check is
# check.cmake around one command: its exact exit code, what it prints, the files it writes.
set(WMR_CLI $<TARGET_FILE:wmr-nmpc-cli>)
set(WMR_EMU $<TARGET_FILE:pioneer-emu>)
set(WMR_CHECK ${CMAKE_CURRENT_SOURCE_DIR}/check.cmake)
set(WMR_SCRATCH ${CMAKE_CURRENT_BINARY_DIR}/scratch)

# wmr_check(<name> EXIT <code> [STDOUT regex] [STDERR regex] [FILES f...] [ABSENT f...]
#           [SCRATCH dir] COMMAND exe args...)
function(wmr_check name)
  cmake_parse_arguments(C "" "EXIT;STDOUT;STDERR;SCRATCH" "FILES;ABSENT;COMMAND" ${ARGN})
  # Lists go as "|"-separated values: a ";" would split the argument on its way to CTest.
  list(JOIN C_FILES "|" files)
  list(JOIN C_ABSENT "|" absent)
  add_test(NAME ${name} COMMAND ${CMAKE_COMMAND}
    "-DEXIT=${C_EXIT}" "-DSTDOUT=${C_STDOUT}" "-DSTDERR=${C_STDERR}"
    "-DFILES=${files}" "-DABSENT=${absent}" "-DSCRATCH=${C_SCRATCH}"
    -P ${WMR_CHECK} -- ${C_COMMAND})
  set_tests_properties(${name} PROPERTIES TIMEOUT 600 LABELS integration)  # processes, as run
endfunction()

wmr_check(cli_help EXIT 0 STDOUT "usage: wmr-nmpc-cli VERB.*reproduce .options."
  COMMAND ${WMR_CLI} --help)
wmr_check(cli_scenarios EXIT 0 STDOUT "forward-90.*parallel-270.*circle.*eight"
  COMMAND ${WMR_CLI} scenarios)
wmr_check(cli_parameters EXIT 0 STDOUT "q11 +controller.q11.*v_min +bounds.v_min"
  COMMAND ${WMR_CLI} parameters)
wmr_check(cli_parameter_flag_range EXIT 64 STDERR "--q22 must be in .0, 1000000."
  COMMAND ${WMR_CLI} run --scenario forward-90 --q22 -1)
wmr_check(cli_conditions EXIT 0 STDOUT "17a.*17b"
  COMMAND ${WMR_CLI} conditions --scenario forward-90)
wmr_check(cli_conditions_json EXIT 0 STDOUT "^[ \t\r\n]*{.*}[ \t\r\n]*$"
  COMMAND ${WMR_CLI} conditions --scenario circle --json)
# One closed loop on the embedded simulator: Ipopt, the KKT route and the runner at once;
# and one on the default solver, the structured one.
wmr_check(cli_run_json EXIT 0 STDOUT "\"end\": \"completed\""
  SCRATCH ${WMR_SCRATCH}/run FILES ${WMR_SCRATCH}/run/run.csv
  COMMAND ${WMR_CLI} run --scenario forward-90 --design region --duration 3 --quiet --json
          --solver ipopt --csv ${WMR_SCRATCH}/run/run.csv)
wmr_check(cli_run_riccati_json EXIT 0 STDOUT "\"end\": \"completed\""
  COMMAND ${WMR_CLI} run --scenario forward-90 --design region --duration 3 --quiet --json)
# A run in which every solve failed is a failure: exit 1, in words.
wmr_check(cli_run_every_solve_failed EXIT 1 STDOUT "failed: every solve failed .10 of 10."
  COMMAND ${WMR_CLI} run --scenario forward-90 --design equality --N 2 --duration 3 --quiet)
# Section V without Qt: every table and log, no figures, and the note that says why.
wmr_check(cli_reproduce_headless EXIT 0 STDERR "no figures: .*without Qt"
  STDOUT "wrote no figures"
  SCRATCH ${WMR_SCRATCH}/reproduce
  FILES ${WMR_SCRATCH}/reproduce/table1.md ${WMR_SCRATCH}/reproduce/table1.csv
        ${WMR_SCRATCH}/reproduce/tracking.md ${WMR_SCRATCH}/reproduce/FIGURES.md
  ABSENT ${WMR_SCRATCH}/reproduce/fig2-forward.png
  COMMAND ${WMR_CLI} reproduce --out ${WMR_SCRATCH}/reproduce --quiet)
# A parameter study without Qt: the table, and a clear refusal of the map before any cell runs.
wmr_check(cli_sweep_headless EXIT 0 STDERR "3 cells in"
  SCRATCH ${WMR_SCRATCH}/sweep FILES ${WMR_SCRATCH}/sweep/sweep.csv
  COMMAND ${WMR_CLI} sweep --scenario forward-90 --design region --duration 3 --quiet
          --param alpha=2,4,6 --csv ${WMR_SCRATCH}/sweep/sweep.csv)
wmr_check(cli_sweep_png_headless EXIT 64 STDERR "--png: cannot draw the map: .*without Qt"
  SCRATCH ${WMR_SCRATCH}/sweep-png ABSENT ${WMR_SCRATCH}/sweep-png/map.png
  COMMAND ${WMR_CLI} sweep --scenario forward-90 --param alpha=2,4
          --png ${WMR_SCRATCH}/sweep-png/map.png)
wmr_check(cli_sweep_bad_param EXIT 64 STDERR "--param: unknown parameter 'q23'"
  COMMAND ${WMR_CLI} sweep --scenario forward-90 --param q23=1:2:3)
wmr_check(cli_unknown_option EXIT 64 STDERR "unknown option"
  COMMAND ${WMR_CLI} run --scenario forward-90 --no-such-option)
wmr_check(cli_unknown_verb EXIT 64 COMMAND ${WMR_CLI} no-such-verb)
wmr_check(cli_scenario_error EXIT 65 STDERR "scenario error"
  COMMAND ${WMR_CLI} conditions --scenario ${CMAKE_CURRENT_SOURCE_DIR}/no-such-scenario.json)
# --version from project(... VERSION); the exit codes of app/common/exit_codes.hpp.
wmr_check(cli_version EXIT 0 STDOUT "^wmr-nmpc-cli ${PROJECT_VERSION}" COMMAND ${WMR_CLI} --version)
wmr_check(emu_version EXIT 0 STDOUT "^pioneer-emu ${PROJECT_VERSION}" COMMAND ${WMR_EMU} --version)
wmr_check(cli_robot_unreachable EXIT 69 STDERR "could not connect: "
  COMMAND ${WMR_CLI} run --scenario forward-90 --duration 1 --quiet --robot tcp:127.0.0.1:1)
wmr_check(emu_help EXIT 0 STDOUT "usage: pioneer-emu" COMMAND ${WMR_EMU} --help)
wmr_check(emu_unknown_option EXIT 64 STDERR "unknown option" COMMAND ${WMR_EMU} --no-such-option)

# The CLI driving the emulator over TCP: the robot layer end to end, both executables.
add_test(NAME cli_run_on_emulator
  COMMAND /bin/sh ${CMAKE_CURRENT_SOURCE_DIR}/run_on_emulator.sh ${WMR_EMU} ${WMR_CLI}
          ${WMR_SCRATCH}/emulator)
set_tests_properties(cli_run_on_emulator PROPERTIES TIMEOUT 120 LABELS "integration;realtime")
