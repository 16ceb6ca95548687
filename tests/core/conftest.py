"""The core suite: its test folders mirror the sub-packages of ``freecad_euler.core``
(``curves/``, ``fairness/``, ``numerics/``, ``fillets/``, ``blends/``, ``surfaces/``), test
files named after the modules they cover; the tests of the core's public contract, the paper's
figures and the docstring examples sit here.  The shared checks (``fillet_checks``,
``blend_checks``) are importable from every folder."""
import sys
from pathlib import Path

HERE = str(Path(__file__).resolve().parent)
if HERE not in sys.path:
    sys.path.insert(0, HERE)
