"""Parameter sets on which the closed form must match the 60-digit reference.

Each case is ``(label, kind, m, c, k, x0, v0, t)``; ``kind`` names the class of the case, which
has its own tolerance in ``tests/test_model.py``. Times reach far into the decay
(many time constants) and, for light damping, over many periods; the paper's
parameters are k = 3065 N/m, c = 700 N s/m, x0 = 0.1 m, v0 = 0.
"""

import numpy as np

K, C = 3065.0, 700.0


def _times(m, c, k, decays=40.0, periods=40.0, n=400):
    """Times out to ``decays`` time constants of the slowest mode and at least ``periods`` periods."""
    a = c / (2 * m)
    wn2 = k / m
    if a * a < wn2:
        slow = a  # decay rate of the envelope
    else:
        slow = wn2 / (a + np.sqrt(a * a - wn2))  # slow root, without cancellation
    end = max(decays / slow if slow > 0 else 0.0, periods * 2 * np.pi / np.sqrt(wn2))
    return np.concatenate([[0.0], np.geomspace(end * 1e-9, end, n // 2), np.linspace(0, end, n // 2)[1:]])


def _with_zeta(zeta, m=40.0, k=K):
    return m, float(zeta * 2.0 * np.sqrt(m * k)), k


def hard_cases():
    cases = []
    for m in (30.0, 40.0, C * C / (4 * K), 50.0, C * C / (4 * K * 0.25**2), 640.0):
        cases.append((f"paper m={m:g} kg", "paper", m, C, K, 0.1, 0.0, _times(m, C, K)))
    for delta in (1e-6, 1e-9, 1e-12):
        for sign in (-1, 1):
            m, c, k = _with_zeta(1 + sign * delta)
            cases.append(
                (f"zeta=1{'+' if sign > 0 else '-'}{delta:g}", "near-critical", m, c, k, 0.1, 0.0, _times(m, c, k))
            )
    # exactly critical in double precision: c^2 == 4 m k holds exactly
    for m, c, k in ((49.0, 140.0, 100.0), (1.0, 2.0, 1.0), (40.0, 700.0, 3062.5)):
        assert c * c == 4 * m * k
        cases.append((f"critical m={m:g} c={c:g} k={k:g}", "critical", m, c, k, 0.1, 0.0, _times(m, c, k)))
        cases.append((f"critical v0<0 m={m:g}", "critical", m, c, k, 0.1, -3.0, _times(m, c, k)))
    for zeta in np.geomspace(1e-4, 1e6, 21):
        m, c, k = _with_zeta(zeta)
        # over 40 time constants of light damping the phase w_d t reaches 40/zeta radians: its
        # rounding, eps w_d t, grows as 1/zeta
        kind = "light" if zeta < 0.01 else "sweep"
        cases.append((f"zeta={zeta:.3g}", kind, m, c, k, 0.1, 0.0, _times(m, c, k)))
        cases.append((f"zeta={zeta:.3g} v0=+2", kind, m, c, k, 0.1, 2.0, _times(m, c, k)))
    for m, k in ((1e-6, 1e-3), (1e-6, 1e6), (1e6, 1e-3), (1e6, 1e9), (1e-9, 1e9), (1e9, 1e-6)):
        for zeta in (0.01, 0.999, 1.001, 30.0):
            mm, c, kk = _with_zeta(zeta, m, k)
            cases.append((f"m={m:g} k={k:g} zeta={zeta:g}", "scales", mm, c, kk, 0.1, 0.0, _times(mm, c, kk)))
    for x0, v0 in ((1e-12, 0.0), (1e6, 0.0), (0.0, 1e-9), (0.0, 1e7), (1e3, -1e5), (-0.2, 50.0)):
        for zeta in (0.05, 1.0 + 1e-10, 5.0):
            m, c, k = _with_zeta(zeta)
            cases.append((f"x0={x0:g} v0={v0:g} zeta={zeta:g}", "states", m, c, k, x0, v0, _times(m, c, k)))
    m, c, k = _with_zeta(0.0)
    cases.append(("undamped c=0", "undamped", m, 0.0, k, 0.1, 0.5, _times(m, 0.0, k, periods=100)))
    return cases
