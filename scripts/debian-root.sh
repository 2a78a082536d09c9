# shellcheck shell=sh
# Sourced by scripts/test-in-debian.sh and scripts/test-package.sh: minimal Debian roots
# made with debootstrap and cached, and the mounts a chroot into one needs. Needs root.
#   make_pristine SUITE DIR  debootstrap --variant=minbase into DIR once, with the release's
#                            updates and security suites, as a default install has them;
#                            nothing is ever installed into it (scripts/test-package.sh
#                            works in copies)
#   make_root SUITE DIR      a root to build in: a copy of the pristine root beside DIR
#                            (SUITE-pristine, made first if need be), so that an empty cache
#                            costs one debootstrap per release, not one per root
#   mount_root DIR           proc, sys and dev in DIR, undone by umount_roots (on exit)
# DIR/.wmr-root-ready marks a finished root; an interrupted one starts over.
# WMR_DEBIAN_MIRROR: the mirror (default http://deb.debian.org/debian).
mirror=${WMR_DEBIAN_MIRROR:-http://deb.debian.org/debian}

make_pristine() {
  if ! command -v debootstrap >/dev/null 2>&1; then
    apt-get update
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends debootstrap
  fi
  mkdir -p "$(dirname "$2")"
  # One maker at a time: CI makes roots in the background (scripts/test-in-debian.sh
  # --prepare) while a stage may already ask for the same one.
  (
  flock 9
  if [ ! -f "$2/.wmr-root-ready" ]; then
    rm -rf "$2"
    debootstrap --variant=minbase "$1" "$2" "$mirror"
    cat >"$2/etc/apt/sources.list" <<EOS
deb $mirror $1 main
deb $mirror $1-updates main
deb http://deb.debian.org/debian-security $1-security main
EOS
    touch "$2/.wmr-root-ready"
  fi
  ) 9>"$2.lock"
}

make_root() {
  mkdir -p "$(dirname "$2")"
  (
  flock 9
  if [ ! -f "$2/.wmr-root-ready" ]; then
    _pristine=$(dirname "$2")/$1-pristine
    make_pristine "$1" "$_pristine"
    rm -rf "$2" "$2.partial"
    cp -a "$_pristine" "$2.partial"
    mv "$2.partial" "$2"
  fi
  ) 9>"$2.lock"
}

mounted=""
umount_roots() {
  for m in $mounted; do umount -R -l "$m" 2>/dev/null || true; done
  mounted=""
}

# Recursive binds, so that /dev/pts (the tests open pseudo-terminals) and /dev/shm come
# along; slaves, so that unmounting here never propagates back to the host.
mount_root() {
  mount -t proc proc "$1/proc"
  mounted="$1/proc $mounted"
  for fs in sys dev; do
    mount --rbind "/$fs" "$1/$fs"
    mount --make-rslave "$1/$fs"
    mounted="$1/$fs $mounted"
  done
  cp /etc/resolv.conf "$1/etc/resolv.conf" 2>/dev/null || true
}
