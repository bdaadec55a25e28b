#!/usr/bin/env bash
# bootstrap.sh -- idempotent set-up of scoursph on a Debian/Ubuntu machine.
#
#   1. system packages (as root, only when something is missing), installed non-interactively
#      with apt-get: the build's libhdf5-dev, pkg-config, build-essential, python3-venv,
#      python3-dev, and slurm-wlm and munge, whose daemons the SLURM test starts as a
#      single-node cluster (tests/workflow/test_slurm.py; without root they are not installed
#      and that test is skipped, except under CI=true, where it fails);
#   2. the virtual environment .venv (python3 -m venv), recreated when it is broken;
#   3. `pip install -e '.[test,workflow]'`, which compiles the C core into the cffi extension and
#      installs the test tools and Snakemake (with its SLURM executor plugin) for the workflow.
#
# A stamp file (.venv/.scoursph-bootstrap) makes a repeated run quick: step 3 is redone only
# when core/*.c, core/*.h, pyproject.toml, setup.py or python/scoursph/_build.py are newer
# than the stamp, or when the extension no longer imports.
# Environment: VENV (default .venv), PYTHON (default python3).
set -euo pipefail
cd "$(dirname "$0")/.."

ROOT=$(pwd -P)
VENV=${VENV:-.venv}
[[ $VENV = /* ]] || VENV="$ROOT/$VENV"
PYTHON=${PYTHON:-python3}
STAMP="$VENV/.scoursph-bootstrap"
BUILD_INPUTS=(core/*.c core/*.h pyproject.toml setup.py python/scoursph/_build.py)
BUILD_PACKAGES=(libhdf5-dev pkg-config build-essential python3-venv python3-dev)
SLURM_PACKAGES=(slurm-wlm munge)

say() { echo "bootstrap: $*"; }

up_to_date() {
    [ -f "$STAMP" ] || return 1
    [ -z "$(find "${BUILD_INPUTS[@]}" -newer "$STAMP" 2>/dev/null)" ] || return 1
    (cd / && "$VENV/bin/python" -c "import scoursph._core") >/dev/null 2>&1 || return 1
    [ -x "$VENV/bin/snakemake" ]
}

# What the build needs from the system, one word per missing piece.
missing_system() {
    { command -v pkg-config >/dev/null 2>&1 && pkg-config --exists hdf5; } || echo hdf5
    command -v cc >/dev/null 2>&1 && [ -e /usr/include/stdio.h ] || echo compiler
    "$PYTHON" -c "import ensurepip, venv" >/dev/null 2>&1 || echo venv
    "$PYTHON" -c "import os, sysconfig; assert os.path.exists(os.path.join(sysconfig.get_paths()['include'], 'Python.h'))" \
        >/dev/null 2>&1 || echo python-headers
}

# The daemons and commands of the SLURM test's cluster: "slurm" when one is missing.
missing_slurm() {
    local c
    for c in munged mungekey slurmctld slurmd sbatch srun squeue scontrol scancel; do
        command -v "$c" >/dev/null 2>&1 || [ -x "/usr/sbin/$c" ] || { echo slurm; return 0; }
    done
}

# $1: the build's missing pieces (missing_system), $2: "slurm" or empty.  As root, one apt-get
# installs the packages of both; otherwise a missing build piece stops here and missing SLURM
# packages only leave the SLURM test skipped.
install_system() {
    local build=$1 slurm=$2 pkgs=()
    [ -z "$build" ] || pkgs+=("${BUILD_PACKAGES[@]}")
    [ -z "$slurm" ] || pkgs+=("${SLURM_PACKAGES[@]}")
    [ ${#pkgs[@]} -gt 0 ] || return 0
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then
        say "missing: $build$slurm -> installing ${pkgs[*]} with apt-get"
        export DEBIAN_FRONTEND=noninteractive
        apt-get update -q
        apt-get install -y -q --no-install-recommends "${pkgs[@]}" </dev/null
        return 0
    fi
    if [ -n "$build" ]; then
        say "missing: $build" >&2
        say "install them first, e.g. as root: apt-get install ${BUILD_PACKAGES[*]}" \
            "${slurm:+(and ${SLURM_PACKAGES[*]} for the SLURM test)}" >&2
        exit 1
    fi
    say "missing: ${SLURM_PACKAGES[*]} (installed only as root with apt-get): the SLURM test" \
        "(pytest -m slurm) is skipped; as root: apt-get install ${SLURM_PACKAGES[*]}" >&2
}

make_venv() {
    if [ -x "$VENV/bin/python" ] && "$VENV/bin/python" -m pip --version >/dev/null 2>&1; then
        return 0
    fi
    [ -e "$VENV" ] && say "$VENV is broken (no working pip): recreating it"
    rm -rf "$VENV"
    say "creating $VENV with $PYTHON -m venv"
    "$PYTHON" -m venv "$VENV"
}

SLURM_MISSING=$(missing_slurm)
if up_to_date; then
    install_system "" "$SLURM_MISSING"
    say "up to date ($STAMP)"
    exit 0
fi
install_system "$(missing_system | tr '\n' ' ')" "$SLURM_MISSING"
make_venv
say "pip install -e '.[test,workflow]' (compiles the C core)"
"$VENV/bin/python" -m pip install --disable-pip-version-check -q -e '.[test,workflow]'
(cd / && "$VENV/bin/python" -c "import scoursph._core")
"$VENV/bin/snakemake" --version >/dev/null
date -u +%Y-%m-%dT%H:%M:%SZ > "$STAMP"
say "done"
