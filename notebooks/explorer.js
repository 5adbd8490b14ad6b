// The free response of m x'' + c x' + k x = 0 in the browser: the body of the Bokeh CustomJS
// callback of the book's explorer page (explorer.ipynb, beside this file, inlines it).
//
// The formulas mirror suspension.model.free_response and characteristic_roots operation for
// operation, so that the page plots what the package computes:
//   a = c/2m, wn2 = k/m, D = a^2 - wn2, p0 = x0, r = v0 + a x0;
//   underdamped (D < 0), w = sqrt(-D):   x = e^{-at} (x0 cos wt + (r/w) sin wt);
//   near-critical (|D| tmax^2 <= 2^-53): x = e^{-at} (x0 + r t), exact to double precision;
//   overdamped (D > 0), s = sqrt(D):     x = e^{l1 t} (x0 + (x0/2 - r/2s) expm1(-2st)),
//     with the slow root l1 = -wn2 / (a + s), which neither overflows (no cosh, sinh) nor loses
//     accuracy near critical damping or at large damping ratios.
// The readouts mirror suspension.measures: the damped period, the first overshoot after a
// release from rest, and the 2 % settling time, the last time |x| equals 2 % of |x0|, found on
// the exact response as measures.settling_time finds it.
//
// Displacements are in mm: the response is linear in (x0, v0), so x in mm is the response to
// x0 in mm and v0 in mm/s.
//
// Bokeh passes the objects named in CustomJS's args as variables: `action` says what called
// (a slider or a button), the sliders, the data sources, the readouts, the plot's ranges and
// the starting values. Outside Bokeh (a test that evaluates this file) they are undefined and
// only the functions are defined.

const SEAM = 2 ** -53; // suspension.model._SEAM
const BAND = 0.02; // the settling band, a share of |x0| (suspension.measures.settling_time)
const MAX_PINNED = 5; // pinned curves kept; the oldest goes first

function freeResponse(t, m, c, k, x0, v0) {
  const a = c / (2.0 * m);
  const wn2 = k / m;
  const d = a * a - wn2;
  let tmax = 0.0;
  for (const ti of t) {
    tmax = Math.max(tmax, ti);
  }
  const p0 = x0;
  const r = v0 + a * x0;
  const near = Math.abs(d) * (tmax * tmax) <= SEAM;
  const root = Math.sqrt(Math.abs(d));
  const x = new Float64Array(t.length);
  if (near) {
    for (let i = 0; i < t.length; i++) {
      x[i] = Math.exp(-a * t[i]) * (p0 + r * t[i]);
    }
  } else if (d > 0) {
    const q = 0.5 * p0 - r / (2.0 * root);
    const slow = -wn2 / (a + root);
    for (let i = 0; i < t.length; i++) {
      x[i] = Math.exp(slow * t[i]) * (p0 + q * Math.expm1(-2.0 * root * t[i]));
    }
  } else {
    const q = r / root;
    for (let i = 0; i < t.length; i++) {
      const wt = root * t[i];
      x[i] = Math.exp(-a * t[i]) * (p0 * Math.cos(wt) + q * Math.sin(wt));
    }
  }
  return x;
}

// The roots of m l^2 + c l + k = 0 as [[re1, im1], [re2, im2]], in the paper's order (eq. 8):
// l1 the slow one when real, -a + i w when complex.
function characteristicRoots(m, c, k) {
  const a = c / (2.0 * m);
  const wn2 = k / m;
  const d = a * a - wn2;
  if (d > 0) {
    const s = Math.sqrt(d);
    return [
      [-wn2 / (a + s), 0.0],
      [-(a + s), 0.0],
    ];
  }
  const w = Math.sqrt(-d);
  return [
    [-a, w],
    [-a, -w],
  ];
}

function dampingRatio(m, c, k) {
  return c / (2.0 * Math.sqrt(m) * Math.sqrt(k));
}

// The damped angular frequency (0 when the motion does not oscillate), as model.damped_frequency.
function dampedFrequency(m, c, k) {
  const a = c / (2.0 * m);
  return Math.sqrt(Math.max(-(a * a - k / m), 0.0));
}

// The sign of c^2 - 4mk in double precision, as suspension.model.regime decides it.
function regime(m, c, k) {
  const sign = Math.sign(c * c - 4.0 * m * k);
  return sign > 0 ? "overdamped" : sign < 0 ? "underdamped" : "critically damped";
}

// The decay envelope R e^{-at}, R = hypot(x0, (v0 + a x0)/w), of an underdamped response
// (model.decay_envelope); null when the motion does not oscillate.
function decayEnvelope(t, m, c, k, x0, v0) {
  const a = c / (2.0 * m);
  const d = a * a - k / m;
  if (d >= 0) {
    return null;
  }
  const b = (v0 + a * x0) / Math.sqrt(-d);
  const amplitude = Math.hypot(x0, b);
  return Float64Array.from(t, (ti) => amplitude * Math.exp(-a * ti));
}

// The first overshoot after a release from rest, a share of x0 (measures.overshoot).
function overshoot(m, c, k) {
  const zeta = dampingRatio(m, c, k);
  return zeta >= 1 ? 0.0 : Math.exp((-zeta * Math.PI) / Math.sqrt(1 - zeta * zeta));
}

// A root of f between lo and hi, where f changes sign, by bisection to the last bits.
function bisect(f, lo, hi) {
  let flo = f(lo);
  for (let i = 0; i < 200 && hi - lo > 1e-14 * Math.max(1.0, Math.abs(hi)); i++) {
    const mid = 0.5 * (lo + hi);
    const fmid = f(mid);
    if (fmid === 0) {
      return mid;
    }
    if (Math.sign(fmid) === Math.sign(flo)) {
      [lo, flo] = [mid, fmid];
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

// The time t > 0 where tanh(rt)/r = y (t = y when r = 0), or null (measures._first_root).
function firstRoot(y, r) {
  if (!(y > 0 && y < Infinity) || r * y >= 1) {
    return null;
  }
  return r ? Math.atanh(r * y) / r : y;
}

// The last time at which |x(t)| = BAND |x0| (s), as suspension.measures.settling_time finds it:
// after the last extreme outside the band; NaN when it is not defined (x0 = 0, or c = 0).
function settlingTime(m, c, k, x0, v0) {
  if (x0 === 0 || c === 0) {
    return NaN;
  }
  const level = BAND * Math.abs(x0);
  const outside = (t) => Math.abs(freeResponse([t], m, c, k, x0, v0)[0]) - level;
  const a = c / (2 * m);
  const q = a * v0 + (k / m) * x0;
  const w = dampedFrequency(m, c, k);
  if (w > 0) {
    const half = Math.PI / w;
    const angle = Math.atan2(w * v0, q);
    const first = (angle - Math.PI * Math.floor(angle / Math.PI)) / w; // mod pi, as numpy's
    if (outside(first) <= 0) {
      return bisect(outside, 0.0, first);
    }
    let inside = 1;
    while (outside(first + inside * half) > 0) {
      inside *= 2;
    }
    let last = 0;
    while (inside - last > 1) {
      const mid = Math.floor((last + inside) / 2);
      if (outside(first + mid * half) > 0) {
        last = mid;
      } else {
        inside = mid;
      }
    }
    return bisect(outside, first + last * half, first + inside * half);
  }
  const extreme = firstRoot(q ? v0 / q : Infinity, Math.sqrt(Math.max(a * a - k / m, 0.0)));
  if (extreme !== null && outside(extreme) <= 0) {
    return bisect(outside, 0.0, extreme);
  }
  const start = extreme === null ? 0.0 : extreme;
  let end = start + 1 / a;
  while (outside(end) > 0) {
    end *= 2;
  }
  return bisect(outside, start, end);
}

// The smallest of 1, 2, 5 times a power of ten at least value (explorer.nice_ceiling).
function niceCeiling(value) {
  const power = 10 ** Math.floor(Math.log10(value));
  for (const step of [1, 2, 5, 10]) {
    if (step * power >= value * (1 - 1e-12)) {
      return Number((step * power).toPrecision(12));
    }
  }
  return 10 * power;
}

// A number to a fixed number of decimals, with a minus sign (U+2212) rather than a hyphen: the
// digits the book's pages give the same quantities (suspension.quantities): the damping ratio to
// 5 decimals, the roots to 4, the critical mass to 3, the damped period to 3.
function format(value, decimals) {
  return value.toFixed(decimals).replaceAll("-", "−");
}

const SUPERSCRIPTS = { 0: "⁰", 1: "¹", 2: "²", 3: "³", 4: "⁴", 5: "⁵", 6: "⁶", 7: "⁷", 8: "⁸", 9: "⁹", "-": "⁻" };

// To three significant digits, as the book gives overshoots and settling times; below 10⁻³ as
// 1.68 × 10⁻¹⁴, as suspension.quantities writes a small number.
function significant(value) {
  if (value !== 0 && Math.abs(value) < 1e-3) {
    const [mantissa, exponent] = value.toExponential(2).split("e");
    const power = String(Number(exponent)).replace(/[-0-9]/g, (d) => SUPERSCRIPTS[d]);
    return `${mantissa} × 10${power}`.replaceAll("-", "−");
  }
  return value.toPrecision(3).replaceAll("-", "−");
}

// A slider's value as it reads, without trailing zeros: 640, 0.1, 3065.8.
function plain(value) {
  return String(Number(value.toPrecision(6))).replaceAll("-", "−");
}

function formatRoot([re, im]) {
  if (im === 0) {
    return `${format(re, 4)} 1/s`;
  }
  return `${format(re, 4)} ${im < 0 ? "−" : "+"} ${format(Math.abs(im), 4)} i 1/s`;
}

function timeGrid(tEnd, n) {
  const t = new Float64Array(n);
  for (let i = 0; i < n; i++) {
    t[i] = (tEnd * i) / (n - 1);
  }
  return t;
}

// The sliders' values: m (kg), c (N s/m), k (N/m), x0 (mm), v0 (m/s).
function settings() {
  return { m: mass.value, c: damping.value, k: stiffness.value, x0: x0.value, v0: v0.value };
}

// The curve of settings s in mm, at the times t.
function curve(t, s) {
  return freeResponse(t, s.m, s.c, s.k, s.x0, 1000.0 * s.v0);
}

function shown(index) {
  return overlays.active.includes(index);
}

function describe(s) {
  return (
    `m = ${plain(s.m)} kg, c = ${plain(s.c)} N s/m, k = ${plain(s.k)} N/m, ` +
    `x0 = ${plain(s.x0)} mm, v0 = ${plain(s.v0)} m/s`
  );
}

// Recompute every curve and the readouts from the sliders' values. The axes stay as they are,
// but for the time axis, which runs over the time shown.
function update() {
  const s = settings();
  if (message.tags[0] !== JSON.stringify(s)) {
    message.text = ""; // a message of the c²/4k button holds for the settings it was given
  }
  const { m, c, k } = s;
  const t = timeGrid(duration.value, source.data.t.length);
  source.data = { t, x: curve(t, s) };
  const cases = { t };
  for (const mc of masses) {
    cases[`x${mc}`] = curve(t, { ...paper, m: mc });
  }
  caseSource.data = cases;
  const upper = decayEnvelope(t, m, c, k, s.x0, 1000.0 * s.v0);
  envelopeSource.data =
    upper === null ? { t: [], upper: [], lower: [] } : { t, upper, lower: upper.map((u) => -u) };
  const pins = pinnedSource.data;
  const ys = pins.m.map((_, i) => curve(t, { m: pins.m[i], c: pins.c[i], k: pins.k[i], x0: pins.x0[i], v0: pins.v0[i] }));
  pinnedSource.data = { ...pins, xs: pins.m.map(() => t), ys };
  xRange.start = 0.0;
  xRange.end = duration.value;
  xRange.reset_start = 0.0;
  xRange.reset_end = duration.value;
  for (const line of caseLines) {
    line.visible = shown(0);
  }
  for (const line of envelopeLines) {
    line.visible = shown(1) && upper !== null;
  }
  for (const item of legendItems.cases) {
    item.visible = shown(0);
  }
  legendItems.envelope.visible = shown(1) && upper !== null;
  legendItems.pinned.visible = pins.m.length > 0;

  const [l1, l2] = characteristicRoots(m, c, k);
  const critical = (c * c) / (4.0 * k);
  const w = dampedFrequency(m, c, k);
  // measures.damped_period: defined when zeta < 1 (at zeta = 1 in doubles w may still be > 0)
  const period = w > 0 && dampingRatio(m, c, k) < 1 ? `<span class="explorer-period">${format((2 * Math.PI) / w, 3)}</span> s` : "none, no oscillation";
  const settling = settlingTime(m, c, k, s.x0, 1000.0 * s.v0); // mm and mm/s
  const settles = Number.isNaN(settling)
    ? c === 0
      ? "never (c = 0)"
      : "not defined (x0 = 0)"
    : `<span class="explorer-settling">${significant(settling)}</span> s`;
  // the regime is the sign of c² − 4mk in doubles; where that is only rounding (the c²/4k button's
  // mass), or c = 0, the readout says so beside it
  const disc = c * c - 4.0 * m * k;
  const aside =
    c === 0
      ? " (undamped: c = 0)"
      : disc !== 0 && Math.abs(disc) <= 1e-12 * c * c
        ? ` (critical to rounding: c² − 4mk = ${significant(disc / (c * c))} c²)`
        : "";
  readout.text =
    `<p class="explorer-readout"><b>ζ = ${format(dampingRatio(m, c, k), 5)}</b>: ` +
    `<b class="explorer-regime">${regime(m, c, k)}</b>${aside}<br>` +
    `roots λ₁ = <span class="explorer-root">${formatRoot(l1)}</span>, ` +
    `λ₂ = <span class="explorer-root">${formatRoot(l2)}</span><br>` +
    `critical mass c²/4k = ${format(critical, 3)} kg<br>` +
    `damped period T<sub>d</sub> = ${period}; ` +
    `overshoot from rest <span class="explorer-overshoot">${significant(100 * overshoot(m, c, k))}</span> % of x0; ` +
    `settling time (2 % of |x0|) ${settles}</p>`;
  message.visible = message.text !== ""; // an empty text takes no room
  pinnedList.visible = pins.m.length > 0;
  pinnedList.text = pins.m.length
    ? `<p class="explorer-pinned">Pinned (grey): ` +
      pins.m.map((_, i) => describe({ m: pins.m[i], c: pins.c[i], k: pins.k[i], x0: pins.x0[i], v0: pins.v0[i] })).join("; ") +
      "</p>"
    : "";
}

// The curves on the plot: the current one, the pinned ones, and the paper's cases when shown.
function drawnSettings() {
  const all = [settings()];
  const pins = pinnedSource.data;
  for (let i = 0; i < pins.m.length; i++) {
    all.push({ m: pins.m[i], c: pins.c[i], k: pins.k[i], x0: pins.x0[i], v0: pins.v0[i] });
  }
  if (shown(0)) {
    for (const mc of masses) {
      all.push({ ...paper, m: mc });
    }
  }
  return all;
}

// The time axis to the slowest decay drawn (TIME_MARGIN its settling time); the displacement
// axis to the largest |x| drawn, with a margin.
function fitAxes() {
  const times = [];
  for (const s of drawnSettings()) {
    const settling = settlingTime(s.m, s.c, s.k, s.x0, 1000.0 * s.v0);
    if (!Number.isNaN(settling)) {
      times.push(settling);
    } else if (s.c === 0) {
      times.push((5 * 2 * Math.PI) / Math.sqrt(s.k / s.m)); // undamped: five periods
    }
  }
  if (times.length) {
    const span = Math.max(duration.start, Math.ceil(start.time_margin * Math.max(...times) * 10) / 10);
    if (span > duration.end) {
      duration.end = niceCeiling(span);
    }
    duration.value = span;
  }
  update();
  let largest = 0.0;
  const columns = [source.data.x, ...pinnedSource.data.ys];
  if (shown(0)) {
    columns.push(...masses.map((mc) => caseSource.data[`x${mc}`]));
  }
  for (const x of columns) {
    for (const xi of x) {
      largest = Math.max(largest, Math.abs(xi));
    }
  }
  setSpan(largest > 0 ? start.y_margin * largest : 1.0);
}

function setSpan(span) {
  yRange.start = -span;
  yRange.end = span;
  yRange.reset_start = -span;
  yRange.reset_end = span;
}

// The starting view with the given k and c: the paper's mass, initial conditions and time shown.
function reset(c, k) {
  const values = { mass: paper.m, damping: c, stiffness: k, x0: paper.x0, v0: paper.v0, duration: start.time_shown };
  for (const [slider, value] of [
    [mass, values.mass],
    [damping, values.damping],
    [stiffness, values.stiffness],
    [x0, values.x0],
    [v0, values.v0],
    [duration, values.duration],
  ]) {
    slider.start = Math.min(slider.start, value);
    slider.end = Math.max(slider.end, value);
    slider.value = value;
  }
  update();
  setSpan(start.y_span);
}

// The mass c^2/4k of the current c and k, the mass slider's range widened to reach it.
function critical() {
  const c = damping.value;
  const k = stiffness.value;
  const target = (c * c) / (4.0 * k);
  if (!(target > 0)) {
    message.text = `<p class="explorer-status">With c = 0 no mass is critically damped (c²/4k = 0 kg): the mass stays ${plain(mass.value)} kg.</p>`;
    message.tags = [JSON.stringify(settings())];
    message.visible = true;
    return;
  }
  let note = "";
  if (target > mass.end || target < mass.start) {
    mass.start = Math.min(mass.start, target);
    mass.end = Math.max(mass.end, niceCeiling(target));
    note = ` The mass slider now runs from ${plain(mass.start)} to ${plain(mass.end)} kg.`;
  }
  message.text = `<p class="explorer-status">m = c²/4k = ${format(target, 3)} kg.${note}</p>`;
  message.tags = [JSON.stringify({ ...settings(), m: target })];
  message.visible = true;
  mass.value = target; // the slider's callback redraws
}

if (typeof source !== "undefined") {
  if (action === "preset") {
    // one of the paper's masses: the mass only
    mass.value = Math.min(Math.max(preset, mass.start), mass.end); // the slider's callback redraws
  } else if (action === "critical") {
    critical();
  } else if (action === "paper") {
    reset(paper.c, paper.k);
  } else if (action === "fitted") {
    reset(fitted.c, fitted.k);
  } else if (action === "pin") {
    const pins = pinnedSource.data;
    const s = settings();
    const last = pins.m.length - 1;
    const again = last >= 0 && ["m", "c", "k", "x0", "v0"].every((name) => pins[name][last] === s[name]);
    const keep = again ? 0 : pins.m.length >= MAX_PINNED ? 1 : 0; // the same curve is pinned once
    const column = (name) => (again ? [...pins[name]] : [...pins[name].slice(keep), s[name]]);
    const m = column("m");
    const empty = m.map(() => []); // every column as long as the others, until update() draws them
    pinnedSource.data = { xs: empty, ys: empty, m, c: column("c"), k: column("k"), x0: column("x0"), v0: column("v0") };
    update();
  } else if (action === "clear") {
    pinnedSource.data = { xs: [], ys: [], m: [], c: [], k: [], x0: [], v0: [] };
    update();
  } else if (action === "fit") {
    fitAxes();
  } else {
    update();
  }
}
