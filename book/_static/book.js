// What the theme has no option for (tests/test_browser.py checks each):
// - one switch per page, under its title, that shows or folds all the page's code cells at once
//   (each is folded on its own by MyST-NB's hide-input, the rule of every notebook);
// - a tap or click on a figure opens the figure's image full size;
// - a displayed equation wider than the column (a long sympy result on a phone) is set smaller
//   until it fits, down to the size of the text around it, and scrolls sideways beyond that,
//   rather than cut off at the right of its box or shrunk to an unreadable size.
document.addEventListener("DOMContentLoaded", () => {
  const article = document.querySelector(".bd-article");
  if (!article) return;

  const folds = [...article.querySelectorAll("details.hide.above-input")];
  const title = article.querySelector("h1");
  if (folds.length && title) {
    const button = document.createElement("button");
    button.type = "button";
    button.className = "code-switch";
    const label = () => {
      const open = folds.every((d) => d.open);
      const cells = folds.length === 1 ? "1 cell" : `${folds.length} cells`;
      button.textContent = open ? "Hide all code" : `Show all code (${cells})`;
      button.setAttribute("aria-pressed", String(open));
    };
    button.addEventListener("click", () => {
      const open = !folds.every((d) => d.open);
      folds.forEach((d) => { d.open = open; });
      label();
    });
    folds.forEach((d) => d.addEventListener("toggle", label));
    label();
    title.after(button);
  }

  for (const img of article.querySelectorAll("figure img, div.output img, section > img, div.container > img")) {
    if (img.closest("a")) continue;
    const link = document.createElement("a");
    link.href = img.getAttribute("src");
    link.className = "figure-full-size";
    link.title = "Open the figure full size";
    img.replaceWith(link);
    link.append(img);
  }
});

// A displayed equation wider than its box is set smaller, but never below the size of the text
// around it (tests/test_browser.py, MATH_FLOOR_PX): one that still does not fit scrolls sideways
// at that size instead (class "scrolls"), rather than shrinking to an unreadable size.
function fitEquations() {
  for (const math of document.querySelectorAll('.bd-article mjx-container[display="true"]')) {
    math.style.fontSize = "";
    math.classList.remove("scrolls");
    const room = math.clientWidth, need = math.scrollWidth;
    if (room === 0 || need <= room + 1) continue;
    const size = parseFloat(getComputedStyle(math).fontSize);
    const floor = parseFloat(getComputedStyle(math.parentElement).fontSize);
    const fitted = Math.max(Math.min(size, floor), (size * (room - 2)) / need);
    math.style.fontSize = `${fitted}px`;
    if (math.scrollWidth > math.clientWidth + 1) math.classList.add("scrolls");
  }
}
window.addEventListener("load", () => {
  if (window.MathJax && MathJax.startup && MathJax.startup.promise) MathJax.startup.promise.then(fitEquations);
});
window.addEventListener("resize", fitEquations);
