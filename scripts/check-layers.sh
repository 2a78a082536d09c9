#!/bin/sh
# The include rules that the layers' include roots (core/CMakeLists.txt) cannot express, or
# that must hold whatever a CMake file says, checked over the sources in seconds (CI's first
# stage; docs/architecture.md lists the rules):
#   - core/riccati and the widgets include nothing of core/nmpc (the Ipopt layer);
#   - the widgets include nothing of core/riccati either: solver logic is core's;
#   - core/control includes nothing of core/stability, core/nmpc, core/riccati, core/settings
#     or core/experiment: the wrapper and the options every solver reads sit below every solver;
#   - core/scenario includes nothing of core/settings: the table of parameters and the files
#     sit above the scenario they read and write;
#   - core includes nothing of widgets/ or app/, and nothing of Qt.
# Each finding prints as file:line: the include, and the script exits 1.
set -eu
cd "$(dirname "$0")/.."
status=0
# forbid FOLDER PATTERN WHY: no `#include "PATTERN..."` in any source under FOLDER.
forbid() {
  found=$(grep -rn -E "^[[:space:]]*#[[:space:]]*include[[:space:]]*[\"<]($2)" "$1" \
    --include='*.hpp' --include='*.cpp' --include='*.h' 2>/dev/null || true)
  if [ -n "$found" ]; then
    echo "check-layers: $1 must not include $2 ($3):"
    echo "$found" | sed 's/^/  /'
    status=1
  fi
}
forbid core/riccati 'core/nmpc/' "the structured solver does not see the Ipopt layer"
forbid widgets 'core/nmpc/|core/riccati/' "the widgets hold no solver"
forbid core/control 'core/(stability|nmpc|riccati|settings|experiment)/' "the wrapper sits below every solver"
forbid core/scenario 'core/settings/' "the files and the table of parameters sit above the scenario"
forbid core 'widgets/|app/|Q[A-Z][A-Za-z]+|qcustomplot' "core runs without Qt"
[ "$status" -eq 0 ] && echo "check-layers: the include rules hold"
exit "$status"
