"""Mutation testing of ``suspension/`` against the fast tier of the tests (``make mutation``).

Each mutant is one realistic single-point change to one module of the package: an arithmetic
operator swapped (``+``/``-``, ``*``/``/``, ``**`` to ``*``), a comparison flipped or made
non-strict (``<``/``<=``, ``>``/``>=``, ``==``/``!=``, ``in``/``not in``, ``is``/``is not``), a
sign dropped (unary ``-``, ``not``), ``and``/``or`` swapped, a numeric constant changed (an
integer by one, the off-by-one; a float scaled by 1.1; 0 made 1) or a ``raise`` dropped. Strings
(messages, docstrings, keys) are not mutated, nor is ``suspension/plots.py`` (the figures have
their own tests, which look at pictures, not numbers).

The fast tier is ``pytest tests suspension`` (unit tests and doctests) without the files that
build, print, unpack or execute (``FAST_TIER_EXCLUDES``) and the ``browser`` marker. Each mutant
runs only the tests that execute the mutated lines (found once, by running the fast tier under
coverage with one context per test), with ``-x``: a failing test, an error or a timeout kills it;
a mutant on a line no test executes survives without running.

How it runs: the package is imported once; for each mutant a forked child re-executes the mutated
module's source in that module's namespace (and rebinds the names other package modules imported
from it), then runs pytest in-process. Nothing is written to the source tree.

A mutant's key says where it is by content, not by line number: the module, the function (or class)
it is in, the change and the text it changes, ``fit:curvature:> -> >= in `q_se > 0```. An edit
elsewhere (a line added at the top of the module, a new function) leaves every key as it was.

Usage::

    python tests/mutation.py [--jobs 2] [--module model] [--match "model:_coefficients:"] [--list]

prints every mutant that survived and the kill rate, of all mutants (the equivalent ones of
``EQUIVALENT`` count as survivors, their reasons printed) and of those not shown equivalent; exit
status 0 when the first rate is at least ``THRESHOLD``.
"""

import argparse
import ast
import functools
import importlib
import json
import os
import pathlib
import re
import signal
import sys
import tempfile
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
PACKAGE = ROOT / "suspension"
NOT_MUTATED = {"__init__.py", "plots.py"}
FAST_TIER_EXCLUDES = [
    "tests/test_end_to_end.py",  # builds a copy of the project's data and reruns the chapters
    "tests/test_notebooks.py",  # executes the notebooks
    "tests/test_book_build.py",  # builds the book
    "tests/test_browser.py",  # drives Chromium on the built book
    "tests/test_pdf.py",  # reads the printed PDF, and builds the single page again
    "tests/test_archive.py",  # unpacks the runnable archive and runs a chapter from it
    "tests/test_reader.py",  # starts JupyterLab, and executes every notebook alone
    "tests/test_range_ends.py",  # reruns the chapters at the ends of the input ranges
]
#: Tests left out besides those marked ``browser`` and ``timing`` (which measure speed, not results).
NOT_RUN = []
THRESHOLD = 0.90

#: Surviving mutants shown equivalent: their key -> why no test can tell the mutant from the original.
#: Each is printed with its reason. A key names the module, the function, the change and the text it
#: changes (:func:`mutation_keys`), not a line: an edit elsewhere in the module leaves it valid.
EQUIVALENT = {
    # --- a boundary that no input reaches -------------------------------------------------------
    # d == 0 satisfies |d| t_max^2 <= _SEAM, and the near-critical branch is chosen first
    "model:_coefficients:> -> >= in `d > 0`": "d == 0 is always in the near-critical branch, which takes precedence",
    "model:_coefficients:> -> >= in `d > 0` #2": "the same for the coefficient q: d == 0 takes the near-critical value",
    # x'(0) = -(x0/2) c/30 computed from float roots never equals (x0/2) * 0.01 to the last bit
    "claims:_x30_verdict:> -> >= in `abs(_paper_30kg_mismatch(c, k)) > allowed`": (
        "the erratum's threshold is met with equality by no float input: > and >= agree"
    ),
    # direction is the sign of a non-zero velocity or spring force (direction == 0 stops before)
    "damper:bilinear_response:> -> >= in `direction > 0`": (
        "direction is -1 or 1 here (0 has stopped the loop): > 0 and >= 0 agree"
    ),
    "damper:bilinear_response:> -> >= in `direction > 0` #2": "direction is never 0 here: >= and > agree",
    "damper:bilinear_response:> -> >= in `spring > 0`": "spring != 0 holds here, so spring > 0 and spring >= 0 agree",
    # a force, a position or an event time equal to another float to the last bit
    "damper:bilinear_response:<= -> < in `abs(spring) <= (fr if direction > 0 else fc)`": (
        "a spring force at rest equal to the friction to the last bit: no input gives it"
    ),
    "damper:bilinear_response:> -> >= in `abs(spring) > (fr if spring > 0 else fc)`": (
        "a spring force at a turning point equal to the friction to the last bit: no input gives it"
    ),
    "damper:bilinear_response:0 -> 1 in `spring != 0`": (
        "spring != 1 instead of != 0: a turning point exactly at 0 or at 1 N occurs for no input"
    ),
    "damper:bilinear_response:or -> and in `sol.status != 1 or stop >= end`": (
        "status != 1 means stop == end: only an event exactly at the end could differ"
    ),
    "damper:bilinear_response:>= -> > in `stop >= end`": (
        "solve_ivp never passes the end: stop > end never holds, stop == end only at status 0"
    ),
    # all elements equal x[0] exactly when all equal x[1]
    "fit:_line_fit:0 -> 1 in `x[0]`": "x == x[0] everywhere if and only if x == x[1] everywhere",
    # q_se is a float standard error of least squares: exactly 0 only for exact arithmetic
    "fit:curvature:> -> >= in `q_se > 0`": (
        "q_se == 0 (the only case where > and >= differ) does not occur for float data"
    ),
    "fit:curvature:== -> != in `q == 0`": "in the q_se == 0 branch, which float data do not reach",
    "fit:curvature:0.0 -> 1.0 in `0.0 if q == 0 else float(np.copysign(np.inf, q))`": (
        "in the q_se == 0 branch, which float data do not reach"
    ),
    "fit:curvature:0 -> 1 in `q == 0`": "in the q_se == 0 branch, which float data do not reach",
    # --- a numerical setting whose change no result shows --------------------------------------
    # comfort.weighted_rms: the natural frequency and the corners only place breakpoints of quad
    "comfort:weighted_rms:/ -> * in `float(model.natural_frequency(m, k)) / (2 * np.pi)`": (
        "a breakpoint of quad moved: a_w changes by 1e-15 relative (measured down to zeta = 0.0026)"
    ),
    "comfort:weighted_rms:* -> / in `2 * np.pi`": "a breakpoint of quad moved: a_w changes by 1e-15 relative",
    "comfort:weighted_rms:2 -> 3 in `2 * np.pi`": "a breakpoint of quad moved: a_w changes by 1e-15 relative",
    "comfort:weighted_rms:< -> <= in `lo < q < hi`": (
        "a breakpoint on an end of the band splits nothing; no corner lies on it"
    ),
    "comfort:weighted_rms:< -> <= in `lo < q < hi` #2": (
        "a breakpoint on an end of the band splits nothing; no corner lies on it"
    ),
    "comfort:weighted_rms:200 -> 201 in `limit=200`": "quad converges in far fewer than 200 subintervals",
    "comfort:weighted_rms:1e-10 -> 1.1000000000000001e-10 in `epsrel=1e-10`": (
        "quad's relative tolerance 10 % looser: a_w moves below 1e-10"
    ),
    # damper.bilinear_response: the scale of the absolute tolerance, where rtol = 1e-11 governs
    "damper:bilinear_response:* -> / in `abs(v0) * np.sqrt(m / k)`": (
        "the absolute tolerance's scale: rtol 1e-11 governs the error, the results agree to 1e-12"
    ),
    "damper:bilinear_response:/ -> * in `m / k`": (
        "the absolute tolerance's scale: rtol 1e-11 governs the error, the results agree to 1e-12"
    ),
    "damper:bilinear_response:<= -> < in `abs(state[0]) <= 1e-15 * scale`": (
        "the decayed-to-rounding exit at exactly 1e-15 x scale: no turning point lies on it"
    ),
    "damper:bilinear_response:1e-15 -> 1.1000000000000001e-15 in `1e-15 * scale`": (
        "a rounding-level exit 10 % higher: the motion left is below 1e-15"
    ),
    "damper:bilinear_response:0 -> 1 in `state[0]` #4": (
        "records the velocity 0 instead of a position below 1e-15 x scale"
    ),
    # damper.STIFF_ZETA: which of two integrators, at the same rtol, takes a stroke of zeta in (10, 11]
    "damper:<module>:10.0 -> 11.0 in `STIFF_ZETA = 10.0`": (
        "DOP853 instead of Radau at zeta in (10, 11]: the motions agree to 1e-10 x0 (measured at 10, 10.5, 11), "
        "in under a second each; the tests of the switch read STIFF_ZETA"
    ),
    # settling_time: brentq's tolerances; the brackets, which only have to hold the one root
    "measures:settling_time.root:1e-14 -> 1.1e-14 in `xtol=1e-14`": (
        "brentq's tolerance 10 % looser at 1e-14: below the double's resolution of t"
    ),
    "measures:settling_time.root:1e-14 -> 1.1e-14 in `rtol=1e-14`": (
        "brentq's relative tolerance 10 % looser: below the double's resolution"
    ),
    "measures:settling_time:1 -> 2 in `inside = 1`": (
        "the doubling starts from the second extreme: the bisection finds the same last one"
    ),
    "measures:settling_time:2 -> 3 in `inside *= 2`": (
        "tripling instead of doubling: the bisection finds the same last extreme in any bracket"
    ),
    "measures:settling_time:// -> / in `(last + inside) // 2`": (
        "inside is a power of two and last starts at 0: every midpoint is whole, / and // agree"
    ),
    "measures:settling_time:1 -> 2 in `1 / a`": (
        "the first end tried: doubling from any positive time reaches the band after the one root"
    ),
    "measures:settling_time:/ -> * in `1 / a`": (
        "the first end tried: doubling from any positive time reaches the band after the one root"
    ),
    "measures:settling_time:2 -> 3 in `end *= 2`": (
        "tripling instead of doubling: any end inside the band brackets the same one root"
    ),
    "measures:_first_root:< -> <= in `0 < y < np.inf`": (
        "y == 0 (v0 = 0) gives the extreme arctanh(0)/r = 0: start = 0 either way"
    ),
    # an extreme exactly on the band: |x| equal to band |x0| to the last bit, or r y == 1 exactly
    "measures:settling_time:<= -> < in `outside(first) <= 0`": (
        "the first extreme exactly on the band's edge: no input gives it"
    ),
    "measures:settling_time:> -> >= in `outside(first + inside * half) > 0`": (
        "an extreme exactly on the band's edge: no input gives it"
    ),
    "measures:settling_time:> -> >= in `outside(first + mid * half) > 0`": (
        "an extreme exactly on the band's edge: no input gives it"
    ),
    "measures:settling_time:<= -> < in `outside(extreme) <= 0`": (
        "an extreme exactly on the band's edge: no input gives it"
    ),
    "measures:settling_time:> -> >= in `outside(end) > 0`": "a time exactly on the band's edge: no input gives it",
    "measures:_first_root:>= -> > in `r * y >= 1`": (
        "r y == 1 exactly puts the extreme at infinite time: no float input gives it"
    ),
    # model: the array bookkeeping of free_response
    "model:_response:- -> + in `ndim - branch.ndim`": (
        "more leading ones in pshape: reshape ignores them; at worst the exact element path"
    ),
    "model:_response:1 -> 2 in `(1,)` #2": "leading 2s in tshape: only ever selects the exact element-wise path",
    "model:_response:drop unary - in `-1` #2": (
        "reshape(rows, 1) of an array of `rows` elements equals reshape(rows, -1)"
    ),
    "model:_response:+ -> - in `ndim + 1`": (
        "range(ndim - 1) misses split = ndim - 1: the default ndim takes a path of the same values"
    ),
    "model:_response:1 -> 2 in `ndim + 1`": (
        "range(ndim + 2): i = ndim, whose empty tail is all ones, is found before ndim + 1"
    ),
    "model:_response:1 -> 2 in `-1`": "reshape(-2): numpy takes any negative size as the one to infer",
    "model:_response:1 -> 2 in `-1` #2": "reshape(rows, -2): numpy takes any negative size as the one to infer",
    "model:_response:1 -> 2 in `:1`": "[:, :2] of one column: the trailing axes of pshape are all 1 on this path",
    # model: placeholders that np.where discards, a branch's label, the seam of the near-critical formula
    "model:characteristic_roots:0.0 -> 1.0 in `np.where(over, d, 0.0)`": (
        "s of a set that is not overdamped, discarded by np.where(over, ...) below"
    ),
    "model:characteristic_roots:1.0 -> 1.1 in `np.where(over, a + s, 1.0)`": (
        "the divisor of a set that is not overdamped, discarded by the outer np.where"
    ),
    "model:_coefficients:1.0 -> 1.1 in `np.where(near, 1.0, root)`": (
        "the divisor of a near-critical set, whose q is r: discarded by np.where(near, r, ...)"
    ),
    "model:_coefficients:2 -> 3 in `np.where(d > 0, 2, 0)`": (
        "the label of the overdamped branch: _evaluate takes any label but 0 and 1 as overdamped"
    ),
    "model:_coefficients:<= -> < in `np.abs(d) * (tmax * tmax) <= _SEAM`": (
        "|d| t_max^2 equal to the seam to the last bit: both formulas are exact to rounding there"
    ),
    "model:<module>:2.0 -> 2.2 in `2.0**-53`": (
        "a seam 156 times smaller: the exact branches are accurate that close to critical "
        "(the pointwise tests, at their per-class tolerances, pass)"
    ),
    "model:<module>:53 -> 54 in `-53`": "a seam half as wide: the pointwise tests, at their per-class tolerances, pass",
    # data: the fast paths of the CSV reader, and what only they compute
    "data:_count_message:> -> >= in `n > len(header)`": (
        "the message is made only for a count other than the header's: n == len(header) never"
    ),
    "data:_cells_by_scan:- -> + in `len(counts) - 1`": (
        "len(counts) + 1: the slice [: last + 1] runs past the end, which gives the same rows"
    ),
    "data:_cells_by_scan:- -> + in `len(buf) - 1`": (
        "starts never exceed len(buf) - 1 (the text ends in a non-blank): the same minimum"
    ),
    "data:_cells_by_scan:>= -> > in `first >= 0x80`": (
        "0x80 is a UTF-8 continuation byte, never a line's first: > 0x80 selects the same lines"
    ),
    "data:_cells_by_scan:128 -> 129 in `first >= 0x80`": (
        "0x80 is a UTF-8 continuation byte, never a line's first: >= 0x81 selects the same lines"
    ),
    "data:_cells_by_quoted_scan:in -> not in in `_SENTINEL in body`": (
        "files without the sentinel go to the exact parser (the same cells); with it, the check "
        "of the sentinel column still rejects every short row"
    ),
    "data:_cells_by_quoted_scan:+ -> - in `len(header) + 1`": (
        "fewer names than cells: pandas raises, and the exact parser gives the same cells"
    ),
    "data:_cells_by_quoted_scan:1 -> 2 in `len(header) + 1`": (
        "an empty column past the header's, which no loader reads"
    ),
    'data:_cells_by_quoted_scan:+ -> - in `body.count("\\n") + 1`': (
        "a line count that never matches: every quoted file goes to the exact parser, the same cells"
    ),
    'data:_cells_by_quoted_scan:1 -> 2 in `body.count("\\n") + 1`': (
        "a line count that never matches: every quoted file goes to the exact parser, the same cells"
    ),
    "data:_find_columns:1 -> 2 in `n=1`": "get_close_matches returns the best first: the hint uses only close[0]",
    "data:load_damper_test:1 -> 2 in `n=1`": "get_close_matches returns the best first: the hint uses only close[0]",
    "data:_too_few_distinct:0 -> 1 in `written[0]`": (
        "the first two values play the same role: equal in a constant column, the same pair in a two-valued one"
    ),
    # data: the reading of the file's bytes
    'data:_read_bytes:0 -> 1 in `getattr(os, "O_NOCTTY", 0)`': "the default of a flag POSIX defines: unused here",
    'data:_read_bytes:0 -> 1 in `getattr(os, "O_NONBLOCK", 0)`': "the default of a flag POSIX defines: unused here",
    "data:<module>:1 -> 2 in `1 << 24`": "the size of a piece checked at a time: any size gives the same check",
    "data:<module>:24 -> 25 in `1 << 24`": "the size of a piece checked at a time: any size gives the same check",
    "data:_check_utf8:< -> <= in `stop < 0`": "stop, found at or after start + _PIECE > 0, is -1 or positive, never 0",
    "data:_check_utf8:0 -> 1 in `stop < 0`": "stop, found at or after start + _PIECE > 0, is -1 or positive, never 0",
    'data:_not_utf8:0 -> 1 in `raw.rfind(b"\\n", 0, offset)`': (
        "a line end at byte 0 ends an empty first line: from byte 0 the row read differs by that line end only, "
        "which neither the count of commas nor the stripped reading sees"
    ),
    'data:_not_utf8:0 -> 1 in `raw.rfind(b"\\r", 0, offset)`': (
        "a line end at byte 0 ends an empty first line: from byte 0 the row read differs by that line end only, "
        "which neither the count of commas nor the stripped reading sees"
    ),
    "data:_not_utf8:>= -> > in `i >= 0` #2": "a line end found at or after the bad byte is past byte 0: never 0",
    "data:_not_utf8:0 -> 1 in `i >= 0` #2": "a line end found at or after the bad byte is past byte 0: never 0",
    # data: the fast reader of plain files, whose every fault falls back to the exact reader (tested equal)
    'data:_pandas_reads_floats_exactly:0 -> 1 in `{0: "float64"}`': (
        "without a dtype, pandas reads the column of numbers as float64, with the same converter"
    ),
    "data:<module>:1 -> 2 in `1 << 23`": "the size past which the rows are parsed in halves: the same columns",
    "data:<module>:23 -> 24 in `1 << 23`": "the size past which the rows are parsed in halves: the same columns",
    "data:<module>:1 -> 2 in `1 << 18`": "the rows parsed at a time: any number fills the same columns",
    "data:<module>:18 -> 19 in `1 << 18`": "the rows parsed at a time: any number fills the same columns",
    "data:_parse_plain:< -> <= in `len(kind.categories) < 127`": (
        "int8 codes hold 127 categories as well (-1 to 126): the loaders' only categories are the two strokes"
    ),
    "data:_parse_plain:127 -> 128 in `len(kind.categories) < 127`": (
        "int8 codes hold 127 categories as well (-1 to 126): the loaders' only categories are the two strokes"
    ),
    "data:_parse_plain:> -> >= in `end - body > 2 * _HALF`": (
        "whether the rows are parsed in two halves: the halves give the columns of one parse (tested equal)"
    ),
    "data:_parse_plain:- -> + in `end - body`": (
        "whether the rows are parsed in two halves: the halves give the columns of one parse (tested equal)"
    ),
    "data:_parse_plain:* -> / in `2 * _HALF`": (
        "whether the rows are parsed in two halves: the halves give the columns of one parse (tested equal)"
    ),
    "data:_parse_plain:2 -> 3 in `2 * _HALF`": (
        "whether the rows are parsed in two halves: the halves give the columns of one parse (tested equal)"
    ),
    "data:_parse_plain:- -> + in `end - body` #2": (
        "where the halves are cut (at a line end, or not at all past the end): the same columns"
    ),
    "data:_parse_plain:2 -> 3 in `(end - body) // 2`": "where the halves are cut (at a line end): the same columns",
    "data:_parse_plain:+ -> - in `body + (end - body) // 2`": (
        "where the halves are cut (at a line end; at the first row, one half empty): the same columns"
    ),
    "data:_parse_plain:0 -> 1 in `middle <= 0`": "middle is 0 (no cut) or past the header's line end: never 1",
    "data:_parse_plain:2 -> 3 in `concurrent.futures.ThreadPoolExecutor(2)`": "a third thread for two halves: idle",
    "data:_plain_cells:< -> <= in `newline < 0`": (
        "a line end at the first byte leaves an empty header, which no loader accepts: the exact reader names it"
    ),
    "data:_plain_cells:0 -> 1 in `newline < 0`": (
        "a line end at the first byte leaves an empty header, which no loader accepts: the exact reader names it"
    ),
    "data:_plain_cells:> -> >= in `len(header) > 1`": (
        "headers that differ in the empty names they keep name at most one column, which no loader accepts"
    ),
    "data:_plain_cells:1 -> 2 in `len(header) > 1`": (
        "headers that differ in the empty names they keep name at most one column, which no loader accepts"
    ),
    "data:_plain_cells:> -> >= in `column.factor > 1`": "no unit's factor is in (1, 2]; a factor of 1 never overflows",
    "data:_plain_cells:1 -> 2 in `column.factor > 1`": "no unit's factor is in (1, 2]; a factor of 1 never overflows",
    "data:_load:1 -> 2 in `column.factor == 1`": "x * 1.0 is x: a copy of the numbers instead of the numbers",
    "data:load_damper_test:1 -> 2 in `-1`": "a stroke's code is never negative: -2 matches no row, as -1 does not",
    "data:_utf16:// -> / in `len(sample) // 2`": "the sample has an even length: its half is whole either way",
    # data: the search for a table pasted twice
    "data:_period:64 -> 65 in `min(p, 64)`": "the rows of the first look: any number gives the same blocks",
    # fit: the scaled least squares
    "fit:_least_squares:0 -> 1 in `ys[0]`": "ys == ys[0] everywhere if and only if ys == ys[1] everywhere",
    "fit:_least_squares:0 -> 1 in `ys[0]` #2": "in the branch of constant ys, where ys[1] is ys[0]",
    "fit:_least_squares:1 -> 2 in `bias=1`": "numpy.cov takes bias as a truth value: 2 is true as 1 is",
    "fit:_three_distinct:0 -> 1 in `x[0]`": (
        "the first two values play the same role: x[0] and x[1], and the first value unlike it, count the same"
    ),
    "fit:_determined:<= -> < in `lo <= 0 <= hi`": "an interval's end at 0 to the last bit: no data give it",
    "fit:_determined:<= -> < in `lo <= 0 <= hi` #2": "an interval's end at 0 to the last bit: no data give it",
    "fit:_determined:< -> <= in `hi < 0`": "an interval's end at 0 to the last bit: no data give it",
    "fit:_determined:< -> <= in `line.r_squared < MIN_R_SQUARED`": (
        "R^2 is r**2 of a rounded square root: four files of exact R^2 = 1/2 gave 0.5 plus or minus one ulp, none 0.5"
    ),
    "fit:curvature:< -> <= in `singular[-1] < MIN_RELATIVE_SPREAD * singular[0]`": (
        "a condition number of 2^26 to the last bit: no data give it"
    ),
    "fit:curvature:> -> >= in `singular[-1] > 0`": (
        "the smallest singular value of a design at 3 distinct x is not 0 to the last bit"
    ),
    "fit:curvature:drop unary - in `-1` #3": "singular[1] > 0 as singular[-1] > 0: no design at 3 distinct x has a 0",
    "fit:curvature:1 -> 2 in `-1` #3": "singular[-2] > 0 as singular[-1] > 0: no design at 3 distinct x has a 0",
    # forced: at 2 zeta^2 = 1 the formula gives the branch's values
    "forced:force_resonance:>= -> > in `2 * zeta * zeta >= 1`": (
        "at 2 zeta^2 = 1 the formula gives f = 0 and 1/(2 zeta sqrt(1 - zeta^2)) = 1, as the branch"
    ),
    # quarter_car: the size of a block of parameter sets, a speed setting, not a result
    "quarter_car:<module>:1 -> 2 in `1 << 18`": (
        "the block size of the vectorised sum (2^18 or 2^19 elements): the same sums"
    ),
    "quarter_car:<module>:18 -> 19 in `1 << 18`": "the block size of the vectorised sum: the same sums",
    "quarter_car:weighted_rms:1 -> 2 in `max(1, _BLOCK // points)`": (
        "two parameter sets per block, not one, when the grid outgrows a block: the same sums"
    ),
    "quarter_car:weighted_rms:== -> != in `workers == 1`": (
        "threads or a loop compute the same blocks into their own rows (tested equal)"
    ),
    "quarter_car:weighted_rms:1 -> 2 in `workers == 1`": (
        "threads or a loop compute the same blocks into their own rows (tested equal)"
    ),
    "quarter_car:weighted_rms:1 -> 2 in `workers=1`": (
        "two threads by default instead of one: the same blocks, the same rows (tested equal)"
    ),
    'damper:bilinear_response:drop raise in `raise RuntimeError(f"solve_ivp failed: {sol.message}")`': (
        "DOP853 does not fail on this smooth system: no input reaches the raise"
    ),
}


# --- the mutants --------------------------------------------------------------------------------

BINOPS = {
    ast.Add: ast.Sub,
    ast.Sub: ast.Add,
    ast.Mult: ast.Div,
    ast.Div: ast.Mult,
    ast.Pow: ast.Mult,
    ast.FloorDiv: ast.Div,
}
CMPOPS = {
    ast.Lt: ast.LtE,
    ast.LtE: ast.Lt,
    ast.Gt: ast.GtE,
    ast.GtE: ast.Gt,
    ast.Eq: ast.NotEq,
    ast.NotEq: ast.Eq,
    ast.In: ast.NotIn,
    ast.NotIn: ast.In,
    ast.Is: ast.IsNot,
    ast.IsNot: ast.Is,
}
SYMBOL = {
    ast.Add: "+",
    ast.Sub: "-",
    ast.Mult: "*",
    ast.Div: "/",
    ast.Pow: "**",
    ast.FloorDiv: "//",
    ast.Lt: "<",
    ast.LtE: "<=",
    ast.Gt: ">",
    ast.GtE: ">=",
    ast.Eq: "==",
    ast.NotEq: "!=",
    ast.In: "in",
    ast.NotIn: "not in",
    ast.Is: "is",
    ast.IsNot: "is not",
}


def _skipped(tree):
    """Nodes never mutated: docstrings, f-strings, ``__all__`` and type annotations."""
    skip = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.JoinedStr) or (
            isinstance(node, ast.Assign) and any(isinstance(t, ast.Name) and t.id == "__all__" for t in node.targets)
        ):
            skip.update(id(n) for n in ast.walk(node))
        if isinstance(node, ast.AnnAssign | ast.arg) and node.annotation is not None:
            skip.update(id(n) for n in ast.walk(node.annotation))
        if isinstance(node, ast.FunctionDef) and node.returns is not None:
            skip.update(id(n) for n in ast.walk(node.returns))
    return skip


def _constant_variants(value):
    if isinstance(value, bool) or not isinstance(value, int | float):
        return []
    if isinstance(value, int):
        return [value + 1] if value != 0 else [1]
    return [value * 1.1] if value != 0 else [1.0]


def mutation_points(tree):
    """Yield ``(index, line, description, kind, payload)`` for every mutant of ``tree``.

    ``index`` is the position of the node in ``ast.walk`` order, which :func:`apply` uses to find
    it again in a fresh copy of the tree.
    """
    skip = _skipped(tree)
    for index, node in enumerate(ast.walk(tree)):
        if id(node) in skip:
            continue
        line = getattr(node, "lineno", 0)
        if isinstance(node, ast.BinOp | ast.AugAssign) and type(node.op) in BINOPS:
            new = BINOPS[type(node.op)]
            yield index, line, f"{SYMBOL[type(node.op)]} -> {SYMBOL[new]}", "binop", new
        elif isinstance(node, ast.Compare):
            for j, op in enumerate(node.ops):
                if type(op) in CMPOPS:
                    new = CMPOPS[type(op)]
                    yield index, line, f"{SYMBOL[type(op)]} -> {SYMBOL[new]}", "cmpop", (j, new)
        elif isinstance(node, ast.UnaryOp) and isinstance(node.op, ast.USub | ast.Not):
            yield index, line, "drop unary " + ("-" if isinstance(node.op, ast.USub) else "not"), "unary", None
        elif isinstance(node, ast.BoolOp):
            new = ast.Or if isinstance(node.op, ast.And) else ast.And
            yield index, line, ("and -> or" if new is ast.Or else "or -> and"), "boolop", new
        elif isinstance(node, ast.Constant):
            for value in _constant_variants(node.value):
                yield index, line, f"{node.value!r} -> {value!r}", "constant", value
        elif isinstance(node, ast.Raise):
            yield index, line, "drop raise", "raise", None


class _Apply(ast.NodeTransformer):
    def __init__(self, index, kind, payload):
        self.target = index
        self.kind = kind
        self.payload = payload
        self.positions = {}

    def visit(self, node):
        if self.positions.get(id(node)) != self.target:
            return self.generic_visit(node)
        kind, payload = self.kind, self.payload
        if kind in ("binop", "boolop"):
            node.op = payload()
        elif kind == "cmpop":
            node.ops[payload[0]] = payload[1]()
        elif kind == "unary":
            return node.operand
        elif kind == "constant":
            node.value = payload
        elif kind == "raise":
            return ast.Pass()
        return node


def apply(source, index, kind, payload):
    """The source of the module with the one mutation applied."""
    tree = ast.parse(source)
    transformer = _Apply(index, kind, payload)
    transformer.positions = {id(n): i for i, n in enumerate(ast.walk(tree))}
    tree = ast.fix_missing_locations(transformer.visit(tree))
    return ast.unparse(tree)


#: The longest mutated text a key quotes (longer texts are cut, with "..."; "#n" tells cut texts apart).
KEY_TEXT = 60


def _owners(tree):
    """``{id(node): qualified name of the function or class it is in}``; ``"<module>"`` at the top level.

    A function's decorators, default values and annotations belong to the function itself, as its body does.
    """
    owners = {}

    def visit(node, owner):
        for child in ast.iter_child_nodes(node):
            owners[id(child)] = owner
            if isinstance(child, ast.FunctionDef | ast.AsyncFunctionDef | ast.ClassDef):
                visit(child, child.name if owner == "<module>" else f"{owner}.{child.name}")
            else:
                visit(child, owner)

    owners[id(tree)] = "<module>"
    visit(tree, "<module>")
    return owners


def _segments(source):
    """A function giving a node's source text, as ``ast.get_source_segment`` does, in constant time per node."""
    data = source.encode()
    starts = [0]
    for line in data.splitlines(keepends=True):
        starts.append(starts[-1] + len(line))

    def segment(node):
        if getattr(node, "end_lineno", None) is None:
            return ""
        begin = starts[node.lineno - 1] + node.col_offset  # the offsets count UTF-8 bytes
        return data[begin : starts[node.end_lineno - 1] + node.end_col_offset].decode()

    return segment


def _texts(tree, source):
    """``{id(node): the text a key quotes for a mutation of node}``, whitespace collapsed.

    The node's own source for an operator (``q_se > 0``, ``x.size - 3``, ``a and b``) and the first line
    of a ``raise``; for a constant, the source of the expression around it (``x[0]``, ``n=1``,
    ``2 * np.pi``), or ``name=value`` for a default value of a parameter.
    """
    segment = _segments(source)
    texts, parents = {}, {}
    for node in ast.walk(tree):
        for child in ast.iter_child_nodes(node):
            parents[id(child)] = node
        if isinstance(node, ast.arguments):
            positional = node.posonlyargs + node.args
            pairs = list(zip(positional[len(positional) - len(node.defaults) :], node.defaults, strict=True))
            pairs += [(arg, value) for arg, value in zip(node.kwonlyargs, node.kw_defaults, strict=True) if value]
            for arg, value in pairs:
                texts[id(value)] = f"{arg.arg}={segment(value)}"
    for node in ast.walk(tree):
        if id(node) in texts or not hasattr(node, "lineno"):
            continue
        target = parents.get(id(node), node) if isinstance(node, ast.Constant) else node
        text = segment(target) or segment(node)
        if isinstance(node, ast.Raise):
            text = text.splitlines()[0]
        texts[id(node)] = text
    return {key: " ".join(text.split()) for key, text in texts.items()}


def mutation_keys(name, source):
    """The key of every mutant of the module ``name`` whose text is ``source``, in :func:`mutation_points` order.

    A key names the module, the function (or class) the change is in, the change and the text it changes:
    ``"fit:curvature:> -> >= in `q_se > 0`"``. Of several equal keys in a function, in the order of the source,
    the second gets ``" #2"``, the third ``" #3"``. Nothing in a key depends on a line number: an edit outside
    the function, or elsewhere in it, leaves the keys of its other mutants as they are.
    """
    tree = ast.parse(source)
    nodes = list(ast.walk(tree))
    owners, texts = _owners(tree), _texts(tree, source)
    points = []
    for order, (index, _, description, _, _) in enumerate(mutation_points(tree)):
        node = nodes[index]
        text = texts.get(id(node), "")
        if len(text) > KEY_TEXT:
            text = text[: KEY_TEXT - 3] + "..."
        key = f"{name}:{owners.get(id(node), '<module>')}:{description} in `{text}`"
        points.append(((getattr(node, "lineno", 0), getattr(node, "col_offset", 0), order), key))
    keys = [None] * len(points)
    seen = {}
    for (_, _, order), key in sorted(points):
        seen[key] = seen.get(key, 0) + 1
        keys[order] = key if seen[key] == 1 else f"{key} #{seen[key]}"
    return keys


def mutants(modules, sources=None):
    """Every mutant of the named modules, as dicts with ``module, line, key, description, source``.

    ``sources`` maps a module's name to a text to mutate instead of its file (the tests of the keys use it).
    """
    out = []
    for name in modules:
        source = (sources or {}).get(name)
        if source is None:
            source = (PACKAGE / f"{name}.py").read_text()
        tree = ast.parse(source)
        lines = {}
        for node in ast.walk(tree):
            if hasattr(node, "lineno"):
                lines.setdefault(id(node), (node.lineno, getattr(node, "end_lineno", node.lineno)))
        nodes = list(ast.walk(tree))
        keys = mutation_keys(name, source)
        for (index, line, description, kind, payload), key in zip(mutation_points(tree), keys, strict=True):
            first, last = lines.get(id(nodes[index]), (line, line))
            out.append(
                dict(
                    module=name,
                    line=line,
                    lines=list(range(first, last + 1)),
                    description=description,
                    key=key,
                    apply=(index, kind, payload),
                    source=source,  # as read now: later edits of the file do not shift the mutants
                )
            )
    return out


# --- running the tests ----------------------------------------------------------------------------


def _pytest_args(extra):
    args = ["-x", "-q", "-p", "no:cacheprovider", "-m", "not browser and not timing", "--no-header", "-o", "addopts="]
    # --assert=plain: the test modules are imported before pytest starts, once, for every mutant
    args += ["--doctest-modules", "--strict-markers", "-W", "error", "--assert=plain"]
    ignores = [f"--ignore={ROOT / p}" for p in FAST_TIER_EXCLUDES]
    deselect = [f"--deselect={n}" for n in NOT_RUN]
    return args + ignores + deselect + extra


class _Select:
    """pytest plugin: keep only the chosen node ids; run those in ``first`` first, quickest first.

    With ``-x`` a mutant is killed by its first failing test, so the tests that execute the
    mutated line, which are the likeliest to fail, go before the rest of their files.
    """

    def __init__(self, nodeids, first=(), durations=None):
        self.nodeids = set(nodeids)
        self.first = set(first)
        self.durations = durations or {}

    def pytest_collection_modifyitems(self, config, items):
        if not self.nodeids:  # every test
            return
        config.hook.pytest_deselected(items=[item for item in items if item.nodeid not in self.nodeids])
        kept = [item for item in items if item.nodeid in self.nodeids]
        kept.sort(key=lambda item: (item.nodeid not in self.first, self.durations.get(item.nodeid, 1.0)))
        items[:] = kept


class _Contexts:
    """pytest plugin: one coverage context per test, and each test's duration."""

    def __init__(self, cov):
        self.cov = cov
        self.durations = {}

    @pytest.hookimpl(tryfirst=True)
    def pytest_runtest_setup(self, item):  # before the fixtures are set up
        self.cov.switch_context(item.nodeid)

    def pytest_runtest_logreport(self, report):
        self.durations[report.nodeid] = self.durations.get(report.nodeid, 0.0) + report.duration


def _quiet(path=os.devnull):
    out = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
    os.dup2(out, 1)
    os.dup2(out, 2)


def coverage_map(out_path):
    """In a child: run the fast tier under coverage; write {file: {line: [nodeid]}} and durations."""
    import coverage

    _quiet(pathlib.Path(out_path).with_suffix(".log"))  # shown if the unmutated fast tier fails
    cov = coverage.Coverage(include=[str(PACKAGE / "*.py")], data_file=None)
    plugin = _Contexts(cov)
    cov.start()
    for name in sys.modules.copy():  # the package was imported before coverage started
        if name.startswith("suspension"):
            del sys.modules[name]
    code = pytest.main(_pytest_args(["tests", "suspension"]), plugins=[plugin])
    cov.stop()
    data = cov.get_data()
    result = {"exit": int(code), "durations": plugin.durations, "lines": {}}
    for filename in data.measured_files():
        by_line = data.contexts_by_lineno(filename)
        result["lines"][pathlib.Path(filename).stem] = {str(k): sorted(set(v)) for k, v in by_line.items()}
    pathlib.Path(out_path).write_text(json.dumps(result))


def _install(module, source):
    """Execute ``source`` in ``module``'s namespace; rebind what other package modules took from it."""
    old = dict(module.__dict__)
    exec(compile(source, module.__file__, "exec"), module.__dict__)
    rebound = {id(v): module.__dict__[k] for k, v in old.items() if k in module.__dict__}
    for other in list(sys.modules.values()):
        if other is module or not getattr(other, "__name__", "").startswith(("suspension", "tests")):
            continue
        for key, value in list(vars(other).items()):
            if id(value) in rebound and value is old.get(key, value):
                setattr(other, key, rebound[id(value)])


def _install_importers(name, done):
    """Execute again, importers first, the package modules that import ``name``.

    A module can compute with another's constants as it is imported (``inputs`` makes its settings'
    defaults from ``scenario``): a mutated constant reaches the tests only through such a module
    executed again.
    """
    imports = re.compile(rf"^from \.(?:{name}\b| import [^\n]*\b{name}\b)", re.M)
    for other in sorted(m for m in sys.modules if m.startswith("suspension.")):
        short = other.split(".", 1)[1]
        path = PACKAGE / f"{short}.py"
        if short in done or not path.is_file() or not imports.search(text := path.read_text()):
            continue
        done.add(short)
        _install(sys.modules[other], text)
        _install_importers(short, done)


def _run_child(mutant, nodeids, files, first=(), durations=None, verbose=False):
    """In a forked child: install the mutant, run the selected tests, exit with pytest's status."""
    if not verbose:
        _quiet()
    module = sys.modules[f"suspension.{mutant['module']}"]
    source = mutant["source"]
    source = ast.unparse(ast.parse(source)) if mutant["apply"] is None else apply(source, *mutant["apply"])
    try:
        _install(module, source)
        _install_importers(mutant["module"], {mutant["module"]})
    except Exception:
        os._exit(3)  # the mutant does not import: killed
    # the test files to run are imported again, so that what they bound at import (a function in
    # a parametrize list, a name imported from the module) is the mutant's, not the original's
    for path in files:
        if path.startswith("tests/"):
            sys.modules.pop("tests." + pathlib.Path(path).stem, None)
    code = pytest.main(_pytest_args(files), plugins=[_Select(nodeids, first, durations)])
    os._exit(int(code))


@functools.cache
def _files_naming(module):
    tests = [p for p in (ROOT / "tests").glob("test_*.py") if f"tests/{p.name}" not in FAST_TIER_EXCLUDES]
    named = {f"tests/{p.name}" for p in tests if re.search(rf"\b{module}\b", p.read_text())}
    return named | {f"suspension/{module}.py"}


def run(selected, cov, jobs, timeout_factor=5.0, minimum=20.0, everything=False, verbose=False):
    """Run every mutant; return a list of (mutant, status) with status killed/survived/timeout."""
    durations = cov["durations"]
    queue = []
    results = []
    for mutant in selected:
        by_line = cov["lines"].get(mutant["module"], {})
        nodeids = sorted({n for line in mutant["lines"] for n in by_line.get(str(line), []) if n})
        if everything:
            nodeids = sorted(durations)
        elif not nodeids and any(by_line.get(str(line)) == [""] for line in mutant["lines"]):
            # module-level code, run at import (constants, default arguments): every test of a
            # file that names the module, and the module's doctests
            naming = _files_naming(mutant["module"])
            nodeids = sorted(n for n in durations if n.split("::")[0] in naming)
        if not nodeids:
            results.append((mutant, "survived (no test executes this line)"))
            continue
        files = sorted({n.split("::")[0] for n in nodeids})
        first = nodeids
        # every test of those files: a line run by a module-scoped fixture is recorded under the
        # first test that set the fixture up, not under the later tests that read its result
        nodeids = sorted(n for n in durations if n.split("::")[0] in files)
        budget = max(minimum, timeout_factor * sum(durations.get(n, 1.0) for n in nodeids))
        queue.append((mutant, nodeids, files, first, budget))
    running = {}
    done = 0
    total = len(queue)
    while queue or running:
        while queue and len(running) < jobs:
            mutant, nodeids, files, first, budget = queue.pop(0)
            pid = os.fork()
            if pid == 0:
                try:
                    _run_child(mutant, nodeids, files, first, durations, verbose)
                finally:
                    os._exit(5)
            running[pid] = (mutant, time.monotonic() + budget)
        pid, status = os.waitpid(-1, os.WNOHANG)
        if pid == 0:
            now = time.monotonic()
            for p, (mutant, deadline) in list(running.items()):
                if now > deadline:
                    os.kill(p, signal.SIGKILL)
                    os.waitpid(p, 0)
                    del running[p]
                    results.append((mutant, "killed (timeout)"))
                    done += 1
            time.sleep(0.05)
            continue
        mutant, _ = running.pop(pid)
        code = os.waitstatus_to_exitcode(status)
        results.append((mutant, "survived" if code == 0 else f"killed (exit {code})"))
        done += 1
        print(f"{done}/{total} {mutant['key']}: {results[-1][1]}", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    return results


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--jobs", type=int, default=2, help="mutants run at once (default 2)")
    parser.add_argument("--module", action="append", help="mutate only this module (repeatable)")
    parser.add_argument("--list", action="store_true", help="list the mutants and stop")
    parser.add_argument("--match", action="append", help="run only the mutants whose key contains this (repeatable)")
    parser.add_argument(
        "--every",
        type=int,
        default=1,
        help="run every n-th mutant of the listing (a systematic sample; default 1, all of them)",
    )
    args = parser.parse_args(argv)
    os.chdir(ROOT)
    sys.path.insert(0, str(ROOT))
    # any subprocess of a test imports this project's package too, as under make
    os.environ["PYTHONPATH"] = os.pathsep.join(filter(None, [str(ROOT), os.environ.get("PYTHONPATH")]))
    os.environ["CI"] = "1"  # tests/conftest.py: hypothesis derandomized, no example database
    os.environ.setdefault("MPLBACKEND", "Agg")
    names = sorted(p.stem for p in PACKAGE.glob("*.py") if p.name not in NOT_MUTATED)
    names = args.module or names
    selected = mutants(names)[:: args.every]
    if args.match:
        selected = [m for m in selected if any(text in m["key"] for text in args.match)]
    if args.list:
        for m in selected:
            print(m["key"])
        print(f"{len(selected)} mutants")
        return 0
    t0 = time.monotonic()
    with tempfile.TemporaryDirectory() as tmp:
        out = pathlib.Path(tmp) / "coverage.json"
        pid = os.fork()
        if pid == 0:
            try:
                coverage_map(out)
            finally:
                os._exit(0)
        os.waitpid(pid, 0)
        cov = json.loads(out.read_text())
        log = out.with_suffix(".log").read_text()
    if cov["exit"] != 0:
        print("\n".join(log.splitlines()[-40:]))
        print(f"the fast tier fails on the unmutated package (pytest exit {cov['exit']})")
        return 2
    print(f"fast tier: {len(cov['durations'])} tests, {sum(cov['durations'].values()):.1f} s", file=sys.stderr)
    # everything the tests need, imported once before forking
    for name in names:
        importlib.import_module(f"suspension.{name}")
    importlib.import_module("suspension")
    excluded = {pathlib.Path(p).stem for p in FAST_TIER_EXCLUDES}
    for path in sorted((ROOT / "tests").glob("test_*.py")):
        if path.stem not in excluded:
            importlib.import_module(f"tests.{path.stem}")
    # the unmutated module, re-executed the same way, must pass every test (else the harness is broken)
    identity = [dict(m, apply=None, lines=[], key=f"{m['module']}:identity") for m in mutants(names)[:1]]
    check = run(identity, {"durations": cov["durations"], "lines": {}}, 1, everything=True, verbose=True)
    if not check[0][1].startswith("survived"):
        print(f"the harness fails on the unmutated package: {check[0][1]}")
        return 2
    results = run(selected, cov, args.jobs)
    killed = sum(status.startswith("killed") for _, status in results)
    survivors = [(m, s) for m, s in results if not s.startswith("killed")]
    print(f"{len(results)} mutants of {len(names)} modules, {time.monotonic() - t0:.0f} s")
    print("survivors:")
    for mutant, status in sorted(survivors, key=lambda r: (r[0]["module"], r[0]["line"])):
        reason = EQUIVALENT.get(mutant["key"])
        note = f"  equivalent: {reason}" if reason else ""
        print(f"  {mutant['key']}  [{status}]{note}")
    listed = {m["key"] for m in mutants(names)}
    run_keys = {m["key"] for m, _ in results}
    surviving = {m["key"] for m, _ in survivors}
    for key in sorted(EQUIVALENT):
        if key.split(":")[0] in names and key not in listed:
            print(f"  (listed as equivalent but gone: {key})")
        elif key in run_keys and key not in surviving:
            print(f"  (listed as equivalent but killed: {key})")
    rate = killed / len(results) if results else 1.0
    print(f"killed {killed} of {len(results)} mutants: {100 * rate:.1f} %")
    equivalent = sum(mutant["key"] in EQUIVALENT for mutant, _ in survivors)
    if equivalent:
        rest = len(results) - equivalent
        print(f"without the {equivalent} shown equivalent: killed {killed} of {rest}: {100 * killed / rest:.1f} %")
    return 0 if rate >= THRESHOLD else 1


if __name__ == "__main__":
    sys.exit(main())
