#!/bin/sh
# Make sure headless Chromium is available for the HTML report test (tests/report):
# /usr/bin/chromium (Debian package `chromium`). Installs it with apt-get when it is missing and
# this script runs as root; otherwise prints how to install it and fails.
set -eu
CHROMIUM="${MCEC_CHROMIUM:-/usr/bin/chromium}"
if [ -x "$CHROMIUM" ]; then exit 0; fi
if [ "$(id -u)" = "0" ] && command -v apt-get >/dev/null 2>&1; then
  echo "ensure_chromium: $CHROMIUM missing, installing the Debian package chromium" >&2
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null
  [ -x "$CHROMIUM" ] && exit 0
fi
echo "ensure_chromium: $CHROMIUM not found. The HTML report test needs headless Chromium:" >&2
echo "  sudo apt-get install chromium     (Debian/Ubuntu), or set MCEC_CHROMIUM=/path/to/chromium" >&2
exit 1
