# Every target creates the local virtual environment (.venv) on first use.
# PyTorch: a CPU-only machine gets the CPU build (the local wheel if the machine has one, else the
# CPU index), never the multi-GB CUDA build: scripts/install_torch.sh, and README.md.
VENV ?= .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed
TORCH_VERSION ?= 2.13.0

.PHONY: setup demo test test-expensive mutate lint bench clean

$(STAMP): pyproject.toml
	@echo "Installing mcec into $(VENV): pip, PyTorch $(TORCH_VERSION) (a CPU build without an NVIDIA GPU), then mcec and its dependencies; 1-3 minutes"
	python3 -m venv $(VENV)
	$(PY) -m pip install -q --upgrade "pip>=24"
	sh scripts/install_torch.sh $(PY) $(TORCH_VERSION)
	$(PY) -m pip install -q -e ".[dev,fast,torchrl]"
	touch $(STAMP)

setup: $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/mcec reproduce --preset demo

test: $(STAMP)
	$(PY) -m ruff check src tests
	$(PY) -m mypy
	sh scripts/ensure_chromium.sh
	$(PY) -m pytest -q -n 2 -m "not expensive"

test-expensive: $(STAMP)
	$(PY) -m pytest -q -m expensive

# Mutation testing (docs/testing.md): cosmic-ray over sim/, the update code and the heuristics,
# each target in a copy of the tree; not part of `make test`. TARGETS=steering limits it, and
# SAMPLE=0.2 runs a seeded fifth of the mutants.
mutate: $(STAMP)
	$(PY) -m pip install -q "cosmic-ray>=8.4,<9"
	$(PY) scripts/mutate.py $(TARGETS) $(if $(SAMPLE),--sample $(SAMPLE))

lint: $(STAMP)
	$(PY) -m ruff check src tests
	$(PY) -m mypy

bench: $(STAMP)
	$(VENV)/bin/mcec bench env

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache
