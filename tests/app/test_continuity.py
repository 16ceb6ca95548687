"""edge_continuity on solids it did not make: PartDesign's circular fillets are G1 with a jump of
1/r across their boundaries; a box's edges are G0 at a right angle; measured volumes."""
import math

import pytest

import Part

import freecad_euler
from freecad_euler.app.continuity import continuity_counts
from freecad_euler.app.solid_measures import measured_volume
from pad_helpers import partdesign_filleted_box


def test_partdesign_fillet_boundaries_are_g1_with_a_jump_of_one_over_r(doc):
    body, fillet = partdesign_filleted_box(doc, radius=2.0)
    records = freecad_euler.edge_continuity(fillet)
    shape = fillet.Shape
    cylinders = {f"Face{k + 1}" for k, f in enumerate(shape.Faces) if isinstance(f.Surface, Part.Cylinder)}
    planes = {f"Face{k + 1}" for k, f in enumerate(shape.Faces) if isinstance(f.Surface, Part.Plane)}
    assert len(cylinders) == 4
    boundaries = [r for r in records if len(set(r.faces) & cylinders) == 1 and len(set(r.faces) & planes) == 1]
    assert len(boundaries) == 8             # each fillet meets the top and its side
    for record in boundaries:
        assert record.continuity == "G1" and record.angle < 1e-9
        assert record.jump_across == pytest.approx(0.5, abs=1e-9) and record.jump_along < 1e-9
    sharp = [r for r in records if not set(r.faces) & cylinders]
    assert sharp and all(r.continuity == "G0" and r.angle == pytest.approx(math.pi / 2, abs=1e-9) for r in sharp)
    counts = continuity_counts(records)
    assert counts["G2"] + counts["G1"] + counts["G0"] == len(records) and counts["gap"] == 0


def test_a_shape_or_an_object(doc):
    box = Part.makeBox(3, 4, 5)
    feature = doc.addObject("Part::Feature", "Box")
    feature.Shape = box
    from_shape = freecad_euler.edge_continuity(box)
    from_object = freecad_euler.edge_continuity(feature)
    assert len(from_shape) == len(from_object) == 12
    assert all(r.continuity == "G0" for r in from_shape)


def test_tolerances_move_the_classes():
    box = Part.makeBox(10, 10, 10)
    rounded = box.makeFillet(2.0, [e for e in box.Edges if e.BoundBox.ZMin > 9.9])
    strict = continuity_counts(freecad_euler.edge_continuity(rounded))
    lenient = continuity_counts(freecad_euler.edge_continuity(rounded, curvature_tolerance=100.0))
    assert strict["G1"] > 0 and lenient["G1"] == 0 and lenient["G2"] == strict["G2"] + strict["G1"]


def test_measured_volume_of_filleted_box():
    box = Part.makeBox(10, 10, 10)
    rounded = box.makeFillet(2.0, [e for e in box.Edges if e.BoundBox.ZMin > 9.9])
    # the four edge fillets remove (4 - pi) r^2 per unit length; the corners are not simple:
    # compare with OpenCASCADE's own volume, which is accurate on these few-knot faces
    assert measured_volume(rounded) == pytest.approx(rounded.Volume, rel=1e-9)
    assert measured_volume(Part.makeCylinder(3, 7)) == pytest.approx(math.pi * 9 * 7, rel=1e-9)
