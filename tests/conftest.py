import pathlib

import pytest

from planner.subject import study_subject

REPO = pathlib.Path(__file__).resolve().parents[1]
EXAMPLES = REPO / "examples"


@pytest.fixture(scope="session")
def average():
    return study_subject()
