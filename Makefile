# Euler Fillet -- developer entry points.
#
#   make setup     install the Debian packages the workbench and its tests need
#   make install   link this checkout into FreeCAD's user Mod folder
#   make test      core + App tests (pytest), then the GUI tests under Xvfb
#   make test-gui  GUI tests only (real FreeCAD GUI under xvfb-run)
#   make demo      per-corner report, gallery documents and pictures, GUI screenshots
#   make bench     run bench/run.py
#   make report    run scripts/report.py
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

export PYTHONPATH := $(ROOT)$(if $(PYTHONPATH),:$(PYTHONPATH))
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

.PHONY: help setup install uninstall test test-core test-app test-gui demo bench report clean

help:
	@sed -n 's/^#   make /  make /p' $(lastword $(MAKEFILE_LIST))

setup:
	@missing=(); \
	for p in $(APT_PACKAGES); do \
	  status="$$(dpkg-query -W -f='$${Status}' "$$p" 2>/dev/null || true)"; \
	  [ "$$status" = "install ok installed" ] || missing+=("$$p"); \
	done; \
	if [ $${#missing[@]} -eq 0 ]; then \
	  echo "setup: all packages present ($(APT_PACKAGES))"; \
	else \
	  echo "setup: installing $${missing[*]}"; \
	  $(SUDO) apt-get -o DPkg::Lock::Timeout=600 update; \
	  $(SUDO) apt-get -o DPkg::Lock::Timeout=600 install -y --no-install-recommends "$${missing[@]}"; \
	fi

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

# One pytest run per folder, so that an empty folder cannot hide behind the
# others.  pytest exits with 5 when it collects nothing; that is a failure
# here, as is a missing folder (exit 4).
define pytest_sh
( cd "$(ROOT)" && rc=0 && echo "== pytest $(1) ==" && $(PYTEST) $(1) || rc=$$?; \
  if [ $$rc -eq 5 ]; then echo "FAILED: no tests were collected in $(1)" >&2; fi; \
  exit $$rc )
endef

# All suites run even when an earlier one fails; the target fails if any did.
test: setup install
	@failed=(); \
	$(call pytest_sh,tests/core) || failed+=(tests/core); \
	$(call pytest_sh,tests/app) || failed+=(tests/app); \
	$(gui_sh) || failed+=(tests/gui); \
	if [ $${#failed[@]} -ne 0 ]; then echo "make test: FAILED: $${failed[*]}" >&2; exit 1; fi; \
	echo "make test: all suites passed"

test-core:
	@$(call pytest_sh,tests/core)

test-app: setup install
	@$(call pytest_sh,tests/app)

# The GUI runner is executed by the real FreeCAD GUI under Xvfb; it must end
# the process itself with os._exit(status) (FreeCAD ignores the event loop's
# exit code), and the timeout catches a runner that never does.
define gui_sh
( if [ ! -f "$(ROOT)/tests/gui/run_gui_tests.py" ]; then \
    echo "test-gui: SKIPPED -- tests/gui/run_gui_tests.py does not exist yet"; \
  else \
    echo "== GUI tests (tests/gui/run_gui_tests.py under $(XVFB_RUN)) =="; \
    cd "$(ROOT)" && timeout --kill-after=20 $(GUI_TIMEOUT) \
      $(XVFB_RUN) $(FREECAD) "$(ROOT)/tests/gui/run_gui_tests.py"; \
  fi )
endef

test-gui: setup install
	@$(gui_sh)

define run_script
	@if [ ! -f "$(ROOT)/$(1)" ]; then echo "$@: $(1) is missing" >&2; exit 1; fi
	cd "$(ROOT)" && $(PYTHON) $(1)
endef

demo: setup install
	$(call run_script,scripts/demo.py)
	$(call run_script,scripts/gallery.py)
	cd "$(ROOT)" && timeout --kill-after=20 $(GUI_TIMEOUT) \
	  xvfb-run -a -s "-screen 0 1920x1200x24" $(FREECAD) "$(ROOT)/scripts/screenshots.py"

bench: setup install
	$(call run_script,bench/run.py)

report: setup install
	$(call run_script,scripts/report.py)
	$(call run_script,scripts/blend_table.py)
	$(call run_script,scripts/readme_tables.py)

clean:
	find "$(ROOT)" -name __pycache__ -type d -prune -exec rm -rf {} +
	rm -rf "$(ROOT)/out" "$(ROOT)/.pytest_cache" "$(ROOT)/.hypothesis"
