# deploy_planner — every target builds/refreshes .venv itself on a fresh machine.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
STAMP := $(VENV)/.installed

export NUMBA_CACHE_DIR := $(CURDIR)/.numba_cache
export ROS_AUTOMATIC_DISCOVERY_RANGE := LOCALHOST
export PYTHONHASHSEED := 0

#: the interface package's sources: a change rebuilds it (tools/build_interfaces.py)
MSGS := deploy_planner_msgs
MSG_SOURCES := $(wildcard $(MSGS)/msg/*.msg) $(MSGS)/CMakeLists.txt $(MSGS)/package.xml \
	$(MSGS)/requirements-build.txt tools/build_interfaces.py

.PHONY: venv interfaces demo test validate bench clean

venv: $(STAMP)

interfaces: $(STAMP)

$(STAMP): requirements.txt requirements-dev.txt setup.py $(MSG_SOURCES)
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install -q --upgrade pip
	$(PY) -m pip install -q -r requirements-dev.txt -r $(MSGS)/requirements-build.txt
	$(PY) tools/build_interfaces.py
	$(PY) -m pip install -q -e . --no-deps
	$(VENV)/bin/deploy-ops compile
	touch $(STAMP)

demo: $(STAMP)
	$(VENV)/bin/deploy-ops demo

test: $(STAMP)
	$(PY) -m pytest -q --durations=12 test

validate: $(STAMP)
	$(PY) -m pytest -q -m validate test --run-validate
	$(PY) tools/write_validation.py

bench: $(STAMP)
	-$(PY) -m pip install -q pykep
	$(PY) bench/run_all.py

clean:
	rm -rf $(VENV) .numba_cache .pytest_cache build/$(MSGS)
