# antsmc_ndo's tuned gains with the boundary layer phi x2.0 (the rest as tuned): a base that chatters less
sliding:
  phi: [0.151827, 0.378934]
