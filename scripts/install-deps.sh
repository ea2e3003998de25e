#!/usr/bin/env bash
# Installs the Debian packages rapteam builds with, and only those that are missing.
# Idempotent: a second run installs nothing and exits 0. apt-get only; nothing is downloaded
# from anywhere else.
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config
  python3               # scripts/check-layers.py (CTest layers.*)
  libxerces-c-dev       # XML parsing and XSD validation of plans, rosters, scenarios
  libboost-dev          # Asio, Beast, Geometry (header-only parts)
  libeigen3-dev         # vectors, covariances, grids
  libsqlite3-dev        # journals, results, votes
  nlohmann-json3-dev    # command-line JSON, plan-test reports
  libcli11-dev          # command-line parsing
  libfmt-dev                # text formatting
  libgtest-dev libgmock-dev # tests
  libbenchmark-dev      # bench/
  libssl-dev            # rapteam::net_tcp: mutual TLS between proxies, `rapteam keys` (OpenSSL)
  openssl               # inspecting the team's keys; the MQTT TLS test makes its certificates
  libmosquitto-dev      # rapteam::net_mqtt: the MQTT link (libmosquitto)
  mosquitto             # the broker the MQTT tests and benchmarks start on loopback
  mosquitto-clients     # mosquitto_pub: the process tests' malformed frame, published by hand
  chromium              # headless browser for the page tests (CTest web.browser.*)
  chromium-driver       # chromedriver: tests/web/webdriver.py drives Chromium over its HTTP API
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]} == 0)); then
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then
  sudo_cmd=(sudo)
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
