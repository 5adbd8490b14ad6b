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
   link resolves. It adds what an article has and the web pages lack: a title block (the
   authors from ``CITATION.cff``, the version and the date of the build), a table of contents
   (``pdf_print.py`` fills in its page numbers), the part titles of ``_toc.yml`` and the numbers
   of the chapters and sections (in the headings, so the contents, the running heads and the
   PDF's outline carry them). Each chapter is set on pages of its own name (CSS named pages), whose
   running head is its number and title. ``pdf_book.css`` (print media only) sets the text in
   Latin Modern (``pdf_fonts.py``), hides the navigation, the code inputs and what only the web
   has, and keeps figures and headings with what follows them. Figure and equation numbers are
   Sphinx's, the same as in the HTML pages, and so are the table numbers: book.pdf prints every
   numbered table and figure (the home page's summary of the claims table, Table 1, in the front
   matter) and no figure without a number (the home page's copy of Figure 5 is left out), which
   ``pdf_print.py`` checks; paper.pdf numbers what it prints from 1.
   **The paper-length version** is the same page printed with ``html.paper``: only the chapters
   of ``PAPER_CHAPTERS``, numbered from 1, the errata in brief, without the contents; a block of
   class ``pdf-paper-only`` is printed there only, one of class ``pdf-book-only`` everywhere but
   there. The role ``{paper}`text``` links it. Within a sentence or a caption, the roles
   ``{book-only}`words``` and ``{paper-only}`words``` give the words that only the book (the
   web pages and book.pdf) and only paper.pdf print: a caption names the columns that each prints.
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

import pathlib

import yaml
from docutils import nodes
from sphinx import addnodes
from sphinx.builders.singlehtml import SingleFileHTMLBuilder
from sphinx.util.console import darkgreen
from sphinx.util.nodes import inline_all_toctrees

HERE = pathlib.Path(__file__).resolve().parent
ROOT = HERE.parents[1]
PAGE = "book.html"  # the single page, at the root of _build/singlehtml
PDF = "book.pdf"  # the PDF, at the root of _build/pdf and of _build/html
PAPER = "paper.pdf"  # the paper-length version, beside it
TAG = "pdf"  # the Sphinx tag of the single-page build, for ``{only} pdf`` blocks
UNNUMBERED = ("book/references",)  # chapters without a number (the bibliography)
# chapters whose sections carry their own numbers in their titles ("7. The critical mass")
OWN_NUMBERS = ("notebooks/errata",)
# The chapters of the paper-length version (paper.pdf), in the book's order.
PAPER_CHAPTERS = (
    "book/introduction",
    "book/method",
    "notebooks/spring_test",
    "notebooks/damper_test",
    "notebooks/free_response",
    "book/conclusion",
    "notebooks/claims",
    "notebooks/errata",
    "book/references",
)


def authors(root=ROOT):
    """The authors' names, from the book's ``CITATION.cff`` (``name``, or ``given-names family-names``).

    A book without one (a test's small book) is signed by ``_config.yml``'s ``author``.
    """
    cff = yaml.safe_load((root / "CITATION.cff").read_text())
    names = []
    for author in cff.get("authors") or []:
        name = author.get("name") or " ".join(
            part for part in (author.get("given-names"), author.get("family-names")) if part
        )
        if name:
            names.append(name.strip())
    if not names:
        raise ValueError(f"{root / 'CITATION.cff'}: no author with a name under authors")
    return names


def _css_string(text):
    """``text`` as a CSS string literal (for the running heads)."""
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"').replace("\n", " ") + '"'


class PrintableBook(SingleFileHTMLBuilder):
    """Sphinx's ``singlehtml``, at the root of the build, laid out as an article for print."""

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
        import pdf_fonts

        pdf_fonts.install(pathlib.Path(self.outdir) / "_static" / "pdf_fonts")

    def assemble_doctree(self):
        root = self.config.root_doc
        tree = self.env.get_doctree(root)
        _add_title_block(tree, self.app)
        for toctree in list(tree.findall(addnodes.toctree)):
            caption = toctree.get("caption")
            entries = [docname for _, docname in toctree["entries"]]
            # a part of one chapter with the part's name (References) needs no part title
            titles = [self.env.titles[d].astext() for d in entries if d in self.env.titles]
            alone = titles == [caption]
            if caption and not alone:
                parent = toctree.parent
                rubric = nodes.rubric(caption, caption, classes=["pdf-part"], first=entries[0])
                parent.insert(parent.index(toctree), rubric)
        tree = inline_all_toctrees(self, set(), root, tree, darkgreen, [root])  # a copy of the tree
        tree["docname"] = root
        parts = [(rubric["first"], rubric) for rubric in tree.findall(nodes.rubric) if "pdf-part" in rubric["classes"]]
        chapters = _number_chapters(tree, self.env)
        _style_the_pages(tree, chapters, dict(parts), self.env.titles[root].astext())
        _add_contents(chapters, parts)
        self.env.resolve_references(tree, root, self)
        self.fix_refuris(tree)
        return tree


def _add_title_block(tree, app):
    """Under the book's title and subtitle: the authors, the version and the date of the build."""
    title = next(tree.findall(nodes.title), None)
    if title is None:
        return
    facts = getattr(app, "provenance", {})
    byline = nodes.paragraph(classes=["pdf-byline"])
    cff = pathlib.Path(app.srcdir) / "CITATION.cff"
    byline += nodes.Text(", ".join(authors(cff.parent)) if cff.exists() else app.config.author)
    version = nodes.paragraph(classes=["pdf-version"])
    version += nodes.Text(f"Version {facts.get('version', '?')} · {facts.get('build_date', '?')}")
    section = title.parent
    # after the title and its subtitle: a paragraph, or paragraphs in {only} blocks (one for the
    # web, one for the PDF), if there are
    start = at = section.index(title) + 1

    def only_paragraphs(node):
        return isinstance(node, addnodes.only) and all(isinstance(c, nodes.paragraph) for c in node)

    while at < len(section) and only_paragraphs(section[at]):
        at += 1
    if at == start and at < len(section) and isinstance(section[at], nodes.paragraph):
        at += 1
    section.insert(at, [byline, version])


class Chapter:
    """A chapter of the printed book: its page's name, section node, number in the book and in the paper."""

    def __init__(self, docname, section, number, paper_number):
        self.docname, self.section = docname, section
        self.number, self.paper_number = number, paper_number
        self.title = section[0].astext() if section.children and isinstance(section[0], nodes.title) else docname


def _number(title, book, paper):
    """Put the number of a heading before its title: the book's and, if it has one, the paper's."""
    numbers = [nodes.inline("", f"{book}\u2002", classes=["pdf-number", "pdf-book-number"])]
    if paper is not None:
        numbers.append(nodes.inline("", f"{paper}\u2002", classes=["pdf-number", "pdf-paper-number"]))
    title.insert(0, numbers)


def _number_chapters(tree, env):
    """Number the chapters and their sections (the book's numbers, and the paper's), in reading order."""
    chapters, number, paper_number = [], 0, 0
    for start in tree.findall(addnodes.start_of_file):
        docname = start["docname"]
        section = next((child for child in start.children if isinstance(child, nodes.section)), None)
        if section is None:
            continue
        in_paper = docname in PAPER_CHAPTERS
        classes = ["pdf-chapter", "pdf-doc-" + docname.replace("/", "-")] + (["pdf-in-paper"] if in_paper else [])
        section["classes"].extend(classes)
        if docname in UNNUMBERED:
            chapters.append(Chapter(docname, section, None, None))
            continue
        number += 1
        paper_number += in_paper
        chapter = Chapter(docname, section, number, paper_number if in_paper else None)
        chapters.append(chapter)
        _number(section[0], chapter.number, chapter.paper_number)
        if docname not in OWN_NUMBERS:
            _number_sections(section, [chapter.number], [chapter.paper_number] if in_paper else None)
    return chapters


def _number_sections(section, book, paper):
    subsections = [child for child in section.children if isinstance(child, nodes.section)]
    for i, sub in enumerate(subsections, 1):
        if not (sub.children and isinstance(sub[0], nodes.title)):
            continue
        b, p = [*book, i], ([*paper, i] if paper else None)
        _number(sub[0], ".".join(map(str, b)), ".".join(map(str, p)) if p else None)
        _number_sections(sub, b, p)


def _add_contents(chapters, parts):
    """A table of contents before the first part: parts and chapters, with a page number for each.

    The page numbers are filled in by ``pdf_print.py``, which prints the book, reads on which page
    each chapter starts, and prints it again; a number takes a box of fixed width, so filling it
    in moves nothing.
    """
    if not parts:
        return
    first = dict(parts)
    contents = nodes.container(classes=["pdf-contents"])
    contents += nodes.rubric("Contents", "Contents", classes=["pdf-contents-title"])
    for chapter in chapters:
        if chapter.docname in first:
            caption = first[chapter.docname].astext()
            contents += nodes.paragraph("", caption, classes=["pdf-toc-part"])
        link = nodes.reference("", "", refid=chapter.section["ids"][0], classes=["pdf-toc-label"])
        link += nodes.inline("", str(chapter.number or ""), classes=["pdf-toc-number"])
        link += nodes.Text(chapter.title)
        entry = nodes.paragraph("", "", classes=["pdf-toc-chapter"])
        entry += [link, nodes.inline("", "", classes=["pdf-toc-page"])]
        contents += entry
    rubric = parts[0][1]
    rubric.parent.insert(rubric.parent.index(rubric), contents)


def _style_the_pages(tree, chapters, parts, book_title):
    """Each chapter on pages of its own name, whose running head is its number and title (CSS named pages).

    A part title is printed on the first page of its first chapter.
    """
    rules = [f"@page {{ @top-left {{ content: {_css_string(book_title)}; }} }}"]
    for i, chapter in enumerate(chapters, 1):
        name = f"pdf-chapter-{i}"
        head = f"{chapter.number}\u2002{chapter.title}" if chapter.number else chapter.title
        # the anchor before the chapter (its page's link target) goes on the chapter's page: as a
        # box of another page name it would be printed on a blank page of its own
        rules.append(
            f"span[id={_css_string('document-' + chapter.docname)}], .pdf-page-{i} {{ page: {name}; }}\n"
            f"span[id={_css_string('document-' + chapter.docname)}] {{ display: block; height: 0; }}\n"
            f"@page {name} {{ @top-right {{ content: {_css_string(head)}; }} }}"
        )
        chapter.section["classes"].append(f"pdf-page-{i}")
        if chapter.docname in parts:
            parts[chapter.docname]["classes"].append(f"pdf-page-{i}")
    # paper.pdf's pages (pdf_book.css gives every box of html.paper this name)
    rules.append('@page pdf-paper { @top-right { content: "Paper-length version"; } }')
    # the title page (last: Chromium lets a later @page rule win over a more specific one)
    rules.append("@page :first { @top-left { content: none; } @top-right { content: none; } }")
    rules.append("@page pdf-paper:first { @top-left { content: none; } @top-right { content: none; } }")
    style = "<style>\n@media print {\n" + "\n".join(rules) + "\n}\n</style>"
    tree.insert(0, nodes.raw("", style, format="html"))


class paper_link(nodes.reference):
    """A link to the paper-length version, given its URL when the page is written."""


def paper_role(name, rawtext, text, lineno, inliner, options=None, content=None):
    """``{paper}`text```: a link to the paper-length version, ``paper.pdf``, with ``text`` as its label."""
    return [paper_link(rawtext, text or PAPER)], []


def book_only_role(name, rawtext, text, lineno, inliner, options=None, content=None):
    """``{book-only}`words```: words the web pages and book.pdf print, and paper.pdf leaves out."""
    return [nodes.inline(rawtext, text, classes=["pdf-book-only"])], []


def paper_only_role(name, rawtext, text, lineno, inliner, options=None, content=None):
    """``{paper-only}`words```: words that only paper.pdf prints (the web pages do not hold them)."""
    return [nodes.inline(rawtext, text, classes=["pdf-paper-only"])], []


def _resolve_paper_links(app, doctree, docname):
    import posixpath

    if app.builder.name != PrintableBook.name:  # the web pages: what only the paper prints is not in them
        for node in list(doctree.findall(nodes.inline)):
            if "pdf-paper-only" in node["classes"]:
                node.parent.remove(node)

    for node in list(doctree.findall(paper_link)):
        if app.builder.name == "html":
            uri = posixpath.relpath(PAPER, posixpath.dirname(docname) or ".")
            node.replace_self(nodes.reference(node.rawsource, node.astext(), refuri=uri))
        else:  # the printed book: the paper is a file beside it
            node.replace_self(nodes.literal(node.astext(), PAPER))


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
            button["buttons"].append(
                {
                    "type": "link",
                    "url": context["pathto"](PAPER, 1),
                    "text": "Paper-length version (.pdf)",
                    "tooltip": "The reproduction as a paper of a few pages (make pdf)",
                    "icon": "fas fa-file-pdf",
                    "label": "download-paper-pdf-button",
                }
            )


def _add_print_style(app):
    if app.builder.name == PrintableBook.name:
        app.config.html_static_path.append(str(HERE / "pdf_static"))
        app.add_css_file("pdf_book.css")


def setup(app):
    app.add_builder(PrintableBook, override=True)
    app.add_role("paper", paper_role)
    app.add_role("book-only", book_only_role)
    app.add_role("paper-only", paper_only_role)
    app.add_node(paper_link)
    app.connect("doctree-resolved", _resolve_paper_links)
    app.connect("builder-inited", _add_print_style)
    # after sphinx-book-theme has built the menus (its handler runs at priority 501)
    app.connect("html-page-context", _link_the_pdf, priority=600)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
