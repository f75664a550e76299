"""Numeric kernels emitted by tools/regenerate.py from derivations/. Do not edit."""
