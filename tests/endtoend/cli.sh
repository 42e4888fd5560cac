#!/usr/bin/env bash
# The porosph command line: version, help, and the documented exit codes for bad input.
set -u
porosph="$1"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
check() {  # check NAME EXPECTED_CODE PATTERN -- command...
  local name=$1 want=$2 pattern=$3
  shift 4
  "$@" >"$tmp/out" 2>&1
  local got=$?
  if [ "$got" != "$want" ]; then echo "FAIL $name: exit $got, expected $want"; cat "$tmp/out"; fail=1; return; fi
  if ! grep -q -- "$pattern" "$tmp/out"; then echo "FAIL $name: output lacks '$pattern'"; cat "$tmp/out"; fail=1; return; fi
  echo "ok   $name"
}
check version 0 "porosph 0" -- "$porosph" --version
check help 0 "run" -- "$porosph" --help
check run-help 0 "--device" -- "$porosph" run --help
check no-command 2 "" -- "$porosph"
check bad-option 2 "" -- "$porosph" run --nonsense
check missing-case 3 "case file not found" -- "$porosph" run "$tmp/nowhere"
mkdir -p "$tmp/bad"
printf '[case]\ndimension = 4\n' >"$tmp/bad/case.toml"
check bad-case 3 "case.dimension" -- "$porosph" run "$tmp/bad"
check bad-device 2 "" -- "$porosph" run "$tmp/bad" --device tpu
# not UTF-8 (this input made toml11 read past its buffer before the reader checked the bytes)
mkdir -p "$tmp/latin1" && printf "'\xd9'" >"$tmp/latin1/case.toml"
check not-utf8 3 "line 1: not valid UTF-8" -- "$porosph" run "$tmp/latin1"
cat >"$tmp/ok.toml" <<'CASE'
[case]
dimension = 2
[domain]
min = [0.0, 0.0]
max = [0.02, 0.02]
periodic = ["x", "y"]
[particles]
dp = 0.001
[[phases]]
name = "water"
rho0 = 1000.0
c0 = 10.0
nu = 1e-6
[[fluid]]
box = { min = [0.0, 0.0], max = [0.02, 0.02] }
[time]
end = 0.0001
CASE
chmod 0555 "$tmp" 2>/dev/null
if [ "$(id -u)" != 0 ]; then
  check unwritable-output 5 "not writable" -- "$porosph" run "$tmp/ok.toml" --output "$tmp/out-ro"
fi
chmod 0755 "$tmp"
check runs 0 "done" -- "$porosph" run "$tmp/ok.toml" --output "$tmp/o1"
check output-file-in-the-way 5 "cannot create output directory" -- bash -c "touch '$tmp/file'; '$porosph' run '$tmp/ok.toml' --output '$tmp/file/x'"
# Particle files named by a case: missing, truncated, malformed.
file_case() {  # file_case NAME FILE: ok.toml with the fluid read from FILE
  sed 's|^box = { min = \[0.0, 0.0\], max = \[0.02, 0.02\] }$|file = "'"$2"'"|' "$tmp/ok.toml" >"$tmp/$1.toml"
}
file_case missing-file nowhere.vtu
check missing-particle-file 3 "particle file '.*nowhere.vtu' does not exist" -- "$porosph" run "$tmp/missing-file.toml" --output "$tmp/o3"
head -c 3000 "$tmp/o1/particles_0000.vtu" >"$tmp/cut.vtu"
file_case cut-file cut.vtu
check truncated-particle-file 3 "cut.vtu: not a readable VTU file: .*truncated" -- "$porosph" run "$tmp/cut-file.toml" --output "$tmp/o4"
printf 'x,y\n0.001,0.001\n0.002\n' >"$tmp/short.csv"
file_case short-row short.csv
check short-csv-row 3 "short.csv:3: expected 2 values, got 1" -- "$porosph" run "$tmp/short-row.toml" --output "$tmp/o5"
printf 'x,y\n0.001,nan\n' >"$tmp/nan.csv"
file_case nan-row nan.csv
check nan-in-particle-file 3 "nan.csv. has a non-finite position" -- "$porosph" run "$tmp/nan-row.toml" --output "$tmp/o6"
if ! "$porosph" --version | grep -q cuda; then
  check no-cuda 6 "without the CUDA backend" -- "$porosph" run "$tmp/ok.toml" --device cuda --output "$tmp/o2"
fi
# A water column settling under gravity from uniform density compresses by about g H / c0^2: 20 % at
# c0 = 1 m/s, which the run warns of once and goes on; 0.2 % at c0 = 10 m/s, which it does not.
column() {  # column NAME C0
  cat >"$tmp/$1.toml" <<CASE
[case]
dimension = 2
[domain]
min = [0.0, -0.004]
max = [0.02, 0.03]
periodic = ["x"]
[particles]
dp = 0.001
[[phases]]
name = "water"
rho0 = 1000.0
c0 = $2
nu = 1e-6
[physics]
gravity = [0.0, -9.81]
artificial_viscosity = 0.1
[[fluid]]
box = { min = [0.0, 0.0], max = [0.02, 0.02] }
[[wall]]
name = "bottom"
plate = { axis = "y", at = 0.0, side = "below" }
[time]
end = 0.06
CASE
}
column soft 1.0
check compressible-warning 0 "warning: case '.*': rho/rho0 = 1\.[0-9]* at step .*raise the phases' c0" -- \
  "$porosph" run "$tmp/soft.toml" --output "$tmp/o7" --quiet
if [ "$(grep -c warning "$tmp/out")" != 1 ]; then echo "FAIL compressible-warning: not once"; cat "$tmp/out"; fail=1; fi
column stiff 10.0
check stiff-column-runs 0 "done" -- "$porosph" run "$tmp/stiff.toml" --output "$tmp/o8"
if grep -q warning "$tmp/out"; then echo "FAIL stiff-column-runs: warned"; cat "$tmp/out"; fail=1; else echo "ok   no-warning"; fi
exit $fail
