"""Render the README's picture of a PDF sheet: pages of a case file's PDF as PNG.

    python docs/render_pdf_page.py examples/impact/section4-hard-projectile.yaml 1 2

writes docs/pdf-sheet-page-N.png: the PDF that `--format pdf` writes for the file, each page
rasterised by the same Typst compiler (its PNG output) at 100 pixels per inch.
"""

from __future__ import annotations

import sys
from pathlib import Path

import typst

from actions_cli import runner
from actions_cli.report import document, pdf


def main(path: str, pages: list[int]) -> None:
    (loaded,) = runner.load_files([Path(path)], None)
    sheets = runner.compute(loaded)
    doc = document.build(runner.part_project(loaded), [document.part(loaded, sheets, runner.figures(loaded, sheets))])
    images = typst.compile(
        pdf.source(doc).encode("utf-8"),
        format="png",
        ppi=100,
        sys_inputs=pdf.figure_inputs(doc),
        ignore_system_fonts=True,
        font_paths=list(pdf.font_paths()),
    )
    images = images if isinstance(images, list) else [images]
    for n in pages:
        out = Path(__file__).parent / f"pdf-sheet-page-{n}.png"
        out.write_bytes(images[n - 1])
        print(f"wrote {out}")


if __name__ == "__main__":
    main(sys.argv[1], [int(n) for n in sys.argv[2:]] or [1])
