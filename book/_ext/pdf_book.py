"""Sphinx extension: the whole book on one page, laid out to be printed as a PDF (``make pdf``).

``make pdf`` runs ``jupyter-book build --builder singlehtml`` into ``_build/singlehtml`` and then
``book/_ext/pdf_print.py``, which prints ``_build/singlehtml/book.html`` with Debian's Chromium to
``_build/pdf/book.pdf`` and copies it into the HTML build as ``book.pdf``.

1. **No second execution.** The single-page build reads the environment (``_build/.doctrees``)
   and the executed notebooks (``_build/jupyter_execute``) that ``make book`` left: a build with
   nothing changed re-reads no page and executes no notebook. That is why this extension is
   loaded by every build (``_config.yml``): a change of the extension list would make Sphinx
   re-read, and so re-execute, the whole book.
2. **The page.** Sphinx's ``singlehtml`` writes the root page at ``book/index.html`` but links
   its images and static files as if it were at the root of the build (the root page of this
   book lives in ``book/``). The builder here writes it at the root, as ``book.html``, so every
   link resolves. It adds what a paper has and the web pages lack: the authors and the date
   under the title, and the part titles of the table of contents (``_toc.yml`` captions) as
   headings. ``pdf_book.css`` (print media only) hides the navigation and the code inputs,
   numbers the chapters and sections, and keeps figures whole on a page. Figure and equation
   numbers are Sphinx's, the same as in the HTML pages.
3. **The link.** Every page of the HTML book gets an entry "Whole book (.pdf)" in its download
   menu, pointing at ``book.pdf`` at the root of the HTML build.
4. **Hook for interactive content.** The single-page build sets the Sphinx tag ``pdf``. What
   cannot be printed (a Bokeh explorer, an iframe, sliders) goes in an ``only`` block, with a
   static figure for the PDF::

       ```{only} not pdf
       ... the interactive figure ...
       ```
       ```{only} pdf
       ... a static image of it, with a caption that names the interactive page ...
       ```

   A notebook cell whose output is interactive can instead carry the cell tag ``pdf-hide``
   (any element with the class ``pdf-hide`` is left out of the PDF). ``pdf_print.py`` refuses to
   print a page that still shows a form control, an iframe or a Bokeh root, naming it.
"""

import datetime
import pathlib

from docutils import nodes
from sphinx import addnodes
from sphinx.builders.singlehtml import SingleFileHTMLBuilder
from sphinx.util.console import darkgreen
from sphinx.util.nodes import inline_all_toctrees

HERE = pathlib.Path(__file__).resolve().parent
PAGE = "book.html"  # the single page, at the root of _build/singlehtml
PDF = "book.pdf"  # the PDF, at the root of _build/pdf and of _build/html
TAG = "pdf"  # the Sphinx tag of the single-page build, for ``{only} pdf`` blocks


class PrintableBook(SingleFileHTMLBuilder):
    """Sphinx's ``singlehtml``, written at the root of the build, with a byline and part titles."""

    name = "singlehtml"

    def init(self):
        super().init()
        self.tags.add(TAG)

    def get_outfilename(self, pagename):
        if pagename == self.config.root_doc:
            return str(pathlib.Path(self.outdir) / PAGE)
        return super().get_outfilename(pagename)

    def finish(self):
        super().finish()
        # the theme's pages load searchindex.js, which singlehtml does not write
        self.dump_search_index()
        # the build's index.html opens the single page (Jupyter Book would point it at book/index.html)
        index = pathlib.Path(self.outdir) / "index.html"
        index.write_text(f'<meta http-equiv="Refresh" content="0; url={PAGE}" />\n')

    def assemble_doctree(self):
        root = self.config.root_doc
        tree = self.env.get_doctree(root)
        _add_byline(tree, self.config)
        for toctree in list(tree.findall(addnodes.toctree)):
            caption = toctree.get("caption")
            entries = [docname for _, docname in toctree["entries"]]
            # a part of one chapter with the part's name (References) needs no part title
            titles = [self.env.titles[d].astext() for d in entries if d in self.env.titles]
            alone = titles == [caption]
            if caption and not alone:
                parent = toctree.parent
                parent.insert(parent.index(toctree), nodes.rubric(caption, caption, classes=["pdf-part"]))
        tree = inline_all_toctrees(self, set(), root, tree, darkgreen, [root])
        tree["docname"] = root
        self.env.resolve_references(tree, root, self)
        self.fix_refuris(tree)
        return tree


def _add_byline(tree, config):
    """The authors and the date of the build under the book's title and subtitle."""
    title = next(tree.findall(nodes.title), None)
    if title is None:
        return
    today = datetime.date.today().isoformat()
    byline = nodes.paragraph(classes=["pdf-byline"])
    byline += nodes.Text(f"{config.author} · {today}")
    note = nodes.paragraph(classes=["pdf-note"])
    note += nodes.Text(
        "Printed from the HTML book of the same build. The code of the notebooks is hidden here; "
        "each chapter of the HTML book shows it and offers the notebook for download."
    )
    section = title.parent
    # after the title and its subtitle, before the first section (the abstract)
    first = next((i for i, child in enumerate(section.children) if isinstance(child, nodes.section)), len(section))
    section.insert(first, [byline, note])


def _link_the_pdf(app, pagename, templatename, context, doctree):
    """An entry for the whole book's PDF in the download menu of every HTML page."""
    if app.builder.name != "html":
        return
    for button in context.get("header_buttons", []):
        if button.get("label") == "download-buttons":
            button["buttons"].append(
                {
                    "type": "link",
                    "url": context["pathto"](PDF, 1),
                    "text": "Whole book (.pdf)",
                    "tooltip": "The whole book as one PDF (make pdf)",
                    "icon": "fas fa-book",
                    "label": "download-book-pdf-button",
                }
            )


def _add_print_style(app):
    if app.builder.name == PrintableBook.name:
        app.config.html_static_path.append(str(HERE / "pdf_static"))
        app.add_css_file("pdf_book.css")


def setup(app):
    app.add_builder(PrintableBook, override=True)
    app.connect("builder-inited", _add_print_style)
    # after sphinx-book-theme has built the menus (its handler runs at priority 501)
    app.connect("html-page-context", _link_the_pdf, priority=600)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
