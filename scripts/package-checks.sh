#!/bin/sh
# Run by scripts/test-package.sh inside a fresh copy of a pristine Debian root, as root:
# installs the package DEB as a user would, uses what it installed, purges it, and fails at
# the first thing that is not as documented.
#   package-checks.sh DEB
set -eu
deb=$1
export DEBIAN_FRONTEND=noninteractive
t0=$(date +%s)
say() { echo "package-checks: [$(( $(date +%s) - t0 )) s] $*"; }
fail() { echo "package-checks: FAILED: $*" >&2; exit 1; }

apt-get update -qq
find /usr -xdev | sort >/tmp/usr-before

# 1. The install, with the Depends alone (shlibdeps): nothing else is there to help.
apt-get install -y --no-install-recommends "$deb"
pkg=$(dpkg-deb --field "$deb" Package)
version=$(dpkg-deb --field "$deb" Version)
dpkg-query -L "$pkg" | sort >/tmp/pkg-files
say "installed $pkg $version: $(wc -l </tmp/pkg-files) paths"

# 2. The programs, from a directory that is no source tree.
cd /
for exe in wmr-nmpc wmr-nmpc-cli pioneer-emu; do
  [ -x "/usr/bin/$exe" ] || fail "/usr/bin/$exe is missing"
done
wmr-nmpc-cli --help >/tmp/help.txt || fail "wmr-nmpc-cli --help"
grep -q "reproduce" /tmp/help.txt || fail "wmr-nmpc-cli --help lists no reproduce"
pioneer-emu --help >/dev/null || fail "pioneer-emu --help"
QT_QPA_PLATFORM=offscreen wmr-nmpc --help >/dev/null || fail "wmr-nmpc --help"
for exe in wmr-nmpc-cli pioneer-emu; do
  out=$($exe --version 2>&1) || fail "$exe --version: $out"
  echo "$out" | grep -qF "${version%%[~-]*}" || fail "$exe --version says '$out', not $version"
  say "$exe --version: $out"
done
out=$(QT_QPA_PLATFORM=offscreen wmr-nmpc --version 2>&1) || fail "wmr-nmpc --version: $out"
echo "$out" | grep -qF "${version%%[~-]*}" || fail "wmr-nmpc --version says '$out', not $version"
# The example scenarios: the catalogue's, each the same as its catalogue name, and ours.
scenarios=/usr/share/wmr-nmpc/scenarios
count=$(find "$scenarios" -maxdepth 1 -name '*.wmr.json' | wc -l)
[ "$count" -ge 11 ] || fail "fewer than 11 example scenarios in $scenarios"
for f in "$scenarios"/*.wmr.json; do
  wmr-nmpc-cli conditions --scenario "$f" >/tmp/conditions.txt || fail "the installed example $f"
  name=$(basename "$f" .wmr.json)
  if wmr-nmpc-cli conditions --scenario "$name" >/tmp/conditions-catalogue.txt 2>/dev/null; then
    cmp -s /tmp/conditions.txt /tmp/conditions-catalogue.txt || fail "$f is not the catalogue's $name"
  fi
done
say "$count example scenarios load; those named after the catalogue match it"

# 3. reproduce from /, with no --out: as root into /wmr-nmpc-reproduction, as a user (who
#    cannot write into /) into $HOME/wmr-nmpc-reproduction; with the figures (Qt off screen).
useradd --create-home --shell /bin/sh wmr-user
ids="$(id -u wmr-user):$(id -g wmr-user)"  # chroot --userspec: coreutils, in every root (setpriv is not)
chroot --userspec="$ids" / \
  env HOME=/home/wmr-user sh -c 'cd / && wmr-nmpc-cli reproduce --quiet' >/tmp/reproduce.txt 2>&1 ||
  fail "reproduce from / as a user: $(tail -5 /tmp/reproduce.txt)"
for f in table1.md table1.csv tracking.md fig2-forward.png fig5-tracking-errors.png; do
  [ -s "/home/wmr-user/wmr-nmpc-reproduction/$f" ] || fail "reproduce wrote no $f"
done
[ ! -e /wmr-nmpc-reproduction ] || fail "reproduce as a user wrote into /"
say "reproduce from / as a user: $(grep -c . /home/wmr-user/wmr-nmpc-reproduction/table1.csv) lines of Table I, $(find /home/wmr-user/wmr-nmpc-reproduction -maxdepth 1 -name '*.png' | wc -l) figures in ~/wmr-nmpc-reproduction"

# 4. The desktop integration, with the tools a desktop has.
apt-get install -y --no-install-recommends desktop-file-utils appstream shared-mime-info \
  hicolor-icon-theme xvfb xauth x11-utils dex procps >/dev/null
app=/usr/share/applications/org.wmrnmpclab.WmrNmpcLab.desktop
meta=/usr/share/metainfo/org.wmrnmpclab.WmrNmpcLab.metainfo.xml
desktop-file-validate "$app" || fail "desktop-file-validate $app"
sh /tmp/validate-metainfo.sh "$meta" || fail "validate-metainfo.sh $meta"
for size in 16 22 24 32 48 64 128 256; do
  [ -s "/usr/share/icons/hicolor/${size}x${size}/apps/wmr-nmpc.png" ] || fail "no ${size}x${size} icon"
done
[ -s /usr/share/icons/hicolor/scalable/apps/wmr-nmpc.svg ] || fail "no scalable icon"
grep -q 'application/x-wmr-nmpc-scenario+json:\*\.wmr\.json' /usr/share/mime/globs2 ||
  fail "the MIME database has no *.wmr.json"
grep -q 'application/x-wmr-nmpc-scenario+json=org.wmrnmpclab.WmrNmpcLab.desktop' \
  /usr/share/applications/mimeinfo.cache || fail "the desktop database does not open *.wmr.json with the app"
[ -s /usr/share/doc/wmr-nmpc-lab/user-guide.md ] || fail "no user guide in /usr/share/doc/wmr-nmpc-lab"
say "desktop entry, AppStream metadata, icons, MIME type and docs in place and valid"

# 5. The app started from its desktop entry, on a virtual display: its window must come up.
#    A scenario file given on its command line (Exec=wmr-nmpc %f) opens the same way, with
#    no warning box (a window named "wmr-nmpc" of class wmr-nmpc); a bad one is refused on
#    stderr with exit 65 before any window opens.
# windows CMD...: runs CMD under Xvfb until the main window is up, then 2 s more, and leaves
# the display's window tree in /tmp/windows.txt; fails when no main window came in 180 s
# (a loaded machine starts the app, Qt and Debian 13's Open MPI in a fresh root slowly: 60 s
# ran out once, and the app then only reported the display going away).
# In a network namespace of its own: X's abstract sockets are per network namespace, so
# this Xvfb cannot collide with a display of the host's.
windows() {
  # shellcheck disable=SC2016  # the inner shell expands its own "$@" and $i
  unshare --net xvfb-run -a -s "-screen 0 1280x800x24" sh -c '
    "$@" 2>/tmp/app.err &
    for i in $(seq 180); do
      sleep 1
      if xwininfo -root -tree | grep -q "WMR-NMPC Lab\": (\"wmr-nmpc\""; then
        sleep 2
        xwininfo -root -tree >/tmp/windows.txt
        pgrep -x wmr-nmpc >/dev/null
        exit
      fi
    done
    exit 1' windows "$@"
  status=$?
  pkill -x wmr-nmpc || true  # this PID namespace's app, the only one it can see
  return $status
}
warning_box() { grep -q '"wmr-nmpc": ("wmr-nmpc"' /tmp/windows.txt; }
windows dex "$app" || fail "the app did not come up from its desktop entry: $(cat /tmp/app.err)"
say "the app started from its desktop entry (dex) and showed its window"
example=/usr/share/wmr-nmpc/scenarios/parallel-0-lateral.wmr.json
windows wmr-nmpc "$example" || fail "the app did not start with $example"
! warning_box || fail "the app could not open $example"
echo '{"name": 1}' >/tmp/bad.wmr.json
status=0
QT_QPA_PLATFORM=offscreen wmr-nmpc /tmp/bad.wmr.json 2>/tmp/app.err || status=$?
if [ "$status" -ne 65 ] || ! grep -q "scenario error" /tmp/app.err; then
  fail "a bad scenario file: exit $status, $(cat /tmp/app.err)"
fi
say "the app opened a scenario file given on its command line, and refused a bad one"
# No display at all: said plainly with the headless ways, exit 69, and nothing after it (on
# Debian 13, Qt's abort used to be followed by Open MPI's crash dump).
status=0
env -i PATH=/usr/bin:/bin HOME=/root wmr-nmpc 2>/tmp/app.err || status=$?
if [ "$status" -ne 69 ] || ! grep -q "needs a display" /tmp/app.err ||
   grep -q -i -e "mpi" -e "abort" -e "signal" /tmp/app.err; then
  fail "the app without a display: exit $status, $(cat /tmp/app.err)"
fi
say "the app without a display says so and exits 69"

# 6. The purge: the package's files are gone, and so is every folder it brought that no other
#    package holds.
apt-get purge -y "$pkg" >/dev/null
status=$(dpkg-query -W -f='${db:Status-Abbrev}' "$pkg" 2>/dev/null || true)
case "$status" in
  ""|un*|pn*) ;;
  *) fail "dpkg still has $pkg: $status" ;;
esac
left=""
while read -r path; do
  case "$path" in /usr/*) ;; *) continue ;; esac
  [ -e "$path" ] || continue
  grep -qxF "$path" /tmp/usr-before && continue  # there before the install (/usr/bin, ...)
  dpkg-query -S "$path" >/dev/null 2>&1 && continue  # another package's now (hicolor-icon-theme's folders)
  left="$left $path"
done </tmp/pkg-files
[ -z "$left" ] || fail "left after apt purge:$left"
! grep -q 'wmr-nmpc' /usr/share/mime/globs2 || fail "the MIME database still has the scenario type"
! grep -q 'WmrNmpcLab' /usr/share/applications/mimeinfo.cache 2>/dev/null ||
  fail "the desktop database still names the app"
say "apt purge left nothing of $pkg in /usr"
