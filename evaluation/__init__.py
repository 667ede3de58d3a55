"""Robustness evaluation of classical and learned controllers."""
