"""Run the GUI tests inside a real FreeCAD GUI.

Usage (what ``make test-gui`` does)::

    xvfb-run -a -s "-screen 0 1600x1000x24" freecad tests/gui/run_gui_tests.py

FreeCAD executes this file after its main window is up.  The tests are
started from a single-shot timer, i.e. once the Qt event loop runs; pytest
prints its usual report to stdout and FreeCAD exits with pytest's exit code
("no tests collected" counts as a failure).  Extra pytest arguments can be
passed in the environment variable ``EULER_GUI_PYTEST_ARGS``.
"""
import faulthandler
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


UNEXPECTED_MODALS = []


def _close_unexpected_modal():
    """Close any modal dialog: nothing in the workbench may block the event loop.

    This timer only fires while something runs a nested event loop (a modal
    dialog's exec); the dialog is closed so that the run cannot hang, and the
    run then fails.
    """
    from PySide import QtGui

    widget = QtGui.QApplication.activeModalWidget()
    if widget is None:
        return
    text = widget.windowTitle()
    if isinstance(widget, QtGui.QMessageBox):
        text += ": " + widget.text()
    UNEXPECTED_MODALS.append(text)
    print(f"\nrun_gui_tests: closed an unexpected modal dialog ({text})", flush=True)
    if isinstance(widget, QtGui.QDialog):
        widget.reject()
    else:
        widget.close()


#: Seconds of event processing before the first test: FreeCAD 1.1 finishes its start-up
#: (start page, workbench loading) in the event loop after running this file.
STARTUP_SETTLE = 3.0


def _settle(seconds):
    import time

    end = time.monotonic() + seconds
    while time.monotonic() < end:
        QtCore.QCoreApplication.processEvents()
        time.sleep(0.02)


def _exit(code):
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


#: The whole run's limit (s): past it every thread's traceback is printed to the terminal
#: and FreeCAD ends with status 1 (below the Makefile's timeout, which kills what is left).
RUN_TIMEOUT = float(os.environ.get("EULER_GUI_TIMEOUT", "600"))
#: The terminal's stdout and stderr, line-buffered: FreeCAD's own sys.stdout / sys.stderr
#: may write to its report view only and have no file number.
TERMINAL_OUT = os.fdopen(os.dup(1), "w", buffering=1)
TERMINAL_ERR = os.fdopen(os.dup(2), "w", buffering=1)


def _run():
    code = 3
    sys.stdout, sys.stderr = TERMINAL_OUT, TERMINAL_ERR
    faulthandler.dump_traceback_later(RUN_TIMEOUT, exit=True, file=TERMINAL_ERR)
    try:
        if ROOT not in sys.path:
            sys.path.insert(0, ROOT)
        os.chdir(ROOT)
        import pytest

        args = ["-p", "no:cacheprovider", "--capture=sys", "-r", "fEs",
                "-o", "console_output_style=classic",
                # FreeCAD's own Draft modules are not ours to fix
                "-W", "ignore:invalid escape sequence:DeprecationWarning"]
        extra = shlex.split(os.environ.get("EULER_GUI_PYTEST_ARGS", ""))
        if not any(os.path.exists(a.split("::")[0]) for a in extra if not a.startswith("-")):
            args.append(TESTS_DIR)
        args += extra
        _settle(STARTUP_SETTLE)
        watchdog = QtCore.QTimer()
        watchdog.setInterval(1500)
        watchdog.timeout.connect(_close_unexpected_modal)
        watchdog.start()
        code = int(pytest.main(args))
        watchdog.stop()
        if UNEXPECTED_MODALS:
            print(f"FAILED: {len(UNEXPECTED_MODALS)} modal dialog(s) blocked the GUI: "
                  + "; ".join(UNEXPECTED_MODALS), flush=True)
            code = code or 1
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
