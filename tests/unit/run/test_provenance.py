"""A dataset names the code that ran it: the git revision as it was when the run started, not
when it ended (a commit made during a 3-hour run stamped case B2's dataset before this)."""
from solver.contract import files
from solver.run import loop
from tests.conftest import run_shipped


def test_a_commit_made_during_a_run_does_not_stamp_its_dataset(monkeypatch):
    files._provenance.cache_clear()
    head = {"rev": "rev-at-start"}
    monkeypatch.setattr(files, "git_revision", lambda: head["rev"])
    finish = loop.finish

    def commit_then_finish(*args, **kwargs):  # a commit lands after the last step, before the dataset is made
        head["rev"] = "rev-committed-meanwhile"
        return finish(*args, **kwargs)

    monkeypatch.setattr(loop, "finish", commit_then_finish)
    try:
        ds = run_shipped("couette", "run.steps=20", "output.interval=10")
        assert ds.attrs["git_revision"] == "rev-at-start"
    finally:
        files._provenance.cache_clear()
