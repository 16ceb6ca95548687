import sys, time, cProfile, pstats
sys.path.insert(0, "/work/wt/corpus"); sys.path.insert(0, "/work/wt/corpus/tests/corpus")
from freecad_euler.app.freecad_path import add_freecad; add_freecad()
import FreeCAD, Part, numpy as np
import corpus_reader as cr, corpus_checks as cc
from freecad_euler.app.profile import read_profile
ident = sys.argv[1]; method = sys.argv[2]
src = [(s,p) for s,p in cr.source_files() if p.stem in ident]
prof = [x for s,p in src for x in (cr._dxf_profile if p.suffix.lower()==".dxf" else cr._document_profiles)(s,p) if x.id == ident][0]
doc = FreeCAD.newDocument("C")
base = doc.addObject("Part::Feature", "Profile"); base.Shape = prof.shape
o = cc.Outcome(prof.id, method)
pr = cProfile.Profile(); pr.enable()
t=time.time()
fillet, corners = cc.round_profile_feature(base, method, o)
print("total", time.time()-t, "make_fillet", o.seconds)
pr.disable()
print(o.status, o.problems(), o.refusals[:3])
pstats.Stats(pr).sort_stats("cumulative").print_stats(int(sys.argv[3]) if len(sys.argv) > 3 else 35)
