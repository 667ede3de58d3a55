# The antsmc_ndo gains the identification experiments record their logs with (identify_calibration,
# identify_validation, identify_closed_loop): the 300-trial tuning's, shipped when the ranges' floors were
# calibrated, fixed here so that retuning the ladder leaves the logs, and the identification's results, as they are.
# antsmc_ndo tuned by pipe-robot tune on randomized, seeds 30000..30019: trial 250 of 300, objective 0.9383 (normalized RMSE 0.5195 + 0.1 x chattering 4.187)
adaptive:
  eta: 6.1073238103088965
ndo:
  gain: 60.70919170078633
observer:
  eps: 0.013304722554297772
sliding:
  gamma: 0.6744716317412983
  k1:
  - 0.06446488098053364
  - 56.302367149219194
  k2:
  - 8.379250311227263
  - 46.21899983009868
  mu: 0.13399010231314604
  phi:
  - 0.6031988625044407
  - 1.1058172588783992
  reaching:
  - 87.0692625046778
  - 11.836717249780946
