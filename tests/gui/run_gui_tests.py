"""Run the GUI tests inside a real FreeCAD GUI.

Usage (what ``make test-gui`` does)::

    xvfb-run -a -s "-screen 0 1600x1000x24" freecad tests/gui/run_gui_tests.py

FreeCAD executes this file after its main window is up.  The tests are
started from a single-shot timer, i.e. once the Qt event loop runs; pytest
prints its usual report to stdout and FreeCAD exits with pytest's exit code
("no tests collected" counts as a failure).  Extra pytest arguments can be
passed in the environment variable ``EULER_GUI_PYTEST_ARGS``.
"""
import os
import shlex
import sys
import traceback

from PySide import QtCore


def _tests_dir():
    here = globals().get("__file__")
    if here:
        return os.path.dirname(os.path.abspath(here))
    return os.path.join(os.getcwd(), "tests", "gui")


TESTS_DIR = _tests_dir()
ROOT = os.path.dirname(os.path.dirname(TESTS_DIR))


def _exit(code):
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


def _run():
    code = 3
    try:
        if ROOT not in sys.path:
            sys.path.insert(0, ROOT)
        os.chdir(ROOT)
        import pytest

        args = ["-p", "no:cacheprovider", "--capture=sys", "-r", "fEs",
                "-o", "console_output_style=classic"]
        extra = shlex.split(os.environ.get("EULER_GUI_PYTEST_ARGS", ""))
        if not any(os.path.exists(a.split("::")[0]) for a in extra if not a.startswith("-")):
            args.append(TESTS_DIR)
        args += extra
        code = int(pytest.main(args))
        if code == 5:
            print("FAILED: no GUI tests were collected in " + TESTS_DIR, flush=True)
            code = 1
    except SystemExit as exc:
        code = exc.code if isinstance(exc.code, int) else 1
    except BaseException:
        traceback.print_exc()
        code = 3
    _exit(code)


QtCore.QTimer.singleShot(200, _run)
