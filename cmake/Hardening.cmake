# Compiler hardening as Debian builds its packages: the flags `dpkg-buildflags` gives with
# DEB_BUILD_MAINT_OPTIONS=hardening=+all (on Debian 12 and 13: -D_FORTIFY_SOURCE=2,
# -fstack-protector-strong, -Wformat -Werror=format-security, -Wl,-z,relro, -Wl,-z,now; PIE is
# the compiler's default), so that the tests run the very binaries the package ships and
# lintian's hardening checks pass (scripts/lint-package.sh). Only the hardening flags are
# taken: -O2 and -g would undo the build type's. Off in a sanitizer or TSan build (their
# flags in CMAKE_CXX_FLAGS: fortified libc calls hide accesses from the sanitizers) and
# where dpkg-buildflags is missing (not Debian); -DWMR_HARDENING=OFF turns it off.
option(WMR_HARDENING "Debian's hardening build flags (dpkg-buildflags), for the package" ON)
find_program(WMR_DPKG_BUILDFLAGS dpkg-buildflags)
set(WMR_HARDENING_FLAGS "")
if(WMR_HARDENING AND WMR_DPKG_BUILDFLAGS AND NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  foreach(kind CPPFLAGS CXXFLAGS LDFLAGS)
    execute_process(
      COMMAND ${CMAKE_COMMAND} -E env DEB_BUILD_MAINT_OPTIONS=hardening=+all
              ${WMR_DPKG_BUILDFLAGS} --get ${kind}
      OUTPUT_VARIABLE flags OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE failed)
    if(failed)
      continue()
    endif()
    separate_arguments(flags UNIX_COMMAND "${flags}")
    foreach(flag IN LISTS flags)
      if(flag MATCHES "^-D_FORTIFY_SOURCE=|^-fstack-protector|^-fstack-clash-protection$|^-fcf-protection|^-Wformat|^-Werror=format-security$")
        add_compile_options(${flag})
        list(APPEND WMR_HARDENING_FLAGS ${flag})
      elseif(kind STREQUAL "LDFLAGS" AND flag MATCHES "^-Wl,-z,(relro|now)$")
        add_link_options(${flag})
        list(APPEND WMR_HARDENING_FLAGS ${flag})
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES WMR_HARDENING_FLAGS)
  message(STATUS "Hardening (dpkg-buildflags): ${WMR_HARDENING_FLAGS}")
endif()
