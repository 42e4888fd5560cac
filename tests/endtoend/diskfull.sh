#!/usr/bin/env bash
# A disk that fills mid-run: the run stops with exit code 5 and a message naming the file that could not
# be written and why; nothing half-written is left behind, every frame already written is whole, and the
# last checkpoint restarts the run elsewhere. Needs a small tmpfs (root or a user namespace); skipped
# (exit 77) where neither can be had.
set -u
porosph="$1"
case_dir="$(cd "$(dirname "$0")/../../tutorials/couette" && pwd)"
tmp=$(mktemp -d)
mnt="$tmp/small-disk"
mkdir -p "$mnt"
cleanup() { umount "$mnt" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
fail=0
ok() { echo "ok   $*"; }
bad() { echo "FAIL $*"; fail=1; }

times="[0.002, 0.004, 0.006, 0.008, 0.010, 0.012, 0.014, 0.016, 0.018, 0.020, 0.022, 0.024, 0.026, 0.028, 0.030]"
args=(--set particles.dp=5e-5 --set time.end=0.03 --set "time.output_times=$times"
      --set output.checkpoint_interval=0.005 --threads 2 --quiet)
# 300 KiB hold the first checkpoints and a handful of the 37 KB frames, not all sixteen.
run_small() {
  if mount -t tmpfs -o size=300k tmpfs "$mnt" 2>/dev/null; then
    "$porosph" run "$case_dir" "${args[@]}" --output "$mnt/out" >"$tmp/msg" 2>&1
  elif unshare -rm true 2>/dev/null; then
    unshare -rm sh -c 'mount -t tmpfs -o size=300k tmpfs "$1" && shift && "$@"' sh "$mnt" \
      "$porosph" run "$case_dir" "${args[@]}" --output "$mnt/out" >"$tmp/msg" 2>&1
  else
    echo "cannot mount a small tmpfs here: skipped"
    exit 77
  fi
}
run_small
code=$?
[ "$code" = 5 ] && ok "full disk: exit code 5" || { bad "full disk: exit code $code"; cat "$tmp/msg"; }
grep -Eq "cannot write '$mnt/out/[^']+': No space left on device" "$tmp/msg" &&
  ok "full disk: message names the file and the cause" || { bad "full disk: message"; cat "$tmp/msg"; }
if mountpoint -q "$mnt"; then
  leftovers=$(find "$mnt/out" -name '*.tmp' | wc -l)
  [ "$leftovers" = 0 ] && ok "no temporary files left" || bad "$leftovers temporary files left"
  frames=$(ls "$mnt/out"/particles_*.vtu | wc -l)
  [ "$frames" -ge 2 ] && [ "$frames" -lt 16 ] && ok "$frames frames written before the disk filled" ||
    bad "$frames frames: the disk did not fill mid-run"
  for f in "$mnt/out"/particles_*.vtu; do
    [ "$(tail -c 11 "$f")" = "</VTKFile>" ] || bad "$(basename "$f") is not whole"
  done
  [ "$(tail -c 1 "$mnt/out/history.csv" | od -An -c | tr -d ' ')" = '\n' ] && ok "history.csv ends with a whole line" ||
    bad "history.csv ends mid-line"
  cp "$mnt/out/checkpoint.bin" "$tmp/last.bin"
  "$porosph" run "$case_dir" "${args[@]}" --output "$tmp/elsewhere" --restart "$tmp/last.bin" >"$tmp/msg" 2>&1 &&
    [ -f "$tmp/elsewhere/particles_0015.vtu" ] && ok "the surviving checkpoint restarts the run" ||
    { bad "restart from the surviving checkpoint"; cat "$tmp/msg"; }
else
  echo "(the small disk lived in a user namespace: its files were checked by the exit code and message only)"
fi
exit $fail
