#!/bin/sh
# Builds and tests a clean `git archive` of HEAD inside a minimal root of a Debian release,
# as a user of that release would: `./scripts/test.sh` installs that release's packages.
#
#   scripts/test-in-debian.sh SUITE [ctest args...]     SUITE: bookworm | trixie
#   scripts/test-in-debian.sh --headless SUITE [...]    a robot's PC: a root of its own with
#       the headless packages only (`./scripts/test.sh --headless`), checked to hold no Qt
#
# The root is made once with debootstrap from Debian's own mirror and cached outside the
# repository (WMR_ROOT_CACHE, default /var/cache/wmr-nmpc-lab/roots); later runs reuse it,
# along with its apt cache and a ccache folder, so a second run only rebuilds what changed.
# Needs root (debootstrap, mount, chroot).
set -eu
headless=""
if [ "${1:-}" = "--headless" ]; then
  headless=--headless
  shift
fi
[ $# -ge 1 ] || { echo "usage: $0 [--headless] bookworm|trixie [ctest args...]" >&2; exit 64; }
suite=$1; shift
case "$suite" in
  bookworm|trixie) ;;
  *) echo "$0: unsupported suite '$suite' (bookworm or trixie)" >&2; exit 64 ;;
esac
[ "$(id -u)" -eq 0 ] || { echo "$0: must run as root (debootstrap, mount, chroot)" >&2; exit 77; }

repo=$(cd "$(dirname "$0")/.." && pwd)
cache=${WMR_ROOT_CACHE:-/var/cache/wmr-nmpc-lab/roots}
root=$cache/$suite${headless:+-headless}
mirror=${WMR_DEBIAN_MIRROR:-http://deb.debian.org/debian}

if ! command -v debootstrap >/dev/null 2>&1; then
  apt-get update
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends debootstrap
fi

# A root counts as made only once debootstrap finished: an interrupted run starts over.
if [ ! -f "$root/.wmr-root-ready" ]; then
  rm -rf "$root"
  mkdir -p "$cache"
  debootstrap --variant=minbase "$suite" "$root" "$mirror"
  # The updates and security suites, as a default install of that release has them.
  cat >"$root/etc/apt/sources.list" <<EOF
deb $mirror $suite main
deb $mirror $suite-updates main
deb http://deb.debian.org/debian-security $suite-security main
EOF
  touch "$root/.wmr-root-ready"
fi

mounted=""
cleanup() {
  for m in $mounted; do umount -R -l "$m" 2>/dev/null || true; done
}
trap cleanup EXIT INT TERM HUP
# Recursive binds, so that /dev/pts (the tests open pseudo-terminals) and /dev/shm come
# along; slaves, so that unmounting here never propagates back to the host.
mount -t proc proc "$root/proc"
mounted="$root/proc"
for fs in sys dev; do
  mount --rbind "/$fs" "$root/$fs"
  mount --make-rslave "$root/$fs"
  mounted="$root/$fs $mounted"
done
cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true

# A clean copy of HEAD: what is committed, nothing from this work tree or its build folder.
src=/wmr-src
rm -rf "${root:?}$src"
mkdir -p "$root$src"
git -C "$repo" archive --format=tar HEAD | tar -x -C "$root$src"

mkdir -p "$root/var/cache/wmr-ccache"
chroot "$root" /usr/bin/env -i \
  HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
  CCACHE_DIR=/var/cache/wmr-ccache \
  /bin/sh -c "cd $src && ./scripts/test.sh $headless \"\$@\"" wmr-test "$@"

if [ -n "$headless" ]; then
  # The point of the headless root: nothing of Qt came in, not even by a dependency.
  qt=$(chroot "$root" dpkg-query -W -f='${Package}\n' | grep -i -E '^(lib)?qt' || true)
  [ -z "$qt" ] || { echo "$0: the headless root holds Qt packages:" $qt >&2; exit 1; }
  echo "headless: the $suite root holds no Qt package"
fi
