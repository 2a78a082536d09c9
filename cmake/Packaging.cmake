# The Debian package wmr-nmpc-lab, made by CPack's DEB generator from the install rules
# (cmake/Install.cmake and whatever else installs, e.g. man pages): `./scripts/package.sh`,
# or `cpack -G DEB` in a configured build. Its Depends are computed by dpkg-shlibdeps from
# the installed programs (dpkg-dev and file are build dependencies of the package, installed
# by `scripts/install-deps.sh --package`), so a package built on Debian 12 depends on Debian
# 12's sonames and one built on Debian 13 on Debian 13's: build it on the release it is for.
set(WMR_PACKAGE_MAINTAINER "WMR-NMPC Lab developers <wmr-nmpc-lab@example.org>" CACHE STRING
    "The Maintainer field of the .deb (scripts/package.sh sets it from git's user)")

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME wmr-nmpc-lab)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "WMR-NMPC Lab")
set(CPACK_PACKAGE_CONTACT "${WMR_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "stabilizing nonlinear MPC lab for wheeled mobile robots")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # wmr-nmpc-lab_<version>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${WMR_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${WMR_PUBLIC_URL}")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The extended description, below the summary (CPack puts that first and formats the lines
# as Debian wants them: a space before each, " ." for an empty one). No double quotes: they
# would not survive into CPackConfig.cmake.
set(CPACK_DEBIAN_PACKAGE_DESCRIPTION "WMR-NMPC Lab implements stabilizing nonlinear model predictive control of a
unicycle robot: the terminal-equality design and the terminal-region design
with terminal cost, their stability conditions, and the parking and tracking
experiments of the paper Comparison of Stabilizing NMPC Designs for Wheeled
Mobile Robots: an Experimental Study.

The package holds the desktop app (wmr-nmpc), the headless command-line tool
(wmr-nmpc-cli, which also reproduces the paper's Table I and figures), and a
Pioneer robot emulator (pioneer-emu). The app and the tool run on an embedded
simulator or on a Pioneer 3-AT, MobileSim or AMRISim.")
if(TARGET wmr-nmpc)
  # Found by no shlibdeps: Qt loads its platform plugins at run time (in libqt6gui6 on
  # Debian 12 and 13, already a dependency). The desktop's caches for icons, MIME types and
  # entries are refreshed by those packages' dpkg triggers when they are installed.
  set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "shared-mime-info, desktop-file-utils, hicolor-icon-theme")
endif()

include(CPack)
