# Two set-up commands: `make demo` and `make test`. Both create .venv on first use.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test lint typecheck bench bytecode clean

$(STAMP): pyproject.toml
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -e ".[dev,cluster]"
	touch $(STAMP)

# Bytecode for the project's own modules (pip compiles only the installed packages): where the environment sets
# PYTHONDONTWRITEBYTECODE, every process would compile them again (about 0.1 s per process; a study starts one per
# worker). Up-to-date files are skipped, so this costs about 0.1 s.
bytecode: $(STAMP)
	$(BIN)/python -m compileall -q cosim control perception

demo: $(STAMP) bytecode
	$(BIN)/cosim run sumo_scenarios/paper_experiment.toml --controller safe_tube --out runs/demo

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

typecheck: $(STAMP)
	$(BIN)/mypy

test: $(STAMP) bytecode lint typecheck
	$(BIN)/python -m pytest tests

bench: $(STAMP)
	$(BIN)/python benchmarks/qp.py
	$(BIN)/python benchmarks/render.py
	$(BIN)/python benchmarks/loop.py
	$(BIN)/python benchmarks/perception.py

clean:
	rm -rf $(VENV) runs build *.egg-info
