"""ISO 2631-1 in suspension.comfort: W_f, motion sickness (Annex D), the comfort bands (Annex C), input checks.

The tests of W_k, the road and the ride are in tests/test_beyond.py.
"""

import re

import numpy as np
import pytest
from scipy import integrate

from suspension import comfort

C, K = 700.0, 3065.0

# W_f weighting factors x 1000 at the one-third-octave bands of ISO 2631-1:1997 Table 3, 0.02 Hz to
# 4 Hz, at the nominal band frequencies, typed from the table as remembered (they are the values of
# the Annex A filter with the Table A.2 parameters, which the test checks independently); kept as
# text so that each is checked to one unit in its own last digit.
WF_TABLE = {
    0.02: "24.2", 0.025: "37.7", 0.0315: "59.7", 0.04: "97.1", 0.05: "157", 0.063: "267", 0.08: "461",
    0.1: "695", 0.125: "895", 0.16: "1006", 0.2: "992", 0.25: "854", 0.315: "619", 0.4: "384", 0.5: "224",
    0.63: "116", 0.8: "53.0", 1.0: "23.5", 1.25: "9.98", 1.6: "3.77", 2.0: "1.55", 2.5: "0.64", 3.15: "0.25",
    4.0: "0.097",
}  # fmt: skip


def last_digit(text):
    """One unit in the last digit of a tabulated number: 0.1 for '24.2', 1 for '157'."""
    return 10.0 ** -(len(text.split(".")[1]) if "." in text else 0)


@pytest.mark.parametrize(("f", "text"), WF_TABLE.items())
def test_wf_matches_the_tabulated_factors(f, text):
    """Within one unit of the table's last digit at every band from 0.02 Hz to 4 Hz."""
    assert 1000 * comfort.wf_weighting(f) == pytest.approx(float(text), abs=last_digit(text))


def test_wf_matches_an_independent_evaluation_of_its_transfer_function():
    """The product of the factors of Annex A with W_f's parameters, typed here, at s = 2 pi i f."""
    f = np.geomspace(0.005, 50, 300)
    s = 2j * np.pi * f
    w1, w2, w4, w5, w6 = (2 * np.pi * x for x in (0.08, 0.63, 0.25, 0.0625, 0.1))
    q1 = 1 / np.sqrt(2)
    hh = s**2 / (s**2 + w1 * s / q1 + w1**2)
    hl = w2**2 / (s**2 + w2 * s / q1 + w2**2)
    ht = 1 / (1 + s / (0.86 * w4) + s**2 / w4**2)  # f3 = infinity
    hs = (s**2 + w5 * s / 0.80 + w5**2) / (s**2 + w6 * s / 0.80 + w6**2)
    np.testing.assert_allclose(comfort.wf_weighting(f), np.abs(hh * hl * ht * hs), rtol=1e-12)


def test_wf_parameters_are_those_of_annex_a():
    """As tabulated for ISO 8041 in the Larson Davis HVM200 Reference Manual, Table 3.1."""
    expected = dict(f1=0.08, f2=0.63, f3=np.inf, f4=0.25, q4=0.86, f5=0.0625, q5=0.80, f6=0.1, q6=0.80)
    assert comfort.WF == expected


@pytest.mark.parametrize("weighting", [comfort.wk_weighting, comfort.wf_weighting])
@pytest.mark.parametrize("shape", [(0,), (1,), (3,), (2, 3)])
def test_weightings_return_an_array_of_the_shape_of_an_array(weighting, shape):
    f = np.linspace(0.1, 10, int(np.prod(shape))).reshape(shape)
    out = weighting(f)
    assert isinstance(out, np.ndarray)
    assert out.shape == shape
    if out.size:
        np.testing.assert_array_equal(out.ravel(), [weighting(x) for x in f.ravel()])


@pytest.mark.parametrize("weighting", [comfort.wk_weighting, comfort.wf_weighting])
def test_weightings_return_a_float_for_a_scalar(weighting):
    for f in (1.0, 2, np.float64(0.5), np.array(0.5)):
        out = weighting(f)
        assert np.ndim(out) == 0
        assert isinstance(out, float)  # numpy.float64 is a float
    assert weighting(0.0) == 0.0  # the high pass blocks the static component


def test_wk_returns_an_array_for_a_length_one_array():
    """It used to return a scalar for a length-1 array."""
    out = comfort.wk_weighting([6.3])
    assert isinstance(out, np.ndarray)
    assert out.shape == (1,)


def direct_rms(m, c, g_d, weighting, points, speed=50 / 3.6):
    """The one-mass weighted r.m.s. written out here: body acceleration, road G_d(n0) and weighting, by quad."""
    wn2, two_zeta_wn = K / m, c / m

    def integrand(f):
        w = 2 * np.pi * f
        t2 = (wn2**2 + (two_zeta_wn * w) ** 2) / ((wn2 - w * w) ** 2 + (two_zeta_wn * w) ** 2)
        road = g_d * (f / speed / 0.1) ** -2 / speed
        return float(w**4 * t2 * weighting(f) ** 2 * road)

    value, _ = integrate.quad(integrand, 0.011 * speed, 2.83 * speed, points=points, limit=1000, epsabs=0, epsrel=1e-12)
    return np.sqrt(value)


def test_weighted_rms_with_wf_matches_a_direct_integration():
    expected = direct_rms(640.0, C, 64e-6, comfort.wf_weighting, [0.1, 0.25, 0.35, 0.63])  # class B
    assert comfort.weighted_rms(640.0, C, K, "B", 50 / 3.6, weighting="f") == pytest.approx(expected, rel=1e-8)


@pytest.mark.parametrize("c", [10.0, 2.0])
def test_weighted_rms_at_light_damping_matches_a_direct_integration(c):
    """zeta = 0.013 and 0.0026 at 50 kg: a narrow resonance peak, which a loose quadrature misses (by
    0.2 % and 3 % with an absolute tolerance of 1 m^2/s^4); the peak is a breakpoint of the reference."""
    peak = np.sqrt(K / 50.0) / (2 * np.pi)
    expected = direct_rms(50.0, c, 16e-6, comfort.wk_weighting, [peak])  # class A
    assert comfort.weighted_rms(50.0, c, K, "A", 50 / 3.6) == pytest.approx(expected, rel=1e-8)


def test_weighted_rms_keeps_wk_as_its_default():
    assert comfort.weighted_rms(50.0, C, K, "A") == comfort.weighted_rms(50.0, C, K, "A", weighting="k")
    unweighted = comfort.weighted_rms(50.0, C, K, "A", weighted=False)
    assert comfort.weighted_rms(50.0, C, K, "A", weighted=False, weighting="f") == unweighted


def test_wf_weights_a_floating_mass_more_than_a_stiff_one():
    """W_f looks at 0.1 Hz to 0.5 Hz: the heavy, slow mass feels more of it, the light one less."""
    heavy = comfort.weighted_rms(640.0, C, K, "B", weighting="f")
    light = comfort.weighted_rms(50.0, C, K, "B", weighting="f")
    assert heavy > light


def test_msdv_of_a_stationary_motion():
    assert float(comfort.msdv(0.1, 3600.0)) == pytest.approx(6.0, rel=1e-15)
    assert float(comfort.msdv(0.5, 0.0)) == 0.0
    np.testing.assert_allclose(comfort.msdv([[0.1], [0.2]], [100.0, 400.0]), [[1.0, 2.0], [2.0, 4.0]], rtol=1e-15)


def test_msdv_is_the_root_of_the_integral_of_the_squared_acceleration():
    """Annex D's definition, sqrt(integral of a_w(t)^2 dt), for a sinusoid of known r.m.s."""
    t = np.linspace(0.0, 600.0, 600_001)
    a = np.sqrt(2) * 0.3 * np.sin(2 * np.pi * 0.2 * t)  # r.m.s. 0.3 m/s^2, whole periods
    dose = np.sqrt(integrate.trapezoid(a**2, t))
    assert float(comfort.msdv(0.3, 600.0)) == pytest.approx(dose, rel=1e-9)


def test_vomiting_percentage_is_a_third_of_the_dose_for_a_mixed_population():
    assert float(comfort.vomiting_percentage(6.0)) == pytest.approx(2.0, rel=1e-15)
    assert float(comfort.vomiting_percentage(6.0, k_m=0.5)) == pytest.approx(3.0, rel=1e-15)
    np.testing.assert_allclose(comfort.vomiting_percentage([0.0, 3.0, 30.0]), [0.0, 1.0, 10.0], rtol=1e-15)


# --- Annex C ------------------------------------------------------------------------------------

NOT, LITTLE, FAIRLY = "not uncomfortable", "a little uncomfortable", "fairly uncomfortable"
UNC, VERY, EXTREME = "uncomfortable", "very uncomfortable", "extremely uncomfortable"

# ISO 2631-1 Annex C: each edge (m/s^2), the labels just below it and the labels at and just above it.
EDGES = {
    0.315: ([NOT], [LITTLE]),
    0.5: ([LITTLE], [LITTLE, FAIRLY]),
    0.63: ([LITTLE, FAIRLY], [FAIRLY]),
    0.8: ([FAIRLY], [FAIRLY, UNC]),
    1.0: ([FAIRLY, UNC], [UNC]),
    1.25: ([UNC], [UNC, VERY]),
    1.6: ([UNC, VERY], [VERY]),
    2.0: ([VERY], [VERY, EXTREME]),
    2.5: ([VERY, EXTREME], [EXTREME]),
}


@pytest.mark.parametrize(("edge", "labels"), EDGES.items())
def test_comfort_reactions_on_both_sides_of_every_band_edge(edge, labels):
    below, above = labels
    assert comfort.comfort_reactions(edge - 1e-9) == below
    assert comfort.comfort_reactions(np.nextafter(edge, 0)) == below
    assert comfort.comfort_reactions(edge) == above
    assert comfort.comfort_reactions(edge + 1e-9) == above


def test_comfort_reactions_far_from_the_edges():
    assert comfort.comfort_reactions(0.0) == [NOT]
    assert comfort.comfort_reactions(0.4) == [LITTLE]
    assert comfort.comfort_reactions(0.55) == [LITTLE, FAIRLY]
    assert comfort.comfort_reactions(1.4) == [UNC, VERY]
    assert comfort.comfort_reactions(2.2) == [VERY, EXTREME]
    assert comfort.comfort_reactions(100.0) == [EXTREME]


def test_comfort_edges_are_those_of_annex_c():
    assert comfort.COMFORT_EDGES == tuple(EDGES)


def test_comfort_bands_are_those_of_annex_c():
    """ISO 2631-1:1997 Annex C, the likely reactions to a_w in public transport (m/s^2)."""
    annex_c = (
        (NOT, 0.0, 0.315),
        (LITTLE, 0.315, 0.63),
        (FAIRLY, 0.5, 1.0),
        (UNC, 0.8, 1.6),
        (VERY, 1.25, 2.5),
        (EXTREME, 2.0, np.inf),
    )
    assert comfort.COMFORT_BANDS == annex_c


@pytest.mark.parametrize("edge", EDGES)
@pytest.mark.parametrize("delta", [-1e-3, -1e-6, 0.0, 1e-6, 1e-3])
def test_comfort_margin_on_both_sides_of_every_band_edge(edge, delta):
    margin = comfort.comfort_margin(edge + delta)
    assert margin.edge == edge
    assert margin.distance == pytest.approx(delta, abs=1e-12)
    assert margin.relative == pytest.approx(delta / edge, abs=1e-12)


def test_comfort_margin_says_how_far_above_an_edge():
    """The book's sentence: 0.632 m/s^2 is 0.3 % above the 0.63 band edge."""
    margin = comfort.comfort_margin(0.632)
    assert margin.edge == 0.63
    assert margin.distance == pytest.approx(0.002, rel=1e-9)
    assert f"{margin.relative:.1%}" == "0.3%"
    edge, distance, relative = comfort.comfort_margin(0.3)  # a named tuple
    assert (edge, distance, relative) == (0.315, pytest.approx(-0.015), pytest.approx(-0.015 / 0.315))


def test_comfort_margin_midway_and_at_the_ends():
    assert comfort.comfort_margin(0.0).edge == 0.315
    assert comfort.comfort_margin(10.0).edge == 2.5
    assert comfort.comfort_margin(0.9).edge == 0.8  # midway between 0.8 and 1: the lower
    assert comfort.comfort_margin(0.9000001).edge == 1.0


# --- input checks -------------------------------------------------------------------------------

ROAD = comfort.road_profile
BAD_INPUTS = [
    (comfort.road_psd, (0.1, "I"), "got 'I'"),
    (comfort.road_psd, (0.1, 2), "road_class must be one of ['A', 'B', 'C', 'D', 'E', 'F', 'G', 'H'], got 2"),
    (comfort.road_psd, (0.0, "A"), "spatial frequency must be positive and finite, got n=0.0 cycles/m"),
    (comfort.road_psd, ([0.1, np.nan], "A"), "got n=nan cycles/m (at index 1)"),
    (comfort.road_psd, ("x", "A"), "spatial frequency must be a real numbe"),
    (ROAD, (0.0, 0.1), "road length must be positive and finite, got length=0.0 m"),
    (ROAD, (100.0, -0.1), "sample spacing must be positive and finite, got dx=-0.1 m"),
    (ROAD, (100.0, 0.5), "dx must be at most 0.1767 m to resolve 2.83 cycles/m, got dx=0.5 m"),
    (ROAD, (1.0, 0.1), "length must hold at least 16 samples of dx, got length=1.0 m"),
    (ROAD, (100.0, [0.1, 0.1]), "sample spacing must be a single number in m, got dx of shape (2,)"),
    (ROAD, (100.0, 0.1, "Z"), "road_class must be one of"),
    (ROAD, (100.0, 0.1, "A", -1), "seed must be a non-negative whole number, got seed=-1"),
    (ROAD, (100.0, 0.1, "A", 1.5), "seed must be a non-negative whole number, got seed=1.5"),
    (ROAD, (100.0, 0.1, "A", True), "seed must be a non-negative whole number, got seed=True"),
    (comfort.wk_weighting, (-1.0,), "frequency must be non-negative and finite, got f=-1.0 Hz"),
    (comfort.wf_weighting, ([1.0, np.inf],), "frequency must be non-negative and finite, got f=inf Hz (at index 1)"),
    (comfort.wf_weighting, ("a",), "frequency must be a real numbe"),
    (comfort.wk_filter, (200.0,), "fs must be at least 1000 Hz for the W_k filter, got fs=200.0 Hz"),
    (comfort.wk_filter, (np.nan,), "sample rate must be positive and finite, got fs=nan Hz"),
    (comfort.wk_filter, ([1000.0, 2000.0],), "sample rate must be a single number in Hz, got fs of shape (2,)"),
    (comfort.weighted_rms, (-50.0, C, K), "mass must be positive and finite, got m=-50.0 kg"),
    (comfort.weighted_rms, (50.0, 0.0, K), "damping coefficient must be positive and finite, got c=0.0 N s/m"),
    (comfort.weighted_rms, (50.0, C, np.nan), "stiffness must be positive and finite, got k=nan N/m"),
    (comfort.weighted_rms, ([50.0, 60.0], C, K), "mass must be a single number in kg, got m of shape (2,)"),
    (comfort.weighted_rms, (50.0, C, K, "Q"), "road_class must be one of"),
    (comfort.weighted_rms, (50.0, C, K, "A", 0.0), "speed must be positive and finite, got speed=0.0 m/s"),
    (comfort.weighted_rms, (50.0, C, K, "A", 10.0, "yes"), "weighted must be True or False, got weighted='yes'"),
    (comfort.weighted_rms, (50.0, C, K, "A", 10.0, True, "d"), "must be one of ['f', 'k'], got weighting='d'"),
    (comfort.simulate_ride, (-50.0, C, K), "mass must be positive and finite, got m=-50.0 kg"),
    (comfort.simulate_ride, (50.0, -C, K), "damping coefficient must be non-negative and finite, got c=-700.0 N s/m"),
    (comfort.simulate_ride, (50.0, C, 0.0), "stiffness must be positive and finite, got k=0.0 N/m"),
    (comfort.simulate_ride, (50.0, C, K, "J"), "road_class must be one of"),
    (comfort.simulate_ride, (50.0, C, K, "A", -1.0), "speed must be positive and finite, got speed=-1.0 m/s"),
    (comfort.simulate_ride, (50.0, C, K, "A", 10.0, 0.0), "duration must be positive and finite, got duration=0.0 s"),
    (comfort.simulate_ride, (50.0, C, K, "A", 10.0, 5.0, 500.0), "fs must be at least 1000 Hz"),
    (comfort.simulate_ride, (50.0, C, K, "A", 10.0, 5.0, 1000.0, -3), "seed must be a non-negative whole numbe"),
    (comfort.comfort_reactions, (-0.1,), "acceleration must be non-negative and finite, got a_w=-0.1 m/s^2"),
    (comfort.comfort_reactions, (np.nan,), "got a_w=nan m/s^2"),
    (comfort.comfort_reactions, ([0.1, 0.2],), "weighted r.m.s. acceleration must be a single number in m/s^2"),
    (comfort.comfort_margin, (-1.0,), "acceleration must be non-negative and finite, got a_w=-1.0 m/s^2"),
    (comfort.comfort_margin, (np.inf,), "got a_w=inf m/s^2"),
    (comfort.msdv, (-0.1, 10.0), "W_f-weighted r.m.s. acceleration must be non-negative and finite, got a_wf_rms=-0.1"),
    (comfort.msdv, (0.1, -10.0), "duration must be non-negative and finite, got duration=-10.0 s"),
    (comfort.vomiting_percentage, (-1.0,), "dose value must be non-negative and finite, got MSDV_z=-1.0 m/s^1.5"),
    (comfort.vomiting_percentage, (1.0, 0.0), "K_m must be positive and finite, got k_m=0.0 % per m/s^1.5"),
]  # fmt: skip


@pytest.mark.parametrize(("function", "args", "message"), BAD_INPUTS, ids=lambda x: getattr(x, "__name__", None))
def test_every_public_function_names_a_bad_input(function, args, message):
    with pytest.raises(ValueError, match=re.escape(message)):
        function(*args)


def test_a_negative_mass_no_longer_gives_a_ride():
    """simulate_ride used to return an r.m.s. of 2.8e74 m/s^2 for m = -50 kg."""
    with pytest.raises(ValueError, match=re.escape("got m=-50.0 kg")):
        comfort.simulate_ride(-50.0, C, K, "A", duration=5.0)


# --- judging a claim of comfort -----------------------------------------------------------------


@pytest.mark.parametrize(
    ("a_w", "verdict", "worse", "largest", "road"),
    [
        ({"A": 0.045, "B": 0.089, "C": 0.179}, "not contradicted", (), 0.179, "C"),
        # 0.315 m/s^2, where Annex C's 'a little uncomfortable' begins, is no longer 'not uncomfortable' alone
        ({"A": 0.3149, "B": 0.315}, "contradicted", ("B",), 0.315, "B"),
        ({"C": 2.0, "A": 0.1, "B": 0.9}, "contradicted", ("C", "B"), 2.0, "C"),
        ({"B": 0.2, "A": 0.2}, "not contradicted", (), 0.2, "B"),  # of equal values, the first road
        ({"A": 0.0}, "not contradicted", (), 0.0, "A"),
        ({"C": 0.1, "A": 0.5}, "contradicted", ("A",), 0.5, "A"),  # the largest value, not the last road
    ],
)
def test_judge_comfort_against_the_band_of_annex_c(a_w, verdict, worse, largest, road):
    judgement = comfort.judge_comfort(a_w)
    assert judgement == (verdict, worse, largest, road)
    assert judgement.contradicted is (verdict == "contradicted")


def test_judge_comfort_names_the_road_of_a_bad_value_and_refuses_no_road():
    with pytest.raises(
        ValueError, match=r"road 'B': weighted r.m.s. acceleration must be non-negative and finite, got a_w=-0.1"
    ):
        comfort.judge_comfort({"A": 0.1, "B": -0.1})
    with pytest.raises(ValueError, match=r"road 'A': .*got a_w=nan"):
        comfort.judge_comfort({"A": float("nan")})
    with pytest.raises(ValueError, match="at least one road, got none"):
        comfort.judge_comfort({})


def test_road_profile_and_simulate_ride_default_to_the_documented_seed_duration_and_rate():
    default, seeded = comfort.road_profile(50.0, 0.05, "B"), comfort.road_profile(50.0, 0.05, "B", seed=0)
    other = comfort.road_profile(50.0, 0.05, "B", seed=1)
    assert np.array_equal(default[1], seeded[1]) and not np.array_equal(default[1], other[1])
    ride = comfort.simulate_ride(50.0, C, K)  # 60 s at 1000 Hz over class A, seed 0
    again = comfort.simulate_ride(50.0, C, K, road_class="A", duration=60.0, fs=1000.0, seed=0)
    assert len(ride["t"]) == 60_000 and ride["t"][1] == pytest.approx(1e-3, rel=1e-12)
    assert np.array_equal(ride["acc"], again["acc"])


def test_simulate_ride_gives_the_steady_state_displacement_of_the_periodic_road():
    """The road repeats over the record, so the steady motion is X = H(i 2 pi f) Z at every frequency of
    its discrete Fourier transform, H = (c s + k) / (m s^2 + c s + k): the ride, not its start from rest."""
    m, fs = 50.0, 1000.0
    ride = comfort.simulate_ride(m, C, K, road_class="A", duration=5.0, fs=fs, seed=3)
    z = ride["road"]
    f = np.fft.rfftfreq(z.size, 1 / fs)
    s = 2j * np.pi * f
    steady = np.fft.irfft((C * s + K) / (m * s**2 + C * s + K) * np.fft.rfft(z), n=z.size)
    assert np.max(np.abs(ride["x"] - steady)) <= 1e-3 * np.max(np.abs(steady))
    assert ride["x"][0] == pytest.approx(steady[0], rel=1e-2, abs=1e-3 * np.max(np.abs(steady)))


@pytest.mark.parametrize(("m", "c"), [(50.0, C), (640.0, C), (50.0, 0.0), (30.0, 9000.0)])
def test_simulate_ride_is_scipy_lsim_on_the_road_run_twice(m, c):
    """The ride's recurrence, run by lfilter, gives what ``scipy.signal.lsim`` gives on the same inputs.

    Underdamped, lightly damped, undamped (the start from rest never dies out: the two differ most) and
    overdamped; the road rebuilt from road_profile with the ride's seed, its rate the slope times the speed.
    """
    from scipy import signal

    speed, fs, duration = 50 / 3.6, 1000.0, 4.0
    ride = comfort.simulate_ride(m, c, K, "B", speed=speed, duration=duration, fs=fs, seed=5)
    _, z, slope = comfort.road_profile(speed * duration, speed / fs, "B", seed=5)
    a, b = [[0.0, 1.0], [-K / m, -c / m]], [[0.0, 0.0], [K / m, c / m]]
    system = signal.StateSpace(a, b, [[1.0, 0.0], [-K / m, -c / m]], [[0.0, 0.0], [K / m, c / m]])
    u = np.column_stack([np.tile(z, 2), np.tile(slope * speed, 2)])
    _, y, _ = signal.lsim(system, u, np.arange(2 * z.size) / fs)
    for column, name in ((0, "x"), (1, "acc")):
        expected = y[z.size :, column]
        assert np.max(np.abs(ride[name] - expected)) <= 1e-9 * np.max(np.abs(expected)), name


def test_road_profile_is_the_documented_sum_of_cosines():
    """The elevation summed directly, z(x) = sum_i A_i cos(2 pi n_i x + phi_i), with A_i = sqrt(2 G_d(n_i) dn)
    in the ISO band and phases phi_i uniform on [0, 2 pi) from numpy's default generator with the seed
    (as the docstring says): the inverse FFT of road_profile evaluates the same sum."""
    length, dx, seed = 20.0, 0.1, 5
    x, z, slope = comfort.road_profile(length, dx, "C", seed=seed)
    count = x.size
    n = np.arange(count // 2 + 1) / length
    phase = np.random.default_rng(seed).uniform(0.0, 2 * np.pi, n.size)
    inside = (n >= 0.011) & (n <= 2.83)
    g_d = 256e-6 * (np.where(inside, n, 0.1) / 0.1) ** -2  # class C, G_d(n0) = 256e-6 m^3
    amplitude = np.where(inside, np.sqrt(2 * g_d * n[1]), 0.0)
    amplitude[-1] /= 2  # the Nyquist term (count even) enters the inverse FFT once, not twice
    arg = 2 * np.pi * np.outer(x, n) + phase
    np.testing.assert_allclose(z, np.cos(arg) @ amplitude, rtol=0, atol=1e-12 * np.max(np.abs(z)))
    expected_slope = -np.sin(arg) @ (2 * np.pi * n * amplitude)
    np.testing.assert_allclose(slope, expected_slope, rtol=0, atol=1e-12 * np.max(np.abs(slope)))
