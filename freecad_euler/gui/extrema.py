"""The curvature-extremum point of each fillet on a set of edges.

The curved edges are chained into paths; along each path the unsigned
curvature is sampled and every local maximum is one fillet's extremum
(neighbouring fillets that meet without a straight piece between them meet
at an inflection, where the unsigned curvature has a minimum).  A maximum
inside an edge is refined by golden-section search; one at a joint (the two
halves of an Euler Bézier fillet meet there) is exact already.
"""

from freecad_euler.app.polyline_source import is_line

SAMPLES = 64
REFINE_STEPS = 40
JOIN_TOLERANCE = 1e-7
FLAT_TOLERANCE = 1e-3     # relative variation below which curvature counts as constant
GOLDEN = 0.6180339887498949


def _curvature(edge, u):
    try:
        return float(edge.curvatureAt(u))
    except Exception:      # singular parameter (zero speed): treat as no curvature
        return 0.0


def _ends(edge):
    return edge.valueAt(edge.FirstParameter), edge.valueAt(edge.LastParameter)


def _close(p, q):
    return (p - q).Length <= JOIN_TOLERANCE


def chains(edges):
    """Curved edges -> [(closed, [(edge, forward)])] joined end to start."""
    left = [e for e in edges if not is_line(e)]
    result = []
    while left:
        chain = [(left.pop(0), True)]
        grown = True
        while grown:
            grown = False
            tail_edge, tail_forward = chain[-1]
            tail = _ends(tail_edge)[1 if tail_forward else 0]
            head_edge, head_forward = chain[0]
            head = _ends(head_edge)[0 if head_forward else 1]
            for i, edge in enumerate(left):
                start, end = _ends(edge)
                if _close(start, tail) or _close(end, tail):
                    chain.append((left.pop(i), _close(start, tail)))
                    grown = True
                    break
                if _close(end, head) or _close(start, head):
                    chain.insert(0, (left.pop(i), _close(end, head)))
                    grown = True
                    break
        first_edge, first_forward = chain[0]
        last_edge, last_forward = chain[-1]
        closed = len(chain) > 1 and _close(_ends(first_edge)[0 if first_forward else 1],
                                           _ends(last_edge)[1 if last_forward else 0])
        result.append((closed, chain))
    return result


def _samples(chain):
    """[(edge, u, kappa)] along the chain; a joint is sampled once."""
    rows = []
    for edge, forward in chain:
        first, last = edge.FirstParameter, edge.LastParameter
        params = [first + (last - first) * i / SAMPLES for i in range(SAMPLES + 1)]
        if not forward:
            params.reverse()
        if rows:
            params = params[1:]
        rows += [(edge, u, _curvature(edge, u)) for u in params]
    return rows


def _refine(edge, a, b):
    """Golden-section search for the largest curvature between parameters a and b."""
    if a > b:
        a, b = b, a
    c, d = b - GOLDEN * (b - a), a + GOLDEN * (b - a)
    fc, fd = _curvature(edge, c), _curvature(edge, d)
    for _ in range(REFINE_STEPS):
        if fc >= fd:
            b, d, fd = d, c, fc
            c = b - GOLDEN * (b - a)
            fc = _curvature(edge, c)
        else:
            a, c, fc = c, d, fd
            d = a + GOLDEN * (b - a)
            fd = _curvature(edge, d)
    u = 0.5 * (a + b)
    return u, _curvature(edge, u)


def _local_maxima(values, closed, tolerance):
    """Indices of local maxima (a plateau counts once, at its middle)."""
    n = len(values)
    found = []
    i = 0
    while i < n:
        j = i
        while j + 1 < n and abs(values[j + 1] - values[i]) <= tolerance:
            j += 1
        if closed:
            before, after = values[(i - 1) % n], values[(j + 1) % n]
        else:
            before = values[i - 1] if i > 0 else -1.0
            after = values[j + 1] if j + 1 < n else -1.0
        if values[i] > before + tolerance and values[i] > after + tolerance:
            found.append((i + j) // 2)
        i = j + 1
    return found


def curvature_extrema(edges):
    """[(point, curvature)]: the largest-curvature point of each fillet on ``edges``.

    Curves of (nearly) constant curvature, such as circles, give nothing.
    """
    marks = []
    for closed, chain in chains(edges):
        rows = _samples(chain)
        if closed and len(rows) > 1:
            rows = rows[:-1]
        values = [k for _, _, k in rows]
        if not values:
            continue
        kmax, kmin = max(values), min(values)
        if kmax <= 0 or kmax - kmin <= FLAT_TOLERANCE * kmax:
            continue
        tolerance = 1e-9 * kmax
        for i in _local_maxima(values, closed, tolerance):
            edge, u, k = rows[i]
            if values[i] < FLAT_TOLERANCE * kmax:
                continue
            neighbours = [rows[j] for j in (i - 1, i + 1) if 0 <= j < len(rows)]
            if len(neighbours) == 2 and all(n[0] is edge for n in neighbours):
                ur, kr = _refine(edge, neighbours[0][1], neighbours[1][1])
                if kr >= k:
                    u, k = ur, kr
            marks.append((edge.valueAt(u), k))
    return marks
