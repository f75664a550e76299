"""Developer tools: code regeneration, benchmarks, long validations."""
