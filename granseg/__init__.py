"""granseg: segregation of an intruder in a heated granular dense gas."""
