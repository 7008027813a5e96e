#!/usr/bin/env bash
# Installs medea's build and test dependencies from Debian 12's packages (run as root).
# Does nothing when they are all installed already, so scripts can call it every time.
set -euo pipefail

packages=(
  # lld: clang's link-time optimised builds link with it (cmake/clang_lto_linker.cmake)
  build-essential cmake ninja-build pkg-config clang lld
  capnproto libcapnp-dev libzstd-dev libfmt-dev catch2 libcli11-dev libtomlplusplus-dev
  # medea sweep --slurm and its test (tests/slurm: a single-node cluster on localhost), medea
  # plot (gnuplot's pngcairo and svg terminals), the plot test's SVG check (xmllint)
  slurm-wlm munge gnuplot-nox libxml2-utils
  # medea view's page (zlib for its gzip blobs); the page's unit tests (node) and its browser
  # test (Debian's Chromium, driven by playwright-core from viewer/package-lock.json)
  zlib1g-dev chromium
  # bench/bench_view.sh times commands with /usr/bin/time
  time
  # medea export's SQLite databases (libsqlite3-dev); its test reads them with the real clients:
  # sqlite3, pandas, and Biopython for the Newick trees
  libsqlite3-dev sqlite3 python3-pandas python3-biopython
  # medea genomes --pca: the eigensolver of the genomes' covariance (replay/genome_space.cpp);
  # tests/cli/analysis_cli_tests.sh reads its and medea consensus's tables with pandas
  libeigen3-dev
  # R reads our exports (RSQLite for the databases, read.csv for the CSVs): the tutorial's R
  # block runs in tests/cli/tutorial_tests.sh so that it cannot rot
  r-base-core r-cran-rsqlite
)
# node and npm: Debian's, unless a node is already installed (its own npm comes with it).
command -v node > /dev/null || packages+=(nodejs npm)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  if [ "$(id -u)" -ne 0 ]; then
    echo "install_deps: missing packages: ${missing[*]}; run as root (or: sudo $0)" >&2
    exit 1
  fi
  echo "install_deps: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The browser test's driver, at the version the lock file pins (no browser download: it drives
# Debian's /usr/bin/chromium).
viewer_dir="$(dirname "$0")/../viewer"
if [ ! -d "$viewer_dir/node_modules/playwright-core" ]; then
  echo "install_deps: npm ci in viewer/ (playwright-core)"
  (cd "$viewer_dir" && npm ci --no-audit --no-fund --loglevel=error)
fi
