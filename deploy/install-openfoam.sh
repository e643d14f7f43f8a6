#!/usr/bin/env bash
# Installs OpenFOAM v1912 (Debian 12 packages) and the source headers the
# actuatorDiskPropeller plugin (openfoam/) is compiled against.
#
#   deploy/install-openfoam.sh [HEADER_DIR]       (default /opt/seaprop/openfoam-src)
#
# 1. apt-get installs openfoam, libopenfoam, openfoam-examples and an MPI
#    runtime (the packages ship no headers).
# 2. The headers come from Debian's source package. The machine's apt sources
#    have no deb-src entry, and this script must not add one: it copies
#    /etc/apt/sources.list.d/debian.sources with `Types: deb-src` into a
#    private apt directory and runs `apt-get source --download-only` against
#    that alone. Only the folders the plugin needs are extracted, and each
#    library's lnInclude folder (flat symlinks to its headers, as wmake's
#    wmakeLnInclude builds them) is made here, so no wmake is needed.
#
# Idempotent: with the packages installed and HEADER_DIR/.complete present a
# second run only checks and returns (well under a second). Works as root;
# otherwise uses sudo for apt-get install.
#
# Prints the value to pass to cmake as -DSEAPROP_OPENFOAM_SOURCE_DIR.
set -euo pipefail

header_dir="${1:-/opt/seaprop/openfoam-src}"
packages=(openfoam libopenfoam openfoam-examples openmpi-bin)

# The libraries the plugin (and a moving-mesh-aware plugin) includes from.
# Each becomes HEADER_DIR/src/<lib> with its lnInclude.
source_libs=(
  OpenFOAM OSspecific/POSIX finiteVolume meshTools fvOptions
  dynamicMesh dynamicFvMesh sixDoFRigidBodyMotion fileFormats surfMesh
)

sudo_cmd=""
[ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"

is_installed() {
  dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"
}

install_packages() {
  local missing=() p
  for p in "${packages[@]}"; do is_installed "$p" || missing+=("$p"); done
  if [ ${#missing[@]} -eq 0 ]; then
    echo "install-openfoam: packages present (${packages[*]})"
    return
  fi
  echo "install-openfoam: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -qq
  $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# wmakeLnInclude's rule: every header-like file below a library's folder,
# linked flat into <lib>/lnInclude (relative links, so the tree can move).
make_lninclude() {
  local lib="$1"
  mkdir -p "$lib/lnInclude"
  (cd "$lib/lnInclude" &&
    find .. -path ../lnInclude -prune -o -path ../Make -prune -o -type f \
      \( -name '*.H' -o -name '*.h' -o -name '*.hpp' -o -name '*.C' -o -name '*.cxx' \
      -o -name '*.type' \) -printf '../%P\0' | xargs -0 -r ln -sf -t .)
}

fetch_headers() {
  if [ -f "$header_dir/.complete" ]; then
    echo "install-openfoam: headers present in $header_dir"
    return
  fi
  command -v apt-get >/dev/null || { echo "install-openfoam: apt-get not found" >&2; exit 1; }
  local system_sources=/etc/apt/sources.list.d/debian.sources
  [ -r "$system_sources" ] || { echo "install-openfoam: $system_sources not readable" >&2; exit 1; }

  apt_dir="$(mktemp -d /tmp/seaprop-openfoam-apt.XXXXXX)"  # global: the EXIT trap reads it
  trap 'rm -rf "$apt_dir"' EXIT
  mkdir -p "$apt_dir/sources" "$apt_dir/lists/partial" "$apt_dir/archives/partial"
  sed 's/^Types:.*/Types: deb-src/' "$system_sources" >"$apt_dir/sources/debian-src.sources"
  # Every option points apt at the private directory: the machine's own
  # sources, lists and state are read by nothing below and changed by nothing.
  local apt_opts=(
    -o Dir::Etc::SourceList=/dev/null
    -o Dir::Etc::SourceParts="$apt_dir/sources"
    -o Dir::State::Lists="$apt_dir/lists"
    -o Dir::Cache::Archives="$apt_dir/archives"
    -o Dir::Cache::pkgcache="" -o Dir::Cache::srcpkgcache=""
  )
  # As root apt downloads as _apt, which cannot write the private mktemp dir
  [ "$(id -u)" -ne 0 ] || apt_opts+=(-o APT::Sandbox::User=root)
  echo "install-openfoam: fetching the openfoam source package (private apt config in $apt_dir)"
  apt-get "${apt_opts[@]}" update -qq
  (cd "$apt_dir" && apt-get "${apt_opts[@]}" source --download-only -qq openfoam)
  local tarballs=("$apt_dir"/openfoam_*.orig.tar.*)
  local orig="${tarballs[0]}"
  [ -f "$orig" ] || { echo "install-openfoam: no openfoam orig tarball downloaded" >&2; exit 1; }

  local staging="$header_dir.partial"
  rm -rf "$staging"
  mkdir -p "$staging"
  # Members by pattern: the tarball's top folder name is not assumed.
  local members=() lib
  for lib in "${source_libs[@]}"; do members+=("*/src/$lib/*"); done
  echo "install-openfoam: extracting ${source_libs[*]} from $(basename "$orig")"
  tar -xf "$orig" -C "$staging" --strip-components=1 --wildcards "${members[@]}"
  for lib in "${source_libs[@]}"; do make_lninclude "$staging/src/$lib"; done
  echo "$(basename "$orig")" >"$staging/.complete"
  rm -rf "$header_dir"
  mv "$staging" "$header_dir"
}

install_packages
fetch_headers
echo "install-openfoam: SEAPROP_OPENFOAM_SOURCE_DIR=$header_dir"
