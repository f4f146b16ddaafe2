"""`actions package`: one bound calculation package from many case files."""

from __future__ import annotations

import hashlib
import io
import re

import yaml
import shutil

import pypdf
import pytest
from conftest import EXAMPLES, SECTION4
from conftest import invoke as _invoke
from conftest import pdf_page_texts as page_texts

from actions_cli import discovery


@pytest.fixture(scope="module")
def examples_pdf(tmp_path_factory):
    """`actions package examples -o …/examples.pdf`, built once for the module."""
    out = tmp_path_factory.mktemp("pkg") / "reports" / "examples.pdf"
    result = _invoke("package", EXAMPLES, "-o", out, "--jobs", "1")  # two jobs: tests/test_package_jobs.py
    assert result.exit_code == 0, result.output
    data = out.read_bytes()
    return pypdf.PdfReader(io.BytesIO(data)), page_texts(data), result  # text extracted once


def _outline(reader, items=None, depth=0):
    """(depth, title, page number) of every bookmark (the PDF's contents)."""
    out = []
    for item in reader.outline if items is None else items:
        if isinstance(item, list):
            out += _outline(reader, item, depth + 1)
        else:
            out.append((depth, item.title, reader.get_destination_page_number(item) + 1))
    return out


def _case_files():
    files, _ = discovery.discover([EXAMPLES])
    return files


@pytest.mark.slow(seconds=30)  # the module's fixture binds every example into one package
def test_examples_package_page_count_and_contents(examples_pdf):
    reader, pages, _ = examples_pdf
    files = _case_files()
    assert len(files) == len(list(EXAMPLES.rglob("*.yaml"))) - 1  # the examples (not package.yaml, the cover)
    n_cases = sum(len(yaml.safe_load(f.read_text(encoding="utf-8"))["cases"]) for f in files)
    top = [(t, n) for d, t, n in _outline(reader) if d == 0]
    titles = [t for t, _ in top]
    assert titles == [
        "Summary",
        "Assumptions and limitations",
        *(str(f) for f in files),
        "References",
        "Appendix A: input files",
        "Appendix B: verification",
    ]
    # every case is an entry under its file, numbered through the package
    cases = [t for d, t, _ in _outline(reader) if d == 1 and re.match(r"\d+\. ", t)]
    assert [int(t.split(".")[0]) for t in cases] == list(range(1, n_cases + 1))
    # page numbers in the printed contents are where the headings are
    first_entry = min(n for _, n in top)
    contents = "\n".join(pages[1 : first_entry - 1])  # the contents may run over more than one page
    assert "Contents" in pages[1]
    for title, page in top:
        assert re.search(re.escape(title) + r"[ .]*" + str(page) + r"\b", contents), title
        assert title in pages[page - 1], (title, page)
    # page count: each file starts on a new page after the summary, appendices at the end
    assert len(pages) == top[-1][1]  # appendix B is the last page
    assert 100 <= len(pages) <= 400  # 30 example files


def test_every_page_is_numbered_continuously(examples_pdf):
    _, pages, _ = examples_pdf
    total = len(pages)
    for n, text in enumerate(pages, start=1):
        assert f"Sheet {n} of {total}" in text, n
        assert "Job EX-ALL" in text


def test_cover_from_package_yaml_and_summary_of_every_case(examples_pdf):
    reader, pages, _ = examples_pdf
    cover = pages[0]
    assert "actions-cli worked examples — calculation package" in cover
    assert "EX-PKG-001" in cover and "Designed" in cover and "Checked" in cover and "Approved" in cover
    assert "The worked examples of the README, bound as one package" in cover  # revision table
    assert reader.metadata.subject == "EX-PKG-001"
    summary = "\n".join(pages[2:8])  # the summary of every case runs over several pages
    for name in ("Car on a bollard", "Yielding bracket", "Section 4 example", "Sandbag on a stiff bracket"):
        assert name in summary
    assert "2383 kN" in summary  # heavy-lorry-stiff-pier: design force (2DOF reaction K·x + c·ẋ)


def test_appendix_a_has_every_input_verbatim_with_its_hash(examples_pdf):
    _, pages, _ = examples_pdf
    text = "\n".join(pages)
    appendix = text[text.index("Appendix A: input files\nEvery input file") :]
    for path in _case_files():
        digest = hashlib.sha256(path.read_bytes()).hexdigest()
        assert digest in appendix.replace("\n", ""), path
        first = next(line for line in path.read_text(encoding="utf-8").splitlines() if line.startswith("command:"))
        assert first in appendix


def test_appendix_b_states_the_expectations_met(examples_pdf):
    """Appendix B counts every expectation the example files state (one line of an ``expect:``
    block each, counted here from the YAML), all met (tests/test_examples.py checks them)."""
    _, pages, result = examples_pdf
    total = sum(len(case.get("expect", {})) for f in _case_files() for case in yaml.safe_load(f.read_text())["cases"])
    assert total > 100
    last = pages[-1]
    assert f"{total} of {total} expectations met" in last
    assert "actions-cli 0.1.0" in last
    assert f"{total} of {total} expectations met" in result.stderr


# --------------------------------------------------------------------------- smaller packages


@pytest.fixture
def mixed(tmp_path):
    """A folder with one file of each command."""
    folder = tmp_path / "job"
    folder.mkdir()
    for rel in (
        "impact/section4-hard-projectile.yaml",
        "seismic/melbourne-office.yaml",
        "pier-collision/car-park-column.yaml",
    ):
        shutil.copy(EXAMPLES / rel, folder / rel.split("/")[1])
    return folder


def test_html_package(tmp_path, mixed):
    out = tmp_path / "out" / "job.html"
    result = _invoke("package", mixed, "-o", out)
    assert result.exit_code == 0, result.output
    html = out.read_text(encoding="utf-8")
    for anchor in ("summary", "assumptions", "references", "appendix-a", "appendix-b", "case-1", "case-3"):
        assert f'href="#{anchor}"' in html and f'id="{anchor}"' in html
    assert html.count('<section class="case"') == 3
    assert html.count('<h1 class="part"') == 5  # three files, two appendices
    assert '<pre class="yaml">' in html  # the inputs, highlighted
    for path in mixed.iterdir():
        assert hashlib.sha256(path.read_bytes()).hexdigest() in html
    assert re.search(r"<strong>(\d+) of \1 expectations met</strong>", html)
    # the cover comes from the first file's project: (no package.yaml), the calc number from -o
    assert "Calc no.</th><td>job</td>" in html


def test_nothing_written_when_any_input_is_invalid(tmp_path, mixed):
    (mixed / "zz-bad.yaml").write_text(SECTION4.replace("mass: 10 kg", "mass: 10 m"), encoding="utf-8")
    out = tmp_path / "out" / "job.pdf"
    result = _invoke("package", mixed, "-o", out)
    assert result.exit_code == 2
    assert "zz-bad.yaml:5: cases[0].projectile.mass" in result.stderr
    assert not out.exists() and not out.parent.exists()


def test_invalid_package_yaml_is_reported_by_key(tmp_path, mixed):
    (mixed / "package.yaml").write_text("project:\n  title: Job\n  revisions: [{rev: A}]\n", encoding="utf-8")
    out = tmp_path / "out" / "job.pdf"
    result = _invoke("package", mixed, "-o", out)
    assert result.exit_code == 2
    assert "package.yaml:3: project.revisions[0].description: required key is missing" in result.stderr
    assert not out.exists()


def test_the_output_must_be_pdf_or_html(tmp_path, mixed):
    result = _invoke("package", mixed, "-o", tmp_path / "job.docx")
    assert result.exit_code == 2 and "must be a .pdf or an .html file" in result.stderr
    assert not (tmp_path / "job.docx").exists()


def test_expectations_not_met_are_stated_and_fail(tmp_path, mixed):
    path = mixed / "section4-hard-projectile.yaml"
    text = path.read_text(encoding="utf-8")
    path.write_text(re.sub(r"reaction_force: [^\n]+", "reaction_force: 5 kN ± 1%", text, count=1), encoding="utf-8")
    out = tmp_path / "out" / "job.pdf"
    result = _invoke("package", mixed, "-o", out)
    assert result.exit_code == 1
    assert "1 expectations not met" in result.stderr
    last = page_texts(out.read_bytes())[-1]
    met, total = re.search(r"(\d+) of (\d+) expectations met", last).groups()
    assert int(total) - int(met) == 1


def test_check_and_the_commands_skip_package_yaml(tmp_path, mixed):
    (mixed / "package.yaml").write_text("project: {title: Job}\n", encoding="utf-8")
    files, _ = discovery.discover([mixed])
    assert "package.yaml" not in {f.name for f in files}
    with_cover, _ = discovery.discover([mixed], with_package=True)
    assert "package.yaml" in {f.name for f in with_cover}
