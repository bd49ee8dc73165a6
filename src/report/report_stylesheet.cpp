#include "report/report_stylesheet.hpp"

namespace buoysim {

std::string_view reportStylesheet() {
  return R"css(
:root { --ink: #222; --muted: #595959; --rule: #d9d9d9; --head: #f4f5f6; --accent: #285f9b;
        --pass: #1b6e35; --pass-bg: #e5f3e8; --fail: #a8231b; --fail-bg: #fbe8e6; }
* { box-sizing: border-box; }
html { font-family: "DejaVu Sans", "Segoe UI", "Helvetica Neue", Arial, sans-serif; font-size: 15px;
       line-height: 1.5; color: var(--ink); background: #fff; }
body { margin: 0 auto; max-width: 1060px; padding: 28px 40px 48px; }
header { border-bottom: 3px solid var(--accent); padding-bottom: 0.9rem; }
h1 { font-size: 1.85rem; line-height: 1.25; margin: 0 0 0.35rem; }
h2 { font-size: 1.3rem; margin: 2.1rem 0 0.6rem; padding-bottom: 0.2rem; border-bottom: 1px solid var(--rule); }
h3 { font-size: 1.05rem; margin: 1.4rem 0 0.4rem; }
p { margin: 0.5rem 0; max-width: 78ch; }
.summary { color: var(--muted); margin: 0.2rem 0 0.7rem; }
.overall { display: inline-block; font-weight: 700; padding: 0.3rem 0.8rem; border-radius: 4px; margin: 0; }
.overall.pass { color: var(--pass); background: var(--pass-bg); }
.overall.fail { color: var(--fail); background: var(--fail-bg); }
nav.contents { font-size: 0.88rem; color: var(--muted); margin-top: 0.8rem; }
nav.contents a { color: var(--accent); text-decoration: none; margin-right: 0.9rem; white-space: nowrap; }
nav.contents a:hover { text-decoration: underline; }
table { border-collapse: collapse; width: 100%; margin: 0.5rem 0 1.3rem; font-size: 0.9rem;
        font-variant-numeric: tabular-nums; }
caption { caption-side: top; text-align: left; font-weight: 700; padding: 0 0 0.4rem; }
th, td { padding: 0.32rem 0.6rem; border-bottom: 1px solid var(--rule); text-align: left; vertical-align: top; }
thead th { background: var(--head); border-bottom: 2px solid #a6a6a6; font-weight: 700; }
th.number, td.number { text-align: right; }
td.number { white-space: nowrap; }
.table-scroll { overflow-x: auto; margin: 0.5rem 0 1.3rem; }
.table-scroll > table { margin: 0; }
table.verdicts td.verdict { font-weight: 700; white-space: nowrap; }
table.verdicts tr.pass td.verdict { color: var(--pass); background: var(--pass-bg); }
table.verdicts tr.fail td.verdict { color: var(--fail); background: var(--fail-bg); }
table.provenance td.hash { font-family: "DejaVu Sans Mono", Menlo, Consolas, monospace; font-size: 0.82rem;
                           word-break: break-all; }
figure { margin: 0.8rem 0 1.6rem; }
figure svg { display: block; width: 100%; height: auto; border: 1px solid var(--rule); background: #fff; }
figure video { display: block; width: 100%; height: auto; background: #000; }
figcaption { font-size: 0.88rem; color: var(--muted); margin-top: 0.4rem; }
figcaption b { color: var(--ink); }
footer { margin-top: 2.5rem; font-size: 0.85rem; color: var(--muted); }
.print-only { display: none; }
@media print {
  @page { size: A4; margin: 15mm 14mm; }
  html { font-size: 10.5pt; }
  body { max-width: none; padding: 0; }
  nav.contents, figure video { display: none; }
  .print-only { display: block; }
  h2, h3 { break-after: avoid; }
  figure, tr, caption { break-inside: avoid; }
  .table-scroll { overflow: visible; }
  .overall, table.verdicts td.verdict { print-color-adjust: exact; -webkit-print-color-adjust: exact; }
  thead { display: table-header-group; }
}
)css";
}

}  // namespace buoysim
