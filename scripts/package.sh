#!/bin/sh
# Builds the Debian package of the release this machine runs (Debian 12 or 13):
# build/package/wmr-nmpc-lab_<version>~debNNu1_<arch>.deb (0.1.0~deb12u1 on Debian 12,
# 0.1.0~deb13u1 on Debian 13), with its Depends computed by dpkg-shlibdeps from that
# release's libraries (cmake/Packaging.cmake).
#   scripts/package.sh
# Installs what is missing (scripts/install-deps.sh --package: the build packages plus
# dpkg-dev and file), builds build/ as scripts/build.sh does (an existing build/ is reused,
# so after scripts/test.sh only CPack runs), then runs CPack.
# The project's values (docs/packaging.md), none of which may be a placeholder such as
# example.org (exit 64 before anything is built):
#   WMR_PACKAGE_MAINTAINER  "Name <mail>", the Maintainer; else git's user.name <user.email>
#   WMR_PUBLIC_URL          where the repository is published (the Homepage, the AppStream
#                           homepage and screenshots); empty: the package has none of them
# Install the result with `sudo apt install ./build/package/wmr-nmpc-lab_*.deb`;
# scripts/test-package.sh tests that install in a pristine Debian root and
# scripts/lint-package.sh runs lintian on it.
set -eu
cd "$(dirname "$0")/.."
# shellcheck source=scripts/package-values.sh
. ./scripts/package-values.sh
package_values || exit 64
./scripts/install-deps.sh --package
./scripts/build.sh
# Configured only when a value changes: a configure run costs more than CPack itself. The
# prefix is the package's, /usr, so that the help and the man pages name the paths the
# package installs (/usr/share/doc/wmr-nmpc-lab, /usr/share/wmr-nmpc/scenarios); changing it
# rebuilds the command-line library and relinks the programs only.
if ! grep -qxF "WMR_PACKAGE_MAINTAINER:STRING=$maintainer" build/CMakeCache.txt ||
   ! grep -qxF "WMR_PUBLIC_URL:STRING=$url" build/CMakeCache.txt ||
   ! grep -qxF "CMAKE_INSTALL_PREFIX:PATH=/usr" build/CMakeCache.txt; then
  cmake build -DCMAKE_INSTALL_PREFIX=/usr -DWMR_PACKAGE_MAINTAINER="$maintainer" \
    -DWMR_PUBLIC_URL="$url" >/dev/null
  cmake --build build
fi
rm -f build/package/wmr-nmpc-lab_*.deb
(cd build && cpack -G DEB)
set -- build/package/wmr-nmpc-lab_*.deb
if [ $# -ne 1 ] || [ ! -f "$1" ]; then
  echo "$0: expected one package in build/package, found: $*" >&2
  exit 70
fi
echo "package: $1"
dpkg-deb --field "$1" Package Version Architecture Maintainer Homepage Depends
