"""A self-contained HTML page (inline CSS, figures as base64 PNG) for the design-review report."""

from __future__ import annotations

import base64
import html
import io

STYLE = """
body { font-family: system-ui, sans-serif; margin: 1.5rem auto; max-width: 1100px; padding: 0 1rem; color: #222; }
h1 { font-size: 1.5rem; } h2 { font-size: 1.2rem; border-bottom: 1px solid #ccc; margin-top: 2rem; }
.scroll { overflow-x: auto; max-width: 100%; }
table { border-collapse: collapse; font-size: 0.8rem; margin: 0.5rem 0; }
th, td { border: 1px solid #ccc; padding: 2px 6px; text-align: right; white-space: nowrap; }
th { background: #f0f0f0; } td:first-child, th:first-child { text-align: left; }
img { max-width: 100%; height: auto; display: block; margin: 0.5rem 0; }
.fail { color: #b00; font-weight: bold; } .pass { color: #070; } p.note { font-size: 0.85rem; color: #555; }
.verdict { border: 2px solid #070; padding: 0 0.8rem 0.5rem; margin: 1rem 0; }
.verdict-fail { border-color: #b00; } .verdict-marginal { border-color: #b60; } .verdict h2 { border: none; margin-top: 0.6rem; }
.verdict td.detail { white-space: normal; text-align: left; min-width: 24rem; } .verdict td.word { text-align: center; }
.verdict th { text-align: left; }
tr.check-pass td.word { color: #070; font-weight: bold; }
tr.check-fail td.word, tr.check-marginal td.word { color: #b00; font-weight: bold; } tr.check-not-assessed td.word { color: #777; }
"""


def figure_tag(figure, alt: str, dpi: int = 110) -> str:
    """An ``<img>`` holding the Matplotlib ``figure`` as an inline base64 PNG."""
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=dpi)
    data = base64.b64encode(buffer.getvalue()).decode("ascii")
    return f'<img alt="{html.escape(alt)}" src="data:image/png;base64,{data}">'


def cell(value) -> str:
    if isinstance(value, bool):
        return f'<span class="{"pass" if value else "fail"}">{"yes" if value else "NO"}</span>'
    if isinstance(value, float):
        return f"{value:.4g}"
    return html.escape("-" if value is None else str(value))


def table(headers, rows) -> str:
    """An HTML table in a horizontally scrolling wrapper (wide tables scroll instead of being cut)."""
    head = "".join(f"<th>{html.escape(str(h))}</th>" for h in headers)
    body = "".join("<tr>" + "".join(f"<td>{cell(v)}</td>" for v in row) + "</tr>" for row in rows)
    return f'<div class="scroll"><table><thead><tr>{head}</tr></thead><tbody>{body}</tbody></table></div>'


def paragraph(text: str, note: bool = False) -> str:
    return ("<p class='note'>" if note else "<p>") + html.escape(text) + "</p>"


def bullets(lines) -> str:
    return "<ul>" + "".join(f"<li>{html.escape(line)}</li>" for line in lines) + "</ul>"


def anchor(heading: str) -> str:
    """The id of a section's heading (letters and digits, the rest as '-')."""
    return "".join(c if c.isalnum() else "-" for c in heading.lower()).strip("-")


def verdict_block(overall: str, rows) -> str:
    """The verdict at the top: the overall word, then one row per check (``check``, ``verdict``, ``detail``,
    ``section``), each check linking to its section."""
    body = "".join(
        f'<tr class="check-{html.escape(r["verdict"].replace(" ", "-"))}"><td><a href="#{anchor(r["section"])}">'
        f'{html.escape(r["check"])}</a></td><td class="word">{html.escape(r["verdict"].upper())}</td>'
        f"<td class='detail'>{html.escape(r['detail'])}</td></tr>" for r in rows)
    return (f'<section id="verdict" class="verdict verdict-{html.escape(overall)}"><h2>Verdict: {html.escape(overall.upper())}'
            f'</h2><div class="scroll"><table><thead><tr><th>check</th><th>verdict</th><th>why</th></tr></thead>'
            f"<tbody>{body}</tbody></table></div></section>")


def page(title: str, sections, verdict: str = "") -> str:
    """The whole page: ``verdict`` (:func:`verdict_block`) first, then ``sections``, a list of (heading, list of
    HTML fragments), each heading with its :func:`anchor` id."""
    parts = [f'<h2 id="{anchor(heading)}">{html.escape(heading)}</h2>' + "".join(fragments)
             for heading, fragments in sections]
    return (f'<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>'
            f'<meta name="viewport" content="width=device-width, initial-scale=1"><style>{STYLE}</style></head>'
            f"<body><h1>{html.escape(title)}</h1>{verdict}{''.join(parts)}</body></html>\n")
