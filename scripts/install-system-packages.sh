#!/usr/bin/env bash
# Install the Debian packages the build needs, only those that are missing.
#   scripts/install-system-packages.sh book   # Python, venv, Node/npm, EGL/Mesa for headless VTK
#   scripts/install-system-packages.sh test   # the same plus Chromium for the browser test
set -euo pipefail
want=()
have_lib() { ldconfig -p 2>/dev/null | grep -q "$1"; }
command -v python3 >/dev/null || want+=(python3)
python3 -c "import venv, ensurepip" 2>/dev/null || want+=(python3-venv)
command -v npm >/dev/null || want+=(nodejs npm)
have_lib 'libEGL.so.1' || want+=(libegl1)
have_lib 'libEGL_mesa.so.0' || want+=(libegl-mesa0)
ls /usr/lib/*/dri/swrast_dri.so /usr/lib/*/dri/llvmpipe_dri.so >/dev/null 2>&1 || want+=(libgl1-mesa-dri)
have_lib 'libGL.so.1' || want+=(libgl1)
have_lib 'libXrender.so.1' || want+=(libxrender1)
if [ "${1:-book}" = test ]; then
  command -v chromium >/dev/null || want+=(chromium)
  command -v chromedriver >/dev/null || want+=(chromium-driver)
fi
[ ${#want[@]} -eq 0 ] && exit 0
echo "Installing missing system packages: ${want[*]}"
sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "error: need root (or sudo) to apt-get install ${want[*]}" >&2; exit 1; }
  sudo=sudo
fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${want[@]}" >/dev/null
