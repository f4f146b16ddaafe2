"""`actions package --jobs 2` writes the same bytes as a serial run."""

from __future__ import annotations

import shutil

import pytest
from conftest import EXAMPLES


@pytest.mark.usefixtures("drawn_afresh")
def test_package_with_two_jobs_is_byte_identical_to_serial(cli, tmp_path):
    folder = tmp_path / "cases"
    folder.mkdir()
    for name in ("impact/section4-hard-projectile.yaml", "seismic/paper-table-1.yaml"):
        shutil.copy(EXAMPLES / name, folder / name.split("/")[1])
    outs = []
    for jobs in ("1", "2"):
        out = tmp_path / f"jobs{jobs}" / "package.pdf"
        result = cli("package", folder, "-o", out, "--jobs", jobs, "--quiet")
        assert result.exit_code == 0, result.output
        outs.append(out.read_bytes())
    assert outs[0] == outs[1]
    assert outs[0].startswith(b"%PDF")
