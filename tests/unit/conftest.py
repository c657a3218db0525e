"""Fixtures of the unit tests."""
import shutil

import pytest


@pytest.fixture
def counted_catalogue(tmp_path, monkeypatch):
    """A copy of config/cases.yaml and the list of the validations made of it (each a path),
    for the tests that the catalogue is read once per content of the file."""
    from solver.config import catalogue
    from solver.config.paths import CASES

    calls = []
    real = catalogue.validated_file
    monkeypatch.setattr(catalogue, "validated_file", lambda p, s: calls.append(p) or real(p, s))
    f = tmp_path / "cases.yaml"
    shutil.copy(CASES, f)
    return f, calls
