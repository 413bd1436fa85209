#!/usr/bin/env bash
# The README's two set-up commands, for a fresh Debian machine:
#   bash setup.sh run    install what is missing, build in Release, run train_pendulum with defaults
#   bash setup.sh test   install what is missing, build in Release in build-test/ (clang++ when it works), run the test suite
# Extra: bash setup.sh sanitize   the same tests built with -fsanitize=address,undefined
#        bash setup.sh paper      the paper's four figures (docs/figures) and docs/results.json / results.md
set -euo pipefail
cd "$(dirname "$0")"
mode=${1:-}
case "$mode" in run|test|sanitize|paper) ;; *) echo "usage: bash setup.sh run|test|sanitize|paper" >&2; exit 2 ;; esac

need=()
pkgs=(cmake g++ make libeigen3-dev libbullet-dev)
[ "$mode" = test ] && pkgs+=(clang-format)  # ctest repo/clang_format: the tree follows .clang-format
for pkg in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$pkg" 2>/dev/null | grep -q "install ok installed" || need+=("$pkg")
done
if [ ${#need[@]} -gt 0 ]; then
  echo "installing missing packages: ${need[*]}"
  sudo_cmd=""
  [ "$(id -u)" -eq 0 ] || sudo_cmd="sudo"
  $sudo_cmd apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo_cmd apt-get install -y -qq "${need[@]}"
fi

jobs=$(nproc)

# The Release tests are built with clang++ when it works here: it compiles our Eigen-heavy templates faster
# than g++ 12 (nine heaviest units: 228 CPU s against 397), which keeps .ci/run shorter. The main job and the
# sanitizer build keep the default compiler (the README's figures were measured with it; sanitized by clang 14,
# the pendulum experiment test alone ran 199 s, the whole g++-sanitized suite about 30 s). An existing build
# directory keeps its compiler.
test_cxx() {  # $1: build directory
  local dir=$1 probe
  [ -f "$dir/CMakeCache.txt" ] && return 0
  command -v clang++ >/dev/null 2>&1 || return 0
  probe=$(mktemp -d)
  if echo 'int main() { return 0; }' | clang++ -std=c++20 -x c++ - -o "$probe/a.out" >/dev/null 2>&1 &&
     "$probe/a.out"; then
    echo "-DCMAKE_CXX_COMPILER=clang++"
  fi
  rm -rf "$probe"
}
case "$mode" in
  run)
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMINNORM_EXPORT_NATIVE=ON >/dev/null
    cmake --build build -j"$jobs" --target train_pendulum
    ./build/train_pendulum
    ;;
  paper)
    cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DMINNORM_EXPORT_NATIVE=ON >/dev/null
    cmake --build build -j"$jobs" --target reproduce_paper
    commit=$(git rev-parse --short HEAD 2>/dev/null || echo unknown)
    git diff --quiet HEAD 2>/dev/null || commit="$commit+changes"
    ./build/reproduce_paper --commit "$commit" --out docs --runs out/paper
    ;;
  test)
    cmake -S . -B build-test -DCMAKE_BUILD_TYPE=Release -DMINNORM_EXPORT_NATIVE=ON $(test_cxx build-test) >/dev/null
    cmake --build build-test -j"$jobs"
    ctest --test-dir build-test --output-on-failure -j"$jobs"
    ;;
  sanitize)
    # Sanitized code is slow: the slow learning tests are left to the Release run above.
    # -O1 without debug info: a quicker build that still runs the learning tests at a usable speed.
    cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="-O1" -DMINNORM_SANITIZE=ON \
      -DMINNORM_TEST_PCH=OFF -DMINNORM_NATIVE=OFF -DMINNORM_BUILD_APPS=OFF >/dev/null
    cmake --build build-sanitize -j"$jobs"
    ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
      ctest --test-dir build-sanitize --output-on-failure -j"$jobs" -LE slow -E packaging
    ;;
esac
