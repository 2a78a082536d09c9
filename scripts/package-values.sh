#!/bin/sh
# Sourced by scripts/package.sh and scripts/test-in-debian.sh: the project's values for a
# package, checked before anything is built (docs/packaging.md).
#   package_values   sets maintainer (WMR_PACKAGE_MAINTAINER, else git's "user.name
#                    <user.email>") and url (WMR_PUBLIC_URL, may be empty); says on stderr
#                    and returns 1 when the maintainer is missing or is not "Name <mail>", or
#                    when either names a host reserved for examples (example.org, .com, .net,
#                    *.example, *.invalid, *.test, localhost: RFC 2606, RFC 6761), which
#                    cmake/Placeholders.cmake refuses too.
placeholder() {
  # A test package (CI's: WMR_PACKAGE_FOR_TESTS=1, never published) may name a mail host
  # under .test, the name RFC 6761 keeps for testing; nothing else, and no web address.
  if [ "${WMR_PACKAGE_FOR_TESTS:-}" = 1 ] &&
     printf '%s\n' "$1" | tr '[:upper:]' '[:lower:]' | grep -Eq '^[^<>]+ <[^<>@ ]+@[a-z0-9.-]+\.test>$'; then
    return 1
  fi
  printf '%s\n' "$1" | tr '[:upper:]' '[:lower:]' |
    grep -Eq '(^|[@./])(example\.(org|com|net)|[a-z0-9-]+\.(example|invalid|test)|localhost)([/:>]|$)'
}

package_values() {
  maintainer=${WMR_PACKAGE_MAINTAINER:-}
  if [ -z "$maintainer" ] && name=$(git config user.name 2>/dev/null) &&
     email=$(git config user.email 2>/dev/null); then
    maintainer="$name <$email>"
  fi
  url=${WMR_PUBLIC_URL:-}
  if [ -z "$maintainer" ]; then
    echo "package: no maintainer: set WMR_PACKAGE_MAINTAINER='Name <mail>' (docs/packaging.md)" >&2
    return 1
  fi
  if ! printf '%s\n' "$maintainer" | grep -Eq '^[^<>]+ <[^<>@ ]+@[^<>@ ]+>$'; then
    echo "package: WMR_PACKAGE_MAINTAINER='$maintainer' is not 'Name <mail>'" >&2
    return 1
  fi
  if placeholder "$maintainer"; then
    echo "package: the maintainer '$maintainer' is a placeholder (a host reserved for examples):" \
         "set WMR_PACKAGE_MAINTAINER='Name <mail>' to who answers for the package (docs/packaging.md)" >&2
    return 1
  fi
  if [ -n "$url" ] && { placeholder "$url" || ! printf '%s\n' "$url" | grep -Eq '^https?://[^/]+'; }; then
    echo "package: WMR_PUBLIC_URL='$url' is no published address (https://HOST/..., no example" \
         "host): set it to where the repository is published, or leave it empty (docs/packaging.md)" >&2
    return 1
  fi
}
