# core: the Qt-free layers, one library per folder (docs/architecture.md draws the graph).
#
# Each folder's headers are published through an include root of their own (a link in the
# build tree, core/layers/<folder>/core/<folder>), and the project root is on no core
# library's include path: a file sees only the folders its library links, so an include
# that goes the wrong way fails to compile instead of quietly tangling the layers.
#
# wmr_layer(<folder> [DEPS ...] [PRIVATE_DEPS ...]) makes wmr_<folder> from the folder's
# *.cpp, globbed with CONFIGURE_DEPENDS so that a file added to the folder joins its layer
# at the next build. A folder without sources is an INTERFACE library; it becomes a static
# one by itself when its first .cpp arrives. Extra sources (SOURCES) and glob exclusions
# (EXCLUDE_REGEX) are for nmpc's KKT route.
function(wmr_layer folder)
  cmake_parse_arguments(L "" "EXCLUDE_REGEX" "DEPS;PRIVATE_DEPS;SOURCES" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${folder}/*.cpp)
  if(L_EXCLUDE_REGEX)
    list(FILTER sources EXCLUDE REGEX "${L_EXCLUDE_REGEX}")
  endif()
  list(APPEND sources ${L_SOURCES})
  set(root ${CMAKE_CURRENT_BINARY_DIR}/layers/${folder})
  if(NOT IS_SYMLINK ${root}/core/${folder})
    file(MAKE_DIRECTORY ${root}/core)
    file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/${folder} ${root}/core/${folder} SYMBOLIC)
  endif()
  set(target wmr_${folder})
  if(sources)
    add_library(${target} STATIC ${sources})
    target_include_directories(${target} PUBLIC ${root})
    target_link_libraries(${target} PUBLIC ${L_DEPS} PRIVATE ${L_PRIVATE_DEPS})
  else()
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE ${root})
    target_link_libraries(${target} INTERFACE ${L_DEPS} ${L_PRIVATE_DEPS})
  endif()
endfunction()

# util: strict JSON reading and the layout of written files over nlohmann-json, the version
# header generated from project(... VERSION), and the forward-mode automatic differentiation
# of dual.hpp. The version header is generated into an include root of its own in the build
# tree (the layer's root is a link to the source folder, which stays free of build outputs).
wmr_layer(util DEPS nlohmann_json::nlohmann_json)
configure_file(util/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/util/version.hpp @ONLY)
target_include_directories(wmr_util PUBLIC ${CMAKE_CURRENT_BINARY_DIR}/generated)
# model: the unicycle (1), its error state and dynamics (3)-(5), angles.
wmr_layer(model DEPS Eigen3::Eigen)
# problem: what a design is made of: terminal design, weights, gains, input bounds (21),
# membership of the terminal region (18).
wmr_layer(problem DEPS wmr_model)
# reference: the parking pose and the parametric trajectories (19), (20).
wmr_layer(reference DEPS wmr_model)
# stability: conditions (17a)/(17b), admissible alpha/beta, region (18), their JSON form.
wmr_layer(stability DEPS wmr_model wmr_problem wmr_util)
# ocp: the optimal control problem as data (dims, stage cost, model, terminal ingredient),
# apart from any solver.
wmr_layer(ocp DEPS wmr_model wmr_problem wmr_reference wmr_util)
# control: what a closed loop asks of a controller, what one step returns, the options every
# solver reads, and the MPC wrapper over any solver of the Ocp: checks, deadline, the chain
# of starts, fallback and the step's result, written once.
wmr_layer(control DEPS wmr_model wmr_problem wmr_reference wmr_ocp)
# nmpc: the NMPC on Ipopt, the only layer that sees Ipopt. Exactly one KKT route is
# compiled, the one of the Ipopt version found (core/nmpc/kkt_route.hpp).
wmr_layer(nmpc
  DEPS wmr_control wmr_ocp wmr_model
  PRIVATE_DEPS PkgConfig::IPOPT
  EXCLUDE_REGEX "/nmpc/kkt_route_ipopt[0-9]+\\.cpp$"
  SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/nmpc/kkt_route_ipopt${WMR_IPOPT_ROUTE}.cpp)
# riccati: the structured interior point method for the same Ocp, a Riccati recursion per
# Newton step over fixed-size stage blocks; no Ipopt.
wmr_layer(riccati DEPS wmr_control wmr_ocp wmr_model wmr_util)
# scenario: one experiment as a value, the paper's catalogue, files, the limits table.
wmr_layer(scenario DEPS wmr_model wmr_problem wmr_reference wmr_util)
# simulation: the Plant interface and the embedded simulator.
wmr_layer(simulation DEPS wmr_model)
# robot: the Pioneer protocol, its Boost.Asio client, PioneerPlant and the emulator.
wmr_layer(robot DEPS wmr_model wmr_problem wmr_simulation Boost::headers Threads::Threads)
target_compile_definitions(wmr_robot PUBLIC BOOST_ASIO_NO_DEPRECATED)
# settings: a run's settings as one value and the one table of its parameters (name, file
# member, log key, flag, unit, range, help, get/set); the scenario files read and written
# through it.
wmr_layer(settings DEPS wmr_scenario wmr_simulation wmr_control wmr_nmpc wmr_riccati wmr_util)
# experiment: the closed-loop runner, metrics, logs and the reproduction of section V; its
# study/ folder, the parameter studies over grids of closed loops, joins the same library.
file(GLOB WMR_STUDY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/experiment/study/*.cpp)
wmr_layer(experiment
  DEPS wmr_settings wmr_control wmr_nmpc wmr_riccati wmr_ocp wmr_scenario wmr_simulation wmr_model
       wmr_reference wmr_util wmr_stability
  SOURCES ${WMR_STUDY_SOURCES})
# lesson: guided lessons as data (docs/lessons-format.md): the strict reader, the conditions
# evaluated on the app's state, the setups, the answers, progress and its report.
wmr_layer(lesson DEPS wmr_experiment)

# wmr_core: every layer, for the executables and the widgets, which sit above all of them.
add_library(wmr_core INTERFACE)
target_link_libraries(wmr_core INTERFACE
  wmr_util wmr_model wmr_problem wmr_reference wmr_stability wmr_ocp wmr_control wmr_nmpc
  wmr_riccati wmr_scenario wmr_simulation wmr_settings wmr_robot wmr_experiment wmr_lesson)
