# The ROSS validation environment: a separate venv (/work/main/.venv-ross relative to the repo
# root: ../../.venv-ross) holding ross-rotordynamics 3.x on Python 3.13, kept out of the notebooks'
# .venv.  Used only by tests/test_ross_validation.py and benchmarks/bench_ross.py, which run
# validation/ross_adapter.py under it in a subprocess.
#
#   make -C environment/validation venv    build ../../.venv-ross (rebuilt when the lock changes)
#   make -C environment/validation lock    re-pin requirements.lock from requirements.in
#
# ROSS 3.x needs Python >= 3.13.  PYTHON313 is found on PATH first, then in pyenv's versions
# (the pyenv shim alone refuses to run a version that is not selected).

SHELL      := /bin/bash
ROOT       := $(abspath ../..)
VENV       := $(ROOT)/.venv-ross
LOCK       := requirements.lock
STAMP      := $(VENV)/.ross-installed
UV_VERSION := 0.13.8
TOOLS      := $(ROOT)/build/lock-tools
PYTHON313  ?= $(firstword $(shell for p in python3.13 \
                  $$(ls -d $${PYENV_ROOT:-$$HOME/.pyenv}/versions/3.13*/bin/python3.13 2>/dev/null); do \
                  "$$p" -c 'import sys; assert sys.version_info[:2] == (3, 13)' >/dev/null 2>&1 \
                  && command -v "$$p"; done))

.PHONY: venv lock clean
venv: $(STAMP)

# Rebuilt from scratch whenever the lock is newer than the stamp, so nothing the lock does not
# name survives in it.
$(STAMP): $(LOCK)
	@test -n "$(PYTHON313)" || { echo "[ross-env] no Python 3.13 found (PATH or pyenv); set PYTHON313=" >&2; exit 1; }
	@echo "[ross-env] building $(VENV) from $(abspath $(LOCK)) with $(PYTHON313)"
	rm -rf $(VENV)
	$(PYTHON313) -m venv $(VENV)
	$(VENV)/bin/python -m pip install --quiet --disable-pip-version-check --require-hashes --no-deps -r $(LOCK)
	$(VENV)/bin/python -m pip check
	OPENBLAS_NUM_THREADS=1 $(VENV)/bin/python -c "import ross; print('[ross-env] ross', ross.__version__)"
	touch $@

lock:
	test -x $(TOOLS)/bin/uv || { python3 -m venv $(TOOLS) && $(TOOLS)/bin/pip install --quiet uv==$(UV_VERSION); }
	$(TOOLS)/bin/uv pip compile requirements.in --python-version 3.13 --universal \
	    --generate-hashes --no-header -o $(LOCK)

clean:
	rm -rf $(VENV)
