"""antsmc_ndo with its boundary layer phi widened, alone, against itself as tuned: the base
controller's own accuracy-chattering front that ``pipe-robot train --base-gains`` moves an
agent's base along (docs/levers.md). Mean relative change per episode on the validation seeds.

    python docs/base_boundary_layer.py --seeds 50 [--factors 1.1,1.25,1.5,2,3]
"""

from __future__ import annotations

import argparse
import dataclasses

import numpy as np
from select_residual import add_validation_seeds, validation_seeds

from baselines import default_gains
from evaluation.episodes import episode_rows


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--factors", default="1.1,1.25,1.5,2,3", help="comma-separated multipliers on phi")
    add_validation_seeds(parser)
    args = parser.parse_args()
    seeds = validation_seeds(parser, args.seeds)
    try:
        factors = [float(f) for f in args.factors.split(",")]
    except ValueError:
        parser.error(f"--factors must be comma-separated numbers, got {args.factors!r}")
    if any(not f > 0 for f in factors):
        parser.error(f"--factors must all be > 0, got {args.factors!r}")
    tuned = default_gains("antsmc_ndo")
    reference = episode_rows("antsmc_ndo", "randomized", seeds, gains=tuned)[0]
    print("| phi | RMSE x | RMSE θ | chattering | failed |\n|---|---|---|---|---|")
    for factor in factors:
        sliding = dataclasses.replace(tuned.sliding, phi=tuple(factor * p for p in tuned.sliding.phi))
        rows = episode_rows("antsmc_ndo", "randomized", seeds, gains=dataclasses.replace(tuned, sliding=sliding))[0]
        change = {k: np.mean([r[k] / b[k] - 1.0 for r, b in zip(rows, reference, strict=True)])
                  for k in ("rmse_x", "rmse_theta", "chattering")}
        print(f"| x{factor:g} | {change['rmse_x']:+.1%} | {change['rmse_theta']:+.1%} | {change['chattering']:+.1%} "
              f"| {sum(r['failed'] for r in rows)}/{len(rows)} |")


if __name__ == "__main__":
    main()
