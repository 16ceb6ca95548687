"""The workbench as an installed FreeCAD addon.

These tests check the addon packaging (package.xml, icons, licence), that
``make install`` linked the checkout into FreeCAD's user Mod folder, that
FreeCAD picks it up from there (console and GUI), and that the maths layer
stays importable without FreeCAD.
"""
import json
import os
import re
import shutil
import subprocess
import sys
import textwrap
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

import FreeCAD

import freecad_euler
from helpers import run_gui_process

REPO_ROOT = Path(__file__).resolve().parents[2]
PACKAGE_XML = REPO_ROOT / "package.xml"
NS = {"p": "https://wiki.freecad.org/Package_Metadata"}
SYSTEM_PYTHON = "/usr/bin/python3"
ICONS = (
    "EulerFillet", "EulerFillet_Bezier", "EulerFillet_BSpline",
    "EulerFillet_InSketch", "EulerFillet_Comb", "EulerFillet_Blend", "EulerFillet_CurvatureGraph",
    "EulerFillet_Feature", "EulerFillet_CombFeature", "EulerFillet_BlendFeature",
    "EulerFillet_Pad", "EulerFillet_PadFeature", "EulerFillet_Zebra", "EulerFillet_Continuity",
    "EulerFillet_EdgeFillet",
)
# An error line that concerns this addon (FreeCAD reports failing Init files
# as 'During initialization the error ... occurred in <path>').
ADDON_ERROR = re.compile(
    r"(error|exception|traceback|warning).*(eulerfillet|euler fillet|freecad_euler)"
    r"|(eulerfillet|euler fillet|freecad_euler).*(error|exception|traceback|warning)",
    re.IGNORECASE)


def _user_mod_link():
    return Path(FreeCAD.getUserAppDataDir()) / "Mod" / "EulerFillet"


def _freecadcmd():
    for cand in ("/usr/bin/freecadcmd", shutil.which("freecadcmd"), shutil.which("FreeCADCmd")):
        if cand and os.path.exists(cand):
            return cand
    pytest.fail("freecadcmd not found; run `make setup`")


def _addon_errors(text):
    return [line for line in text.splitlines() if ADDON_ERROR.search(line)]


# --- package.xml -----------------------------------------------------------

@pytest.fixture(scope="module")
def metadata():
    return FreeCAD.Metadata(str(PACKAGE_XML))


def test_package_xml_top_level_fields(metadata):
    assert metadata.Name == "Euler Fillet"
    assert metadata.Version == freecad_euler.__version__ == "0.1.0"
    assert "G2" in metadata.Description
    assert metadata.License == [{"name": "LGPL-2.1-or-later", "file": "LICENSE"}]
    assert metadata.Maintainer and metadata.Maintainer[0]["name"] == "Euler Fillet developers"
    assert "@" in metadata.Maintainer[0]["email"]
    assert metadata.Urls == []          # no address that does not exist yet
    assert metadata.Icon == "icons/EulerFillet.svg"
    assert (REPO_ROOT / metadata.Icon).is_file()
    assert metadata.FreeCADMin.startswith("0.20")
    assert metadata.supportsCurrentFreeCAD()
    assert [d["package"] for d in metadata.Depend] == ["numpy"]


def test_package_xml_workbench_content(metadata):
    workbenches = metadata.Content["workbench"]
    assert len(workbenches) == 1
    wb = workbenches[0]
    assert wb.Classname == "EulerFilletWorkbench"
    assert wb.Subdirectory == "./"
    assert wb.FreeCADMin.startswith("0.20")
    assert [d["package"] for d in wb.Depend] == ["numpy"]
    assert (REPO_ROOT / wb.Subdirectory / "InitGui.py").is_file()
    assert (REPO_ROOT / wb.Subdirectory / "Init.py").is_file()


def test_package_xml_dependency_is_a_python_one():
    # FreeCAD 0.20's Metadata does not expose the dependency type.
    root = ET.parse(PACKAGE_XML).getroot()
    assert root.get("format") == "1"
    for depend in root.iter("{%s}depend" % NS["p"]):
        assert (depend.get("type"), depend.text) == ("python", "numpy")
    assert root.find("p:license", NS).text == "LGPL-2.1-or-later"


def test_license_is_lgpl_2_1():
    text = (REPO_ROOT / "LICENSE").read_text(encoding="utf-8")
    assert "GNU LESSER GENERAL PUBLIC LICENSE" in text
    assert "Version 2.1, February 1999" in text
    assert "END OF TERMS AND CONDITIONS" in text


@pytest.mark.parametrize("name", ICONS)
def test_icon_is_a_64px_svg(name):
    path = REPO_ROOT / "icons" / (name + ".svg")
    root = ET.parse(path).getroot()
    assert root.tag == "{http://www.w3.org/2000/svg}svg"
    assert root.get("viewBox") == "0 0 64 64"
    assert len(list(root)) > 1


# --- installation ------------------------------------------------------------

def test_mod_link_points_to_checkout():
    link = _user_mod_link()
    assert link.is_symlink(), "%s is not a symlink; run `make install`" % link
    assert link.resolve() == REPO_ROOT


def test_import_freecad_scanned_the_installed_addon():
    # FreeCAD puts each user Mod folder on sys.path right before running its
    # Init.py; the addon's package resolves through that folder.
    link = str(_user_mod_link())
    assert any(os.path.normpath(p) == link for p in sys.path), sys.path
    assert Path(freecad_euler.__file__).resolve() == REPO_ROOT / "freecad_euler" / "__init__.py"


def test_package_lazy_attributes():
    assert set(("make_fillet", "make_comb", "fillet_sketch", "make_blend")) <= set(dir(freecad_euler))
    with pytest.raises(AttributeError):
        freecad_euler.no_such_thing
    for name in ("make_fillet", "make_comb", "fillet_sketch", "make_blend"):
        assert callable(getattr(freecad_euler, name))


def test_core_imports_without_freecad():
    code = textwrap.dedent("""
        import sys
        sys.path.insert(0, %r)
        import freecad_euler
        import freecad_euler.core as core
        assert not any("freecad" in p.lower() and p != %r for p in sys.path), sys.path
        bad = sorted(m for m in sys.modules
                     if m.split(".")[0] in ("FreeCAD", "FreeCADGui", "Part", "Sketcher", "PySide2"))
        assert not bad, bad
        for name in ("fillet_polyline", "corner_fillet", "EulerFilletError"):
            assert hasattr(core, name), name
        print("OK")
    """) % (str(REPO_ROOT), str(REPO_ROOT))
    # -E: ignore PYTHONPATH (which may name FreeCAD's folders) and friends.
    proc = subprocess.run([SYSTEM_PYTHON, "-E", "-c", code], cwd="/",
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stdout + proc.stderr
    assert proc.stdout.strip().endswith("OK")


def test_freecadcmd_starts_cleanly_with_addon():
    code = ("import sys, FreeCAD, freecad_euler; "
            "print('EF_PATH=' + freecad_euler.__file__); "
            "print('EF_VERSION=' + freecad_euler.__version__)")
    proc = subprocess.run([_freecadcmd(), "-c", code], cwd="/", capture_output=True,
                          text=True, timeout=180)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    assert "EF_VERSION=%s" % freecad_euler.__version__ in out
    path = re.search(r"EF_PATH=(.*)", out).group(1).strip()
    assert Path(path).resolve() == REPO_ROOT / "freecad_euler" / "__init__.py"
    assert "Mod/EulerFillet" in path  # imported through the installed link
    assert not _addon_errors(out), out


# --- Addon Manager ---------------------------------------------------------------

ADDON_MANAGER_INSTALL = r'''
import json, os, sys
from Addon import Addon
from addonmanager_installer import AddonInstaller, InstallationMethod

url, branch, target, result = %(args)r
addon = Addon("EulerFillet", url, Addon.Status.NOT_INSTALLED, branch)
installer = AddonInstaller(addon, allow_list=[])   # no download of the allow list
installer.installation_path = target               # not the user Mod folder
ok = installer.run(InstallationMethod.ANY)         # a local address: copied
installed = os.path.join(target, "EulerFillet")
sys.path.insert(0, installed)
import FreeCAD, Part
import freecad_euler
doc = FreeCAD.newDocument("AddonManagerInstall")
wire = doc.addObject("Part::Feature", "Wire")
wire.Shape = Part.makePolygon([FreeCAD.Vector(*p) for p in ((0, 0, 0), (10, 0, 0), (10, 8, 0), (0, 0, 0))])
fillet = freecad_euler.make_fillet(wire, size_mode="Setback", size=1.5)
doc.recompute()
outcome = {"ok": ok, "module": freecad_euler.__file__, "edges": len(fillet.Shape.Edges),
           "closed": fillet.Shape.Wires[0].isClosed(),
           "name": FreeCAD.Metadata(os.path.join(installed, "package.xml")).Name}
with open(result, "w") as fh:
    json.dump(outcome, fh)
'''


@pytest.mark.skipif(tuple(int(v) for v in FreeCAD.Version()[:2]) < (1, 0),
                    reason="the Addon Manager's installer API (AddonInstaller) is FreeCAD 1.x's")
def test_addon_manager_installs_from_a_local_clone(tmp_path):
    """FreeCAD 1.x's Addon Manager installs a custom repository given by a local file://
    address (it copies the checkout; git only for repositories named in its preferences),
    and the installed copy works headless."""
    branch = subprocess.run(["git", "-C", str(REPO_ROOT), "rev-parse", "--abbrev-ref", "HEAD"],
                            capture_output=True, text=True, check=True).stdout.strip()
    script, result = tmp_path / "install.py", tmp_path / "result.json"
    target = tmp_path / "Mod"
    target.mkdir()
    script.write_text(ADDON_MANAGER_INSTALL % {"args": (f"file://{REPO_ROOT}", branch, str(target), str(result))})
    # A home of its own: the user Mod folder of this machine may hold an installed link to
    # this checkout, which FreeCAD would load first.
    home = tmp_path / "home"
    home.mkdir()
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("XDG_", "FREECAD_USER"))} | {"HOME": str(home)}
    proc = subprocess.run([_freecadcmd(), str(script)], cwd="/", capture_output=True, text=True,
                          timeout=300, env=env)
    assert result.is_file(), proc.stdout + proc.stderr
    outcome = json.loads(result.read_text())
    assert outcome["ok"] is True
    assert Path(outcome["module"]).resolve() == target / "EulerFillet" / "freecad_euler" / "__init__.py"
    assert outcome["name"] == "Euler Fillet"
    assert outcome["edges"] == 3 + 3 * 2 and outcome["closed"]   # 3 lines, two Euler halves per corner


# --- GUI startup ----------------------------------------------------------------

GUI_PROBE = r'''
import json, os, sys, traceback
import FreeCAD, FreeCADGui
from PySide import QtCore, QtGui

RESULT = %(result)r

def probe():
    res = {}
    try:
        QtWidgets = getattr(__import__("PySide", fromlist=["QtWidgets"]), "QtWidgets", QtGui)
        res["listed"] = "EulerFilletWorkbench" in FreeCADGui.listWorkbenches()
        FreeCADGui.activateWorkbench("EulerFilletWorkbench")
        wb = FreeCADGui.activeWorkbench()
        res["active"] = wb.name()
        res["menu_text"] = wb.MenuText
        res["icon"] = wb.Icon
        res["class_name"] = wb.GetClassName()
        from freecad_euler.gui.commands import COMMANDS
        res["commands"] = list(COMMANDS)
        res["toolbar_commands"] = [c for c in wb.getToolbarItems().get("Euler Fillet", [])
                                   if c != "Separator"]
        mw = FreeCADGui.getMainWindow()
        report = mw.findChild(QtWidgets.QTextEdit, "Report view")
        res["report"] = report.toPlainText() if report is not None else None
    except Exception:
        res["exception"] = traceback.format_exc()
    with open(RESULT, "w") as fh:
        json.dump(res, fh)
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(0)

QtCore.QTimer.singleShot(0, probe)
'''


def test_gui_starts_cleanly_and_activates_workbench(tmp_path):
    xvfb_run = shutil.which("xvfb-run")
    freecad = shutil.which("freecad") or "/usr/bin/freecad"
    assert xvfb_run and os.path.exists(freecad), "xvfb-run/freecad missing; run `make setup`"
    result = tmp_path / "result.json"
    script = tmp_path / "probe_gui.py"
    script.write_text(GUI_PROBE % {"result": str(result)})
    env = dict(os.environ, QTWEBENGINE_DISABLE_SANDBOX="1")
    returncode, out = run_gui_process(
        [xvfb_run, "-a", "-s", "-screen 0 1280x800x24", freecad, str(script)],
        cwd=str(tmp_path), env=env, timeout=300)
    assert returncode == 0, out
    res = json.loads(result.read_text())
    assert "exception" not in res, res["exception"]
    assert res["listed"]
    assert res["active"] == "EulerFilletWorkbench"
    assert res["menu_text"] == "Euler Fillet"
    assert res["class_name"] == "Gui::PythonWorkbench"
    assert os.path.isfile(res["icon"])
    assert Path(res["icon"]).resolve() == REPO_ROOT / "icons" / "EulerFillet.svg"
    assert res["toolbar_commands"] == res["commands"]
    assert res["report"] is not None
    assert not _addon_errors(res["report"]), res["report"]
    assert not _addon_errors(out), out
