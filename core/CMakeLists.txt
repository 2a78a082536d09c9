# core: the Qt-free library. Everything that computes or talks to a robot lives here.
file(GLOB_RECURSE WMR_CORE_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(wmr_core STATIC ${WMR_CORE_SOURCES})
target_include_directories(wmr_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(wmr_core
  PUBLIC Eigen3::Eigen Boost::headers Threads::Threads
  PRIVATE PkgConfig::IPOPT)
target_compile_definitions(wmr_core PUBLIC BOOST_ASIO_NO_DEPRECATED)
