# Shared by the quick-start scripts: install what is missing, configure, build.
# Sourced, not run. Works as root on a fresh Debian 12 (sudo is used when not root).
set -euo pipefail

PCL_IBS_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
PCL_IBS_BUILD="${PCL_IBS_BUILD:-$PCL_IBS_ROOT/build}"

# Debian packages the build, the tests and the demo need.
PCL_IBS_PACKAGES=(build-essential cmake ccache pkg-config libpcl-dev libqhull-dev libeigen3-dev
  libboost-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev xvfb xauth
  libgl1-mesa-dri pcl-tools libopencv-dev libembree-dev libsqlite3-dev libopenmpi-dev openmpi-bin
  libcgal-dev libtbb-dev doxygen graphviz)

ensure_packages() {
  local missing=()
  for p in "${PCL_IBS_PACKAGES[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  echo "[setup] installing: ${missing[*]}"
  local sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}"
}

# configure_and_build [TARGET...]: configure, then build the given targets (all without any).
configure_and_build() {
  cmake -S "$PCL_IBS_ROOT" -B "$PCL_IBS_BUILD" -DCMAKE_BUILD_TYPE=Release >/dev/null
  local targets=()
  for t in "$@"; do targets+=(--target "$t"); done
  local log="$PCL_IBS_BUILD/build.log"
  cmake --build "$PCL_IBS_BUILD" -j"$(nproc)" "${targets[@]}" 2>&1 | tee "$log"
  # The project's own code builds warning-free (CMakeLists.txt: PCL_IBS_WARNING_FLAGS). A fresh
  # build directory (CI's clean clone) compiles every file, and ccache replays a cached
  # compile's warnings, so it sees all of them; an incremental build sees those of the files it
  # recompiles. System headers (/usr/...) are not ours.
  if [ "${PCL_IBS_WARNINGS_FATAL:-0}" = 1 ] && grep -E ': warning:' "$log" | grep -qv '^/usr/'; then
    echo "[build] warnings in the project's own code (PCL_IBS_WARNINGS_FATAL=1):" >&2
    grep -E ': warning:' "$log" | grep -v '^/usr/' | sort -u >&2
    return 1
  fi
}

# timed NAME COMMAND...: runs the command, then says how long it took.
timed() {
  local name=$1 start=$SECONDS
  shift
  "$@"
  echo "[time] $name: $((SECONDS - start)) s"
}

# relations_model WHO: MODEL is the PDDB model scripts/relations.sh trains (or MODEL as given);
# without it, WHO says so and the script stops.
relations_model() {
  MODEL="${MODEL:-${PCL_IBS_OUT:-$PCL_IBS_ROOT/out}/relations/pddb.yml}"
  [ -f "$MODEL" ] || { echo "$1: no model at $MODEL (run scripts/relations.sh first)" >&2; exit 1; }
}

# on_display SCREEN COMMAND...: runs a command that draws on an X server of its own (Xvfb,
# SCREEN e.g. 1280x1024x24). -noreset: by default Xvfb resets when its last client leaves, and a
# client that connects during the reset is dropped; VTK opens a connection for each render
# window, so a command drawing several pictures one after the other (or two commands on one
# server) aborted now and then with "bad X server connection". The search for a free display
# starts at one of this shell's own (xvfb-run -a starts at :99 for every caller).
on_display() {
  local screen=$1
  shift
  xvfb-run -a -n "$((200 + 8 * ($$ % 500)))" -s "-screen 0 $screen -noreset -nolisten tcp" "$@"
}

# split_setting: SPLIT=on|off (default off) for the scripts that segment unlabelled scans
# (--split-touching); SUFFIX is _split when on, so both settings' outputs stand side by side.
split_setting() {
  SPLIT="${SPLIT:-off}"
  [ "$SPLIT" = on ] || [ "$SPLIT" = off ] || { echo "SPLIT must be on or off" >&2; exit 1; }
  SUFFIX=""
  [ "$SPLIT" = off ] || SUFFIX=_split
}
