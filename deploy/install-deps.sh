#!/usr/bin/env bash
# Installs every build and test dependency of seaprop from Debian packages.
# Idempotent: packages already present are skipped by apt-get.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev                                   # engine linear algebra
  libprotobuf-dev protobuf-compiler               # case schema (engine/cli)
  libgrpc++-dev protobuf-compiler-grpc            # service API
  libsqlite3-dev                                  # server storage
  libspdlog-dev libfmt-dev                        # logging
  libyaml-cpp-dev                                 # YAML case files
  libcli11-dev                                    # command-line parsing
  zlib1g-dev                                      # .stl.gz hulls
  libgtest-dev libgmock-dev                       # tests
  libssl-dev                                      # token hashing (SHA-256)
  nlohmann-json3-dev                              # summary.json and --json output
  prometheus-cpp-dev                              # server metrics endpoint (server/metrics/)
  libcpp-httplib-dev                              # the web monitor's HTTP server (server/http/)
  libjs-chart.js                                  # the web monitor's charts, served from /usr/share/javascript
  chromium                                        # the browser tests (tests/integration/browser_*), headless
  fonts-dejavu-core                               # text in their screenshots (a chromium Recommends, not Depends)
  universal-ctags                                 # tests/repo/size_limits_test.sh
  dpkg-dev                                        # dpkg-shlibdeps: the .deb's Depends (cmake/packaging.cmake)
  help2man                                        # the package's seaprop.1, from seaprop --help
  clang libclang-rt-14-dev                        # scripts/fuzz.sh: libFuzzer, ASan + UBSan runtimes
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
sudo_cmd=""
[ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo_cmd apt-get update -qq
$sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
