#!/bin/sh
# ShellCheck over every shell script of the project (scripts/, .ci/run), at its default
# severity: CI's first stage, seconds long. Installs Debian's shellcheck when it is missing.
set -eu
cd "$(dirname "$0")/.."
if ! command -v shellcheck >/dev/null 2>&1; then
  SUDO=""
  [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  $SUDO apt-get update
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y --no-install-recommends shellcheck
fi
# Every file that starts with a shell's #! line, and the sourced library (no #! of its own).
files=$(grep -l -E '^#!/bin/(ba)?sh' scripts/* .ci/run 2>/dev/null || true)
# shellcheck disable=SC2086 # one word per file: the names hold no spaces
shellcheck --shell=sh $files scripts/debian-root.sh
echo "shellcheck: $(echo "$files" scripts/debian-root.sh | wc -w) scripts clean"
