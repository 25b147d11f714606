#!/usr/bin/env bash
# Installs every Debian package the project builds, tests and runs with, plus
# any named as arguments (the sanitizer and fuzz scripts add their own).
# Idempotent: packages already present are skipped, so a warm machine pays nothing.
set -euo pipefail

packages=(
  build-essential g++ cmake ninja-build pkg-config git curl ca-certificates
  libgeographiclib-dev libopenimageio-dev libcpp-httplib-dev
  nlohmann-json3-dev libgtest-dev libbenchmark-dev libgeotiff-dev libtiff-dev zlib1g-dev
  python3 python3-venv python3-pip
)

# Node.js drives the browser test of the viewer (tests/e2e); any Node.js
# already on the machine will do (a nodesource one ships its own npm).
command -v node >/dev/null 2>&1 || packages+=(nodejs npm)
packages+=("$@")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if ((${#missing[@]})); then
  sudo_cmd=()
  [ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
  echo "installing: ${missing[*]}"
  "${sudo_cmd[@]}" apt-get update -qq
  # sudo resets the environment, so DEBIAN_FRONTEND goes through env(1).
  "${sudo_cmd[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
