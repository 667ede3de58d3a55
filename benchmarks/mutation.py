"""Mutation testing of the physics, the control laws, the statistics and the runner, with cosmic-ray.

Too slow for CI: a mutant of a Numba kernel costs a recompilation (5-15 s) plus its tests. Run it
from the repository root, in a venv that has the project's dev dependencies and cosmic-ray
(``pip install cosmic-ray``), at low priority, beside other work::

    nice -n 15 python benchmarks/mutation.py stats reference     # some targets
    nice -n 15 python benchmarks/mutation.py --all               # every target (hours)
    python benchmarks/mutation.py --list                         # the targets
    python benchmarks/mutation.py --report stats                 # re-read a finished session

Each target mutates one module, or only some of its functions, and runs only the fast tests that
guard it. Everything happens in a scratch copy of the tree under ``--out`` (default
``mutation-results/``), so the working tree is never edited. A session can be interrupted and
resumed: cosmic-ray keeps its work list in ``<out>/<target>.sqlite``.

Numba: the kernels are compiled with ``cache=True``, and a cached kernel is not recompiled when a
module it inlines changes. So the baseline run fills a template cache, and each mutant runs with a
fresh copy of it from which the packages that the mutated module compiles into are deleted.

The report (``<out>/<target>.md``) lists killed / total and every survivor with its diff. A
survivor is either equivalent (no test can tell it apart: name it in ``EQUIVALENT`` below with the
reason) or a gap in the tests.
"""

from __future__ import annotations

import argparse
import ast
import os
import shutil
import subprocess
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


@dataclass(frozen=True)
class Target:
    module: str
    """The file to mutate, relative to the repository root."""
    tests: tuple[str, ...]
    """pytest arguments: the fast tests that guard it (run with -x, cheapest first)."""
    functions: tuple[str, ...] = ()
    """Mutate only these top-level functions (all of the module if empty)."""
    stale: tuple[str, ...] = ()
    """Packages whose Numba cache a mutant invalidates (the module's own and those it compiles into)."""
    timeout: float = 300.0
    """Seconds per mutant before it counts as killed (a mutant may loop forever)."""
    float_code: bool = False
    """Numba float arithmetic: skip replacements by bitwise operators, which do not type-check on
    floats (each would cost a failed compilation to be killed)."""
    note: str = field(default="", compare=False)


KERNEL_DEPENDENTS = ("pipe_robot_env", "agents")  # agents' fused kernel inlines the plant's step
TARGETS: dict[str, Target] = {
    "stats": Target("evaluation/stats.py", ("tests/test_stats.py",), timeout=120),
    "reference": Target("pipe_robot_env/kernel.py", ("tests/test_references.py",), ("reference",),
                        KERNEL_DEPENDENTS, float_code=True),
    "friction": Target(
        "pipe_robot_env/kernel.py",
        ("tests/test_friction_laws.py", "tests/test_friction_symmetry.py", "tests/test_physics.py"),
        ("stribeck_level", "_exp_neg", "_one_minus_exp_neg", "smooth_sign", "static_friction", "lugre_substep",
         "lugre_force", "true_acceleration"), KERNEL_DEPENDENTS, float_code=True),
    "plant": Target(
        "pipe_robot_env/kernel.py", ("tests/test_physics.py", "tests/test_reward.py", "tests/test_env.py"),
        ("rotate", "external_wrench", "_next_uniform", "_normal_pair", "_measure", "_track", "_observe",
         "observe_env", "_lumped_disturbance", "_integrate_tick", "advance_env", "clip_actions", "copy_returns_env"),
        KERNEL_DEPENDENTS, float_code=True),
    "terms": Target("pipe_robot_env/terms.py",
                       ("tests/test_friction_laws.py", "tests/test_dynamics_symbolic.py", "tests/test_physics.py"),
                       stale=("pipe_robot_env", "baselines", "agents"), float_code=True),
    "control": Target("baselines/kernel.py",
                      ("tests/test_control_laws.py", "tests/test_baselines.py", "tests/test_ndo_efficacy.py",
                       "tests/test_agents.py::test_residual_is_added_before_saturation_and_seen_by_the_base"),
                      stale=("baselines", "agents"), float_code=True),
    "observers": Target("baselines/observers.py", ("tests/test_control_laws.py", "tests/test_baselines.py")),
    "runner": Target("evaluation/runner.py", ("tests/test_evaluation.py",), timeout=600,
                     note="supported; the runner is being rewritten, so its score is not kept yet"),
}

# Survivors that no test can tell from the original, keyed by (target, original line, mutated line)
# as the report prints them (stripped), with the reason.
_SIZE_0 = "sizes are never negative"
_TAYLOR = "the Taylor branch and the library agree to rounding on both sides of 1e-3: a shortcut, not a law"
_BELOW_ROUNDING = "(Fs - Fc) exp(-40) is below the rounding of Fc"
_SIZE_1 = "one value resampled is that value: the bootstrap returns (x0, x0) too"
EQUIVALENT: dict[tuple[str, str, str], str] = {
    ("stats", "keep = np.isfinite(a) & np.isfinite(b) & (b != 0)",
     "keep = np.isfinite(a) * np.isfinite(b) & (b != 0)"): "* is & on booleans",
    ("stats", "keep = np.isfinite(a) & np.isfinite(b) & (b != 0)",
     "keep = np.isfinite(a) & np.isfinite(b) * (b != 0)"): "* is & on booleans",
    ("stats", "if x.size == 0:", "if x.size <= 0:"): _SIZE_0,
    ("stats", "if a.size == 0:", "if a.size <= 0:"): _SIZE_0,
    ("stats", "if x.size == 1:", "if x.size <= 1:"): "size 0 has returned already",
    ("stats", "if x.size == 1:", "if x.size < 1:"): _SIZE_1,
    ("stats", "if x.size == 1:", "if x.size == 0:"): _SIZE_1,
    ("stats", "return float(x[0]), float(x[0])", "return float(x[ -1]), float(x[0])"): "x has one element here",
    ("stats", "return float(x[0]), float(x[0])", "return float(x[0]), float(x[ -1])"): "x has one element here",
    ("stats", 'return {"n": int(x.size), "mean": float(x.mean()), "std": float(x.std(ddof=1)) if x.size > 1 else 0.0,',
     'return {"n": int(x.size), "mean": float(x.mean()), "std": float(x.std(ddof=1)) if x.size != 1 else 0.0,'):
        "size 0 has returned already",
    ("reference", "if a != 0.0:", "if a != -1.0:"): "a zero amplitude adds zero anyway; amplitudes are >= 0",
    ("reference", "if t <= t0:", "if t < t0:"): "at t = t0 the move adds delta * 0",
    ("reference", "if tau >= 1.0:", "if tau > 1.0:"): "at tau = 1 the polynomial is delta, its slopes zero",
    ("reference", "for k in range((ref.shape[0] - REF_SEGMENTS) // 3):",
     "for k in range((ref.shape[ -1] - REF_SEGMENTS) // 3):"): "a row is one-dimensional",
    ("plant", "return (float(z >> np.uint64(11)) + 1.0) * (1.0 / 9007199254740992.0)",
     "return (float(z >> np.uint64(11)) * 1.0) * (1.0 / 9007199254740992.0)"):
        "(0, 1] becomes [0, 1): the polar method rejects 0 anyway, and it comes once in 2^53 draws",
    ("control", "if kind == CTC:", "if kind <= CTC:"): "PID, the only kind below CTC, took its own branch before",
    ("control", "if kind == PID and not saturated:", "if kind >= PID and not saturated:"):
        "only PID reads its integrator, which no signal shows",
    ("control", "saturated = abs(tau) > limit", "saturated = abs(tau) >= limit"):
        "at |tau| = limit the clipped torque is tau either way",
    ("control", "terminal = kind == NTSMC or kind == NTSMC_NDO or kind == ANTSMC_NDO",
     "terminal = kind >= NTSMC or kind == NTSMC_NDO or kind == ANTSMC_NDO"): "the kinds from NTSMC up are those three",
    ("reference", "break", "continue"): "segments are sorted: every later one starts later still",
    ("reference", "for k in range((ref.shape[0] - REF_SEGMENTS) // 3):",
     "for k in range((ref.shape[0] - REF_SEGMENTS) // 2):"):
        "reference_width leaves an unused segment (t0 = inf) that ends the loop first",
    ("reference", "for k in range((ref.shape[0] - REF_SEGMENTS) // 3):",
     "for k in range((ref.shape[0] - REF_SEGMENTS) / 3):"): "the width is 3 per segment: the quotient is whole",
    ("friction", "if x < 1e-3:", "if x == 1e-3:"): _TAYLOR,
    ("friction", "if x < 1e-3:", "if x <= 1e-3:"): _TAYLOR,
    ("friction", "if r2 > 40.0:  # exp(-40) < 5e-18: below the rounding of coulomb",
     "if r2 > 41.0:  # exp(-40) < 5e-18: below the rounding of coulomb"): _BELOW_ROUNDING,
    ("friction", "if r2 > 40.0:  # exp(-40) < 5e-18: below the rounding of coulomb",
     "if r2 > 39.0:  # exp(-40) < 5e-18: below the rounding of coulomb"): _BELOW_ROUNDING,
    ("friction", "if r2 > 40.0:  # exp(-40) < 5e-18: below the rounding of coulomb",
     "if r2 == 40.0:  # exp(-40) < 5e-18: below the rounding of coulomb"): _BELOW_ROUNDING,
    ("friction", "if r2 > 40.0:  # exp(-40) < 5e-18: below the rounding of coulomb",
     "if r2 >= 40.0:  # exp(-40) < 5e-18: below the rounding of coulomb"): _BELOW_ROUNDING,
    ("friction", "if rate_h < 1e-12:", "if rate_h <= 1e-12:"): "at rate_h = 1e-12 both branches agree to 1e-12",
    ("friction", "if abs(r) > 20.0:", "if abs(r) > 21.0:"): "beyond 19, tanh is within an ulp of +-1",
    ("friction", "if abs(r) > 20.0:", "if abs(r) > 19.0:"): "beyond 19, tanh is within an ulp of +-1",
}

OPERATORS_EXCLUDED = (
    "core/RemoveDecorator",  # dropping @njit: the kernel no longer compiles, trivially killed
)
BITWISE_TARGETS = r"core/ReplaceBinaryOperator_\w+_(BitOr|BitAnd|BitXor|LShift|RShift)$"


def function_lines(path: Path, names: tuple[str, ...]) -> list[str]:
    """'start-end' line ranges of the named top-level functions."""
    tree = ast.parse(path.read_text())
    spans = {node.name: f"{node.lineno}-{node.end_lineno}" for node in tree.body
             if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef)}
    missing = sorted(set(names) - set(spans))
    if missing:
        raise SystemExit(f"{path}: no top-level function(s) {missing}")
    return [spans[name] for name in names]


def scratch_tree(out: Path) -> Path:
    """A copy of the files git knows of (tracked, or new and not ignored), as they are on disk;
    without bytecode, which could be stale for a mutant written within the second of the original."""
    tree = out / "tree"
    for cache in tree.rglob("__pycache__"):
        shutil.rmtree(cache)
    listed = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard", "-z"], cwd=ROOT,
                            check=True, capture_output=True).stdout.decode().split("\0")
    for rel in filter(None, listed):
        src = ROOT / rel
        if src.is_file():
            dst = tree / rel
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dst)
    return tree


def write_runner(tree: Path, name: str, target: Target) -> Path:
    """The per-mutant test command: a fresh copy of the warm Numba cache without the stale packages."""
    template = tree / ".numba-template"
    script = tree / f".run-{name}.sh"
    stale = " ".join(f'"$cache"/{package}_*' for package in target.stale)
    tests = " ".join(target.tests)
    script.write_text(f"""#!/bin/bash
cache=$(mktemp -d)
trap 'rm -rf "$cache"' EXIT
cp -r {template}/. "$cache"/
rm -rf {stale}
cd {tree}
NUMBA_CACHE_DIR="$cache" PYTHONPATH={tree} {sys.executable} -m pytest -x -q -p no:cacheprovider {tests}
""")
    script.chmod(0o755)
    return script


def write_config(tree: Path, out: Path, name: str, target: Target, runner: Path) -> Path:
    lines = ""
    if target.functions:
        ranges = ", ".join(f'"{r}"' for r in function_lines(tree / target.module, target.functions))
        lines = f'\n[cosmic-ray.filters.line-filter.lines]\n"{target.module}" = [{ranges}]\n'
    operators = OPERATORS_EXCLUDED + ((BITWISE_TARGETS,) if target.float_code else ())
    excluded = ", ".join(f"'{op}'" for op in operators)  # TOML literal strings: no escapes
    config = out / f"{name}.toml"
    config.write_text(f"""[cosmic-ray]
module-path = "{target.module}"
timeout = {target.timeout}
excluded-modules = []
test-command = "{runner}"

[cosmic-ray.distributor]
name = "local"

[cosmic-ray.filters.operators-filter]
exclude-operators = [{excluded}]
{lines}""")
    return config


def cosmic(tool: str, *args: str | Path, cwd: Path) -> None:
    exe = Path(sys.executable).with_name(tool)
    subprocess.run([str(exe), *map(str, args)], cwd=cwd, check=True)


def init_session(name: str, out: Path) -> tuple[Path, Path]:
    """The target's config and session (created and filtered on first use)."""
    target = TARGETS[name]
    tree = out / "tree"
    runner = write_runner(tree, name, target)
    config = write_config(tree, out, name, target, runner)
    session = out / f"{name}.sqlite"
    if not session.exists():
        cosmic("cosmic-ray", "init", config, session, cwd=tree)
        cosmic("cr-filter-operators", session, config, cwd=tree)
        if target.functions:
            cosmic("cr-filter-lines", session, "--config", config, cwd=tree)
    return config, session


def run(name: str, out: Path) -> None:
    target = TARGETS[name]
    tree = out / "tree"
    config, session = init_session(name, out)
    # the baseline must pass; it also fills the template cache every mutant starts from
    template = tree / ".numba-template"
    template.mkdir(exist_ok=True)
    started = time.perf_counter()
    env = {**os.environ, "NUMBA_CACHE_DIR": str(template), "PYTHONPATH": str(tree), "PYTHONDONTWRITEBYTECODE": "1"}
    baseline = subprocess.run([sys.executable, "-m", "pytest", "-x", "-q", "-p", "no:cacheprovider", *target.tests],
                              cwd=tree, env=env)
    if baseline.returncode != 0:
        raise SystemExit(f"{name}: the tests fail without any mutation; fix them first")
    print(f"{name}: baseline passed in {time.perf_counter() - started:.0f} s; running the mutants", flush=True)
    cosmic("cosmic-ray", "exec", config, session, cwd=tree)
    report(name, out)


SAMPLED_OUT = "sampled out"


def sample_pending(session: Path, fraction: float) -> None:
    """Mark all but a seeded random ``fraction`` of the pending mutants as skipped ("sampled out")."""
    import random

    from cosmic_ray.work_db import use_db
    from cosmic_ray.work_item import WorkerOutcome, WorkResult

    with use_db(str(session)) as db:
        pending = sorted(item.job_id for item in db.pending_work_items)
        keep = set(random.Random(0).sample(pending, round(fraction * len(pending))))
        dropped = [job for job in pending if job not in keep]
        if dropped:
            db.set_multiple_results(dropped, WorkResult(output=SAMPLED_OUT, worker_outcome=WorkerOutcome.SKIPPED))
    print(f"{session.stem}: {len(keep)} of {len(pending)} pending mutants kept in the sample")


def forget_survivors(session: Path) -> None:
    """Drop the survivors' results so that ``cosmic-ray exec`` runs them again."""
    import sqlite3

    with sqlite3.connect(session) as db:
        gone = db.execute("DELETE FROM work_results WHERE test_outcome = 'SURVIVED'").rowcount
    print(f"{session.stem}: {gone} survivors to run again")


def report(name: str, out: Path) -> dict[str, int]:
    """Write ``<out>/<name>.md`` and return the counts."""
    from cosmic_ray.work_db import WorkDB, use_db
    from cosmic_ray.work_item import TestOutcome, WorkerOutcome

    counts = {"killed": 0, "survived": 0, "equivalent": 0, "incompetent": 0, "skipped": 0, "sampled out": 0,
              "pending": 0}
    survivors = []
    annotations = annotation_spans(out / "tree" / TARGETS[name].module)
    with use_db(str(out / f"{name}.sqlite"), WorkDB.Mode.open) as db:
        results = dict(db.results)
        for item in db.work_items:
            result = results.get(item.job_id)
            if result is None:
                counts["pending"] += 1
            elif result.worker_outcome == WorkerOutcome.SKIPPED:
                counts["sampled out" if result.output == SAMPLED_OUT else "skipped"] += 1
            elif result.test_outcome == TestOutcome.SURVIVED:
                start = tuple(item.mutations[0].start_pos)
                reason = equivalence(name, result.diff or "", start, annotations)  # type: ignore[arg-type]
                counts["equivalent" if reason else "survived"] += 1
                survivors.append((item, result, reason))
            elif result.test_outcome == TestOutcome.INCOMPETENT:
                counts["incompetent"] += 1
            else:
                counts["killed"] += 1
    relevant = counts["killed"] + counts["survived"]
    score = counts["killed"] / relevant if relevant else float("nan")
    lines = [f"# Mutation testing: {name} ({TARGETS[name].module})", "",
             f"killed {counts['killed']} of {relevant} non-equivalent mutants ({100 * score:.1f}%); "
             f"{counts['equivalent']} equivalent, {counts['incompetent']} incompetent, "
             f"{counts['pending']} not run, {counts['sampled out']} sampled out, {counts['skipped']} filtered out",
             ""]
    for item, result, reason in survivors:
        mutation = item.mutations[0]
        lines.append(f"## {'equivalent' if reason else 'SURVIVED'}: {mutation.operator_name} "
                     f"line {mutation.start_pos[0]}" + (f" ({reason})" if reason else ""))
        _, minus, plus = _diff_key(name, result.diff or "")
        lines += ["```diff", f"- {minus}", f"+ {plus}", "```", ""]
    (out / f"{name}.md").write_text("\n".join(lines))
    print(lines[2])
    return counts


def annotation_spans(path: Path) -> list[tuple[tuple[int, int], tuple[int, int]]]:
    """(start, end) positions of the annotations of a module that postpones them (PEP 563): their
    text is never evaluated, so a mutant inside one cannot change behaviour."""
    source = path.read_text()
    if "from __future__ import annotations" not in source:
        return []
    spans = []
    for node in ast.walk(ast.parse(source)):
        annotations = []
        if isinstance(node, ast.arg | ast.AnnAssign) and node.annotation is not None:
            annotations.append(node.annotation)
        if isinstance(node, ast.FunctionDef | ast.AsyncFunctionDef) and node.returns is not None:
            annotations.append(node.returns)
        spans += [((a.lineno, a.col_offset), (a.end_lineno, a.end_col_offset)) for a in annotations]
    return spans


def equivalence(name: str, diff: str, position: tuple[int, int] | None = None,
                annotations: list[tuple[tuple[int, int], tuple[int, int]]] | None = None) -> str | None:
    """Why a survivor is equivalent, or None if it is a gap in the tests."""
    key = _diff_key(name, diff)
    if key in EQUIVALENT:
        return EQUIVALENT[key]
    if position is not None and any(start <= position < end for start, end in annotations or ()):
        return "inside an annotation, which `from __future__ import annotations` never evaluates"
    _, minus, plus = key
    compiled_is = any(plus == minus.replace(f" {a} ", f" {b} ", 1) for a, b in (("==", "is"), ("!=", "is not")))
    if TARGETS[name].float_code and compiled_is:
        return "compiled by Numba, `is` between integers is `==`"
    return None


def _diff_key(name: str, diff: str) -> tuple[str, str, str]:
    """(target, first removed line, first added line) of a mutant's diff, stripped."""
    lines = [line for line in diff.splitlines() if not line.startswith(("---", "+++"))]
    minus = next((line[1:].strip() for line in lines if line.startswith("-")), "")
    plus = next((line[1:].strip() for line in lines if line.startswith("+")), "")
    return name, minus, plus


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("targets", nargs="*", help=f"some of: {', '.join(TARGETS)}")
    parser.add_argument("--all", action="store_true", help="every target")
    parser.add_argument("--list", action="store_true", help="list the targets and exit")
    parser.add_argument("--report", action="store_true", help="only rewrite the reports of finished sessions")
    parser.add_argument("--retest-survivors", action="store_true",
                        help="run the survivors of finished sessions again (after adding tests)")
    parser.add_argument("--sample", type=float, default=None, metavar="FRACTION",
                        help="run only a seeded random FRACTION of the pending mutants (an unbiased estimate "
                             "of the score when the whole module would take too long)")
    parser.add_argument("--out", type=Path, default=ROOT / "mutation-results", help="sessions, reports, scratch tree")
    args = parser.parse_args()
    if args.list:
        for name, t in TARGETS.items():
            scope = f" ({', '.join(t.functions)})" if t.functions else ""
            print(f"{name:10s} {t.module}{scope}; tests: {' '.join(t.tests)}" + (f"; {t.note}" if t.note else ""))
        return
    names = list(TARGETS) if args.all else args.targets
    unknown = sorted(set(names) - set(TARGETS))
    if unknown or not names:
        parser.error(f"name targets among {', '.join(TARGETS)} (unknown: {unknown})")
    args.out = args.out.resolve()
    args.out.mkdir(parents=True, exist_ok=True)
    if args.report:
        for name in names:
            report(name, args.out)
        return
    scratch_tree(args.out)  # afresh: an interrupted run may have left a mutant on disk
    if args.retest_survivors:
        for name in names:
            forget_survivors(args.out / f"{name}.sqlite")
    if args.sample is not None:
        for name in names:
            init_session(name, args.out)
            sample_pending(args.out / f"{name}.sqlite", args.sample)
    for name in names:
        run(name, args.out)


if __name__ == "__main__":
    main()
