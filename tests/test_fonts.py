"""Names in Chinese, Japanese or Korean: every character drawn, in the figures and in the PDF.

DejaVu Sans, the figures' font, has no CJK glyph: matplotlib warns "Glyph ... missing from font(s)" and draws a
box (or the Last Resort font's sign for the block). The figures fall back to ``suspension.plots.FALLBACK_FONT``
for such characters, and leave every text their font draws whole as it was; Chromium, which prints the PDF, finds
the same font through fontconfig (``.ci/run`` installs ``fonts-wqy-microhei``).
"""

import re
import shutil
import subprocess
import warnings

import pandas as pd
import pytest
from matplotlib import font_manager

from suspension import plots
from suspension.fit import damping_coefficients, spring_rate

CJK = "弹簧 バネ 스프링"  # spring, in Chinese, Japanese and Korean
SPRING = pd.DataFrame({"displacement_m": [0.0, 0.01, 0.02, 0.03], "force_N": [0.0, 31.0, 60.0, 92.0]})
DAMPER = pd.DataFrame(
    {
        "stroke": ["rebound"] * 4 + ["compression"] * 4,
        "velocity_m_per_s": [0.1, 0.2, 0.3, 0.4, -0.1, -0.2, -0.3, -0.4],
        "force_N": [70.0, 141.0, 209.0, 281.0, -40.0, -81.0, -119.0, -161.0],
    }
)


def _needs_the_font():
    """Skip where the fallback font is not installed (make check's container); make test requires it (below)."""
    if not plots._fallback_font_installed():
        pytest.skip(f"{plots.FALLBACK_FONT} is not installed: apt-get install fonts-wqy-microhei (.ci/run does)")


def _figures(name):
    return [
        plots.spring_figure(SPRING, spring_rate(SPRING), source=f"/data/{name} spring.csv", paper_k=3065.0),
        plots.damper_figure(DAMPER, damping_coefficients(DAMPER), source=f"/data/{name} damper.csv", paper_c=698.0),
    ]


def _glyph_fonts(svg):
    """The fonts of the glyphs an SVG of matplotlib's draws (``svg.fonttype: path``), by their PostScript names."""
    return {name for name, _ in re.findall(r'<path id="([A-Za-z]+)-([0-9a-f]+)"', svg)}


@pytest.mark.parametrize("figure", [0, 1], ids=["spring", "damper"])
def test_a_cjk_file_name_in_a_legend_has_every_glyph(figure):
    """No "Glyph ... missing" warning (an error here), no .notdef box and no Last Resort sign: each character is
    drawn from a font that has it, the CJK ones from the fallback font."""
    _needs_the_font()
    fig = _figures(CJK)[figure]
    with warnings.catch_warnings():
        warnings.filterwarnings("error", message=r"Glyph .* missing from font")
        svg, png = fig.to_svg(), fig.to_png()
    assert png.startswith(b"\x89PNG")
    ids = set(re.findall(r'<path id="([A-Za-z]+-[0-9a-f]+)"', svg))
    assert "WenQuanYiMicroHei" in _glyph_fonts(svg), sorted(ids)
    assert not {i for i in ids if i.endswith("-0") or i.startswith("LastResort")}, sorted(ids)  # .notdef, Last Resort
    legend = fig.axes[0].get_legend() or fig.legends[0]
    named = [text for text in legend.get_texts() if CJK in text.get_text()]
    assert named and all(plots.FALLBACK_FONT in text.get_fontfamily() for text in named)


@pytest.mark.parametrize("name", ["bench", "bench ü … −1 ζ"], ids=["ascii", "dejavu-draws-it"])
def test_a_name_the_figures_font_draws_leaves_the_figure_as_it_was(monkeypatch, name):
    """A figure whose every text DejaVu Sans draws is the same, byte for byte, with the fallback or without it."""
    with_fallback = [fig.to_svg() for fig in _figures(name)]
    assert _glyph_fonts(with_fallback[0]) == {"DejaVuSans"}
    monkeypatch.setattr(plots, "_with_fallback_font", lambda text: None)
    assert [fig.to_svg() for fig in _figures(name)] == with_fallback


def test_the_fallback_font_is_found_when_matplotlibs_font_list_predates_it(monkeypatch):
    """matplotlib scans the fonts once, into its cache (MPLCONFIGDIR): a font installed later is looked up with
    fontconfig, as ``.ci/run`` on a machine with a warm cache needs."""
    _needs_the_font()
    manager = font_manager.fontManager
    monkeypatch.setattr(manager, "ttflist", [font for font in manager.ttflist if font.name != plots.FALLBACK_FONT])
    plots._fallback_font_installed.cache_clear()
    try:
        assert plots._fallback_font_installed()
        assert any(font.name == plots.FALLBACK_FONT for font in manager.ttflist)
    finally:
        plots._fallback_font_installed.cache_clear()


@pytest.mark.slow
def test_chromium_prints_a_cjk_name_in_the_fallback_font(tmp_path):
    """Chromium finds the font through fontconfig for the characters the PDF's faces (Latin Modern, then the
    generic serif and monospace, DejaVu) lack: the PDF embeds it, and its text holds the name. make test (which
    .ci/run runs, after installing the font) requires the font here, for matplotlib too."""
    assert plots._fallback_font_installed(), f"{plots.FALLBACK_FONT}: apt-get install fonts-wqy-microhei"
    chromium = shutil.which("chromium")
    assert chromium, "no chromium: apt-get install chromium (.ci/run does)"
    page = tmp_path / "name.html"
    page.write_text(
        '<!doctype html><meta charset="utf-8"><p style="font-family: \'Book Serif\', serif">'
        f"{CJK} spring.csv</p><p style=\"font-family: 'Book Mono', monospace\"><code>{CJK} damper.csv</code></p>"
    )
    pdf = tmp_path / "name.pdf"
    subprocess.run(
        [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--no-pdf-header-footer",
         f"--print-to-pdf={pdf}", page.as_uri()],
        check=True, capture_output=True, timeout=120,
    )  # fmt: skip
    fonts = subprocess.run(["pdffonts", str(pdf)], check=True, capture_output=True, text=True).stdout
    assert "WenQuanYiMicroHei" in fonts.replace(" ", ""), fonts
    text = subprocess.run(["pdftotext", str(pdf), "-"], check=True, capture_output=True, text=True).stdout
    assert f"{CJK} spring.csv" in text and f"{CJK} damper.csv" in text, text
