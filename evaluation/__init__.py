"""Robustness evaluation of classical and learned controllers (issue 5)."""
