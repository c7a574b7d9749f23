#!/usr/bin/env bash
# Installs crplan's dependencies from Debian's packages:
#   scripts/install-deps.sh          everything: building, the tests, the fuzzers, the Python module
#   scripts/install-deps.sh --build  only what building and running the `crplan` command needs (the
#                                    main job, scripts/demo.sh): about half the packages and the bytes
# Idempotent: packages already present are skipped, and apt-get is only run when something is missing.
set -euo pipefail

build=(
  build-essential cmake pkg-config
  libompl-dev                     # planners, state spaces, benchmarking
  libfcl-dev libccd-dev           # collision and distance queries
  liboctomap-dev                  # voxel maps
  libdynamicedt3d-dev             # OctoMap's distance transform: the potentials' distance fields
  libeigen3-dev libboost-dev libboost-serialization-dev libboost-filesystem-dev libboost-system-dev
  libyaml-cpp-dev                 # robot, scene and benchmark files
  libassimp-dev                   # mesh obstacles (STL, ASCII and binary)
  libcli11-dev                    # command-line parsing
  nlohmann-json3-dev              # JSON output
  libcairo2-dev                   # pictures (PNG/SVG/PDF)
  libjs-three                     # three.js r111, inlined into the 3-D viewer pages (crplan view)
  libjs-chart.js                  # Chart.js 3.9, inlined into the benchmark report pages (crplan benchmark)
  libsdl2-dev                     # live joysticks and the live window of crplan teleop
)
tests=(
  ompl-demos                      # ompl_benchmark_statistics: crplan benchmark's Planner Arena database
  python3-matplotlib              # ompl_benchmark_statistics --plot (benchmark PDFs); examples/python_workspace.py
  chromium                        # the viewer tests open the pages in headless Chromium (tests/browser/)
  xvfb                            # the live window's test runs under a virtual X server (xvfb-run)
  libgtest-dev libgmock-dev       # unit tests
  libbenchmark-dev                # micro-benchmarks
  clang-14 libclang-rt-14-dev     # the fuzzers (scripts/fuzz.sh): Clang, its ASan/UBSan and libFuzzer runtimes
  libomp-14-dev                   # Clang's OpenMP, for the planners in the fuzz build
  slurm-wlm munge                 # the --slurm tests' private single-node cluster (tests/slurm/)
  pybind11-dev python3-dev        # the crplan Python module (python/), for Debian's /usr/bin/python3
  python3-numpy                   # its arrays in and out
  python3-pytest                  # its tests (ctest runs them)
  python3-mypy                    # the typed example's check (mypy --strict, python/tests/)
  python3-venv python3-pip python3-setuptools python3-wheel  # the `pip install .` test (pyproject.toml)
)

packages=("${build[@]}")
case "${1:-}" in
  --build) ;;
  "") packages+=("${tests[@]}") ;;
  *) echo "usage: $0 [--build]" >&2; exit 2 ;;
esac

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
