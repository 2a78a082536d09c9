#!/bin/sh
# run_on_emulator.sh PIONEER_EMU WMR_NMPC_CLI SCRATCH
# A short closed loop of the CLI on pioneer-emu over TCP, on a port the system picks so that
# parallel test runs on one machine never collide; the emulator must then stop cleanly.
set -u
emu=$1 cli=$2 scratch=$3
rm -rf "$scratch" && mkdir -p "$scratch" || exit 1
"$emu" --port 0 2>"$scratch/emu.log" &
pid=$!
trap 'kill "$pid" 2>/dev/null' EXIT
port=""
for _ in $(seq 100); do
  port=$(sed -n 's/.*listening on [^ ]*:\([0-9][0-9]*\).*/\1/p' "$scratch/emu.log" | head -n 1)
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || { echo "pioneer-emu did not listen:"; cat "$scratch/emu.log"; exit 1; }
"$cli" run --scenario forward-90 --design equality --duration 2 --quiet --json \
  --robot "tcp:127.0.0.1:$port" >"$scratch/run.json" 2>"$scratch/run.err"
rc=$?
kill -TERM "$pid"
wait "$pid"
emu_rc=$?
trap - EXIT
cat "$scratch/run.json" "$scratch/run.err" "$scratch/emu.log"
[ "$rc" -eq 0 ] || { echo "wmr-nmpc-cli run exited with $rc"; exit 1; }
grep -q '"steps"' "$scratch/run.json" || { echo "no metrics in the output"; exit 1; }
[ "$emu_rc" -eq 0 ] || { echo "pioneer-emu exited with $emu_rc"; exit 1; }
grep -q 'connection from' "$scratch/emu.log" || { echo "pioneer-emu saw no client"; exit 1; }
