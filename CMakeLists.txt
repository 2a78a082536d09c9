cmake_minimum_required(VERSION 3.25)
project(wmr_nmpc_lab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_compile_options(-Wall -Wextra -Wpedantic)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(Boost 1.74 REQUIRED)
find_package(Threads REQUIRED)

option(WMR_BUILD_GUI "Build the Qt widgets library and the desktop app" ON)
option(WMR_BUILD_TESTS "Build the Qt Test suites" ON)

add_subdirectory(core)
if(WMR_BUILD_GUI OR WMR_BUILD_TESTS)
  find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Widgets PrintSupport Test)
  find_package(QCustomPlotQt6 REQUIRED)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(WMR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
