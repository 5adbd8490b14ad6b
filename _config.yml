# Jupyter Book 1 configuration: https://jupyterbook.org/en/stable/customize/config.html
title: "Damped oscillation of a motorcycle suspension: a reproduction"
author: The suspension reproduction project
copyright: "2026"
only_build_toc_files: true   # README.md, data/README.md and notes never become pages

execute:
  execute_notebooks: force   # a notebook that is read is executed; book/_ext re-reads those whose inputs changed
  timeout: 300               # seconds per notebook; the slowest takes a few seconds
  allow_errors: false
  raise_on_error: true       # a failing cell fails the build
  exclude_patterns: []

exclude_patterns: [".venv/*", "_build/*", "**/.ipynb_checkpoints", ".pytest_cache/*", "benchmarks/*"]

html:
  use_download_button: true
  home_page_in_navbar: true

launch_buttons:
  notebook_interface: classic
  binderhub_url: ""           # no public repository URL exists yet: no launch buttons (README, "Publishing", says how to switch them on)
  colab_url: ""
  thebe: false

bibtex_bibfiles:
  - book/references.bib

sphinx:
  recursive_update: true   # the config below is merged into Jupyter Book's, not substituted for it
  extra_extensions:
    - sphinx-mathjax-offline   # MathJax served from the build, no CDN
  local_extensions:
    book_build: book/_ext      # re-execute what changed inputs feed; this project's code; no CDN thebe
    figures: book/_ext         # alt text of every figure: the first sentence of its caption
    tables: book/_ext          # {glued-table}: a glued table under a numbered caption, as numfig counts tables
    pdf_book: book/_ext        # make pdf: the book on one page, printed by Chromium (book/_ext/pdf_book.py)
    archive: book/_ext         # the runnable project as a zip in the build, linked from every page
  config:
    html_theme_options:
      # pydata-sphinx-theme 0.17 puts a search field in a top header bar unless this is given;
      # sphinx-book-theme has no top bar (search and the sidebar buttons are in the article
      # header), and the extra bar's hidden .primary-toggle/.secondary-toggle, first in the page,
      # take the click handlers from the visible buttons.
      navbar_persistent: []
    html_sidebars:   # the search page is its own search field: none in its sidebar
      search: [navbar-logo.html, icon-links.html, sbt-sidebar-nav.html]
    html_static_path: [book/_static]
    html_css_files: [layout.css]   # book/_static/layout.css: what the theme has no option for
    html_js_files: [book.js]       # book/_static/book.js: the page's "show all code" switch; a figure opens full size
    bibtex_reference_style: author_year_round  # in the text: "Rusianto (2023)" (book/_ext/citations.py)
    bibtex_default_style: authoryear      # the list: "Rusianto 2023", sorted by author (book/_ext/citations.py)
    html_context:
      default_mode: auto    # the reader's system scheme until the theme button sets one (and, given, no "Got invalid theme mode" console error)
    nb_mime_priority_overrides: [["html", "text/latex", 0]]   # sympy output as typeset LaTeX, not PNG
    nb_merge_streams: true   # a printed line split by the kernel is shown whole, as nbval compares it
    html_use_index: false   # no general index page: the book has no index entries, and it would be empty
    suppress_warnings: []   # none: every warning fails the build (-W)
