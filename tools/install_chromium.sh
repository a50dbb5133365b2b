#!/usr/bin/env bash
# Install Debian's chromium for the headless browser test (tests/test_viewer_browser.py).
#
# Idempotent: does nothing when /usr/bin/chromium already exists.  Otherwise it runs
# `apt-get update && apt-get install -y chromium` as root (directly, or through sudo when
# available) and exits non-zero with a clear message when that is impossible.  Without root
# outside CI (env CI unset) it only warns and exits 0: the browser test then skips itself.
set -euo pipefail

CHROMIUM=/usr/bin/chromium

if [ -x "$CHROMIUM" ]; then
    echo "install_chromium: $CHROMIUM already present ($("$CHROMIUM" --version 2>/dev/null || echo 'version unknown'))"
    exit 0
fi

if ! command -v apt-get >/dev/null 2>&1; then
    echo "install_chromium: ERROR: $CHROMIUM is missing and apt-get is not available; install Debian's 'chromium' package by hand" >&2
    exit 2
fi

if [ "$(id -u)" -eq 0 ]; then
    AS_ROOT=()
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
    AS_ROOT=(sudo -n)
elif [ -z "${CI:-}" ]; then
    echo "install_chromium: WARNING: $CHROMIUM is missing and installing it needs root; the browser test will be skipped (run this script as root to include it)" >&2
    exit 0
else
    echo "install_chromium: ERROR: $CHROMIUM is missing and installing it needs root (run this script as root, or give passwordless sudo)" >&2
    exit 3
fi

export DEBIAN_FRONTEND=noninteractive
if ! "${AS_ROOT[@]}" apt-get update; then
    echo "install_chromium: ERROR: 'apt-get update' failed (no network to the package mirror?)" >&2
    exit 4
fi
if ! "${AS_ROOT[@]}" apt-get install -y --no-install-recommends chromium; then
    echo "install_chromium: ERROR: 'apt-get install chromium' failed" >&2
    exit 5
fi

if [ ! -x "$CHROMIUM" ]; then
    echo "install_chromium: ERROR: chromium was installed but $CHROMIUM does not exist" >&2
    exit 6
fi
echo "install_chromium: installed $("$CHROMIUM" --version 2>/dev/null || echo chromium)"
