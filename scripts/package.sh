#!/bin/sh
# Builds the Debian package of the release this machine runs (Debian 12 or 13):
# build/package/wmr-nmpc-lab_<version>_<arch>.deb, with its Depends computed by
# dpkg-shlibdeps from that release's libraries (cmake/Packaging.cmake).
#   scripts/package.sh
# Installs what is missing (scripts/install-deps.sh --package: the build packages plus
# dpkg-dev and file), builds build/ as scripts/build.sh does (an existing build/ is reused,
# so after scripts/test.sh only CPack runs), then runs CPack. The Maintainer field is
# WMR_PACKAGE_MAINTAINER, else git's user.name <user.email>, else the CMake default.
# Install the result with `sudo apt install ./build/package/wmr-nmpc-lab_*.deb`;
# scripts/test-package.sh tests that install in a pristine Debian root.
set -eu
cd "$(dirname "$0")/.."
./scripts/install-deps.sh --package
./scripts/build.sh
maintainer=${WMR_PACKAGE_MAINTAINER:-}
if [ -z "$maintainer" ] && name=$(git config user.name 2>/dev/null) &&
   email=$(git config user.email 2>/dev/null); then
  maintainer="$name <$email>"
fi
# Configured only when it changes: a configure run costs more than CPack itself.
if [ -n "$maintainer" ] &&
   ! grep -qxF "WMR_PACKAGE_MAINTAINER:STRING=$maintainer" build/CMakeCache.txt; then
  cmake build -DWMR_PACKAGE_MAINTAINER="$maintainer" >/dev/null
  cmake --build build
fi
rm -f build/package/wmr-nmpc-lab_*.deb
(cd build && cpack -G DEB)
deb=$(ls build/package/wmr-nmpc-lab_*.deb)
echo "package: $deb"
dpkg-deb --field "$deb" Package Version Architecture Depends
