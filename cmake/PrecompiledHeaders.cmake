# One precompiled header for every Qt target: the widgets, the app, the Qt Test suites.
# qcustomplot.h alone pulls in the QtCore, QtGui, QtWidgets and QtPrintSupport umbrellas
# (about 300,000 lines), which every view parsed again: with the header precompiled once,
# such a file compiles about three times as fast from an empty cache (docs/reliability.md).
# The .gch is made through ccache like any object, so a warm cache hands back the same file
# and the files that use it hit the cache too: that needs the sloppiness set below.
# Only system headers go in: a project header here would rebuild everything when it changed.
option(WMR_PRECOMPILED_HEADERS "Precompile the Qt, QCustomPlot and Eigen headers of the Qt targets" ON)

# Two headers: Qt Test defines QT_TESTCASE_BUILDDIR as the folder of the target that links
# it, and a precompiled header is only valid where every definition it was made with is the
# same. So the widgets and the app share wmr_pch_qt, and the suites, all in tests/, share
# wmr_pch_qt_test, made there (tests/CMakeLists.txt).
if(WMR_PRECOMPILED_HEADERS)
  add_library(wmr_pch_qt STATIC ${PROJECT_SOURCE_DIR}/cmake/pch_qt.cpp)
  target_link_libraries(wmr_pch_qt PRIVATE Qt6::Widgets Qt6::PrintSupport
    QCustomPlotQt6::QCustomPlotQt6 Eigen3::Eigen)
  set(WMR_PCH_HEADERS <qcustomplot.h> <Eigen/Core> <Eigen/Dense>
    <algorithm> <cmath> <functional> <map> <memory> <optional> <string> <vector>)
  target_precompile_headers(wmr_pch_qt PRIVATE ${WMR_PCH_HEADERS})
endif()

# `target` compiles with the precompiled header of its kind (when enabled): `pch` is
# wmr_pch_qt (widgets, app) or wmr_pch_qt_test (the suites). It must link what the owner does.
function(wmr_use_pch target pch)
  if(TARGET ${pch})
    target_precompile_headers(${target} REUSE_FROM ${pch})
  endif()
endfunction()
