# Sourced by scripts/run and scripts/test: installs the Debian packages the build needs when any
# is missing. Idempotent and quiet when everything is present.
TEMPUS_PACKAGES=(cmake make g++ pkg-config libgtest-dev libgmock-dev libbenchmark-dev libcli11-dev
  libglm-dev nlohmann-json3-dev zlib1g-dev libopenimageio-dev openimageio-tools libtinyobjloader-dev libglfw3-dev
  libgl1-mesa-dri xvfb xauth help2man xdotool)

tempus_install_deps() {
  local missing=()
  local p
  for p in "${TEMPUS_PACKAGES[@]}" "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# Optional, for the benchmark only: Embree, the ray tracer the benchmark runs beside the renderer
# (bench/embree/, docs/performance.md "Beside a ray tracer"). `bench` builds without it and leaves
# the peer out; scripts/make-perf-plots and scripts/test (for the peer's test) install it.
TEMPUS_BENCH_PACKAGES=(libembree-dev)

tempus_install_bench_deps() {
  tempus_install_deps "${TEMPUS_BENCH_PACKAGES[@]}"
}

# The browser page (scripts/web) and its tests: Debian's emscripten and chromium, node and npm
# (Debian's, unless a node is already on PATH), and web/'s npm packages from its lock file
# (puppeteer-core, which downloads no browser, and pngjs). With --no-tests: emscripten only.
TEMPUS_WEB_PACKAGES=(emscripten)
TEMPUS_WEB_TEST_PACKAGES=(chromium)

tempus_install_web_deps() {
  local packages=("${TEMPUS_WEB_PACKAGES[@]}")
  [ "${1:-}" = "--no-tests" ] || packages+=("${TEMPUS_WEB_TEST_PACKAGES[@]}")
  command -v node >/dev/null || packages+=(nodejs)
  command -v npm >/dev/null || [ "${1:-}" = "--no-tests" ] || packages+=(npm)
  tempus_install_deps "${packages[@]}"
  [ "${1:-}" = "--no-tests" ] && return 0
  if [ ! -f web/node_modules/.package-lock.json ] || [ web/package-lock.json -nt web/node_modules/.package-lock.json ]; then
    echo "installing web/'s npm packages (npm ci)"
    (cd web && npm ci --no-audit --no-fund --loglevel=error >/dev/null)
  fi
}
