#!/bin/sh
# Installs the Debian packages the project needs, only when one is missing.
# Package names were looked up with `apt-cache policy` on Debian 12.
set -e
PKGS="cmake g++ make libcgal-dev libgmp-dev libmpfr-dev libboost-dev libgtest-dev doxygen"
missing=""
for p in $PKGS; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing="$missing $p"
done
if [ -n "$missing" ]; then
  echo "installing:$missing" >&2
  SUDO=""
  [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $missing >&2
fi
