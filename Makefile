# stepover: every target works from a clean clone with only Python and pip.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: install bytecode test demo docs bench lint smoke clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/pip install --upgrade pip
	$(BIN)/pip install -e '.[test]'
	$(MAKE) bytecode
	touch $(STAMP)

install: $(STAMP)

# An editable install leaves the package uncompiled (a wheel's install compiles it), and with
# PYTHONDONTWRITEBYTECODE set every command would compile it again: some 0.1 s of each start.
bytecode:
	$(BIN)/python -m compileall -q stepover_cli

test: $(STAMP)
	$(BIN)/python -m pytest

demo: $(STAMP)
	$(BIN)/stepover plan samples/paper-15x5.yaml -o out/paper-15x5 --profile paper-fig5
	$(BIN)/stepover verify out/paper-15x5
	$(BIN)/stepover plot out/paper-15x5
	@echo "figures: out/paper-15x5/plots/  report: out/paper-15x5/verify/report.md"

docs: demo
	cp out/paper-15x5/plots/fig4_zmp_com.png out/paper-15x5/plots/fig5_arm_cog.png \
	   out/paper-15x5/plots/side_view.png out/paper-15x5/plots/joints_legs.png \
	   out/paper-15x5/plots/zmp_error.png out/paper-15x5/plots/top_view.png docs/
	cp out/paper-15x5/verify/snapshots.png docs/verify_snapshots.png
	cp out/paper-15x5/verify/zmp.png docs/verify_zmp.png

bench: $(STAMP) bytecode
	@for b in bench/bench_*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

# The wheel, not the clone: install it into a fresh virtual environment and use it from an
# empty folder, with a bundled sample, an own obstacle file and the gains.
SMOKE := build/smoke
smoke:
	rm -rf $(SMOKE) && mkdir -p $(SMOKE)/run
	$(PYTHON) -m venv $(SMOKE)/venv
	$(SMOKE)/venv/bin/pip install --quiet --upgrade pip
	$(SMOKE)/venv/bin/pip install --quiet .
	cd $(SMOKE)/run && ../venv/bin/stepover samples
	cd $(SMOKE)/run && ../venv/bin/stepover plan paper-15x5 -o m && ../venv/bin/stepover verify m
	printf 'obstacle:\n  height: 0.12\n  width: 0.05\n  length: 1.0\n  position: [0.8, 0.0]\n' \
	  > $(SMOKE)/run/own.yaml
	cd $(SMOKE)/run && ../venv/bin/stepover plan own.yaml -o own && ../venv/bin/stepover plot own
	cd $(SMOKE)/run && ../venv/bin/stepover gains > gains.ini && test -s gains.ini

lint: $(STAMP)
	$(BIN)/ruff check stepover_cli tests bench

clean:
	rm -rf $(VENV) out build *.egg-info .pytest_cache .ruff_cache
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
