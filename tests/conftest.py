from pathlib import Path

import pytest


@pytest.fixture
def repo_root():
    """The repository's root folder (examples/ lives there)."""
    return Path(__file__).resolve().parent.parent
