"""Each chapter's computation: one function per chapter, from the inputs in force to named results.

A chapter notebook reads the inputs (:func:`suspension.inputs.current`), calls its chapter's
``results`` function, pastes the fields of the frozen dataclass it returns into its Markdown
(:func:`suspension.report.paste_results`) and draws its figures from them. Every number and every
short phrase that a chapter's prose depends on is computed here, where the unit tests reach it;
the sentences around them are the notebook's Markdown.

Notes
-----
The modules, one per chapter notebook:

bench
    The two bench files loaded and fitted, shared by every chapter that reads them.
spring_test
    Figure 2: the spring rate, its interval and the curvature test.
damper_test
    Figure 3: a line per stroke of the absorber test, which stroke damps more, what the intercepts
    may mean (friction is one reading), and the curvature test of each stroke.
free_response
    Figures 4 and 5: the critical mass, the damping ratio, regime and roots of each mass, and the
    decay of the Figure 5 mass, with the fitted and with the paper's k and c.
asymmetric_damper
    One damping coefficient per stroke, and friction read from the intercepts: overshoots, when
    and where the mass sticks, and the reversals in closed form (:func:`suspension.damper.half_cycles`).
plausibility
    The static sag of each mass against the spring test and a shock's length, and the decay
    measures of each free response.
forced_response
    The transmissibility of road motion, the resonances and the acceleration gain of each mass.
claims
    The claims table on the inputs in force: the verdicts, their tally, the home page's summary.
errata
    The numbers the errata quote, the bench-file illustrations of errata 13 and 15, and the
    sympy helpers of the checks, which also write the derivation's and the quarter car's results
    in a textbook's order.
explorer
    The explorer's starting values, the damping ratios and overshoots it quotes, its page's HTML.
environment
    The versions of the software that executed the book, and the bench files' checksums.
"""
