#!/usr/bin/env bash
# Creates .venv with the pinned Python test/driver dependencies (idempotent, fast when present),
# installs this checkout's Python package gearwearpy (python/) into it in editable mode and makes
# sure xmllint (Debian libxml2-utils) is installed. libcosimpy: the Open Simulation Platform's
# co-simulation engine (libcosim), used by the FMI 2.0 / SSP tests. scipy + scikit-fem: the FE
# reference of the tooth compliance (scripts/fe_tooth.py; its cantilever check runs in the tests).
# ecospy: the ecos co-simulation engine, for the drivetrain example's comparison (needs libtbb12).
set -euo pipefail
cd "$(dirname "$0")/.."
REQS="fmpy==0.3.32 pytest==9.2.0 numpy==2.4.6 matplotlib==3.11.2 libcosimpy==0.0.6 dask==2026.11.0 distributed==2026.11.0 pyarrow==26.0.1 bokeh==3.9.2 scipy==1.17.1 scikit-fem==12.0.2 ecospy==0.7.2"
STAMP=.venv/.gearwear-reqs
if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
if [ "$(cat "$STAMP" 2>/dev/null)" != "$REQS" ]; then
    .venv/bin/python -m pip install --quiet --disable-pip-version-check $REQS
    echo "$REQS" > "$STAMP"
fi
# editable install of python/ (the dependencies are the pinned REQS above); redone when the venv's
# gearwearpy is not this checkout's
if [ "$(.venv/bin/python -c 'import gearwearpy.paths as p; print(p.ROOT)' 2>/dev/null)" != "$PWD" ]; then
    .venv/bin/python -m pip install --quiet --disable-pip-version-check --no-deps -e python
fi
# Debian packages: xmllint (schema checks of the tests), libtbb12 (the ecos engine of ecospy) and
# GNU time (the paired timing of gearwearpy.paired_time)
missing=()
command -v xmllint >/dev/null 2>&1 || missing+=(libxml2-utils)
[ -x /usr/bin/time ] || missing+=(time)
{ ldconfig -p 2>/dev/null || /sbin/ldconfig -p 2>/dev/null; } | grep -q "libtbb.so.12" || missing+=(libtbb12)
if [ ${#missing[@]} -gt 0 ]; then
    if [ "$(id -u)" = 0 ]; then
        apt-get update -qq >/dev/null
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq "${missing[@]}" >/dev/null
    else
        echo "setup_venv.sh: missing Debian packages ${missing[*]} (install them as root)" >&2
        exit 1
    fi
fi
