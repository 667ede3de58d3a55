"""The experiments behind the published pages: each module regenerates a page or a figure under
``docs/`` (``python -m experiments.NAME --help``), and :mod:`experiments.release` installs what
a release ships (tuned gains, the chosen agents). Not part of the library: install with
``pip install -e ".[experiments]"``. Seeds, goals and tolerances are in :mod:`experiments.protocol`.
"""
