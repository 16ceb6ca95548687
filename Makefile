# Euler Fillet -- developer entry points.
#
#   make setup     install the Debian packages the workbench and its tests need
#   make install   link this checkout into FreeCAD's user Mod folder
#   make test      core, report, App, corpus and GUI suites on FreeCAD 0.20 (this machine), 1.0 and 1.1
#                  (Debian roots built once with debootstrap; see scripts/run_tests.sh)
#   make test-local the suites with this machine's FreeCAD only
#   make test-corpus the real profiles of tests/corpus only (scripts/corpus_table.py: their table)
#   make test-gui  GUI tests only (real FreeCAD GUI under xvfb-run)
#   make demo      per-corner report, gallery documents and pictures, GUI screenshots, into build/
#   make pictures  regenerate the committed gallery (docs/gallery) and screenshots (docs/screenshots)
#   make bench     bench/run.py on FreeCAD 0.20 (this machine), 1.0 and 1.1 (the roots)
#   make report    run scripts/report.py (docs/comparison.md, docs/blend_table.md and the other generated tables)
#   make report-blend  measure docs/comparison_blend.json again (here and in the 1.0 root), then make report
#   make pyclothoids  the clothoid reference of the blend comparison and bench (pip --target)
#
# Everything runs with Debian's Python (/usr/bin/python3), the one FreeCAD's
# modules are built for -- not whichever python3 comes first on PATH.

SHELL := /bin/bash
.SHELLFLAGS := -eu -o pipefail -c
.DEFAULT_GOAL := help

ROOT := $(patsubst %/,%,$(dir $(abspath $(lastword $(MAKEFILE_LIST)))))
PYTHON := /usr/bin/python3
FREECAD := freecad
XVFB_RUN := xvfb-run -a -s "-screen 0 1600x1000x24"
GUI_TIMEOUT := 900
PYTEST_ARGS :=
PYTEST := $(PYTHON) -m pytest -p no:cacheprovider -r fEs $(PYTEST_ARGS)

MOD_NAME := EulerFillet
APT_PACKAGES := freecad python3-numpy python3-pytest python3-hypothesis \
                python3-matplotlib xvfb xauth
# what building the FreeCAD 1.0 / 1.1 roots needs on the host
ROOT_PACKAGES := debootstrap
# Debian suites whose own FreeCAD the suites also run on: trixie (1.0), sid (1.1)
FREECAD_ROOTS := trixie sid
# pyclothoids, a reference for the blend comparison and the benchmark only (never a
# dependency of the workbench): installed with pip into a folder of its own
PYCLOTHOIDS_DIR := $(or $(EULER_PYCLOTHOIDS),/var/cache/euler-fillet/pyclothoids)
# the root whose FreeCAD (>= 0.21) has Surface::FeatureBlendCurve
BLEND_ROOT := trixie

export PYTHONPATH := $(ROOT)$(if $(PYTHONPATH),:$(PYTHONPATH))
export PYTHON PYTEST XVFB_RUN FREECAD GUI_TIMEOUT FREECAD_ROOTS
export EULER_PYCLOTHOIDS := $(PYCLOTHOIDS_DIR)
export QTWEBENGINE_DISABLE_SANDBOX := 1
export DEBIAN_FRONTEND := noninteractive

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

# Prints FreeCAD's user Mod folder (FreeCAD 0.20 on Debian, as root:
# /root/.local/share/FreeCAD/Mod).  Asked from FreeCAD itself so that a
# legacy ~/.FreeCAD or FREECAD_USER_* overrides are honoured.
define USER_MOD_DIR_PY
import os, sys
from freecad_euler.app.freecad_path import find_lib
sys.path.insert(0, find_lib())
import FreeCAD
print("USER_MOD_DIR=" + os.path.join(FreeCAD.getUserAppDataDir(), "Mod"))
endef
export USER_MOD_DIR_PY

.PHONY: help setup setup-roots install uninstall test test-local test-core test-app test-corpus test-gui demo pictures bench bench-local report report-blend pyclothoids clean

help:
	@sed -n 's/^#   make /  make /p' $(lastword $(MAKEFILE_LIST))

# apt_install: install the missing ones of a list of Debian packages.
define apt_install
	@missing=(); \
	for p in $(1); do \
	  status="$$(dpkg-query -W -f='$${Status}' "$$p" 2>/dev/null || true)"; \
	  [ "$$status" = "install ok installed" ] || missing+=("$$p"); \
	done; \
	if [ $${#missing[@]} -eq 0 ]; then \
	  echo "$@: all packages present ($(1))"; \
	else \
	  echo "$@: installing $${missing[*]}"; \
	  $(SUDO) apt-get -o DPkg::Lock::Timeout=600 update; \
	  $(SUDO) apt-get -o DPkg::Lock::Timeout=600 install -y --no-install-recommends "$${missing[@]}"; \
	fi
endef

setup:
	$(call apt_install,$(APT_PACKAGES))

setup-roots:
	$(call apt_install,$(ROOT_PACKAGES))

install: setup
	@moddir="$$($(PYTHON) -c "$$USER_MOD_DIR_PY" | sed -n 's/^USER_MOD_DIR=//p')"; \
	if [ -z "$$moddir" ]; then echo "install: cannot determine FreeCAD's user Mod folder" >&2; exit 1; fi; \
	link="$$moddir/$(MOD_NAME)"; \
	mkdir -p "$$moddir"; \
	if [ -L "$$link" ] && [ "$$(readlink -f "$$link")" = "$$(readlink -f "$(ROOT)")" ]; then \
	  echo "install: $$link -> $(ROOT) (already linked)"; \
	elif [ -e "$$link" ] && [ ! -L "$$link" ]; then \
	  echo "install: $$link exists and is not a symlink; remove it first" >&2; exit 1; \
	else \
	  ln -sfn "$(ROOT)" "$$link"; \
	  echo "install: $$link -> $(ROOT)"; \
	fi

uninstall:
	@moddir="$$($(PYTHON) -c "$$USER_MOD_DIR_PY" | sed -n 's/^USER_MOD_DIR=//p')"; \
	link="$$moddir/$(MOD_NAME)"; \
	if [ -L "$$link" ]; then rm -f "$$link"; echo "uninstall: removed $$link"; \
	else echo "uninstall: no link at $$link"; fi

# Every suite on every version runs even when an earlier one fails; the target
# fails if any did.  scripts/run_tests.sh prints one result line per version and
# suite (one pytest run per folder, so that an empty folder cannot hide behind
# the others; the GUI runner ends FreeCAD itself with pytest's status, and a
# timeout kills a GUI that never does).
test: setup setup-roots install
	@"$(ROOT)/scripts/run_tests.sh" all

test-local: setup install
	@"$(ROOT)/scripts/run_tests.sh" local

test-core: setup
	@"$(ROOT)/scripts/run_tests.sh" local core

test-app: setup install
	@"$(ROOT)/scripts/run_tests.sh" local app

test-corpus: setup install
	@"$(ROOT)/scripts/run_tests.sh" local corpus

test-gui: setup install
	@"$(ROOT)/scripts/run_tests.sh" local gui

define run_script
	@if [ ! -f "$(ROOT)/$(1)" ]; then echo "$@: $(1) is missing" >&2; exit 1; fi
	cd "$(ROOT)" && $(PYTHON) $(1)
endef

BUILD := $(ROOT)/build

# The demo writes into build/ only (FreeCAD documents carry timestamps: regenerating the
# committed ones is `make pictures`, on purpose).
demo: setup install
	$(call run_script,scripts/demo.py)
	cd "$(ROOT)" && $(PYTHON) scripts/gallery.py "$(BUILD)/gallery"
	cd "$(ROOT)" && EULER_SCREENSHOTS="$(BUILD)/screenshots" timeout --kill-after=20 $(GUI_TIMEOUT) \
	  xvfb-run -a -s "-screen 0 1920x1200x24" $(FREECAD) "$(ROOT)/scripts/screenshots.py"
	@echo "demo: wrote $(BUILD)/gallery and $(BUILD)/screenshots"

pictures: setup install
	$(call run_script,scripts/gallery.py)
	cd "$(ROOT)" && timeout --kill-after=20 $(GUI_TIMEOUT) \
	  xvfb-run -a -s "-screen 0 1920x1200x24" $(FREECAD) "$(ROOT)/scripts/screenshots.py"

# The benchmarks on this machine's FreeCAD, then inside each root (FreeCAD 1.0, 1.1).
bench: setup setup-roots install pyclothoids
	$(call run_script,bench/run.py)
	for suite in $(FREECAD_ROOTS); do \
	  "$(ROOT)/scripts/freecad_root.sh" run "$$suite" make --no-print-directory bench-local; \
	done

bench-local: setup install
	$(call run_script,bench/run.py)

report: setup install
	$(call run_script,scripts/report.py)
	$(call run_script,scripts/blend_table.py)
	$(call run_script,scripts/asymmetric_range.py)
	$(call run_script,scripts/docs_tables.py)

pyclothoids:
	$(call apt_install,python3-pip)
	@if PYTHONPATH="$(PYCLOTHOIDS_DIR)" $(PYTHON) -c "import pyclothoids" 2>/dev/null; then \
	  echo "$@: present in $(PYCLOTHOIDS_DIR)"; \
	else \
	  $(PYTHON) -m pip install --no-input --target "$(PYCLOTHOIDS_DIR)" pyclothoids; \
	fi

# The blend comparison: data sets, this project's and pyclothoids' rows here, FreeCAD's
# Surface BlendCurve rows in the FreeCAD 1.0 root, then the report from the data file.
report-blend: setup setup-roots install pyclothoids
	cd "$(ROOT)" && $(PYTHON) scripts/blend_comparison.py host
	"$(ROOT)/scripts/freecad_root.sh" run $(BLEND_ROOT) /usr/bin/python3 scripts/blend_comparison.py freecad
	$(MAKE) --no-print-directory report

clean:
	find "$(ROOT)" -name __pycache__ -type d -prune -exec rm -rf {} +
	rm -rf "$(ROOT)/out" "$(ROOT)/build" "$(ROOT)/.pytest_cache" "$(ROOT)/.hypothesis"
