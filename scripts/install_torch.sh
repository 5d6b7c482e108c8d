#!/bin/sh
# Install PyTorch without pulling the multi-GB CUDA build onto a CPU-only machine.
#   $1: the venv's python, $2: the torch version.
# - a local CPU wheel on pip's find-links (PIP_FIND_LINKS, /opt/wheels): plain `pip install torch==V`
#   takes it;
# - a machine with an NVIDIA driver: the default build from PyPI;
# - any other (CPU-only) machine: the CPU build from PyTorch's CPU index.
set -eu
PY="$1"; V="$2"
if "$PY" -c "import torch" 2>/dev/null; then exit 0; fi
local_wheel=""
for d in ${PIP_FIND_LINKS:-} /opt/wheels; do
  if ls "$d"/torch-"$V"*.whl >/dev/null 2>&1; then local_wheel="$d"; fi
done
if [ -n "$local_wheel" ] || command -v nvidia-smi >/dev/null 2>&1; then
  "$PY" -m pip install -q "torch==$V"
else
  "$PY" -m pip install -q "torch==$V" --index-url https://download.pytorch.org/whl/cpu
fi
