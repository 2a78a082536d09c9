cmake_minimum_required(VERSION 3.25)
project(wmr_nmpc_lab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
include(GNUInstallDirs)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # pch_defines and time_macros: ccache may then cache the precompiled header and the files
  # that include it (cmake/PrecompiledHeaders.cmake); the others are unaffected.
  set(CMAKE_CXX_COMPILER_LAUNCHER env CCACHE_SLOPPINESS=pch_defines,time_macros "${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)
include(cmake/Hardening.cmake)  # Debian's hardening flags (dpkg-buildflags)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(POLICY CMP0167)
  cmake_policy(SET CMP0167 NEW)  # Boost's own BoostConfig.cmake (both releases ship it)
endif()
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# Two Ipopt series are supported, each through its own documented route for core's KKT
# solver (core/nmpc/kkt_route.hpp): 3.11 (Debian 12) and 3.14.12 or later (Debian 13; the
# AlgorithmBuilder's custom-solver name is from 3.14.12).
if(IPOPT_VERSION VERSION_GREATER_EQUAL 3.11 AND IPOPT_VERSION VERSION_LESS 3.12)
  set(WMR_IPOPT_ROUTE 311)
elseif(IPOPT_VERSION VERSION_GREATER_EQUAL 3.14.12 AND IPOPT_VERSION VERSION_LESS 3.15)
  set(WMR_IPOPT_ROUTE 314)
else()
  message(FATAL_ERROR
    "Ipopt ${IPOPT_VERSION} is not supported: WMR-NMPC Lab builds with Ipopt 3.11 (Debian 12, "
    "coinor-libipopt-dev) or Ipopt 3.14.12 and later 3.14 releases (Debian 13).")
endif()
message(STATUS "Ipopt ${IPOPT_VERSION}: KKT solver route kkt_route_ipopt${WMR_IPOPT_ROUTE}.cpp")
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)
# JSON (core/util/json_io.hpp) and the command lines of the three programs (app/common):
# Debian's nlohmann-json3-dev (3.11 in Debian 12 and 13) and libcli11-dev (2.1.2 in Debian 12;
# only API present in 2.1.2 is used).
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)

option(WMR_BUILD_GUI "Build the Qt widgets library, the desktop app and the CLI's figures" ON)
set(WMR_SANITIZER "" CACHE STRING
  "address or thread: the sanitizer this build is instrumented with (scripts/build.sh sets it)")
option(WMR_BUILD_TESTS "Build the tests: the Qt Test suites, or without Qt the CLI and emulator checks" ON)

add_subdirectory(core)
# Qt is needed by the desktop app, the figures of `reproduce` and the Qt Test suites, and by
# nothing else: with WMR_BUILD_GUI=OFF, a machine without Qt (a robot's PC) builds core, the
# CLI and the emulator, and tests them through their command lines (tests/headless).
if(WMR_BUILD_GUI)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Test)
  find_package(QCustomPlotQt6 REQUIRED)
elseif(WMR_BUILD_TESTS)
  find_package(Qt6 6.4 QUIET COMPONENTS Core Gui Widgets PrintSupport Test)
  if(Qt6_FOUND)
    find_package(QCustomPlotQt6 QUIET)
  endif()
endif()
if(Qt6_FOUND AND QCustomPlotQt6_FOUND)
  set(WMR_HAVE_QT ON)
  include(cmake/PrecompiledHeaders.cmake)
  add_subdirectory(widgets)
else()
  set(WMR_HAVE_QT OFF)
endif()
# The man pages the programs generate at build time (app/CMakeLists.txt), read by test_cli.
set(WMR_MAN_DIR ${PROJECT_BINARY_DIR}/man)
add_subdirectory(app)

if(WMR_BUILD_TESTS)
  enable_testing()
  if(WMR_HAVE_QT)
    add_subdirectory(tests)
  else()
    message(STATUS "Qt 6 not found: testing core, the CLI and the emulator through their command lines")
    add_subdirectory(tests/headless)
  endif()
endif()

# Installing and packaging: cmake/Install.cmake (install rules, desktop integration, docs)
# and cmake/Packaging.cmake (the Debian package, scripts/package.sh).
include(cmake/Install.cmake)
include(cmake/Packaging.cmake)
