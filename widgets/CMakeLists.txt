# widgets: Qt widgets and QCustomPlot views. No solver logic: they show core data.
set(CMAKE_AUTOMOC ON)
file(GLOB_RECURSE WMR_WIDGETS_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.hpp)
add_library(wmr_widgets STATIC ${WMR_WIDGETS_SOURCES})
target_include_directories(wmr_widgets PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(wmr_widgets
  PUBLIC wmr_core Qt6::Widgets Qt6::PrintSupport QCustomPlotQt6::QCustomPlotQt6)
wmr_use_pch(wmr_widgets wmr_pch_qt)
