#!/bin/sh
# What Debian would check of the package before it looks at anything else, for CI:
#   scripts/lint-package.sh [DEB]       DEB: default the one in build/package/
#   scripts/lint-package.sh --as-user   the package made again from build/ by a user who is
#                                       not root, with umask 0002, then the checks below on it
# The checks, each failing the script:
#   - lintian: no error (every tag is printed; warnings are listed in docs/packaging.md);
#   - the modes, whoever built it: folders 0755, files 0644 or 0755, all root:root
#     (dpkg-deb -c), so that a builder's umask cannot leak into the package;
#   - the version carries its release's suffix (~debNNu1, NN from /etc/os-release);
#   - no Maintainer, Homepage or metadata address under a host reserved for examples;
#   - the man pages are compressed and name the installed docs, not the source tree's;
#   - changelog.gz and a DEP-5 copyright file are in usr/share/doc/wmr-nmpc-lab;
#   - the AppStream metadata validates (scripts/validate-metainfo.sh: appstreamcli, with the
#     network when it names a homepage, so that its screenshots are fetched). lintian checks
#     the desktop entry, and scripts/package-checks.sh validates both again where installed.
# lintian and appstream are installed from the release's own packages when missing and the
# script runs as root (in a Debian root of scripts/test-in-debian.sh); otherwise exit 69.
set -eu
cd "$(dirname "$0")/.."
as_user=""
if [ "${1:-}" = "--as-user" ]; then
  as_user=1
  shift
fi
fail() { echo "lint-package: FAILED: $*" >&2; exit 1; }

need() {  # need COMMAND PACKAGE
  command -v "$1" >/dev/null 2>&1 && return
  if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null 2>&1; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$2" >/dev/null ||
      { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends "$2" >/dev/null; }
  fi
  command -v "$1" >/dev/null 2>&1 || { echo "lint-package: $1 is missing (apt-get install $2)" >&2; exit 69; }
}
need lintian lintian
need appstreamcli appstream

if [ -n "$as_user" ]; then
  # CPack reads build/ and writes below -B, but for the install's list of files, which
  # CMake writes into the build folder (build/install_manifest.txt): lent to the user for
  # the run. So a user who may not write into build/ makes the package from the very build
  # that was tested. chroot --userspec (coreutils, in every root; setpriv is not) drops to
  # nobody.
  [ "$(id -u)" -eq 0 ] || fail "--as-user needs root, to become another user"
  [ -f build/CPackConfig.cmake ] || fail "no build/CPackConfig.cmake: run scripts/package.sh first"
  out=$(mktemp -d /tmp/wmr-user-package.XXXXXX)
  manifest=$PWD/build/install_manifest.txt
  trap 'rm -rf "$out"; chown 0:0 "$manifest" 2>/dev/null || true' EXIT INT TERM HUP
  chown nobody "$out"
  touch "$manifest"
  chown nobody "$manifest"
  # shellcheck disable=SC2016  # expanded by the user's shell, from its arguments
  chroot --userspec=nobody:nogroup / \
    env HOME="$out" sh -c 'umask 0002 && cd "$1" && cpack -G DEB -B "$2" --config CPackConfig.cmake \
      >"$2/cpack.log" 2>&1' user-package "$PWD/build" "$out" ||
    fail "cpack as nobody with umask 0002: $(tail -5 "$out/cpack.log")"
  chown 0:0 "$manifest"
  set -- "$out"/wmr-nmpc-lab_*.deb
  echo "lint-package: made by nobody with umask 0002: $(basename "$1")"
fi
if [ $# -eq 0 ]; then
  set -- build/package/wmr-nmpc-lab_*.deb
fi
if [ $# -ne 1 ] || [ ! -f "$1" ]; then fail "expected one package, found: $*"; fi
deb=$1

# 1. lintian. --fail-on error: warnings are printed, not fatal (docs/packaging.md lists them).
lintian --fail-on error --tag-display-limit 0 --info "$deb" >/tmp/wmr-lintian.txt 2>&1 || {
  cat /tmp/wmr-lintian.txt
  fail "lintian reports errors on $(basename "$deb")"
}
errors=$(grep -c '^E: ' /tmp/wmr-lintian.txt || true)
warnings=$(grep -c '^W: ' /tmp/wmr-lintian.txt || true)
cat /tmp/wmr-lintian.txt
echo "lint-package: lintian: $errors errors, $warnings warnings"

# 2. The modes and owners of everything in the package.
bad=$(dpkg-deb -c "$deb" | awk '
  $2 != "root/root" { print; next }
  /^d/ && $1 != "drwxr-xr-x" { print; next }
  /^-/ && $1 != "-rw-r--r--" && $1 != "-rwxr-xr-x" { print }')
[ -z "$bad" ] || fail "modes or owners that depend on who built it:
$bad"
echo "lint-package: $(dpkg-deb -c "$deb" | wc -l) entries, folders 0755, files 0644 or 0755, root:root"

# 3. The release's own version.
version=$(dpkg-deb --field "$deb" Version)
# shellcheck source=/dev/null  # the release's own file
release=$(. /etc/os-release && echo "${VERSION_ID:-}")
case "$version" in
  *"~deb${release}u"[0-9]*) ;;
  *) fail "version $version has no ~deb${release}uN suffix of this release (Debian $release)" ;;
esac
case "$(basename "$deb")" in
  *"_${version}_"*) ;;
  *) fail "the file name $(basename "$deb") does not carry the version $version" ;;
esac

# The project's values: no address of a host reserved for examples (example.org was the
# default of both), in the control file or the metadata.
# shellcheck source=scripts/package-values.sh
. ./scripts/package-values.sh
for field in Maintainer Homepage; do
  value=$(dpkg-deb --field "$deb" "$field")
  if [ -n "$value" ] && placeholder "$value"; then fail "$field is a placeholder: $value"; fi
done

# 4. What is inside: man pages, changelog, copyright, metadata.
tree=$(mktemp -d /tmp/wmr-lint-tree.XXXXXX)
trap 'rm -rf "$tree" ${out:+"$out"}' EXIT INT TERM HUP  # the manifest is back with root
dpkg-deb -x "$deb" "$tree"
doc=$tree/usr/share/doc/wmr-nmpc-lab
[ -s "$doc/changelog.gz" ] || fail "no usr/share/doc/wmr-nmpc-lab/changelog.gz"
zcat "$doc/changelog.gz" | head -1 | grep -qF "($version)" ||
  fail "changelog.gz's newest entry is not $version: $(zcat "$doc/changelog.gz" | head -1)"
head -1 "$doc/copyright" | grep -qxF 'Format: https://www.debian.org/doc/packaging-manuals/copyright-format/1.0/' ||
  fail "usr/share/doc/wmr-nmpc-lab/copyright is no DEP-5 file"
pages=0
for page in "$tree"/usr/share/man/man1/*; do
  case "$page" in *.1.gz) ;; *) fail "a man page that is not compressed: ${page#"$tree"}" ;; esac
  zcat "$page" | grep -q '/usr/share/doc/wmr\\-nmpc\\-lab' || fail "${page#"$tree"} does not name /usr/share/doc/wmr-nmpc-lab"
  ! zcat "$page" | grep -q 'docs/' || fail "${page#"$tree"} names the source tree's docs/"
  pages=$((pages + 1))
done
[ "$pages" -ge 2 ] || fail "only $pages man pages"
meta=$tree/usr/share/metainfo/org.wmrnmpclab.WmrNmpcLab.metainfo.xml
if [ -f "$meta" ]; then
  bad=$(grep -o 'https*://[^<"]*' "$meta" |
    while read -r address; do if placeholder "$address"; then echo "$address"; fi; done)
  [ -z "$bad" ] || fail "the AppStream metadata names placeholders: $bad"
  ./scripts/validate-metainfo.sh "$meta" || fail "scripts/validate-metainfo.sh $meta"
fi
echo "lint-package: $(basename "$deb"): lintian $errors errors and $warnings warnings, modes, version, $pages man pages, changelog, copyright, metadata: all as Debian wants"
