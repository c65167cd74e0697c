#!/usr/bin/env bash
# Runs one bundled published study and writes its figures and tables into out/studies/NAME/.
#   bash scripts/studies/run_study.sh insa|lundqvist|azizi|gorai|supertrack [driver options]
# The solver is $TRACKDYN, else build/app/trackdyn (build it first: bash scripts/build.sh). Nothing is built here.
# Completed runs are reused on a rerun (same case files, overrides and solver version, status "complete").
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "${here}/../.." && pwd)"
name="${1:-}"
case "${name}" in
  insa|lundqvist|azizi|gorai|supertrack) ;;
  *) echo "usage: run_study.sh insa|lundqvist|azizi|gorai|supertrack [options]" >&2; exit 1 ;;
esac
shift
export TRACKDYN="${TRACKDYN:-${root}/build/app/trackdyn}"
if [[ ! -x "${TRACKDYN}" ]]; then
  echo "run_study.sh: no trackdyn binary at ${TRACKDYN} (build it, or set TRACKDYN)" >&2
  exit 1
fi
cd "${root}"
# The drivers read the runs through the package (python/), installed into the repository's .venv.
bash "${root}/scripts/install_python.sh"
exec "${root}/.venv/bin/python" "${here}/${name}.py" --out "${root}/out/studies/${name}" "$@"
