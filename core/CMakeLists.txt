# core: the Qt-free library. Everything that computes or talks to a robot lives here.
file(GLOB_RECURSE WMR_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The KKT solver reaches Ipopt by the route of the version found (core/nmpc/kkt_route.hpp):
# exactly one of the route files is compiled.
list(FILTER WMR_CORE_SOURCES EXCLUDE REGEX "/nmpc/kkt_route_ipopt[0-9]+\\.cpp$")
list(APPEND WMR_CORE_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/nmpc/kkt_route_ipopt${WMR_IPOPT_ROUTE}.cpp)
add_library(wmr_core STATIC ${WMR_CORE_SOURCES})
target_include_directories(wmr_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(wmr_core
  PUBLIC Eigen3::Eigen Boost::headers Threads::Threads
  PRIVATE PkgConfig::IPOPT)
target_compile_definitions(wmr_core PUBLIC BOOST_ASIO_NO_DEPRECATED)
