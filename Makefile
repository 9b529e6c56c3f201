# Two commands do everything: `make demo` and `make test`. Both set up what they
# need first (Debian packages, .venv, the catkin workspace build/ws) and are idempotent.
SHELL := /bin/bash
.SHELLFLAGS := -eo pipefail -c
.DEFAULT_GOAL := demo

ROOT := $(CURDIR)
VENV := $(ROOT)/.venv
# The catkin workspace's build and devel spaces live under build/ws (rosrun's search
# of the package skips <package>/build). Its source space, one link to this checkout,
# lives outside it: a link inside would loop rosrun's `find -L` back into the package
# and have it find each node nine times.
WS := $(ROOT)/build/ws
SRC_SPACE := $(HOME)/.cache/pointing_gesture/$(shell printf %s "$(ROOT)" | md5sum | cut -c1-12)/src
CATKIN_MAKE := catkin_make --source $(SRC_SPACE) --build $(WS)/build \
  -DCATKIN_DEVEL_PREFIX=$(WS)/devel
PY := $(VENV)/bin/python3
# Nodes started by rosrun/roslaunch/rostest run `#!/usr/bin/env python3`: the venv's.
export PATH := $(VENV)/bin:$(PATH)
export PYTHONUNBUFFERED := 1
ROSENV := source $(WS)/devel/setup.bash &&
# The detector's models: mediapipe's TFLite face and palm detectors from this pinned
# wheel (Apache-2.0), converted to ONNX in their own environment and verified.
MEDIAPIPE := mediapipe==0.10.21
TOOLS_VENV := $(ROOT)/.tools-venv
TOOLS_PYTHON ?= /usr/bin/python3
MODELS := $(ROOT)/.models
# mediapipe's own pipeline, only for the benchmark's comparison (its own environment).
BENCH_VENV := $(ROOT)/.bench-venv

SOURCES := $(shell git ls-files 2>/dev/null | grep -E '^(CMakeLists.txt|package.xml|setup.py|msg/|srv/|scripts/|src/)')

.PHONY: setup system venv workspace models demo test unit integration rostest lint bench clean

setup: system venv workspace models

system:
	@tools/install-system-packages

$(VENV)/.installed: requirements.txt constraints.txt
	[ -x $(PY) ] || /usr/bin/python3 -m venv --system-site-packages $(VENV)
	$(PY) -m pip install -q --disable-pip-version-check -c constraints.txt -r requirements.txt
	touch $@

venv: system $(VENV)/.installed

$(WS)/.built: $(VENV)/.installed $(SOURCES)
	mkdir -p $(WS) $(SRC_SPACE)
	ln -sfn $(ROOT) $(SRC_SPACE)/pointing_gesture
	cd $(WS) && $(CATKIN_MAKE) -DPYTHON_EXECUTABLE=$(PY) -DCATKIN_ENABLE_TESTING=ON \
	  -DCMAKE_BUILD_TYPE=Release > $(WS)/build.log 2>&1 || { tail -40 $(WS)/build.log; exit 1; }
	touch $@

# The link is made again each time, in case the cache was cleared.
workspace: venv $(WS)/.built
	@mkdir -p $(SRC_SPACE) && ln -sfn $(ROOT) $(SRC_SPACE)/pointing_gesture

$(TOOLS_VENV)/.installed: tools/requirements-convert.txt
	[ -x $(TOOLS_VENV)/bin/python ] || $(TOOLS_PYTHON) -m venv $(TOOLS_VENV)
	$(TOOLS_VENV)/bin/python -m pip install -q --disable-pip-version-check \
	  -r tools/requirements-convert.txt
	touch $@

$(MODELS)/manifest.json: tools/convert_mediapipe.py $(TOOLS_VENV)/.installed
	mkdir -p $(MODELS)/wheel
	ls $(MODELS)/wheel/mediapipe-0.10.21-*.whl >/dev/null 2>&1 || \
	  $(TOOLS_VENV)/bin/python -m pip download -q --disable-pip-version-check --no-deps \
	    --only-binary=:all: --python-version 3.11 --platform manylinux_2_28_x86_64 \
	    -d $(MODELS)/wheel $(MEDIAPIPE)
	$(TOOLS_VENV)/bin/python tools/convert_mediapipe.py $(MODELS)/wheel/mediapipe-0.10.21-*.whl \
	  $(MODELS) 2>&1 | grep -v -i -e warn -e INFO

models: venv $(MODELS)/manifest.json

demo: setup
	$(ROSENV) $(PY) scripts/run_demo $(ARGS)

lint: venv
	$(VENV)/bin/vermin -q -t=3.8- --no-tips --violations --eval-annotations \
	  --backport dataclasses src scripts test bench
	@echo "vermin: code is Python 3.8 compatible"
	$(VENV)/bin/ruff check --quiet src test bench tools scripts/*
	@echo "ruff: no findings"

# The pure-Python core and the nodes' libraries: no models needed (the tests of the
# real detector skip without them; `make test` converts them first).
unit: venv workspace
	$(ROSENV) $(PY) -m pytest -q test/unit

# Whole programs: rosrun of every node, the rviz picture of the running demo.
integration: setup
	$(ROSENV) $(PY) -m pytest -q test/integration

# One rostest at a time (-j1): the real-time ones (real frames, faults) run the whole
# chain on the 2 cores, and a second test's detector beside them starved them (a CI
# run: 5 gestures a second instead of 30, no goal for a pointing frame).
rostest: setup
	rm -rf $(WS)/build/test_results
	$(ROSENV) $(PY) scripts/sim_to_bag --duration 12 /tmp/pointing_gesture_replay.bag
	$(ROSENV) cd $(WS) && $(CATKIN_MAKE) run_tests -j1 > $(WS)/run_tests.log 2>&1 \
	  || { tail -60 $(WS)/run_tests.log; exit 1; }
	grep -E '^\[ROSTEST\]|SUMMARY|RESULT|FAILURE|ERROR' $(WS)/run_tests.log || true
	catkin_test_results --verbose $(WS)/build/test_results

# Fails when any unit test, rostest or the 3.8 check fails.
test: lint models unit integration rostest

$(BENCH_VENV)/.installed: tools/requirements-bench.txt
	[ -x $(BENCH_VENV)/bin/python ] || /usr/bin/python3 -m venv --system-site-packages $(BENCH_VENV)
	$(BENCH_VENV)/bin/python -m pip install -q --disable-pip-version-check --no-deps \
	  -r tools/requirements-bench.txt
	touch $@

bench: setup $(BENCH_VENV)/.installed
	$(ROSENV) $(PY) bench/bench_pointing.py
	$(ROSENV) $(PY) bench/bench_detector.py
	$(ROSENV) $(PY) bench/bench_is_pointing.py
	$(ROSENV) $(PY) bench/bench_system.py
	$(ROSENV) $(PY) bench/bench_people_topics.py
	$(ROSENV) $(PY) bench/bench_receive.py

clean:
	rm -rf $(ROOT)/build $(dir $(SRC_SPACE)) $(VENV) $(TOOLS_VENV) $(MODELS) $(BENCH_VENV)
