# The Debian package wmr-nmpc-lab, made by CPack's DEB generator from the install rules
# (cmake/Install.cmake and whatever else installs, e.g. man pages): `./scripts/package.sh`,
# or `cpack -G DEB` in a configured build. Its Depends are computed by dpkg-shlibdeps from
# the installed programs (dpkg-dev and file are build dependencies of the package, installed
# by `scripts/install-deps.sh --package`), so a package built on Debian 12 depends on Debian
# 12's sonames and one built on Debian 13 on Debian 13's: build it on the release it is for.
# The Maintainer: who answers for the package, "Name <mail>". No default (the project has no
# address of its own yet): scripts/package.sh takes WMR_PACKAGE_MAINTAINER or git's user and
# refuses a placeholder, and so does this file (docs/packaging.md).
set(WMR_PACKAGE_MAINTAINER "" CACHE STRING "The Maintainer field of the .deb: Name <mail>")
if(WMR_PACKAGE_MAINTAINER STREQUAL "WMR-NMPC Lab developers <wmr-nmpc-lab@example.org>")
  # the old default, left in the cache of a build folder configured before (Install.cmake)
  set_property(CACHE WMR_PACKAGE_MAINTAINER PROPERTY VALUE "")
  set(WMR_PACKAGE_MAINTAINER "")
endif()
if(NOT WMR_PACKAGE_MAINTAINER STREQUAL "")
  if(NOT WMR_PACKAGE_MAINTAINER MATCHES "^[^<>]+ <[^<>@ ]+@[^<>@ ]+>$")
    message(FATAL_ERROR "WMR_PACKAGE_MAINTAINER='${WMR_PACKAGE_MAINTAINER}' is not 'Name <mail>'")
  endif()
  wmr_refuse_placeholder(WMR_PACKAGE_MAINTAINER "${WMR_PACKAGE_MAINTAINER}")
endif()

# One package per Debian release, each with its own version, as Debian's backports have it:
# 0.1.0~deb12u1 on Debian 12 and 0.1.0~deb13u1 on Debian 13 (each sorts before a plain 0.1.0,
# and 13's after 12's), so that the two files and versions differ; their Depends name each
# release's sonames. Read from /etc/os-release of the machine that builds.
set(wmr_os_id "")
set(wmr_os_version "")
set(wmr_os_codename "")
if(EXISTS /etc/os-release)
  file(STRINGS /etc/os-release wmr_os_release)
  foreach(line IN LISTS wmr_os_release)
    if(line MATCHES "^ID=\"?([^\"]*)\"?$")
      set(wmr_os_id ${CMAKE_MATCH_1})
    elseif(line MATCHES "^VERSION_ID=\"?([0-9]+)")
      set(wmr_os_version ${CMAKE_MATCH_1})
    elseif(line MATCHES "^VERSION_CODENAME=\"?([a-z]+)")
      set(wmr_os_codename ${CMAKE_MATCH_1})
    endif()
  endforeach()
endif()
set(wmr_suffix "")
if(wmr_os_id STREQUAL "debian" AND wmr_os_version)
  set(wmr_suffix "~deb${wmr_os_version}u1")
endif()
set(WMR_PACKAGE_VERSION_SUFFIX "${wmr_suffix}" CACHE STRING
    "Appended to the version in the .deb: ~debNNu1 for Debian NN (from /etc/os-release)")
set(WMR_PACKAGE_DISTRIBUTION "${wmr_os_codename}" CACHE STRING
    "The distribution of the package's changelog entry (bookworm, trixie)")
if(WMR_PACKAGE_DISTRIBUTION STREQUAL "")
  set(WMR_PACKAGE_DISTRIBUTION unstable)
endif()
set(WMR_PACKAGE_VERSION "${PROJECT_VERSION}${WMR_PACKAGE_VERSION_SUFFIX}")

# The files Debian wants in usr/share/doc/wmr-nmpc-lab: the machine-readable copyright
# (resources/debian/copyright, DEP-5) and the changelog, compressed (resources/debian/
# changelog.in: one entry per release, the newest on top carrying this package's version).
# The package's version has no Debian revision (no "-"): a native package, so changelog.gz.
if(WMR_PUBLIC_URL STREQUAL "")
  set(WMR_SOURCE_TEXT "the WMR-NMPC Lab repository (not published yet)")
else()
  set(WMR_SOURCE_TEXT "${WMR_PUBLIC_URL}")
endif()
configure_file(${PROJECT_SOURCE_DIR}/resources/debian/copyright
               ${PROJECT_BINARY_DIR}/install/copyright @ONLY)
# The entry's date: the release's (WMR_RELEASE_DATE, cmake/Install.cmake) in RFC 5322 form.
execute_process(COMMAND date -u -R -d "${WMR_RELEASE_DATE} 12:00:00"
                OUTPUT_VARIABLE WMR_CHANGELOG_DATE OUTPUT_STRIP_TRAILING_WHITESPACE)
configure_file(${PROJECT_SOURCE_DIR}/resources/debian/changelog.in
               ${PROJECT_BINARY_DIR}/install/changelog @ONLY)
find_program(WMR_GZIP gzip REQUIRED)
execute_process(COMMAND ${WMR_GZIP} -9 -n -k -f ${PROJECT_BINARY_DIR}/install/changelog)
install(FILES ${PROJECT_BINARY_DIR}/install/copyright ${PROJECT_BINARY_DIR}/install/changelog.gz
        DESTINATION ${CMAKE_INSTALL_DOCDIR})
# Without a public address the metadata has no homepage, which AppStream 1.0 (Debian 13 on)
# warns about: the one lintian override, explained in the file (docs/packaging.md). Debian
# 12's AppStream 0.16 does not warn, and its lintian refuses the tag as unknown (alien-tag).
if(WMR_PUBLIC_URL STREQUAL "" AND wmr_os_id STREQUAL "debian" AND wmr_os_version GREATER_EQUAL 13)
  install(FILES ${PROJECT_SOURCE_DIR}/resources/debian/lintian-overrides
          DESTINATION ${CMAKE_INSTALL_DATADIR}/lintian/overrides RENAME wmr-nmpc-lab)
endif()

# The package's modes must not depend on the builder's umask (a user's 0002 made every folder
# 0775): the folders CPack and install() create are 0755, the files keep install()'s 0644 and
# 0755 (tests: scripts/lint-package.sh --as-user).
set(wmr_dir_modes OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
set(CMAKE_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS ${wmr_dir_modes})
set(CPACK_INSTALL_DEFAULT_DIRECTORY_PERMISSIONS ${wmr_dir_modes})

set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME wmr-nmpc-lab)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_DEBIAN_PACKAGE_VERSION ${WMR_PACKAGE_VERSION})
set(CPACK_PACKAGE_VENDOR "WMR-NMPC Lab")
set(CPACK_PACKAGE_CONTACT "${WMR_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "stabilizing nonlinear MPC lab for wheeled mobile robots")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_PACKAGE_DIRECTORY ${PROJECT_BINARY_DIR}/package)

set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # wmr-nmpc-lab_<version>~debNNu1_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${WMR_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
if(NOT WMR_PUBLIC_URL STREQUAL "")
  set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "${WMR_PUBLIC_URL}")
endif()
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
