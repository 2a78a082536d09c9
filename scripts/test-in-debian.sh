#!/bin/sh
# Builds and tests a clean `git archive` of HEAD inside a minimal root of a Debian release,
# as a user of that release would: `./scripts/test.sh` installs that release's packages.
#
#   scripts/test-in-debian.sh SUITE [ctest args...]     SUITE: bookworm | trixie
#   scripts/test-in-debian.sh --headless SUITE [...]    a robot's PC: a root of its own with
#       the headless packages only (`./scripts/test.sh --headless`), checked to hold no Qt
#   scripts/test-in-debian.sh --package SUITE [...]     the tests as above, then the Debian
#       package of that release built in the same root from the same build
#       (`./scripts/package.sh`), copied out to build/packages/SUITE/, and installed, used
#       and purged in a pristine root of that release (scripts/test-package.sh)
#   scripts/test-in-debian.sh --sanitize [--package] SUITE [...]   every suite under ASan
#       and UBSan (`./scripts/test.sh --sanitize`) in place of the release suites; with
#       --package, the package then comes from a release build of the programs alone
#       (WMR_BUILD_TESTS=OFF): CI's Debian 13 stage
#   scripts/test-in-debian.sh --prepare [--headless] SUITE   only make the root and install
#       what the other modes will need, so that CI can do it while it compiles elsewhere
#
# The root is made once, as a copy of the release's pristine root (made with debootstrap
# from Debian's own mirror, scripts/debian-root.sh, and kept for scripts/test-package.sh),
# and cached outside the repository (WMR_ROOT_CACHE, default /var/cache/wmr-nmpc-lab/roots);
# later runs reuse it, along with its apt cache and a ccache folder, so a second run only
# rebuilds what changed.
# Needs root (debootstrap, mount, chroot).
set -eu
mode=""
sanitize=""
prepare=""
while [ $# -gt 0 ]; do
  case "$1" in
    --headless|--package) mode=$1; shift ;;
    --sanitize) sanitize=1; shift ;;
    --prepare) prepare=1; shift ;;
    *) break ;;
  esac
done
usage="usage: $0 [--headless | [--sanitize] [--package] | --prepare [--headless]] bookworm|trixie [ctest args...]"
[ $# -ge 1 ] || { echo "$usage" >&2; exit 64; }
[ -z "$sanitize" ] || [ "$mode" != "--headless" ] || { echo "$usage" >&2; exit 64; }
suite=$1; shift
case "$suite" in
  bookworm|trixie) ;;
  *) echo "$0: unsupported suite '$suite' (bookworm or trixie)" >&2; exit 64 ;;
esac
[ "$(id -u)" -eq 0 ] || { echo "$0: must run as root (debootstrap, mount, chroot)" >&2; exit 77; }

repo=$(cd "$(dirname "$0")/.." && pwd)
. "$repo/scripts/debian-root.sh"
cache=${WMR_ROOT_CACHE:-/var/cache/wmr-nmpc-lab/roots}
root=$cache/$suite  # --package builds where the tests ran
[ "$mode" = "--headless" ] && root=$cache/$suite-headless

# The package's Maintainer and URL: given, or this repository's git user (the root has no
# git), checked before any root is made (scripts/package-values.sh).
maintainer=${WMR_PACKAGE_MAINTAINER:-}
url=${WMR_PUBLIC_URL:-}
if [ "$mode" = "--package" ] && [ -z "$prepare" ]; then
  # shellcheck source=scripts/package-values.sh
  . "$repo/scripts/package-values.sh"
  cd "$repo"
  package_values || exit 64
fi
make_root "$suite" "$root"
# One run in a root at a time: CI prepares a root in the background while it builds, and
# the stage that needs the root waits here for that to finish.
exec 8>"$root.busy"
flock 8
trap umount_roots EXIT INT TERM HUP
mount_root "$root"

# A clean copy of HEAD: what is committed, nothing from this work tree or its build folder.
src=/wmr-src
[ -n "$prepare" ] && src=/wmr-prepare
rm -rf "${root:?}$src"
mkdir -p "$root$src"
git -C "$repo" archive --format=tar HEAD | tar -x -C "$root$src"

headless=""
[ "$mode" = "--headless" ] && headless=--headless
package=""
# The package, then what Debian would check of it: lintian (installed in the root from the
# release's packages), its modes also when a user with umask 0002 makes it.
[ "$mode" = "--package" ] &&
  package="./scripts/package.sh && ./scripts/lint-package.sh && ./scripts/lint-package.sh --as-user"
tests="./scripts/test.sh $headless"
if [ -n "$sanitize" ]; then
  tests="./scripts/test.sh --sanitize"
  # The package needs the release programs, not the release suites (the sanitized ones ran).
  [ -n "$package" ] && package="cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release \
    -DWMR_BUILD_TESTS=OFF >/dev/null && $package"
fi
if [ -n "$prepare" ]; then
  # What the other modes install as they go; lintian and appstream come with
  # scripts/lint-package.sh itself.
  tests="./scripts/install-deps.sh ${headless:---package}"
  package=""
  set --
fi
mkdir -p "$root/var/cache/wmr-ccache"
chroot "$root" /usr/bin/env -i \
  HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
  CCACHE_DIR=/var/cache/wmr-ccache \
  WMR_PACKAGE_MAINTAINER="$maintainer" WMR_PUBLIC_URL="$url" \
  WMR_PACKAGE_FOR_TESTS="${WMR_PACKAGE_FOR_TESTS:-}" \
  /bin/sh -c "cd $src && $tests \"\$@\" && ${package:-true}" wmr-test "$@"
if [ -n "$prepare" ]; then
  rm -rf "${root:?}$src"
  echo "prepare: the $suite root is ready ($root)"
  exit 0
fi

if [ "$mode" = "--headless" ]; then
  # The point of the headless root: nothing of Qt came in, not even by a dependency.
  # shellcheck disable=SC2016  # ${Package} is dpkg-query's field, not the shell's
  qt=$(chroot "$root" dpkg-query -W -f='${Package}\n' | grep -i -E '^(lib)?qt' | tr '\n' ' ' || true)
  [ -z "$qt" ] || { echo "$0: the headless root holds Qt packages: $qt" >&2; exit 1; }
  echo "headless: the $suite root holds no Qt package"
fi

if [ "$mode" = "--package" ]; then
  out=$repo/build/packages/$suite
  mkdir -p "$out"
  rm -f "$out"/wmr-nmpc-lab_*.deb
  cp "$root$src"/build/package/wmr-nmpc-lab_*.deb "$out/"
  umount_roots
  "$repo/scripts/test-package.sh" "$suite" "$out"/wmr-nmpc-lab_*.deb
fi
