#!/usr/bin/env bash
# Checkpoints and restarts (CPU backend): a run killed with SIGKILL and restarted from its last checkpoint
# ends bit for bit where an uninterrupted run ends; SIGTERM writes a checkpoint and exits 143; damaged
# checkpoints are refused with a message and the previous one can be used instead. Species: a miscible
# case (concentrations, reference volumes, masses) restarted from a mid-run checkpoint ends bit for bit
# as the run that wrote it, history.csv and the line probe's CSV included. cpu-float (the GPU's storage) too.
# With a neighbour skin too.
set -u
porosph="$1"
case_dir="$(cd "$(dirname "$0")/../../tutorials/couette" && pwd)"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
args=(--set particles.dp=5e-5 --set time.end=0.12 --set "time.output_times=[0.06, 0.12]" --set output.checkpoint_interval=0.02
      --threads 2 --quiet)
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=1; }
# resumes LABEL CASE OUT "FILES" ARGS...: a run to the end, then a copy of its output with the listed
# particle files removed, resumed from the mid-run checkpoint (checkpoint.prev.bin); every listed file
# must come out byte for byte the same.
resumes() {
  local label=$1 case=$2 out=$3 files=$4 f
  shift 4
  "$porosph" run "$case" "$@" --output "$out" || { bad "$label run"; return; }
  cp -r "$out" "$out-resumed"
  for f in $files; do [[ $f == particles_* ]] && rm -f "$out-resumed/$f"; done
  "$porosph" run "$case" "$@" --output "$out-resumed" --restart "$out-resumed/checkpoint.prev.bin" ||
    { bad "$label restart"; return; }
  for f in $files; do
    if cmp -s "$out/$f" "$out-resumed/$f"; then ok "$label restart: $f identical"; else bad "$label restart: $f differs"; fi
  done
}

"$porosph" run "$case_dir" "${args[@]}" --output "$tmp/full" || bad "uninterrupted run"

# SIGKILL once a checkpoint exists, then restart.
"$porosph" run "$case_dir" "${args[@]}" --output "$tmp/killed" &
pid=$!
while kill -0 $pid 2>/dev/null && [ ! -f "$tmp/killed/checkpoint.prev.bin" ]; do sleep 0.05; done  # however busy the machine
kill -9 $pid 2>/dev/null
wait $pid 2>/dev/null
[ -f "$tmp/killed/checkpoint.bin" ] || bad "no checkpoint before the kill"
"$porosph" run "$case_dir" "${args[@]}" --output "$tmp/killed" --restart || bad "restart after SIGKILL"
for f in particles_0002.vtu history.csv series.pvd; do
  if cmp -s "$tmp/full/$f" "$tmp/killed/$f"; then ok "restart after SIGKILL: $f identical"; else bad "restart after SIGKILL: $f differs"; fi
done

# SIGTERM: checkpoint, exit 143, then restart to the same end.
"$porosph" run "$case_dir" "${args[@]}" --output "$tmp/term" &
pid=$!
while kill -0 $pid 2>/dev/null && [ ! -f "$tmp/term/checkpoint.bin" ]; do sleep 0.05; done
kill -TERM $pid
wait $pid
code=$?
[ "$code" = 143 ] && ok "SIGTERM exits 143" || bad "SIGTERM exit code $code"
"$porosph" run "$case_dir" "${args[@]}" --output "$tmp/term" --restart || bad "restart after SIGTERM"
cmp -s "$tmp/full/particles_0002.vtu" "$tmp/term/particles_0002.vtu" && ok "restart after SIGTERM identical" ||
  bad "restart after SIGTERM differs"

# Damaged checkpoints.
cp "$tmp/full/checkpoint.bin" "$tmp/flipped.bin"
printf '\x55' | dd of="$tmp/flipped.bin" bs=1 seek=200 conv=notrunc 2>/dev/null
"$porosph" run "$case_dir" "${args[@]}" --output "$tmp/full" --restart "$tmp/flipped.bin" >"$tmp/msg" 2>&1
code=$?
[ "$code" = 5 ] && grep -q "flipped.bin: checkpoint checksum mismatch" "$tmp/msg" && ok "flipped byte refused" ||
  { bad "flipped byte: exit $code"; cat "$tmp/msg"; }
head -c 1000 "$tmp/full/checkpoint.bin" >"$tmp/cut.bin"
"$porosph" run "$case_dir" "${args[@]}" --output "$tmp/full" --restart "$tmp/cut.bin" >"$tmp/msg" 2>&1
code=$?
[ "$code" = 5 ] && grep -q "cut.bin: checkpoint is truncated" "$tmp/msg" && ok "truncated checkpoint refused" ||
  { bad "truncated: exit $code"; cat "$tmp/msg"; }
echo "not a checkpoint" >"$tmp/junk.bin"
"$porosph" run "$case_dir" "${args[@]}" --output "$tmp/full" --restart "$tmp/junk.bin" >"$tmp/msg" 2>&1
[ $? = 5 ] && grep -q "not a PoroSPH checkpoint" "$tmp/msg" && ok "junk refused" || { bad "junk"; cat "$tmp/msg"; }
"$porosph" run "$case_dir" "${args[@]}" --set particles.dp=1e-4 --set "domain.max=[1.2e-3, 1.2e-3]" \
  --set "fluid=[{box = {min = [0.0, 0.0], max = [1.2e-3, 1.0e-3]}}]" --output "$tmp/full" --restart >"$tmp/msg" 2>&1
[ $? = 3 ] && grep -q "particles but case" "$tmp/msg" && ok "checkpoint of another case refused" || { bad "other case"; cat "$tmp/msg"; }
# the previous checkpoint is still usable
"$porosph" run "$case_dir" "${args[@]}" --output "$tmp/full" --restart "$tmp/full/checkpoint.prev.bin" &&
  ok "previous checkpoint restarts" || bad "previous checkpoint"
# The GPU's storage (float, positions relative to their cell) through cpu-float: its state round-trips a
# checkpoint bit for bit too (the CUDA backend saves and restores the same arrays).
resumes cpu-float "$case_dir" "$tmp/float" particles_0002.vtu --device cpu-float --set particles.dp=5e-5 \
  --set time.end=0.12 --set "time.output_times=[0.06, 0.12]" --set output.checkpoint_interval=0.06 --threads 2 --quiet
# With a neighbour skin the particles keep the cells of their last sort between sorts: a restart must
# keep them too (re-binning them would reorder the particles that have crossed a cell face since).
for dev in cpu cpu-float; do
  resumes "skin, $dev" "$case_dir" "$tmp/skin-$dev" particles_0002.vtu --device $dev --set neighbours.skin=0.1 \
    --set particles.dp=5e-5 --set time.end=0.12 --set "time.output_times=[0.06, 0.12]" \
    --set output.checkpoint_interval=0.06 --threads 2 --quiet
done
# Multiphase state (pairwise forces, shifting, adaptive h): a restart from the mid-run checkpoint ends bit
# for bit where the run ended (the shifting displacement and each particle's h are part of the state).
mp="$tmp/mpcase"
mkdir -p "$mp"
cat >"$mp/case.toml" <<'TOML'
[case]
dimension = 2
[domain]
min = [0.0, 0.0]
max = [0.2, 0.2]
periodic = ["x", "y"]
[particles]
dp = 0.01
[[phases]]
name = "a"
rho0 = 1000.0
c0 = 2.5
nu = 0.01
[[phases]]
name = "b"
rho0 = 100.0
c0 = 2.5
nu = 0.01
[physics]
shared_B = true
pressure_form = "colagrossi"
continuity_form = "colagrossi"
background_pressure = 20.0
[[pairwise]]
between = ["a", "a"]
strength = 0.05
[[pairwise]]
between = ["b", "b"]
strength = 0.05
[[pairwise]]
between = ["a", "b"]
surface_tension = 0.3
[shifting]
coefficient = 2.0
[smoothing_length]
adaptive = true
[[fluid]]
phase = "a"
box = { min = [0.0, 0.0], max = [0.2, 0.2] }
[[fluid]]
phase = "b"
sphere = { centre = [0.1, 0.1], radius = 0.05 }
[time]
end = 0.2
output_times = [0.1, 0.2]
TOML
resumes multiphase "$mp" "$tmp/mp" "particles_0002.vtu history.csv" --set output.checkpoint_interval=0.1 \
  --threads 2 --quiet
# Species (tutorials/miscible-mixing, coarse, 289 particles: one thread, as the transport tests): restart
# from the checkpoint at t = 0.3 of a run to 0.6.
mix_dir="$(cd "$(dirname "$0")/../../tutorials/miscible-mixing" && pwd)"
for integrator in symplectic verlet; do
  resumes "species ($integrator)" "$mix_dir" "$tmp/mix-$integrator" \
    "particles_0002.vtu particles_0003.vtu history.csv line_diameter.csv series.pvd" --set particles.dp=0.02 \
    --set time.end=0.6 --set "time.output_times=[0.2, 0.4, 0.6]" --set "time.integrator=\"$integrator\"" \
    --set output.checkpoint_interval=0.3 --threads 1 --quiet
done
exit $fail
