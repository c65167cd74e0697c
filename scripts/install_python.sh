#!/usr/bin/env bash
# Installs the Python package (python/) into the repository's .venv (git-ignored), which sees Debian's numpy, h5py,
# matplotlib, xarray, h5netcdf and pandas: Debian's python3 is externally managed (PEP 668), and pip's build
# isolation would need an index. That is
#   /usr/bin/python3 -m venv --system-site-packages .venv
#   .venv/bin/pip install --no-build-isolation --no-index ./python
# and a Jupyter kernel "python3" that runs the venv's interpreter, registered inside the venv, where
# `.venv/bin/python -m nbconvert` finds it before Debian's (not `-m jupyter nbconvert`: that runs Debian's
# /usr/bin/jupyter-nbconvert, under /usr/bin/python3).
# Idempotent: a second run reuses the venv and the kernel, and reinstalls the package only when python/ changed
# since the last install (a sha256 of its files in .venv/trackdyn-source.sha256), so the tests never run a stale
# copy and an unchanged tree costs no pip run (pip takes 5-40 s on the shared machine).
# Debian's interpreter by its path: a python3 earlier on PATH (pyenv, conda) lacks Debian's packages.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
venv=$root/.venv
stamp=$venv/trackdyn-source.sha256
if [ ! -x "$venv/bin/python" ]; then
  /usr/bin/python3 -m venv --system-site-packages "$venv"
fi
# The package's files (not pip's build/ and egg-info/ byproducts), in a fixed order.
source_sha=$(cd "$root/python" && find pyproject.toml README.md trackdyn -name '*.py' -o -name '*.toml' \
               -o -name '*.md' | LC_ALL=C sort | xargs sha256sum | sha256sum | cut -d' ' -f1)
if [ "$(cat "$stamp" 2>/dev/null)" != "$source_sha" ]; then
  rm -f "$stamp"
  "$venv/bin/pip" install --quiet --no-build-isolation --no-index "$root/python"
  # What pyproject.toml cannot declare (h5py, h5netcdf: see there), and the package itself.
  "$venv/bin/python" -c "import h5py, h5netcdf, trackdyn"
  echo "$source_sha" > "$stamp"
fi
if [ ! -f "$venv/share/jupyter/kernels/python3/kernel.json" ]; then
  "$venv/bin/python" -Xfrozen_modules=off -m ipykernel install --prefix "$venv" --name python3 \
    --display-name "Python 3 (trackdyn .venv)" >/dev/null
fi
