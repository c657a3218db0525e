"""Exceptions the command line maps to exit codes (2: bad input, 1: anything else)."""
from __future__ import annotations


class SceneError(ValueError):
    """A scene (or config) that is refused before any step runs. `problems` lists every reason,
    each naming the key and what is allowed."""

    def __init__(self, problems: list[str] | str):
        self.problems = [problems] if isinstance(problems, str) else list(problems)
        super().__init__("; ".join(self.problems))


class InstabilityError(RuntimeError):
    """A run that went unstable: the step, the cause, and what had been recorded until then."""

    def __init__(self, step: int, cause: str, partial=None):
        self.step = step
        self.cause = cause
        self.partial = partial
        super().__init__(f"unstable at step {step}: {cause}")


class TimeBudgetExhausted(RuntimeError):
    """A run stopped at its time budget (a cluster job's limit) after writing its checkpoint: the
    same command resumes it."""

    def __init__(self, step: int, checkpoint):
        self.step = step
        self.checkpoint = checkpoint
        super().__init__(f"stopped at step {step} for its time budget; checkpoint {checkpoint}")
