#!/usr/bin/env bash
# Installs, from Debian's packages, everything Skate needs to build, test and benchmark.
# Idempotent: when every package is present it only checks (well under a second) and exits.
set -euo pipefail

# JavaScript from npm, exactly as each committed lockfile pins it: the replay page's (three.js,
# uPlot, esbuild, puppeteer-core; web/, docs/view.md) and the upstream ROS 2 message
# definitions the IDL is checked against (tests/ros2_msgdefs/, docs/ros2.md). npm ci when a
# folder's node_modules is missing or older than its lockfile. puppeteer-core never downloads a
# browser (the tests drive Debian's chromium).
install_web_deps() {
  local top dir
  top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
  for dir in "$top/web" "$top/tests/ros2_msgdefs"; do
    if [[ -d "$dir/node_modules" && ! "$dir/package-lock.json" -nt "$dir/node_modules" ]]; then
      continue
    fi
    command -v npm > /dev/null || { echo "install-deps: npm is missing (Node.js 18+)" >&2; return 1; }
    echo "install-deps: npm ci in $dir" >&2
    (cd "$dir" && PUPPETEER_SKIP_DOWNLOAD=1 npm ci --no-audit --no-fund --loglevel=error)
    touch "$dir/node_modules"
  done
}

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev libbullet-dev liburdfdom-dev liboctomap-dev liborocos-kdl-dev
  libfastrtps-dev libfastcdr-dev fastddsgen fastdds-tools
  libtinyxml2-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev libalglib-dev
  libxml2-utils gnuplot-nox clang-14 libclang-rt-14-dev clang-format openssl iproute2
  nlohmann-json3-dev jq
  libcpp-httplib-dev
  slurm-wlm munge
  chromium
)

missing=()
for p in "${packages[@]}"; do
  status=$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null || true)
  [[ "$status" == "install ok installed" ]] || missing+=("$p")
done

if [[ ${#missing[@]} -eq 0 ]]; then
  echo "install-deps: all ${#packages[@]} packages present" >&2
  install_web_deps
  exit 0
fi

echo "install-deps: installing ${#missing[@]} missing packages: ${missing[*]}" >&2
sudo_cmd=()
if [[ $(id -u) -ne 0 ]]; then sudo_cmd=(sudo); fi
export DEBIAN_FRONTEND=noninteractive
# A fresh machine has no package lists; refresh them when they are absent or older than a day.
lists=(/var/lib/apt/lists/*_Packages)
if [[ ! -e "${lists[0]}" ]] || [[ -n $(find /var/lib/apt/lists -maxdepth 1 -name '*_Packages' -mmin +1440 -print -quit) ]]; then
  "${sudo_cmd[@]}" apt-get update -q
fi
if ! "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"; then
  # The lists may be stale even if recent: refresh once and retry.
  "${sudo_cmd[@]}" apt-get update -q
  "${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
fi
install_web_deps
echo "install-deps: done" >&2
