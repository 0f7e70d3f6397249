#!/bin/sh
# `cmake --install` to a temporary prefix, then the installed binary run from another working
# directory must find its assets, policies and shaders under PREFIX/share/fingergait: `--version`
# names those folders, `run --task knob --policy` drives the shipped policy, and (with xvfb-run)
# `view --screenshot` draws with the installed shaders.
#
#   install_test.sh BUILD_DIR
set -u
build=$1
prefix=$(mktemp -d "${TMPDIR:-/tmp}/fg_install.XXXXXX")
trap 'rm -rf "$prefix"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cmake --install "$build" --prefix "$prefix" >/dev/null || fail "cmake --install exited $?"
exe="$prefix/bin/fingergait"
[ -x "$exe" ] || fail "$exe was not installed"
cd "$prefix" || exit 1
mkdir elsewhere && cd elsewhere || exit 1

version=$("$exe" --version) || fail "--version exited $?"
echo "$version"
echo "$version" | grep -qx "assets: $prefix/share/fingergait/assets" ||
  fail "the installed binary does not read its installed assets"

out=$("$exe" run --task knob --policy --seconds 2 --json) || fail "run --task knob exited $?"
echo "$out" | grep -q '"task":"knob"' || fail "run printed no knob report: $out"

if echo "$version" | grep -q '^shaders:'; then
  echo "$version" | grep -qx "shaders: $prefix/share/fingergait/shaders" ||
    fail "the installed viewer does not read its installed shaders"
  if command -v xvfb-run >/dev/null 2>&1; then
    XDG_CONFIG_HOME="$prefix/config" xvfb-run -a -s "-screen 0 1280x1024x24" \
      "$exe" view --task knob --screenshot "$prefix/knob.png" --frames 10 ||
      fail "view --screenshot exited $?"
    [ -s "$prefix/knob.png" ] || fail "the screenshot was not written"
  else
    echo "xvfb-run not installed: the screenshot part is skipped"
  fi
fi
echo "install test passed"
