"""Numba's on-disk cache must not outlive an edit of a module a kernel compiles in."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

KERNEL = '''
import numba
from cachedemo import layout
from pipe_robot_env.kernel import key_caches_on_sources


@numba.njit(cache=True)
def column():
    return layout.COLUMN

{keying}
print(column())
'''


def _run(folder: Path, module: str) -> str:
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(folder), *sys.path]), "PYTHONDONTWRITEBYTECODE": "1"}
    done = subprocess.run([sys.executable, "-c", f"import cachedemo.{module}"], env=env, capture_output=True,
                          text=True, timeout=120, check=True)
    return done.stdout.strip()


def test_a_cached_kernel_recompiles_when_a_module_it_draws_on_changes(tmp_path: Path) -> None:
    package = tmp_path / "cachedemo"
    package.mkdir()
    (package / "__init__.py").write_text("")
    (package / "layout.py").write_text("COLUMN = 7\n")
    (package / "keyed.py").write_text(KERNEL.format(keying='key_caches_on_sources(globals(), ("cachedemo",))'))
    (package / "plain.py").write_text(KERNEL.format(keying=""))
    assert (_run(tmp_path, "keyed"), _run(tmp_path, "plain")) == ("7", "7")
    assert any((package / "__pycache__").glob("keyed.column-*.nbi"))  # the cache was written
    (package / "layout.py").write_text("COLUMN = 12\n")
    # Numba alone serves the stale constant from its cache (what the keying is for) ...
    assert _run(tmp_path, "plain") == "7"
    # ... while the keyed kernel sees the layout's edit
    assert _run(tmp_path, "keyed") == "12"
    assert _run(tmp_path, "keyed") == "12"  # and caches the new one


def test_a_numba_without_the_hook_leaves_the_kernel_uncached_rather_than_stale() -> None:
    import numba
    from numba.core.caching import NullCache

    from pipe_robot_env.kernel import key_caches_on_sources

    @numba.njit(cache=True)
    def one() -> int:
        return 1

    del one._cache._cache_file._source_stamp  # type: ignore[attr-defined]  # as if a Numba release renamed it
    key_caches_on_sources({"one": one}, ("tests",))
    assert isinstance(one._cache, NullCache)  # type: ignore[attr-defined]
    assert one() == 1
