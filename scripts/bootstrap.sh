# Sourced by scripts/demo and scripts/test: installs what is missing (Debian packages, the
# harness's Python venv), then configures and builds. Idempotent and quiet when all is there.
set -euo pipefail
NUSSELT_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$NUSSELT_ROOT"
BUILD_DIR="${NUSSELT_BUILD_DIR:-$NUSSELT_ROOT/build}"
VENV_DIR="$NUSSELT_ROOT/.venv"

say() { printf '\033[1m[nusselt]\033[0m %s\n' "$*"; }

install_debian_packages() {
  local wanted missing=()
  wanted=$(sed -e 's/#.*//' -e '/^\s*$/d' scripts/debian-packages.txt)
  for pkg in $wanted; do
    dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || missing+=("$pkg")
  done
  [ ${#missing[@]} -eq 0 ] && return
  say "installing Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    sudo=sudo
  fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

install_python_venv() {
  # Debian's interpreter, so that the venv is the same on every fresh machine.
  local python=/usr/bin/python3 stamp="$VENV_DIR/.requirements.sha256" want
  [ -x "$python" ] || python=python3
  want=$(sha256sum harness/requirements.txt | cut -d' ' -f1)
  if [ -x "$VENV_DIR/bin/python" ] && [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then return; fi
  say "creating the harness venv in .venv (harness/requirements.txt)"
  rm -rf "$VENV_DIR"
  "$python" -m venv "$VENV_DIR"
  "$VENV_DIR/bin/python" -m pip install -q --disable-pip-version-check -r harness/requirements.txt
  echo "$want" >"$stamp"
}

build() {
  if [ ! -f "$BUILD_DIR/build.ninja" ]; then
    say "configuring $BUILD_DIR"
    cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE="${NUSSELT_BUILD_TYPE:-RelWithDebInfo}" >/dev/null
  fi
  say "building"
  cmake --build "$BUILD_DIR" -- -j"$(nproc)"
}

install_debian_packages
install_python_venv
build
