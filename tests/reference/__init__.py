"""Independent reference computations used by the tests (not part of the granseg package)."""
