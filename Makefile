# The two entry points of the README, each self-contained on a fresh clone:
#   make demo   creates .venv, installs FlexCell and runs the main job
#   make test   creates .venv, installs FlexCell with its test tools, lints, type-checks, tests
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed-$(shell cat pyproject.toml | sha1sum | cut -c1-12)

.PHONY: demo test lint typecheck unit browser bench clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	rm -f $(VENV)/.installed-*
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/flexcell demo --seed 3

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

typecheck: $(STAMP)
	$(BIN)/mypy

# The console's browser tests drive Debian's Chromium (Playwright never downloads its own).
# As root with apt (CI, a fresh cell PC) it is installed here; elsewhere those tests skip
# and say why.
browser:
	@if [ ! -x /usr/bin/chromium ]; then \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium >/dev/null; \
	  else \
	    echo "chromium not installed and not root: the browser tests will be skipped"; \
	  fi; \
	fi

# Two workers, one test file each at a time: the emulated-cell runs are CPU-bound (physics,
# rendering, vision) and a file's tests share its fixtures; the slowest show at the end.
unit: $(STAMP) browser
	$(BIN)/pytest -n 2 --dist loadfile --durations=25

test: lint typecheck unit

bench: $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[bench]'
	$(BIN)/python bench/plan_bench.py

clean:
	rm -rf $(VENV) .mypy_cache .ruff_cache .pytest_cache
