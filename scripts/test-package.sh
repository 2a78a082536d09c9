#!/bin/sh
# Installs the Debian package in a pristine root of its release and uses it as a user would:
#   scripts/test-package.sh SUITE DEB        SUITE: bookworm | trixie
# The pristine root (debootstrap --variant=minbase, nothing else) is made once and cached
# (WMR_ROOT_CACHE/SUITE-pristine, default /var/cache/wmr-nmpc-lab/roots); each run works in
# a fresh copy of it (SUITE-install, removed afterwards), so every install starts clean. The
# packages apt downloads are kept between runs (WMR_ROOT_CACHE/SUITE-archives). Inside the
# copy, scripts/package-checks.sh runs: `apt install ./DEB`, the programs, `reproduce` from
# `/`, the desktop entry and the metadata validated, the app started from its desktop entry
# under Xvfb, and `apt purge`, after which nothing of the package may be left in /usr.
# It runs in a PID namespace of its own, so that any process it starts ends with it.
# Needs root (debootstrap, mount, chroot, unshare). Build DEB on SUITE (scripts/package.sh,
# or scripts/test-in-debian.sh --package SUITE): its Depends are that release's sonames.
set -eu
[ $# -eq 2 ] || { echo "usage: $0 bookworm|trixie DEB" >&2; exit 64; }
suite=$1
deb=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
case "$suite" in
  bookworm|trixie) ;;
  *) echo "$0: unsupported suite '$suite' (bookworm or trixie)" >&2; exit 64 ;;
esac
[ -f "$deb" ] || { echo "$0: no package $deb" >&2; exit 66; }
[ "$(id -u)" -eq 0 ] || { echo "$0: must run as root (debootstrap, mount, chroot)" >&2; exit 77; }

repo=$(cd "$(dirname "$0")/.." && pwd)
. "$repo/scripts/debian-root.sh"
cache=${WMR_ROOT_CACHE:-/var/cache/wmr-nmpc-lab/roots}
pristine=$cache/$suite-pristine
work=$cache/$suite-install
archives=$cache/$suite-archives

make_pristine "$suite" "$pristine"
cleanup() {
  umount_roots
  rm -rf "${work:?}"
}
trap cleanup EXIT INT TERM HUP
rm -rf "${work:?}"
cp -a "$pristine" "$work"
mkdir -p "$archives/partial"
for fs in sys dev; do
  mount --rbind "/$fs" "$work/$fs"
  mount --make-rslave "$work/$fs"
  mounted="$work/$fs $mounted"
done
mount --bind "$archives" "$work/var/cache/apt/archives"
mounted="$work/var/cache/apt/archives $mounted"
cp /etc/resolv.conf "$work/etc/resolv.conf" 2>/dev/null || true
cp "$deb" "$work/tmp/"
cp "$repo/scripts/package-checks.sh" "$repo/scripts/validate-metainfo.sh" "$work/tmp/"

# /proc of the new PID namespace, mounted in the copy by unshare.
start=$(date +%s)
unshare --fork --pid --mount-proc="$work/proc" \
  chroot "$work" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
  /bin/sh /tmp/package-checks.sh "/tmp/$(basename "$deb")"
echo "test-package: $suite: $(basename "$deb") installed, used and purged in a pristine root in $(( $(date +%s) - start )) s"
