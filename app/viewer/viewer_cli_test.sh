#!/bin/sh
# Without a display the viewer says so in one line, points at `fingergait run` and exits 2,
# both as `fingergait view` and as plain `fingergait`. A --policy is loaded first: a missing,
# corrupt or wrong-task file is one line naming it and exit 2 (display or not); a good one gets
# as far as the display check. Goal options likewise.
#
#   viewer_cli_test.sh FINGERGAIT ASSETS_DIR
set -u
exe=$1 assets=$2
fail() { echo "FAIL: $*"; exit 1; }
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT

# Runs fingergait without a display; sets $msg and $rc.
headless() {
  msg=$(env -u DISPLAY -u WAYLAND_DISPLAY "$exe" "$@" 2>&1)
  rc=$?
}
one_line() {
  [ "$rc" -eq 2 ] || fail "'fingergait $*' exited $rc, expected 2: $msg"
  [ "$(printf '%s\n' "$msg" | wc -l)" -eq 1 ] || fail "'fingergait $*': expected one line, got: $msg"
}
expect_no_display() {
  one_line "$@"
  printf '%s' "$msg" | grep -q "fingergait run" || fail "'fingergait $*' does not point at fingergait run: $msg"
}
expect_refused() {  # PATTERN ARGS...
  pattern=$1
  shift
  one_line "$@"
  printf '%s' "$msg" | grep -q -- "$pattern" || fail "'fingergait $*': message lacks '$pattern': $msg"
  if printf '%s' "$msg" | grep -q "no display"; then fail "'fingergait $*' was not refused: $msg"; fi
}

headless view --task knob
expect_no_display view --task knob
headless
expect_no_display

# Policy files that do not load, with and without a display.
headless view --task knob --assets "$assets" --policy "$tmp/missing.json"
expect_refused "missing.json" view --policy missing.json
printf '{"format": ' >"$tmp/corrupt.json"
headless view --task knob --assets "$assets" --policy "$tmp/corrupt.json"
expect_refused "corrupt.json" view --policy corrupt.json
msg=$(DISPLAY=:nowhere "$exe" view --task knob --assets "$assets" --policy "$tmp/corrupt.json" 2>&1)
rc=$?
expect_refused "corrupt.json" view --policy corrupt.json with DISPLAY=:nowhere

# The shipped knob policy loads (then there is no display); on the ball task it is refused.
if [ -f "$assets/policies/knob.json" ]; then
  headless view --task knob --assets "$assets" --policy "$assets/policies/knob.json"
  expect_no_display view --task knob --policy knob.json
  headless view --task knob --assets "$assets" --policy
  expect_no_display view --task knob --policy
  headless view --task ball --assets "$assets" --policy "$assets/policies/knob.json"
  expect_refused 'the policy is for "knob"' view --task ball --policy knob.json
  # Without --task the policy's own task is opened, whatever task the settings remember.
  mkdir -p "$tmp/config/fingergait"
  printf '{"task": "ball"}\n' >"$tmp/config/fingergait/viewer.json"
  msg=$(env -u DISPLAY -u WAYLAND_DISPLAY XDG_CONFIG_HOME="$tmp/config" "$exe" view --assets "$assets" \
    --policy "$assets/policies/knob.json" 2>&1)
  rc=$?
  expect_no_display view --policy knob.json with ball remembered
fi
# --policy without a file on a task with no shipped policy says how to train one.
if [ ! -f "$assets/policies/ball.json" ]; then
  headless view --task ball --assets "$assets" --policy
  expect_refused "fingergait train --task ball" view --task ball --policy
fi

# Goal options are checked like `run`'s, before the display check: one line, exit 2. Without
# --task, --goal opens the knob (whatever task is remembered).
headless view --task knob --assets "$assets" --goal 9
expect_refused "knob goal angle 9 rad is outside" view --task knob --goal 9
headless view --assets "$assets" --goal 9
expect_refused "knob goal angle 9 rad is outside" view --goal 9
headless view --task knob --assets "$assets" --goal-pos 0,0,0
expect_refused "apply to tasks with a pose goal (ball, box)" view --task knob --goal-pos 0,0,0
headless view --task box --assets "$assets" --goal-face 9
expect_refused "--goal-face: box face 9: expected 1 to 6" view --task box --goal-face 9
headless view --task ball --assets "$assets" --goal-quat 1,0,0 --no-refine
expect_refused "expected 4 comma-separated numbers" view --task ball --goal-quat 1,0,0
headless view --task knob --assets "$assets" --goal abc
expect_refused "--goal" view --task knob --goal abc
headless view --task knob --assets "$assets" --goal 0.5 --demo
expect_no_display view --task knob --goal 0.5 --demo

# A display name that cannot be opened: glfwInit fails, one line, exit 2.
msg=$(env -u WAYLAND_DISPLAY DISPLAY=:987 "$exe" view --task ball 2>&1)
rc=$?
[ "$rc" -eq 2 ] || fail "unreachable display exited $rc, expected 2"
printf '%s' "$msg" | grep -q "fingergait run" || fail "unreachable display message: $msg"
echo "PASS"
