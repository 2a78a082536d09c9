#!/bin/sh
# Validates the AppStream metadata as a software centre would, for scripts/lint-package.sh
# (in the built package) and scripts/package-checks.sh (where it is installed):
#   scripts/validate-metainfo.sh FILE
# With a homepage, appstreamcli runs with the network, so that the screenshots are fetched.
# Without one (WMR_PUBLIC_URL empty: the project has no public address yet, which is true),
# AppStream 1.0 (Debian 13) warns url-homepage-missing: that one tag is lowered to an info,
# every other finding still fails. AppStream 0.16 (Debian 12) does not know the tag, does
# not warn, and refuses to lower an unknown tag. docs/packaging.md says why.
set -eu
meta=$1
if grep -q '<url type="homepage">' "$meta"; then
  exec appstreamcli validate "$meta"
fi
case "$(appstreamcli --version)" in
  *"version: 0."*) exec appstreamcli validate --no-net "$meta" ;;
  *) exec appstreamcli validate --no-net --override=url-homepage-missing=info "$meta" ;;
esac
