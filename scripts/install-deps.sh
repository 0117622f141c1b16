#!/usr/bin/env bash
# Installs the Debian packages dtec needs to build, test and benchmark.
# Idempotent: packages already present are left alone and nothing is
# downloaded when everything is installed. Debian packages only (apt-get).
#
#   scripts/install-deps.sh            the build, test and benchmark packages
#   scripts/install-deps.sh PKG...     only the named packages (same checks),
#                                      e.g. scripts/slurm-local.sh's slurm-wlm
set -euo pipefail

packages=(
  build-essential cmake pkg-config
  libeigen3-dev        # linear algebra (nn, model)
  libboost-dev         # Boost.Math's noncentral chi-square (Rician fading, model)
  libtomlplusplus-dev  # configuration files
  nlohmann-json3-dev   # JSON in and out
  libcli11-dev         # command line
  libfmt-dev libspdlog-dev  # formatting and logging
  libgtest-dev libgmock-dev # tests
  libbenchmark-dev     # benchmarks
  gnuplot-nox          # figures of `dtec reproduce` (PNG via cairo, SVG)
  clang-14             # make test-sanitize, make fuzz (libFuzzer is clang's)
  libclang-rt-14-dev   # ASan, UBSan and libFuzzer runtimes for clang 14
  llvm-14              # llvm-symbolizer: file:line in sanitizer reports
  pybind11-dev         # the Python module dtec (python/, docs/python.md)
  python3-numpy        # its arrays (observations, actions, info)
  python3-pytest       # its tests, run by ctest (python/tests)
  # `pip install --no-build-isolation .` (pyproject.toml, setup.py) into a
  # venv, offline: pip, the setuptools backend and its bdist_wheel, and
  # `python3 -m venv` (python/tests/test_pip_install.py does all of it)
  python3-pip python3-setuptools python3-wheel python3-venv
  python3-torch        # examples/python/ddpg_torch.py and its test
  libopenblas0-pthread # the BLAS python3-torch and NumPy load
  # dtec-channel-ns3 (`dtec channel generate`): ns-3.37's 3GPP TR 38.901
  # channel; ns3 has its CMake package, libgsl-dev what ns3-mobility links
  libns3-dev ns3 libgsl-dev
  libcpp-httplib-dev   # `dtec serve`'s HTTP status endpoints (/metrics, /healthz, /readyz)
  # `dtec serve`'s gRPC service: proto/dtec/v1 compiled at build time by
  # protoc and grpc_cpp_plugin, linked with libprotobuf and libgrpc++
  libgrpc++-dev libprotobuf-dev protobuf-compiler protobuf-compiler-grpc
  openssl              # the CLI that makes the serve tests' TLS certificates
  prometheus           # promtool and the Prometheus server its metrics tests scrape with
)
if [ $# -gt 0 ]; then
  packages=("$@")
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install-deps: installing missing Debian packages: ${missing[*]}"
if ! command -v apt-get >/dev/null 2>&1; then
  echo "install-deps: apt-get not found; install these packages by hand: ${missing[*]}" >&2
  exit 1
fi
sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    sudo_cmd=(sudo)
  else
    echo "install-deps: not root and no sudo; install these packages by hand: ${missing[*]}" >&2
    exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
if ! "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"; then
  echo "install-deps: first install attempt failed; refreshing package lists" >&2
  "${sudo_cmd[@]}" apt-get update
  if ! "${sudo_cmd[@]}" apt-get install -y --no-install-recommends "${missing[@]}"; then
    echo "install-deps: could not install: ${missing[*]} (see apt-get output above)" >&2
    exit 1
  fi
fi
echo "install-deps: done"
