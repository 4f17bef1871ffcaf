#!/usr/bin/env bash
# Installs the Debian packages ascat needs, only those that are missing.
# Idempotent and quiet when everything is present; exits non-zero with a clear
# message when a package cannot be installed.
#
#   scripts/install-deps.sh        the build, the tests, `make test-sanitize`
#                                  (g++'s ASan/UBSan runtimes come with g++)
#   scripts/install-deps.sh fuzz   the same plus clang and its libFuzzer,
#                                  ASan and UBSan runtimes (`make fuzz`)
#
# Chromium (the browser test of `ascat render --html`) is installed on a
# best-effort basis: when it cannot be installed, the script says so and goes
# on, and that one test reports itself skipped with the reason.  Everything
# else is required.
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libgmp-dev libmpfr-dev libcgal-dev libeigen3-dev
  libboost-graph-dev libboost-program-options-dev
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  nlohmann-json3-dev
  libboost-mpi-dev libopenmpi-dev openmpi-bin
  graphviz gnuplot-nox
  python3 python3-dev pybind11-dev python3-pytest
)
optional=(chromium)
for group in "$@"; do
  case "$group" in
    # libclang-rt-14-dev holds libclang_rt.fuzzer/asan/ubsan (only
    # recommended by clang, so named here); libfuzzer-14-dev is the
    # stand-alone libFuzzer.a and FuzzedDataProvider.h.
    fuzz) packages+=(clang clang-14 libclang-rt-14-dev libfuzzer-14-dev) ;;
    *) echo "install-deps: unknown group '$group' (known: fuzz)" >&2; exit 2 ;;
  esac
done

# install LABEL PACKAGE...: installs those of the packages that are missing;
# returns non-zero (after a message) when that fails.
install() {
  local label="$1"; shift
  local missing=()
  for p in "$@"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "install-deps: installing missing Debian packages ($label): ${missing[*]}" >&2
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1; then sudo="sudo"; else
      echo "install-deps: not root and no sudo; please install: ${missing[*]}" >&2
      return 1
    fi
  fi
  export DEBIAN_FRONTEND=noninteractive
  if [ -z "${apt_updated:-}" ]; then
    if ! $sudo apt-get update -qq >/dev/null; then
      echo "install-deps: 'apt-get update' failed; cannot install ${missing[*]}" >&2
      return 1
    fi
    apt_updated=1
  fi
  if ! $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null; then
    echo "install-deps: 'apt-get install' failed for: ${missing[*]}" >&2
    return 1
  fi
}

install required "${packages[@]}" || exit 1
if ! install optional "${optional[@]}"; then
  echo "install-deps: going on without ${optional[*]}: the browser test of 'ascat render --html' will report itself skipped" >&2
fi
