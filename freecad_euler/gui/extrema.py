"""The curvature-extremum point of each fillet (run of joined curved edges)."""

import Part

SAMPLES = 64
REFINE_STEPS = 40
JOIN_TOLERANCE = 1e-7
FLAT_TOLERANCE = 1e-3     # a run whose curvature varies less than this (relative) has no extremum


def _is_curved(edge):
    return not isinstance(edge.Curve, (Part.Line, Part.LineSegment))


def _curvature(edge, u):
    try:
        return float(edge.curvatureAt(u))
    except Exception:      # singular parameter (zero speed): skip it
        return 0.0


def _runs(edges):
    """Curved edges grouped into connected runs (shared end points)."""
    curved = [e for e in edges if _is_curved(e)]
    parent = list(range(len(curved)))

    def find(i):
        while parent[i] != i:
            parent[i] = parent[parent[i]]
            i = parent[i]
        return i

    ends = [[v.Point for v in e.Vertexes] for e in curved]
    for i in range(len(curved)):
        for j in range(i + 1, len(curved)):
            if any((p - q).Length <= JOIN_TOLERANCE for p in ends[i] for q in ends[j]):
                parent[find(i)] = find(j)
    groups = {}
    for i, edge in enumerate(curved):
        groups.setdefault(find(i), []).append(edge)
    return list(groups.values())


def _refine(edge, a, b):
    """Golden-section search for the largest curvature on [a, b]."""
    ratio = 0.6180339887498949
    c, d = b - ratio * (b - a), a + ratio * (b - a)
    fc, fd = _curvature(edge, c), _curvature(edge, d)
    for _ in range(REFINE_STEPS):
        if fc >= fd:
            b, d, fd = d, c, fc
            c = b - ratio * (b - a)
            fc = _curvature(edge, c)
        else:
            a, c, fc = c, d, fd
            d = a + ratio * (b - a)
            fd = _curvature(edge, d)
    u = 0.5 * (a + b)
    return u, _curvature(edge, u)


def curvature_extrema(edges):
    """[(point, curvature)]: the point of largest curvature of each curved run.

    Runs of (nearly) constant curvature, such as circles, have no extremum
    and give nothing.
    """
    marks = []
    for run in _runs(edges):
        best = None
        low = float("inf")
        for edge in run:
            first, last = edge.FirstParameter, edge.LastParameter
            params = [first + (last - first) * i / SAMPLES for i in range(SAMPLES + 1)]
            values = [_curvature(edge, u) for u in params]
            low = min(low, min(values))
            i = max(range(len(values)), key=values.__getitem__)
            if best is None or values[i] > best[0]:
                best = (values[i], edge, params, i)
        if best is None:
            continue
        kmax, edge, params, i = best
        if kmax <= 0 or kmax - low <= FLAT_TOLERANCE * kmax:
            continue
        u, k = _refine(edge, params[max(i - 1, 0)], params[min(i + 1, len(params) - 1)])
        if k < kmax:
            u, k = params[i], kmax
        marks.append((edge.valueAt(u), k))
    return marks
